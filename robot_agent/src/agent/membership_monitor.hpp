#pragma once
/// @file
/// Heartbeats and the liveness of teammates (private header of iq_agent).

#include <map>
#include <optional>
#include <set>
#include <string>

#include "iq/agent/coalition_agent.hpp"
#include "agent_util.hpp"
#include "iq/agent/messages.hpp"

namespace iq::agent {

/// The membership monitor: the heartbeats of Sec. 3.2.6 (each robot announces its state, task,
/// coalition and pose every `heartbeat_period_s`) and the liveness they tell. A coalition member
/// silent for longer than `helper_timeout_s` since the coalition formed is lost, which starts
/// Alg. 6 among the others; a helper stops providing to a requester it heard from before but
/// not for that long.
class MembershipMonitor {
 public:
  MembershipMonitor(std::string robot_id, double heartbeat_period_s, double helper_timeout_s,
                    int64_t incarnation = 0)
      : robot_id_(std::move(robot_id)), period_s_(heartbeat_period_s), timeout_s_(helper_timeout_s),
        incarnation_(incarnation) {}

  /// What a heartbeat tells of its sender's run (AgentConfig::incarnation).
  enum class Run {
    kSame,       ///< the run heard before (or the first heartbeat, or none announced)
    kRestarted,  ///< a larger incarnation: the robot was restarted, the old run is dead
    kStale,      ///< a smaller one: a late heartbeat of a dead run (ignored)
  };

  /// A teammate's heartbeat, heard at `now_s`.
  /// Any message from `robot` shows it is alive (as a heartbeat does, without its contents):
  /// under message loss, liveness does not rest on heartbeats alone.
  void Heard(const std::string& robot, double now_s) {
    auto& t = last_heard_s_[robot];
    t = std::max(t, now_s);
  }
  /// A kStale heartbeat changes nothing; a kRestarted one replaces the dead run's (its
  /// incarnation was `*old_incarnation`, when given).
  Run OnHeartbeat(const HeartbeatMessage& m, double now_s, int64_t* old_incarnation = nullptr);
  /// The last heartbeat heard from `robot`, if any.
  std::optional<HeartbeatMessage> LastHeartbeat(const std::string& robot) const;
  /// When `robot` was last heard, if ever.
  std::optional<double> LastHeard(const std::string& robot) const;
  /// `robot` was heard, but not for longer than helper_timeout_s.
  bool TimedOut(const std::string& robot, double now_s) const;
  /// The first member of `members` (other than this robot), in id order, silent for longer than
  /// helper_timeout_s since the later of its last heartbeat and `formed_at_s` (a member never
  /// heard counts from `formed_at_s`).
  std::optional<std::string> LostMember(const std::set<std::string>& members, double formed_at_s,
                                        double now_s) const;

  /// This robot's global pose, for its heartbeats.
  void SetPose(double x, double y, double yaw, bool localized);
  /// The state the heartbeats announce instead of the agent's own ("done"); empty: the agent's.
  void SetStatus(const std::string& state_text) { status_override_ = state_text; }
  /// This robot's heartbeat when one is due (every heartbeat_period_s), else nullopt.
  /// `own_state`: the agent's state text, unless SetStatus overrides it; `members`: the
  /// coalition's, or nullptr; the message counts come from `stats` (this heartbeat included).
  std::optional<HeartbeatMessage> Heartbeat(double now_s, const std::string& own_state, const std::string& task_id,
                                            const std::set<std::string>* members, const AgentStats& stats);

 private:
  std::string robot_id_;
  double period_s_;
  double timeout_s_;
  int64_t incarnation_;
  std::map<std::string, int64_t> incarnations_;  // the run of each robot heard (announced ones)
  std::map<std::string, HeartbeatMessage> heartbeats_;  // last heartbeat of each robot
  std::map<std::string, double> last_heard_s_;
  double last_sent_s_{-detail::kNever};
  double x_{0}, y_{0}, yaw_{0};
  bool localized_{false};
  std::string status_override_;
};

}  // namespace iq::agent
