// The step's task graph (engine/task_graph.cpp): edges follow from what the stages declare they
// read and write, nodes run after their predecessors, a failing stage skips its dependents (and
// only them) and its exception reaches the caller of run(), the earliest failure in insertion
// order wins whatever the scheduling, and a graph runs again after a failure.
#include <doctest/doctest.h>
#include <oneapi/tbb/global_control.h>

#include <atomic>
#include <string>
#include <vector>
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
  g.add("a", stamp(0), {.writes = {"x"}});
  g.add("b", stamp(1), {.reads = {"x"}, .writes = {"y"}});
  g.add("c", stamp(2), {.reads = {"x"}, .writes = {"z"}});
  g.add("d", stamp(3), {.reads = {"y", "z"}, .writes = {"w"}});
  g.add("e", stamp(4), {.reads = {"w"}});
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
  const auto a = g.add("a", [] {}, {.writes = {"x"}});
  const auto b = g.add("b", [&] {
    if (fail) throw std::runtime_error("b failed");
  }, {.reads = {"x"}, .writes = {"y"}});
  const auto c = g.add("c", [] {}, {.reads = {"y"}, .writes = {"z"}});
  const auto d = g.add("d", [] {}, {.reads = {"z"}});                     // skipped through c
  const auto e = g.add("e", [] {}, {.reads = {"x"}, .writes = {"u"}});   // independent of b
  const auto f = g.add("f", [] {}, {.reads = {"y", "u"}});              // one broken predecessor is enough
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
  }, {.writes = {"s"}});
  g.add("fast", [] { throw std::logic_error("fast failed"); }, {.writes = {"f"}});
  for (int run = 0; run < 20; ++run) CHECK_THROWS_WITH_AS(g.run(), "slow failed", std::runtime_error);
}

TEST_CASE("task graph: edges from declarations: read after write, write after read, write after write") {
  TaskGraph g;
  g.add("write_x", [] {}, {.writes = {"x"}});
  g.add("read_x", [] {}, {.reads = {"x"}, .writes = {"a"}});
  g.add("read_x_too", [] {}, {.reads = {"x"}, .writes = {"b"}});  // beside read_x: both only read x
  g.add("rewrite_x", [] {}, {.reads = {"a"}, .writes = {"x"}});  // after both readers of the old x
  g.add("write_b", [] {}, {.writes = {"b"}});                    // after the last writer of b
  g.add("independent", [] {}, {.writes = {"c"}});
  using E = std::vector<std::pair<std::string, std::string>>;
  // rewrite_x follows read_x through a (read after write) and x (write after read): one edge; the
  // edge write_x → rewrite_x is implied through read_x and left out.
  CHECK(g.edges() == E{{"write_x", "read_x"}, {"write_x", "read_x_too"}, {"read_x", "rewrite_x"},
                       {"read_x_too", "rewrite_x"}, {"read_x_too", "write_b"}});
  CHECK(g.conflicts().empty());
}

TEST_CASE("task graph: run_in_order runs every node in insertion order and reports before and after") {
  TaskGraph g;
  std::vector<std::string> log;
  g.add("first", [&] { log.push_back("first"); }, {.writes = {"x"}});
  g.add("second", [&] { log.push_back("second"); }, {.writes = {"y"}});
  g.run_in_order([&](TaskGraph::NodeId id, bool after) { log.push_back((after ? "after " : "before ") + std::to_string(id)); });
  CHECK(log == std::vector<std::string>{"before 0", "first", "after 0", "before 1", "second", "after 1"});
  CHECK(g.times()[0].calls == 1);
}
