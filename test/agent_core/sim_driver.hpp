#pragma once
/// @file
/// Simulated time for the deterministic agent tests: a SimDriver owns the clock of a MemoryBus
/// and a list of participants stepped at a fixed dt. One tick advances the clock by dt, delivers
/// the messages due on the bus, then steps every participant in the order they were added. No
/// sleeps and no wall clock: a run is the same every time, and takes as long as the CPU needs.

#include <functional>
#include <utility>
#include <vector>

#include "iq/agent/memory_bus.hpp"

namespace iq::agent::test {

class SimDriver {
 public:
  /// `start_s`: the clock's origin (not 0, so that "never" sentinels and ages stay honest).
  explicit SimDriver(MemoryBus& bus, double dt_s = 0.005, double start_s = 1000.0)
      : bus_(bus), dt_s_(dt_s), now_s_(start_s) {
    bus_.SetTime(now_s_);
  }

  /// Adds a participant, stepped every tick with the tick's time.
  void Add(std::function<void(double now_s)> step) { steps_.push_back(std::move(step)); }

  double now() const { return now_s_; }
  double dt() const { return dt_s_; }

  /// One tick: the clock advances by dt, due messages are delivered, everybody steps.
  void Tick() {
    now_s_ += dt_s_;
    bus_.Deliver(now_s_);
    for (auto& s : steps_) s(now_s_);
  }

  /// Ticks until `done()` holds after a tick, or `seconds` of simulated time have passed.
  /// Returns whether `done()` held.
  bool RunUntil(double seconds, const std::function<bool()>& done) {
    const double end = now_s_ + seconds;
    while (now_s_ + dt_s_ <= end + 1e-9) {
      Tick();
      if (done()) return true;
    }
    return false;
  }
  /// Ticks for `seconds` of simulated time.
  void Run(double seconds) {
    RunUntil(seconds, [] { return false; });
  }

  /// Time passes with nobody stepped and nothing delivered (a stalled process, a late thread).
  void Stall(double seconds) {
    now_s_ += seconds;
    bus_.SetTime(now_s_);
  }

 private:
  MemoryBus& bus_;
  double dt_s_;
  double now_s_;
  std::vector<std::function<void(double)>> steps_;
};

}  // namespace iq::agent::test
