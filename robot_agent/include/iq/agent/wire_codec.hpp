#pragma once
/// @file
/// The wire format of the distributed layer, shared by every transport: the agent's messages
/// encoded as iq_lcm types (the bytes LCM carries on the channels of lcmtypes/README.md), and the
/// decoding, validation and dispatch of received bytes. A message that fails validation (bad
/// counts, unknown type, NaNs, wrong arity) is dropped and counted, never a crash; a message this
/// robot sent itself is ignored. LcmTransport (lcm_transport.hpp) and the in-memory bus of the
/// tests (memory_bus.hpp) both go through it, so the tests cover the codec.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <functional>
#include <memory>
#include <vector>

#include "iq/agent/messages.hpp"
#include "iq/core/information.hpp"
#include "iq/net/auth.hpp"
#include "iq_lcm/channels.hpp"

namespace iq::agent {

/// Channel names, in one place.
using iq::kHeartbeatChannel;  // channel names: iq_lcm/channels.hpp
using iq::kInfoChannel;
using iq::kRequestChannel;
using iq::kSetupChannel;

/// An encoded message and the channel it goes on.
struct WireMessage {
  const char* channel{nullptr};
  std::vector<uint8_t> bytes;
};

class WireCodec {
 public:
  /// `self_id`: messages from this robot are ignored. `types` validates type labels and arities.
  WireCodec(std::string self_id, TypeRegistry types);

  static WireMessage Encode(const InfoMessage& m);
  static WireMessage Encode(const RequestMessage& m);
  static WireMessage Encode(const SetupMessage& m);
  static WireMessage Encode(const HeartbeatMessage& m);

  void SetSink(MessageSink* sink) { sink_ = sink; }
  /// Authenticated messages (iq/net/auth.hpp): with a key, what Seal returns is an envelope
  /// sealed with it, and Dispatch accepts only envelopes that verify, are fresh and not replayed
  /// (the rest is dropped with an "auth: ..." reason). Without (the default), Seal returns the
  /// bare payload and Dispatch unwraps envelopes unverified. `clock_ns` is the wall clock of the
  /// counters and the time window (a simulated one in tests); null: net::WallNs.
  void SetAuth(const net::Authenticator::Options& options, std::function<int64_t()> clock_ns = nullptr);
  /// The bytes to publish for `w`.
  std::vector<uint8_t> Seal(const WireMessage& w);
  const net::AuthCounts& auth_counts() const { return auth_->counts(); }
  bool authenticated() const { return auth_->keyed(); }
  /// Decodes and validates `size` bytes received on `channel` and hands the message to the sink
  /// with `now_s`. Returns whether it reached the sink. Channels not of this layer are ignored
  /// (not counted); everything else counts as received, and as dropped when it fails validation.
  bool Dispatch(const std::string& channel, const void* data, std::size_t size, double now_s);

  int64_t received() const { return received_; }
  int64_t dropped() const { return dropped_; }
  /// Dropped messages by reason ("decode", "arity", "unknown type", "nan", ...).
  const std::map<std::string, int64_t>& dropped_by_reason() const { return dropped_by_reason_; }
  /// Dropped messages by channel, then reason (IQ_SETUP -> "solution shape" -> 2).
  const std::map<std::string, std::map<std::string, int64_t>>& dropped_by_channel() const {
    return dropped_by_channel_;
  }

 private:
  void Drop(const char* channel, const std::string& why);
  bool OnInfo(const void* data, std::size_t size, double now_s);
  bool OnRequest(const void* data, std::size_t size, double now_s);
  bool OnSetup(const void* data, std::size_t size, double now_s);
  bool OnHeartbeat(const void* data, std::size_t size, double now_s);

  std::string self_id_;
  TypeRegistry types_;
  MessageSink* sink_{nullptr};
  std::unique_ptr<net::Authenticator> auth_;
  std::function<int64_t()> clock_ns_;
  int64_t received_{0}, dropped_{0};
  std::map<std::string, int64_t> dropped_by_reason_;
  std::map<std::string, std::map<std::string, int64_t>> dropped_by_channel_;
};

}  // namespace iq::agent
