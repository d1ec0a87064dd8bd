#pragma once
// When an operation of a run acts (scenarios/run/operations.hpp): after every step, each time the
// simulated time reaches the next multiple of a period, or only once the run has ended. A
// periodic trigger that is late (a step jumped past its time) acts once and moves on by one
// period, so its times stay on the period's grid.
#include "engine/io/binary_stream.hpp"

namespace sph::scenarios {

class Trigger {
 public:
  static Trigger every_step() { return Trigger(Kind::EveryStep, 0.0, 0.0); }
  // Due at `first`, first + period, ... (s of simulated time); period > 0.
  static Trigger periodic(double period, double first = 0.0) { return Trigger(Kind::Periodic, period, first); }
  static Trigger at_end() { return Trigger(Kind::AtEnd, 0.0, 0.0); }

  // Whether the operation acts at simulated time t; a periodic trigger that is due moves to its
  // next time.
  bool due(double t) {
    if (kind_ == Kind::EveryStep) return true;
    if (kind_ == Kind::AtEnd || t + slack < next_) return false;
    next_ += period_;
    return true;
  }
  void save(engine::io::BinaryWriter& out) const { out.put(next_); }
  void load(engine::io::BinaryReader& in) { in.get(next_); }

 private:
  enum class Kind { EveryStep, Periodic, AtEnd };
  static constexpr double slack = 1e-15;  // s: a time that lands on the grid up to round-off is due
  Trigger(Kind kind, double period, double first) : kind_(kind), period_(period), next_(first) {}
  Kind kind_;
  double period_, next_;
};

}  // namespace sph::scenarios
