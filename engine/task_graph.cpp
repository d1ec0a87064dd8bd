#include "task_graph.hpp"

#include <oneapi/tbb/flow_graph.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <map>
#include <stdexcept>

namespace sph::engine {

namespace flow = tbb::flow;

struct TaskGraph::Impl {
  flow::graph graph;
  flow::broadcast_node<flow::continue_msg> start{graph};
  std::deque<flow::continue_node<flow::continue_msg>> nodes;  // deque: stable addresses
  std::vector<std::vector<NodeId>> predecessors;
  std::vector<std::exception_ptr> failures;
  // A node that failed or was skipped is broken; its dependents skip. Predecessors finish
  // before a node starts (the flow graph's messages order them), so plain flags suffice.
  std::deque<bool> broken;
  std::vector<std::function<void()>> bodies;  // the timed, failure-catching bodies
  std::vector<Access> access;
  std::vector<std::vector<bool>> reaches;  // reaches[id][p]: p runs before id
  // The declarations so far: each field's last writer and the readers since that write.
  std::map<std::string, NodeId> last_writer;
  std::map<std::string, std::vector<NodeId>> readers_since_write;

  // The predecessors `access` implies for the next node, without those implied by others.
  std::vector<NodeId> predecessors_of(const Access& a) const {
    std::vector<NodeId> after;
    auto writer = [&](const std::string& f) {
      if (auto w = last_writer.find(f); w != last_writer.end()) after.push_back(w->second);
    };
    for (const auto& f : a.reads) writer(f);
    for (const auto& f : a.writes) {
      writer(f);
      if (auto r = readers_since_write.find(f); r != readers_since_write.end())
        after.insert(after.end(), r->second.begin(), r->second.end());
    }
    std::sort(after.begin(), after.end());
    after.erase(std::unique(after.begin(), after.end()), after.end());
    std::vector<NodeId> direct;  // the transitive reduction: drop p when another q reaches it
    for (NodeId p : after)
      if (std::none_of(after.begin(), after.end(), [&](NodeId q) { return q != p && reaches[q][p]; }))
        direct.push_back(p);
    return direct;
  }
  void declare(NodeId id, const Access& a) {
    for (const auto& f : a.reads)
      if (std::find(a.writes.begin(), a.writes.end(), f) == a.writes.end()) readers_since_write[f].push_back(id);
    for (const auto& f : a.writes) last_writer[f] = id, readers_since_write[f].clear();
  }
};

TaskGraph::TaskGraph() : impl_(std::make_unique<Impl>()) {}
TaskGraph::~TaskGraph() { impl_->graph.wait_for_all(); }

TaskGraph::NodeId TaskGraph::add(std::string name, std::function<void()> body, Access access) {
  const NodeId id = impl_->nodes.size();
  std::vector<NodeId> after = impl_->predecessors_of(access);
  times_.push_back({std::move(name), 0.0, 0});
  impl_->failures.emplace_back();
  impl_->broken.push_back(false);
  impl_->bodies.emplace_back([this, id, body = std::move(body)] {
    bool skip = false;
    for (NodeId p : impl_->predecessors[id]) skip = skip || impl_->broken[p];
    impl_->broken[id] = skip;
    if (skip) return;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      body();
    } catch (...) {
      impl_->failures[id] = std::current_exception();
      impl_->broken[id] = true;
    }
    times_[id].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++times_[id].calls;
  });
  impl_->nodes.emplace_back(impl_->graph, [this, id](const flow::continue_msg&) { impl_->bodies[id](); });
  if (after.empty()) flow::make_edge(impl_->start, impl_->nodes[id]);
  for (NodeId p : after) flow::make_edge(impl_->nodes[p], impl_->nodes[id]);
  std::vector<bool> reaches(id + 1, false);
  for (NodeId p : after) {
    reaches[p] = true;
    for (NodeId q = 0; q < p; ++q) reaches[q] = reaches[q] || impl_->reaches[p][q];
  }
  for (auto& row : impl_->reaches) row.push_back(false);
  impl_->reaches.push_back(std::move(reaches));
  impl_->predecessors.push_back(std::move(after));
  impl_->declare(id, access);
  impl_->access.push_back(std::move(access));
  return id;
}

namespace {
void rethrow_first(std::vector<std::exception_ptr>& failures) {
  for (auto& f : failures)
    if (f) {
      const auto first = f;
      for (auto& g : failures) g = nullptr;
      std::rethrow_exception(first);
    }
}
}  // namespace

void TaskGraph::run() {
  impl_->start.try_put(flow::continue_msg());
  impl_->graph.wait_for_all();
  rethrow_first(impl_->failures);
}

void TaskGraph::run_in_order(const std::function<void(NodeId, bool)>& around) {
  for (NodeId id = 0; id < impl_->bodies.size(); ++id) {
    around(id, false);
    impl_->bodies[id]();
    around(id, true);
  }
  rethrow_first(impl_->failures);
}

const Access& TaskGraph::access(NodeId id) const { return impl_->access.at(id); }

std::vector<std::tuple<std::string, std::string, std::string>> TaskGraph::conflicts() const {
  std::vector<std::tuple<std::string, std::string, std::string>> found;
  auto touches = [](const Access& a, const std::string& f) {
    auto in = [&](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), f) != v.end(); };
    return in(a.reads) || in(a.writes);
  };
  for (NodeId b = 0; b < size(); ++b)
    for (NodeId a = 0; a < b; ++a) {
      if (impl_->reaches[b][a]) continue;
      const Access &x = impl_->access[a], &y = impl_->access[b];
      for (const auto& f : x.writes)
        if (touches(y, f)) found.emplace_back(times_[a].name, times_[b].name, f);
      for (const auto& f : y.writes)
        if (touches(x, f)) found.emplace_back(times_[a].name, times_[b].name, f);
    }
  return found;
}

std::size_t TaskGraph::size() const { return impl_->nodes.size(); }

void TaskGraph::reset_times() {
  for (auto& t : times_) t.seconds = 0.0, t.calls = 0;
}

void TaskGraph::restore_times(const std::vector<double>& seconds, const std::vector<std::size_t>& calls) {
  if (seconds.size() != times_.size() || calls.size() != times_.size())
    throw std::runtime_error("stage times from another graph");
  for (std::size_t k = 0; k < times_.size(); ++k) times_[k].seconds = seconds[k], times_[k].calls = calls[k];
}

std::vector<std::string> TaskGraph::node_names() const {
  std::vector<std::string> names;
  for (const auto& t : times_) names.push_back(t.name);
  return names;
}

std::vector<std::pair<std::string, std::string>> TaskGraph::edges() const {
  std::vector<std::pair<std::string, std::string>> result;
  for (NodeId id = 0; id < impl_->predecessors.size(); ++id)
    for (NodeId p : impl_->predecessors[id]) result.emplace_back(times_[p].name, times_[id].name);
  return result;
}

}  // namespace sph::engine
