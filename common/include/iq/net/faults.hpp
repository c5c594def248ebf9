#pragma once
/// @file
/// Message-fault injection on receive (issue "The robot bus under faults"): a seeded model of a
/// lossy radio link between the LCM socket and the decoder. Each datagram that arrives is lost
/// with probability `loss`; one that is kept is delivered after a delay drawn from
/// N(delay_mean_ms, delay_sd_ms) (at least 0), is delivered a second time (independently delayed)
/// with probability `duplicate`, and with probability `reorder` is held an extra
/// `ReorderHoldMs()` so that datagrams arriving after it overtake it. Time is the caller's
/// (simulated) time; nothing here reads a clock, so it is tested over an in-memory bus.

#include <cstdint>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace iq::net {

struct NetFaults {
  double loss{0.0};            ///< probability a datagram is lost, [0, 1]
  double delay_mean_ms{0.0};   ///< delivery delay, ms
  double delay_sd_ms{0.0};
  double duplicate{0.0};       ///< probability a kept datagram is delivered twice
  double reorder{0.0};         ///< probability a kept datagram is held behind later ones
  uint64_t seed{1};
  bool active() const { return loss > 0 || delay_mean_ms > 0 || delay_sd_ms > 0 || duplicate > 0 || reorder > 0; }
  /// The extra hold of a reordered datagram: 3 (mean + sd) + 10 ms.
  double ReorderHoldMs() const { return 3.0 * (delay_mean_ms + delay_sd_ms) + 10.0; }
  /// Throws std::invalid_argument naming the field when a probability is outside [0, 1] or a
  /// delay is negative or not finite.
  void Validate() const;
};

/// The counts of what the link did, for reports.
struct NetFaultCounts {
  int64_t arrived{0};
  int64_t lost{0};
  int64_t duplicated{0};
  int64_t reordered{0};
  int64_t delivered{0};
};

class FaultyLink {
 public:
  struct Datagram {
    std::string channel;
    std::vector<uint8_t> bytes;
  };

  explicit FaultyLink(NetFaults faults);
  /// A datagram arrived at `now_s`: it is lost, or queued once or twice.
  void Arrive(const std::string& channel, const uint8_t* data, size_t size, double now_s);
  /// The datagrams due at `now_s` (in the order of their delivery times, ties in arrival order),
  /// removed from the queue.
  std::vector<Datagram> TakeDue(double now_s);
  size_t pending() const { return queue_.size(); }
  const NetFaultCounts& counts() const { return counts_; }
  const NetFaults& faults() const { return faults_; }

 private:
  struct Queued {
    double due_s;
    uint64_t seq;
    Datagram d;
    bool operator>(const Queued& o) const { return due_s != o.due_s ? due_s > o.due_s : seq > o.seq; }
  };
  double DelayS();

  NetFaults faults_;
  std::mt19937_64 rng_;
  std::priority_queue<Queued, std::vector<Queued>, std::greater<Queued>> queue_;
  uint64_t seq_{0};
  NetFaultCounts counts_;
};

}  // namespace iq::net
