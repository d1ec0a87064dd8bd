#pragma once
// The step as a dependency graph (oneTBB flow graph): each stage a node whose body runs its
// parallel_for, edges the data dependencies, so independent stages run at the same time. The
// graph is built once and run once per step. Every node records its wall time and calls.
//
// A stage declares the fields it reads and writes, and the edges follow from the declarations in
// the order the stages are added, which is the order of a serial step: a stage runs after the
// last writer of each field it reads or writes, and after every reader of a field it writes since
// that field was last written. Two stages that touch the same field, one of them writing it, are
// therefore never concurrent.
//
// A body that throws stops the nodes that depend on it (they are skipped) and `run` rethrows
// the failure of the earliest node in insertion order, so the error named does not depend on
// scheduling.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace sph::engine {

struct StageTime {
  std::string name;
  double seconds = 0.0;
  std::size_t calls = 0;
};

// The fields a stage reads and writes, by name.
struct Access {
  std::vector<std::string> reads = {}, writes = {};
};

class TaskGraph {
 public:
  using NodeId = std::size_t;
  TaskGraph();
  ~TaskGraph();
  TaskGraph(const TaskGraph&) = delete;
  TaskGraph& operator=(const TaskGraph&) = delete;

  NodeId add(std::string name, std::function<void()> body, Access access);
  void run();
  // Runs the nodes one at a time in the order they were added (a valid order of the graph),
  // calling `around(id, false)` before and `around(id, true)` after each: for the tests that
  // check a stage's declaration against what its body changes. Failures propagate as in run().
  void run_in_order(const std::function<void(NodeId, bool)>& around);

  std::size_t size() const;
  const std::vector<StageTime>& times() const { return times_; }
  void reset_times();
  // Restores accumulated times and calls (a resumed run), one entry per node in insertion order.
  void restore_times(const std::vector<double>& seconds, const std::vector<std::size_t>& calls);
  // For `sphdrop graph`: node names in insertion order, and edges as (from, to) names.
  std::vector<std::string> node_names() const;
  std::vector<std::pair<std::string, std::string>> edges() const;
  const Access& access(NodeId id) const;
  // (stage, stage, field) for every two stages that may run at the same time (neither reaches
  // the other) and touch a field that one of them writes. Empty by construction; for the tests.
  std::vector<std::tuple<std::string, std::string, std::string>> conflicts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<StageTime> times_;
};

}  // namespace sph::engine
