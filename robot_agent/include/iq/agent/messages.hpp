#pragma once
/// @file
/// Transport-neutral messages of the distributed layer, and the interfaces that connect the
/// coalition agent to a transport (LCM in deployment: lcm_transport.hpp). The reasoning core and
/// the agent never see LCM types.
///
/// Payload conventions (REP 103 units, metres and radians):
///   F_G(a):    [x, y, yaw] of a in the map frame
///   F_R(a, b): [x, y, yaw] of a in b's frame (b's base_link), i.e. what b's fiducial sees of a
///   other types: application defined (empty is fine).

#include <cstdint>
#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/solution_tree.hpp"

namespace iq::agent {

/// An information instance with its data, sent by `source` (channel IQ_INFO).
struct InfoMessage {
  int64_t utime_us{0};
  std::string source;
  InformationInstance info;  ///< fully instantiated, referents named by robot id (never "local")
  double quality{1.0};
  std::vector<double> payload;
  int32_t request_id{-1};
  double cost{0.0};                  ///< the sender's coalition cost for this information
  std::vector<std::string> members;  ///< the sender's coalition for it, sender included
};

/// A request for information (a CS of Alg. 2; channel IQ_REQUEST).
struct RequestMessage {
  int64_t utime_us{0};
  std::string requester;
  int32_t request_id{0};
  InformationInstance info;          ///< may hold variables; robot ids, never "local"
  std::vector<std::string> targets;  ///< empty: everybody
  double expiry_s{5.0};              ///< how long answers should keep flowing
  int hops{0};
};

/// Request-and-wait negotiation of a coalition (channel IQ_SETUP).
struct SetupMessage {
  enum class Kind { kRequest = 0, kAccept = 1, kReject = 2, kRelease = 3 };
  int64_t utime_us{0};
  std::string sender;
  std::string receiver;
  int32_t setup_id{0};
  Kind kind{Kind::kRequest};
  std::string task_id;
  std::string ms_name;
  std::vector<InformationInstance> items;  ///< what the receiver keeps providing
  double quality{1.0};
  /// kRequest: the coalition solution being set up, one tree per independent part, referents
  /// named by robot id (for the members' logs and checks; not needed to accept).
  std::vector<SolutionTree> solution;
};

/// Liveness and state (channel IQ_HEARTBEAT).
struct HeartbeatMessage {
  int64_t utime_us{0};
  std::string robot;
  std::string state;
  std::string task_id;
  std::vector<std::string> members;
  double x{0.0}, y{0.0}, yaw{0.0};
  bool localized{false};
  int32_t messages_sent{0};
  int32_t messages_received{0};
  int32_t messages_dropped{0};
  int32_t messages_resent{0};
  /// This run of the sender's process (AgentConfig::incarnation): larger after a restart.
  int64_t incarnation{0};
};

/// Where an agent sends its messages. Implementations: LcmTransport; tests may use the same.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual void Send(const InfoMessage& m) = 0;
  virtual void Send(const RequestMessage& m) = 0;
  virtual void Send(const SetupMessage& m) = 0;
  virtual void Send(const HeartbeatMessage& m) = 0;
};

/// What receives decoded, validated messages.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  virtual void OnInfo(const InfoMessage& m, double now_s) = 0;
  virtual void OnRequest(const RequestMessage& m, double now_s) = 0;
  virtual void OnSetup(const SetupMessage& m, double now_s) = 0;
  virtual void OnHeartbeat(const HeartbeatMessage& m, double now_s) = 0;
};

}  // namespace iq::agent
