#pragma once
/// @file
/// The counters of an agent's reports (AgentStats) and the transport wrapper that counts what is
/// sent (private header of iq_agent).

#include <set>
#include <string>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/messages.hpp"

namespace iq::agent {

/// The counters behind AgentStats: messages, potential solutions checked (Alg. 2), and the
/// distinct member sets of the feasible and executable coalitions the search found (Table 7.4
/// counts coalitions of two robots, Table 7.17 those of at most three, as unions over followers;
/// Fig. 7.3 the search's timing). A member set is counted once however often it is found.
class AgentCounters {
 public:
  AgentStats& stats() { return stats_; }
  const AgentStats& stats() const { return stats_; }

  void CountReceived() { ++stats_.messages_received; }
  void CountPosChecked() { ++stats_.potential_solutions_checked; }
  /// A feasible local coalition solution whose coalition (this robot included) is `members`.
  void CountFeasible(const std::set<std::string>& members);
  /// A feasible one that could also be set up (not refused, no loop).
  void CountExecutable(const std::set<std::string>& members);
  /// Copies the sizes of the sets counted so far into stats() (and the executable sets).
  void Publish();

  /// A member set as "a,b,c," (sorted ids), the form of AgentStats::executable_sets.
  static std::string Key(const std::set<std::string>& members);

 private:
  AgentStats stats_;
  std::set<std::string> feasible_sets_, executable_sets_;
  std::set<std::string> feasible_two_, executable_two_;      // two robots (Table 7.4)
  std::set<std::string> feasible_upto3_, executable_upto3_;  // at most three (Table 7.17)
};

/// A Transport that forwards to another and counts every message in AgentStats::messages_sent.
class CountingTransport : public Transport {
 public:
  CountingTransport(Transport& inner, AgentStats& stats) : inner_(inner), stats_(stats) {}
  void Send(const InfoMessage& m) override { inner_.Send(m); ++stats_.messages_sent; }
  void Send(const RequestMessage& m) override { inner_.Send(m); ++stats_.messages_sent; }
  void Send(const SetupMessage& m) override { inner_.Send(m); ++stats_.messages_sent; }
  void Send(const HeartbeatMessage& m) override { inner_.Send(m); ++stats_.messages_sent; }

 private:
  Transport& inner_;
  AgentStats& stats_;
};

}  // namespace iq::agent
