#include "task_graph.hpp"

#include <oneapi/tbb/flow_graph.h>

#include <chrono>
#include <deque>
#include <exception>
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
};

TaskGraph::TaskGraph() : impl_(std::make_unique<Impl>()) {}
TaskGraph::~TaskGraph() { impl_->graph.wait_for_all(); }

TaskGraph::NodeId TaskGraph::add(std::string name, std::function<void()> body, std::vector<NodeId> after) {
  const NodeId id = impl_->nodes.size();
  times_.push_back({std::move(name), 0.0, 0});
  impl_->failures.emplace_back();
  impl_->broken.push_back(false);
  impl_->nodes.emplace_back(impl_->graph, [this, id, body = std::move(body)](const flow::continue_msg&) {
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
  if (after.empty()) flow::make_edge(impl_->start, impl_->nodes[id]);
  for (NodeId p : after) flow::make_edge(impl_->nodes[p], impl_->nodes[id]);
  impl_->predecessors.push_back(std::move(after));
  return id;
}

void TaskGraph::run() {
  impl_->start.try_put(flow::continue_msg());
  impl_->graph.wait_for_all();
  for (auto& f : impl_->failures)
    if (f) {
      const auto first = f;
      for (auto& g : impl_->failures) g = nullptr;
      std::rethrow_exception(first);
    }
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
