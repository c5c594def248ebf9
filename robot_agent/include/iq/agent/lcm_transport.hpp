#pragma once
/// @file
/// The LCM adapter of the distributed layer: encodes the agent's messages as iq_lcm types on the
/// channels of lcmtypes/README.md, and decodes, validates and dispatches what arrives. A message
/// that fails validation (bad counts, unknown type, NaNs, wrong arity) is dropped and counted,
/// never a crash. Messages a robot sent itself are ignored. The encoding and validation are
/// WireCodec's (wire_codec.hpp), shared with the in-memory bus of the tests.

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "iq/agent/messages.hpp"
#include "iq/net/faults.hpp"
#include "iq/agent/wire_codec.hpp"
#include "iq/core/information.hpp"

namespace iq::agent {

/// Default LCM URL: UDP multicast kept on this host (ttl=0).
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

class LcmTransport : public Transport {
 public:
  /// Connects to `url`. `types` validates the type labels and arities of what arrives.
  LcmTransport(const std::string& url, std::string self_id, TypeRegistry types);
  ~LcmTransport() override;
  /// False if LCM could not be initialised (bad URL, no multicast route).
  bool good() const;

  void SetSink(MessageSink* sink);
  /// Injects message faults on receive (loss, delay, duplication, reordering; NetFaults), in
  /// the time of Handle's `now_s`. Inactive faults (all zero) deliver at once, as without.
  void SetFaults(const net::NetFaults& faults);
  /// Authenticated messages (WireCodec::SetAuth, wall clock): with a key every message sent is
  /// sealed, and what arrives must verify (after the injected faults, as on a real radio);
  /// rejections count as drops with an "auth: ..." reason.
  void SetAuth(const net::Authenticator::Options& options);
  const net::AuthCounts& auth_counts() const;
  bool authenticated() const;
  /// What the injected faults did (all zero without them).
  net::NetFaultCounts fault_counts() const;
  /// Waits up to `timeout_ms` for messages and dispatches them to the sink with `now_s`.
  /// Returns the number handled (>= 0), or -1 on an LCM error.
  int Handle(int timeout_ms, double now_s);
  /// The file descriptor to poll, for event loops.
  int fileno() const;

  void Send(const InfoMessage& m) override;
  void Send(const RequestMessage& m) override;
  void Send(const SetupMessage& m) override;
  void Send(const HeartbeatMessage& m) override;

  int64_t sent() const;
  int64_t received() const;
  int64_t dropped() const;
  /// Dropped messages by reason ("decode", "arity", "unknown type", "nan", ...).
  const std::map<std::string, int64_t>& dropped_by_reason() const;
  /// Dropped messages by channel, then reason.
  const std::map<std::string, std::map<std::string, int64_t>>& dropped_by_channel() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iq::agent
