#pragma once
// SIGINT during a run: the handler only raises a flag, and the run loop stops at the end of the
// step it is in (scenarios/run/run_loop.hpp), so the state a checkpoint saves is a whole step's.
namespace sph::scenarios {

// Installs the handler for its lifetime (clearing the flag), and restores the previous one.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int);
};

bool interrupt_requested();

}  // namespace sph::scenarios
