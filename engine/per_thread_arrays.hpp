#pragma once
// Arrays that each thread of the task arena writes alone (one set a thread slot, allocated once),
// for the loops that give a pair's term to both particles and so write to particles other
// threads own: FixedPointSum and ThreadMinimum keep their parts here and combine the threads'
// parts once the loop is over.
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "aligned_vector.hpp"

namespace sph::engine {

template <class T, std::size_t Channels>
class PerThreadArrays {
 public:
  using Part = std::array<AlignedVector<T>, Channels>;  // part[channel][i], 8 lanes a cache line

  // n entries a channel, each `value`, in every thread's part. Allocates on the first call (and
  // when n grows past what a part holds), never inside a step's loops.
  void reset(std::size_t n, T value) {
    const auto threads = static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    if (slots_.size() != threads) slots_.assign(threads, Slot{});
    for (Slot& slot : slots_)
      for (auto& entries : slot.part)
        if (entries.size() != n) entries.resize(n), slot.used = true;  // within the capacity once warm
    for (Slot& slot : slots_)
      if (slot.used) {
        for (auto& entries : slot.part) std::fill(entries.begin(), entries.end(), value);
        slot.used = false;
      }
  }

  // This thread's part (as reset left it, or as this thread wrote it since).
  Part& local() {
    Slot& slot = slots_.at(static_cast<std::size_t>(std::max(0, tbb::this_task_arena::current_thread_index())));
    slot.used = true;
    return slot.part;
  }

  // f(part) for each part written since the last reset.
  template <class F>
  void for_each_written(F&& f) const {
    for (const Slot& slot : slots_)
      if (slot.used) f(slot.part);
  }

 private:
  struct Slot {
    Part part;
    bool used = true;  // written since the last reset (each slot by its own thread only)
  };
  std::vector<Slot> slots_;  // one per thread slot of the task arena
};

}  // namespace sph::engine
