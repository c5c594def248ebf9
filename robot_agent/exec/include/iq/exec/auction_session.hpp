#pragma once
/// @file
/// The robot's side of task allocation around its task session (Alg. 12 with Alg. 7, Sec. 6.1):
/// the bidder's won task becomes the session's task, executed on the coalition it bid; its end
/// goes back to the auctioneer: DONE, FAILED with the reason (also when this robot cannot
/// execute what it won: that must never pass for done, since DONE satisfies preconditions of
/// other tasks), or RELEASED when the coalition broke and nothing replaced it for a while
/// (Sec. 4.2). No ROS and no LCM: the node calls it, tests drive it over the in-memory bus.

#include <iosfwd>
#include <string>

#include "iq/agent/task_bidder.hpp"
#include "iq/exec/task_session.hpp"

namespace iq::exec {

class AuctionSession {
 public:
  struct Options {
    double start_delay_s{2.0};    ///< announcements before this much sensing are ignored (they come again)
    double release_after_s{12.0};  ///< give a won task back after this long without a coalition
    std::string goal_entity{kGoal};  ///< the marker entity that stands for a task's goal
    double goal_tolerance{0.4};
    /// find-entity IMS tasks (MsTask::search_time_s, search_omega).
    double search_time_s{30.0};
    double search_omega{0.5};
  };

  /// `bidder` and `session` must outlive this; `log` may be null.
  AuctionSession(agent::TaskBidder& bidder, TaskSession& session, Options options, std::ostream* log);

  /// Before the session's step: advances the bidder, and turns a won task into the session's.
  /// `t0_s`: when the robot started.
  void BeforeStep(double now_s, double t0_s);
  /// After the session's step `s`: reports the task's end to the auctioneer, or gives it back.
  void AfterStep(double now_s, const ExecutionStep& s);

  int won() const { return won_; }

 private:
  agent::TaskBidder& bidder_;
  TaskSession& session_;
  Options options_;
  std::ostream* log_;
  bool end_reported_{false};
  double waiting_since_s_{-1.0};
  int won_{0};
};

}  // namespace iq::exec
