#pragma once
// A run's operations, each with its trigger (scenarios/run/operations.hpp): after a step the due
// updaters act, then the due analyzers sample, then the due writers write, in the order they were
// added. Checkpoints carry every operation's trigger and state in that same order.
#include <memory>
#include <vector>

#include "operations.hpp"
#include "trigger.hpp"

namespace sph::scenarios {

template <int D>
class Schedule {
 public:
  void add(std::unique_ptr<Updater<D>> op, Trigger when) { updaters_.push_back({std::move(op), when}); }
  void add(std::unique_ptr<Analyzer<D>> op, Trigger when) { analyzers_.push_back({std::move(op), when}); }
  void add(std::unique_ptr<Writer<D>> op, Trigger when) { writers_.push_back({std::move(op), when}); }

  void run_due(engine::Simulation<D>& sim) {
    const double t = sim.time();
    for (auto& e : updaters_)
      if (e.trigger.due(t)) e.op->update(sim);
    for (auto& e : analyzers_)
      if (e.trigger.due(t)) e.op->sample(sim);
    for (auto& e : writers_)
      if (e.trigger.due(t)) e.op->write(sim);
  }
  // The last sample of a run that has reached its end, whatever the analyzers' triggers say.
  void sample_all(const engine::Simulation<D>& sim) {
    for (auto& e : analyzers_) e.op->sample(sim);
  }
  bool analyzers_finished(const engine::Simulation<D>& sim) const {
    for (const auto& e : analyzers_)
      if (e.op->finished(sim)) return true;
    return false;
  }
  void finish(const engine::Simulation<D>& sim) {
    for (auto& e : writers_) e.op->finish(sim);
  }
  void report(const std::filesystem::path& out, nlohmann::json& summary) const {
    for (const auto& e : analyzers_) e.op->report(out, summary);
    for (const auto& e : updaters_) e.op->report(summary);
  }

  void save(engine::io::BinaryWriter& out) const {
    const auto each = [&](const auto& entries) {
      for (const auto& e : entries) e.trigger.save(out), e.op->save(out);
    };
    each(updaters_), each(analyzers_), each(writers_);
  }
  void load(engine::io::BinaryReader& in) {
    const auto each = [&](auto& entries) {
      for (auto& e : entries) e.trigger.load(in), e.op->load(in);
    };
    each(updaters_), each(analyzers_), each(writers_);
  }

 private:
  template <class Op>
  struct Entry {
    std::unique_ptr<Op> op;
    Trigger trigger;
  };
  std::vector<Entry<Updater<D>>> updaters_;
  std::vector<Entry<Analyzer<D>>> analyzers_;
  std::vector<Entry<Writer<D>>> writers_;
};

}  // namespace sph::scenarios
