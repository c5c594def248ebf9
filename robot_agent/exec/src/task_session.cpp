#include "iq/exec/task_session.hpp"

#include <ostream>
#include <utility>

namespace iq::exec {

namespace {

/// The coalition's solution trees as one line each, for logs and report.json.
std::vector<std::string> SolutionText(const agent::Coalition& c) {
  std::vector<std::string> out;
  for (const auto& t : c.solutions) out.push_back(t.ToString());
  return out;
}

}  // namespace

TaskSession::TaskSession(agent::CoalitionAgent& agent, agent::Transport& transport, const RobotCapabilities& robot,
                         EntityCatalog entities, ExecutionParams params, Publish publish, std::ostream* log,
                         bool debug)
    : agent_(agent),
      transport_(transport),
      robot_(robot),
      entities_(std::move(entities)),
      params_(std::move(params)),
      publish_(std::move(publish)),
      log_(log),
      debug_(debug) {}

TaskSession::~TaskSession() = default;

void TaskSession::Assign(const MsTask& task) {
  auto executor = std::make_unique<IqExecutor>(agent_, robot_, entities_, task, params_);  // throws
  executor_ = std::move(executor);
  started_ = finished_ = false;
  last_action_.clear();
  last_formed_ = -1.0;
  if (task.ms_class != "maintain-formation") {
    // F_G(goal) is a-priori information of the task (Sec. 7.1.1, Table 7.2).
    agent_.SetAPrioriValue(ParseInstance("F_G(goal)"), {task.goal.x(), task.goal.y(), 0.0});
    // A marker that stands for the goal is one physical goal: every robot names it alike.
    agent_.SetGoalName(task.goal_entity != kGoal ? task.goal_entity
                                                 : kGoalPrefix + agent_.config().robot_id);
  }
  if (!task.box.empty()) {
    // push-box-to-goal: the geometries F_O(box) and F_O(local) from the marker file (the robot
    // as a circle of its half length, its front), for a robot that approximates F_B (Table 7.6).
    agent_.SetAPrioriValue(ParseInstance("F_O(" + task.box + ")"),
                           Encode(InfoValue::Box(task.box_half.x(), task.box_half.y())));
    agent_.SetAPrioriValue(ParseInstance("F_O(local)"), Encode(InfoValue::Circle(task.robot_half)));
  }
  if (log_)
    *log_ << "[" << agent_.config().robot_id << "] " << task.ms_class << " requires "
          << ToString(executor_->required())
          << (task.strategy == "select-one" ? " (Select-one: the first MS only)"
                                            : " (kernel of the approximated MinIIS, Alg. 5)")
          << "\n";
}

void TaskSession::Start(double now_s, nlohmann::json detail) { Begin(now_s, std::move(detail), false); }

void TaskSession::StartWithCoalition(double now_s, nlohmann::json detail) { Begin(now_s, std::move(detail), true); }

void TaskSession::Begin(double now_s, nlohmann::json detail, bool with_coalition) {
  if (!executor_) return;
  agent_.SetStatus("");  // a new task: the heartbeats say the agent's own state again (not "done")
  if (with_coalition) executor_->StartWithCoalition(now_s);
  else executor_->Start(now_s);
  started_ = true;
  detail["event"] = "search";
  detail["ms_class"] = executor_->task().ms_class;
  Report(TaskReport::kStarted, -1.0, std::move(detail), now_s);
}

void TaskSession::Reset() {
  executor_.reset();
  started_ = finished_ = false;
  last_action_.clear();
}

void TaskSession::Report(TaskReport status, double progress, nlohmann::json detail, double now_s) {
  if (publish_ && executor_)
    publish_(StatusReport{executor_->task().task_id, status, progress, std::move(detail), now_s});
}

ExecutionStep TaskSession::Step(double now_s, const Perception& p, bool reference_done) {
  if (!executor_ || !started_) return {};
  const std::string& self = agent_.config().robot_id;
  IqExecutor& x = *executor_;
  if (reference_done && x.task().ms_class == "maintain-formation") x.ReferenceFinished();
  const ExecutionStep s = x.Step(now_s, p);
  if (s.kept_views) ++kept_view_steps_;
  const std::string action = Alg7ActionName(s.action);
  if (action != last_action_ && log_) {
    *log_ << "[" << self << "] t=" << now_s << " Alg. 7: " << action << " goal " << s.goal_distance;
    for (const auto& q : s.qualities) *log_ << " " << q.info.ToString() << "=" << q.quality;
    *log_ << "\n";
  }
  last_action_ = action;
  const auto& c = agent_.coalition();
  if (c && c->formed_at_s != last_formed_) {
    last_formed_ = c->formed_at_s;
    const auto& st = agent_.stats();
    nlohmann::json d{{"event", "coalition"}, {"ms_class", x.task().ms_class},
                     {"members", std::vector<std::string>(c->members.begin(), c->members.end())},
                     {"cost", c->cost}, {"quality", c->quality}, {"leaves", c->LeafLabels()},
                     {"solution", SolutionText(*c)},
                     {"formed_at", c->formed_at_s}, {"search_started", st.search_started_s},
                     {"feasible", st.feasible_coalitions}, {"executable", st.executable_coalitions},
                     {"feasible_two", st.feasible_two_robot}, {"executable_two", st.executable_two_robot},
                     {"feasible_upto3", st.feasible_upto3}, {"executable_upto3", st.executable_upto3},
                     {"executable_sets", st.executable_sets},
                     {"relaxations", x.relaxations()}};
    if (log_) *log_ << "[" << self << "] coalition " << d.dump() << "\n";
    Report(TaskReport::kStarted, s.goal_distance, std::move(d), now_s);
  }
  if (c) SendConstrainedInformation(s, p, now_s);
  if (s.action == Alg7Action::kFailed && !finished_) {
    finished_ = true;  // nothing more is reported for this task
    agent_.SetStatus("failed");
    if (log_) *log_ << "[" << self << "] task " << x.task().task_id << " FAILED at t=" << now_s << ": " << x.failure() << "\n";
    Report(TaskReport::kFailed, s.goal_distance,
           {{"event", "failed"}, {"reason", x.failure()}, {"relaxations", x.relaxations()}, {"livelocks", x.livelocks()}},
           now_s);
  }
  if (s.action == Alg7Action::kDone && !finished_) {
    finished_ = true;
    agent_.SetStatus("done");
    if (log_) *log_ << "[" << self << "] task " << x.task().task_id << " done at t=" << now_s << "\n";
    Report(TaskReport::kDone, s.goal_distance,
           {{"event", "done"}, {"relaxations", x.relaxations()}, {"livelocks", x.livelocks()}, {"result", x.result()}},
           now_s);
  }
  if (!s.provided.empty() && now_s - last_provided_s_ >= 0.5) {
    // What the MS provides (monitor: F_G(target)), twice a second, for report.json's monitoring.
    last_provided_s_ = now_s;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& v : s.provided)
      list.push_back({{"info", v.info}, {"x", v.x}, {"y", v.y}, {"theta", v.theta}, {"quality", v.quality}});
    Report(TaskReport::kStarted, s.goal_distance, {{"event", "provided"}, {"provided", list}}, now_s);
  }
  if (now_s - last_status_s_ >= 1.0) {
    last_status_s_ = now_s;
    if (debug_ && log_) {
      *log_ << "[" << self << "] t=" << now_s << " " << action << " goal " << s.goal_distance << " cmd "
            << s.command.v << "," << s.command.omega << " kept-views " << kept_view_steps_;
      for (const auto& q : s.qualities) *log_ << " " << q.info.ToString() << "=" << q.quality;
      *log_ << "\n";
    }
    const auto& st = agent_.stats();
    nlohmann::json d = {{"event", "progress"}, {"action", action}, {"relaxations", x.relaxations()},
                        {"livelocks", x.livelocks()},
                        {"feasible", st.feasible_coalitions}, {"executable", st.executable_coalitions},
                        {"feasible_two", st.feasible_two_robot}, {"executable_two", st.executable_two_robot},
                        {"feasible_upto3", st.feasible_upto3}, {"executable_upto3", st.executable_upto3},
                        {"sent", st.messages_sent}, {"received", st.messages_received},
                        {"kept_views", kept_view_steps_}};
    // A follower that has not formed a coalition yet reports the member sets it counted
    // (Table 7.17 takes their union over the followers).
    if (last_formed_ < 0) d["executable_sets"] = st.executable_sets;
    Report(x.failed() ? TaskReport::kFailed : finished_ ? TaskReport::kDone : TaskReport::kStarted, s.goal_distance,
           std::move(d), now_s);
  }
  return s;
}

void TaskSession::SendConstrainedInformation(const ExecutionStep& s, const Perception& p, double now_s) {
  // Alg. 3: the sensor robot sends its constrained information to robots that cannot retrieve
  // it (here: the robot it sees, so that it can hold its place).
  if (now_s - last_alg3_send_s_ < 0.1) return;
  last_alg3_send_s_ = now_s;
  const std::string& self = agent_.config().robot_id;
  for (const auto& a : s.activations) {
    if (a.info_from != self) continue;
    for (const auto& v : p.sensed) {
      if (v.info.type == "F_R" && v.info.referents[0].name == a.robot) {
        agent::InfoMessage m;
        m.utime_us = static_cast<int64_t>(now_s * 1e6);
        m.source = self;
        m.info = agent_.ToNetwork(v.info);
        m.quality = v.quality;
        m.payload = v.payload;
        transport_.Send(m);
      }
    }
  }
}

}  // namespace iq::exec
