#pragma once
// The step as a dependency graph (oneTBB flow graph): each stage a node whose body runs its
// parallel_for, edges the data dependencies, so independent stages run at the same time. The
// graph is built once and run once per step. Every node records its wall time and calls.
//
// A body that throws stops the nodes that depend on it (they are skipped) and `run` rethrows
// the failure of the earliest node in insertion order, so the error named does not depend on
// scheduling.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph::engine {

struct StageTime {
  std::string name;
  double seconds = 0.0;
  std::size_t calls = 0;
};

class TaskGraph {
 public:
  using NodeId = std::size_t;
  TaskGraph();
  ~TaskGraph();
  TaskGraph(const TaskGraph&) = delete;
  TaskGraph& operator=(const TaskGraph&) = delete;

  NodeId add(std::string name, std::function<void()> body, std::vector<NodeId> after = {});
  void run();

  std::size_t size() const;
  const std::vector<StageTime>& times() const { return times_; }
  void reset_times();
  // Restores accumulated times and calls (a resumed run), one entry per node in insertion order.
  void restore_times(const std::vector<double>& seconds, const std::vector<std::size_t>& calls);
  // For `sphdrop graph`: node names in insertion order, and edges as (from, to) names.
  std::vector<std::string> node_names() const;
  std::vector<std::pair<std::string, std::string>> edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<StageTime> times_;
};

}  // namespace sph::engine
