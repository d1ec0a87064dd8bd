#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace sph::scenarios {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }
}  // namespace

InterruptGuard::InterruptGuard() {
  interrupted.store(false);
  previous_ = std::signal(SIGINT, on_interrupt);
}

InterruptGuard::~InterruptGuard() { std::signal(SIGINT, previous_); }

bool interrupt_requested() { return interrupted.load(); }

}  // namespace sph::scenarios
