#pragma once
// The wall time of a run, across the interrupted parts a checkpoint joins.
#include <chrono>

namespace sph::scenarios {

class RunClock {
 public:
  // s of wall time so far, this part and the earlier ones.
  double elapsed() const {
    return before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // A resumed run: the wall time its earlier parts took.
  void continue_from(double before) { before_ = before; }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double before_ = 0.0;
};

}  // namespace sph::scenarios
