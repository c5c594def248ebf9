#pragma once
/// @file
/// One robot's task from assignment to its end (Alg. 7 around the IqExecutor), without ROS: the
/// executor is built for the task (or the reason it cannot be), the task's a-priori information
/// is given to the agent, and every control step reports what a teammate, the auctioneer and
/// report.json need: the coalition when it forms, DONE or FAILED once with the reason, and a
/// progress report each second. Alg. 3's sensor robot also sends its constrained information to
/// the robots it sees. robot_agent's node is a shell around it; tests drive it over the
/// in-memory bus in simulated time.

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "iq/agent/coalition_agent.hpp"
#include "iq/exec/iq_execution.hpp"

namespace iq::exec {

/// What a task status report says (the task_status_t codes, without the LCM dependency).
enum class TaskReport { kStarted, kDone, kFailed, kReleased };

/// One status report of the task this robot executes.
struct StatusReport {
  std::string task_id;
  TaskReport status{TaskReport::kStarted};
  double progress{-1.0};  ///< the MS's own distance to its goal, m; -1 when it has none
  nlohmann::json detail;  ///< {"event": "search" | "coalition" | "done" | "failed" | "progress", ...}
  double now_s{0.0};
};

class TaskSession {
 public:
  using Publish = std::function<void(const StatusReport&)>;

  /// `agent` and `transport` must outlive the session. `log` (may be null) gets one line per
  /// Alg. 7 action change, coalition, end of task; `debug` adds a line per second.
  TaskSession(agent::CoalitionAgent& agent, agent::Transport& transport, const RobotCapabilities& robot,
              EntityCatalog entities, ExecutionParams params, Publish publish, std::ostream* log,
              bool debug = false);
  ~TaskSession();

  /// Builds the executor for `task` and gives the agent the task's a-priori information
  /// (F_G(goal), and the goal's network name when a marker stands for it). Replaces a previous
  /// task. Throws std::exception with the reason when this robot cannot execute it (no
  /// implementation of its MS class, a required instance no rule yields, ...).
  void Assign(const MsTask& task);
  /// Alg. 7, line 1: the search for a coalition starts (reports STARTED "search").
  void Start(double now_s, nlohmann::json detail = {});
  /// Alg. 7 on a coalition the robot won in an auction (Alg. 12): no new search.
  void StartWithCoalition(double now_s, nlohmann::json detail = {});
  /// Drops the task (released or given back); the robot is free again.
  void Reset();

  bool assigned() const { return executor_ != nullptr; }
  bool started() const { return started_; }
  /// The task assigned, if any.
  const MsTask* task() const { return executor_ ? &executor_->task() : nullptr; }
  IqExecutor* executor() { return executor_.get(); }
  const IqExecutor* executor() const { return executor_.get(); }
  /// DONE or FAILED has been reported: nothing more is reported for this task.
  bool finished() const { return finished_; }
  int64_t kept_view_steps() const { return kept_view_steps_; }

  /// One control step of a started task: Alg. 7's pass and the reports it calls for.
  /// `reference_done`: the reference robot of a maintain-formation task announced "done".
  ExecutionStep Step(double now_s, const Perception& p, bool reference_done = false);
  /// Counts a step of the helper's MS^Delta whose command KeepViews changed (for the reports).
  void CountKeptView() { ++kept_view_steps_; }

 private:
  void Begin(double now_s, nlohmann::json detail, bool with_coalition);
  void Report(TaskReport status, double progress, nlohmann::json detail, double now_s);
  void SendConstrainedInformation(const ExecutionStep& s, const Perception& p, double now_s);

  agent::CoalitionAgent& agent_;
  agent::Transport& transport_;
  RobotCapabilities robot_;
  EntityCatalog entities_;
  ExecutionParams params_;
  Publish publish_;
  std::ostream* log_;
  bool debug_;
  std::unique_ptr<IqExecutor> executor_;
  bool started_{false};
  bool finished_{false};
  std::string last_action_;
  double last_formed_{-1.0};
  double last_status_s_{-1e9};
  double last_alg3_send_s_{-1e9};
  double last_provided_s_{-1e9};
  int64_t kept_view_steps_{0};
};

}  // namespace iq::exec
