// The step's task graph (engine/task_graph.cpp): nodes run after their predecessors, a failing
// stage skips its dependents (and only them) and its exception reaches the caller of run(), the
// earliest failure in insertion order wins whatever the scheduling, and a graph runs again after
// a failure.
#include <doctest/doctest.h>
#include <oneapi/tbb/global_control.h>

#include <atomic>
#include <stdexcept>

#include "engine/task_graph.hpp"

using sph::engine::TaskGraph;

namespace {
std::size_t calls(const TaskGraph& g, TaskGraph::NodeId id) { return g.times()[id].calls; }
}  // namespace

TEST_CASE("task graph: every node runs once per run, after all of its predecessors") {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 4);
  TaskGraph g;
  std::atomic<int> clock{0};
  int at[5] = {-1, -1, -1, -1, -1};
  auto stamp = [&](int k) { return [&, k] { at[k] = clock++; }; };
  const auto a = g.add("a", stamp(0));
  const auto b = g.add("b", stamp(1), {a});
  const auto c = g.add("c", stamp(2), {a});
  const auto d = g.add("d", stamp(3), {b, c});
  g.add("e", stamp(4), {d});
  for (int run = 0; run < 20; ++run) {
    g.run();
    CHECK(at[0] < at[1]);
    CHECK(at[0] < at[2]);
    CHECK(at[1] < at[3]);
    CHECK(at[2] < at[3]);
    CHECK(at[3] < at[4]);
  }
  for (TaskGraph::NodeId id = 0; id < g.size(); ++id) CHECK(calls(g, id) == 20);
  CHECK(g.edges() == std::vector<std::pair<std::string, std::string>>{{"a", "b"}, {"a", "c"}, {"b", "d"}, {"c", "d"}, {"d", "e"}});
}

TEST_CASE("task graph: a failing stage skips its dependents, not the others, and its exception reaches run()'s caller") {
  TaskGraph g;
  bool fail = true;
  const auto a = g.add("a", [] {});
  const auto b = g.add("b", [&] {
    if (fail) throw std::runtime_error("b failed");
  }, {a});
  const auto c = g.add("c", [] {}, {b});
  const auto d = g.add("d", [] {}, {c});     // skipped through c
  const auto e = g.add("e", [] {}, {a});     // independent of b
  const auto f = g.add("f", [] {}, {b, e});  // one broken predecessor is enough
  CHECK_THROWS_WITH_AS(g.run(), "b failed", std::runtime_error);
  CHECK(calls(g, a) == 1);
  CHECK(calls(g, b) == 1);
  CHECK(calls(g, c) == 0);
  CHECK(calls(g, d) == 0);
  CHECK(calls(g, e) == 1);
  CHECK(calls(g, f) == 0);
  // The failure is not remembered: the next run that does not fail runs everything.
  fail = false;
  CHECK_NOTHROW(g.run());
  CHECK(calls(g, d) == 1);
  CHECK(calls(g, f) == 1);
}

TEST_CASE("task graph: of two failures the earlier-added node's is rethrown, whatever ran first") {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 4);
  TaskGraph g;
  g.add("slow", [] {
    volatile double x = 0;
    for (int k = 0; k < 100000; ++k) x = x + k;  // finishes after "fast" on most runs
    throw std::runtime_error("slow failed");
  });
  g.add("fast", [] { throw std::logic_error("fast failed"); });
  for (int run = 0; run < 20; ++run) CHECK_THROWS_WITH_AS(g.run(), "slow failed", std::runtime_error);
}
