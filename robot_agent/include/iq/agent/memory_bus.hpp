#pragma once
/// @file
/// An in-memory, simulated-time stand-in for LCM multicast, for deterministic tests of the agent,
/// the bidder and the auction client: no sockets, no ports, no wall clock.
///
/// A MemoryBus carries raw (channel, bytes) messages between endpoints. Publish() stamps a message
/// with the bus time (the `now_s` of the last SetTime() or Deliver()) plus a fixed latency;
/// Deliver(now_s) hands every message due by `now_s` and published before the call to every
/// connected endpoint, in a deterministic order: by due time, then publication order, then
/// endpoint attachment order. What a receiver publishes while a message is delivered waits for
/// the next Deliver() (as with a real network, an answer never arrives in the same instant).
/// Like LCM's UDP multicast on one host, a sender receives its own messages (loopback; the codec
/// ignores them as LcmTransport does). Optional seeded loss drops single (message, receiver)
/// deliveries reproducibly.
///
/// BusTransport is the agent's Transport on a bus: it encodes with WireCodec (the bytes LCM
/// would carry) and decodes, validates and dispatches what is delivered, so tests cover the codec.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "iq/agent/messages.hpp"
#include "iq/net/faults.hpp"
#include "iq/agent/wire_codec.hpp"

namespace iq::agent {

class MemoryBus {
 public:
  struct Options {
    double latency_s{0.0};   ///< due = publication time + latency (simulated seconds)
    double loss{0.0};        ///< probability that one delivery (message, receiver) is lost
    uint64_t seed{1};        ///< of the loss draws
    bool loopback{true};     ///< the sender receives its own messages (as LCM udpm does)
  };
  /// Receives a message: channel, encoded bytes, the delivery time.
  using Receiver = std::function<void(const std::string& channel, const std::vector<uint8_t>& bytes, double now_s)>;

  MemoryBus();
  explicit MemoryBus(Options options);

  /// Adds an endpoint; returns its id (0, 1, ...: the delivery order among receivers).
  int Attach(std::string name, Receiver receiver);
  /// A disconnected endpoint receives nothing (what is delivered meanwhile is lost to it).
  void SetConnected(int endpoint, bool connected);
  bool connected(int endpoint) const;
  /// Removes an endpoint for good (its id is not reused): nothing more is delivered to it.
  void Detach(int endpoint);
  const std::string& name(int endpoint) const;

  /// Queues a message from `from` (an endpoint id, or -1 for nobody on the bus), due at
  /// now() + latency.
  void Publish(int from, const std::string& channel, std::vector<uint8_t> bytes);
  /// Sets the bus time that stamps what is published next (never backwards).
  void SetTime(double now_s);
  double now() const { return now_s_; }
  /// Sets the time to `now_s` and delivers what is due. Returns the deliveries made.
  int Deliver(double now_s);
  /// Messages queued and not yet delivered.
  std::size_t pending() const { return queue_.size(); }

  int64_t published() const { return published_; }
  int64_t delivered() const { return delivered_; }
  int64_t lost() const { return lost_; }

 private:
  struct Queued {
    int from;
    std::string channel;
    std::vector<uint8_t> bytes;
  };
  struct Endpoint {
    std::string name;
    Receiver receiver;
    bool connected{true};
  };
  Options options_;
  std::vector<Endpoint> endpoints_;
  std::map<std::pair<double, uint64_t>, Queued> queue_;  ///< by (due, sequence)
  uint64_t next_seq_{0};
  double now_s_{0.0};
  std::mt19937_64 rng_;
  int64_t published_{0}, delivered_{0}, lost_{0};
};

/// A robot's Transport on a MemoryBus: WireCodec bytes, LcmTransport's semantics and counters.
class BusTransport : public Transport {
 public:
  BusTransport(MemoryBus& bus, std::string self_id, TypeRegistry types);
  ~BusTransport() override;
  BusTransport(const BusTransport&) = delete;
  BusTransport& operator=(const BusTransport&) = delete;

  void SetSink(MessageSink* sink) { codec_.SetSink(sink); }
  /// Off: this robot hears nothing (its messages are lost to it), e.g. a robot that died.
  void SetConnected(bool connected) { bus_.SetConnected(endpoint_, connected); }
  int endpoint() const { return endpoint_; }
  /// Injects message faults on receive, as LcmTransport::SetFaults: what the bus delivers goes
  /// through a FaultyLink, and Poll hands on what is due.
  void SetFaults(const net::NetFaults& faults);
  /// Authenticated messages over the bus (WireCodec::SetAuth), with the bus's clock: the
  /// simulated time as wall-clock ns (now_s * 1e9, plus `epoch_ns`).
  void SetAuth(const net::Authenticator::Options& options, int64_t epoch_ns = 0);
  const net::AuthCounts& auth_counts() const { return codec_.auth_counts(); }
  /// Dispatches the delayed datagrams due at `now_s` (nothing without faults).
  void Poll(double now_s);
  net::NetFaultCounts fault_counts() const { return link_ ? link_->counts() : net::NetFaultCounts{}; }

  void Send(const InfoMessage& m) override { Publish(WireCodec::Encode(m)); }
  void Send(const RequestMessage& m) override { Publish(WireCodec::Encode(m)); }
  void Send(const SetupMessage& m) override { Publish(WireCodec::Encode(m)); }
  void Send(const HeartbeatMessage& m) override { Publish(WireCodec::Encode(m)); }

  int64_t sent() const { return sent_; }
  int64_t received() const { return codec_.received(); }
  int64_t dropped() const { return codec_.dropped(); }
  const std::map<std::string, int64_t>& dropped_by_reason() const { return codec_.dropped_by_reason(); }
  const std::map<std::string, std::map<std::string, int64_t>>& dropped_by_channel() const {
    return codec_.dropped_by_channel();
  }

 private:
  void Publish(WireMessage w);
  MemoryBus& bus_;
  WireCodec codec_;
  std::unique_ptr<net::FaultyLink> link_;
  int endpoint_{-1};
  int64_t sent_{0};
};

}  // namespace iq::agent
