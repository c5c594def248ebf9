#pragma once
/// @file
/// The request-and-wait set-up of a coalition (private header of iq_agent).

#include <map>
#include <set>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/messages.hpp"

namespace iq::agent {

/// A set-up message from `sender` (request, accept, reject or release).
SetupMessage MakeSetup(const std::string& sender, SetupMessage::Kind kind, const std::string& receiver,
                       int32_t setup_id, const std::string& task, const std::string& ms, double now_s);

/// The set-up negotiation of Sec. 3.2.6 ("request and wait"): the robot asks each provider of
/// the chosen coalition to keep providing its items, re-sends to whoever has not answered (a
/// lossy network) and waits until all accept, one rejects or the deadline passes. Robots that
/// rejected or did not answer, or that a coalition lost (Alg. 6), are refused: not built on for
/// AgentConfig::refusal_s, after which a robot that recovered may help again.
class SetupNegotiation {
 public:
  enum class Progress { kWaiting, kAccepted, kFailed };

  SetupNegotiation(const AgentConfig& config, Transport& out) : config_(config), out_(out) {}

  /// Starts a new set-up: one request to each provider with its items and the coalition's
  /// solution (network naming). Done() at once when there is nobody to ask.
  void Begin(const std::map<std::string, std::vector<InformationInstance>>& items,
             const std::vector<SolutionTree>& solution, const std::string& task_id, const std::string& ms_name,
             double now_s);
  /// Every provider of the pending set-up accepted.
  bool Done() const { return awaiting_.empty(); }
  /// Re-sends to the providers that have not answered; kAccepted when all have accepted,
  /// kFailed (the silent ones refused) when the deadline passed, else kWaiting.
  Progress Step(double now_s);
  /// An accept or reject from a provider. Answers to another set-up are ignored (kWaiting); an
  /// accept is kWaiting until Step sees every provider accepted; a reject refuses its sender
  /// and is kFailed.
  Progress OnAnswer(const SetupMessage& m, double now_s);

  /// `who` is not built on for AgentConfig::refusal_s.
  void Refuse(const std::string& who, double now_s) { refused_[who] = now_s + config_.refusal_s; }
  /// Some robot of `members` is refused at `now_s`.
  bool RefusedAny(const std::set<std::string>& members, double now_s) const;
  void ClearRefusals() { refused_.clear(); }
  /// `who` may be built on again (a restarted robot: its new run is not the one refused).
  void Unrefuse(const std::string& who) { refused_.erase(who); }
  /// The pending set-up asks `who` (answered or not).
  bool Involves(const std::string& who) const {
    for (const auto& m : sent_)
      if (m.receiver == who) return true;
    return false;
  }

  int32_t pending() const { return pending_; }
  const std::set<std::string>& awaiting() const { return awaiting_; }

 private:
  const AgentConfig& config_;
  Transport& out_;
  int32_t next_setup_id_{1};
  int32_t pending_{0};
  std::set<std::string> awaiting_;
  double deadline_s_{0.0};
  std::vector<SetupMessage> sent_;  // the pending set-up's requests, re-sent until answered
  double resend_s_{0.0};
  std::map<std::string, double> refused_;  // robot -> refused until
};

}  // namespace iq::agent
