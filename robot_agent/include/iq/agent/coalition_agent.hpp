#pragma once
/// @file
/// One robot's distributed IQ-ASyMTRe / IQ-ASyMTRe+ reasoning (Zhang 2012, Alg. 2 and Alg. 6):
/// searching potential solutions in cost order, temporary activation of EPSs and CSs, answering
/// teammates' requests, Distinct Requests, feasibility against the information actually received,
/// the request-and-wait set-up of the cheapest executable coalition, heartbeats, and constraint
/// relaxation among the current coalition's robots. Event driven; the dissertation's polling gaps
/// T_G and T_C are configuration. No ROS and no LCM: a Transport carries the messages.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "iq/agent/messages.hpp"
#include "iq/core/conversions.hpp"
#include "iq/core/info_value.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/schema.hpp"
#include "iq/core/solution_space.hpp"

namespace iq::agent {

/// Timing and behaviour of an agent.
struct AgentConfig {
  std::string robot_id;
  double t_g{0.0};                  ///< T_G: gap between checking consecutive PoSs (Eq. 7.1)
  double t_c{0.0};                  ///< T_C: messages are processed every T_C seconds (Eq. 7.1)
  double search_time_s{0.3};        ///< after the first executable coalition, wait this long for cheaper ones
  double request_expiry_s{5.0};     ///< temporary activation of a helper's schemas
  double resend_initial_s{0.5};     ///< first re-send of an unanswered request, doubling after
  double resend_max_s{4.0};
  double info_ttl_s{2.0};           ///< information older than this is no longer available
  double heartbeat_period_s{0.5};
  double helper_timeout_s{2.0};     ///< a member silent this long is lost
  double refusal_s{3.0};            ///< how long a robot that failed a set-up is not built on
  double relax_timeout_s{5.0};      ///< a relaxed search finding nothing this long widens to all
  double communication_scale{1.0};  ///< quality factor for communicated information (4.1.3)
  double provide_period_s{0.1};     ///< how often a helper re-sends what it provides
  /// How often a helper re-sends the value of a provision that no requester has set up (a
  /// temporary activation, Sec. 3.3: the requester only searches with it). A new solution, or
  /// one whose cost changed, still goes out at once; a set-up provision streams every
  /// provide_period_s. Must stay well below info_ttl_s. 0: provide_period_s. Issue 18: on one
  /// multicast group every robot answers every request, and streaming each temporary answer at
  /// 10 Hz was most of what a robot received on a column of 20.
  double temporary_provide_period_s{0.5};
  /// How often a helper evaluates again a provision it has no solution for, besides when new
  /// information arrives (0: every provide period). Larger saves a helper's CPU on a large team
  /// (issue 18's chains of 20-30) but answers a sighting that comes and goes later (Fig. 7.2).
  double unsolved_period_s{0.0};
  /// How often a helper evaluates again, in full, a provision it has a solution for when no new
  /// information it may use arrived; in between it re-sends the solution's value evaluated
  /// afresh every provide period (HelperProvisions::Step). New information that fits one of its
  /// leaves, a sighting that appears, or a value that lapses evaluates it at once.
  double reevaluate_period_s{0.5};
  /// A provision whose solution lapsed (its sighting missed a few frames) still counts this
  /// long: a set-up for it is accepted and its sightings are kept in view (ProvidedSightings).
  double provision_hold_s{1.0};
  /// A teammate's pose value (F_G, F_R) is valid at the time it was sent; by the time it is used
  /// the teammate has moved on, and a chain of k hops lags k providing periods (the column's
  /// tail drove on an estimate 0.4-0.8 m behind). A received pose is therefore predicted to the
  /// time it is used, at the rate its last values changed (constant velocity over
  /// `predict_window_s`), at most `predict_horizon_s` ahead. 0 disables the prediction.
  double predict_horizon_s{0.5};
  double predict_window_s{0.5};
  size_t max_potential_solutions{5000};
  /// This run of the robot's process, announced in every heartbeat: a restarted robot must
  /// announce a larger one (robot_agent: wall-clock microseconds at start), so that teammates
  /// tell it from the dead run and release what they held with that one (issue 15, item 5).
  /// 0: none (teammates can only time a silent robot out).
  int64_t incarnation{0};
  /// The conversions RPS nodes are evaluated with; nullptr: ConversionRegistry::Default().
  const ConversionRegistry* conversions{nullptr};
};

/// A value this robot's own EPSs produce now, e.g. F_R(r2, local) from the fiducial.
struct SensedValue {
  InformationInstance info;  ///< fully instantiated, the robot itself named "local"
  std::string sensor;        ///< the EPS's sensor name (as in the robot config)
  std::vector<double> payload;
  double quality{1.0};       ///< IQ measure of this reading
};

/// A sensor constraint of the chosen coalition (Sec. 4.1.1): an EPS leaf of this robot's own
/// local coalition solution whose information depends on the robots' configuration, e.g. this
/// robot's fiducial seeing r2. Helpers' sensor constraints are theirs to monitor.
struct SensorConstraint {
  std::string sensor;
  InformationInstance info;  ///< instantiated, e.g. F_R(r2, local)
};

/// A value evaluated through a coalition solution now, with its IQ measure (Def. 4.1.1).
struct EvaluatedInfo {
  InfoValue value;
  double quality{0.0};
};

/// The coalition an agent has set up for its MS.
struct Coalition {
  std::string ms_name;
  std::string task_id;
  std::set<std::string> members;      ///< including this robot
  double cost{0.0};                   ///< local coalition cost (PoS cost)
  double quality{0.0};                ///< at set-up
  /// The coalition solution of each independent part of the requirement (Alg. 6).
  std::vector<SolutionTree> solutions;
  std::vector<SensorConstraint> constraints;  ///< the EPS leaves of `solutions`
  /// Display labels of every leaf of `solutions` (rendering only).
  std::vector<std::string> LeafLabels() const;
  double formed_at_s{0.0};
};

/// Counters for reports (Table 7.4, Fig. 7.3).
struct AgentStats {
  int64_t messages_sent{0};
  int64_t messages_received{0};
  int64_t messages_dropped{0};   ///< set by the transport
  /// Requests and nested set-ups sent again because no answer came (their back-off re-sends;
  /// the first send is not counted).
  int64_t messages_resent{0};
  /// Requests renewed at their expiry because an unsolved problem still asks for them (also
  /// counted in messages_resent).
  int64_t requests_renewed{0};
  int64_t potential_solutions_checked{0};
  int64_t feasible_coalitions{0};   ///< distinct member sets of feasible LCSs found
  int64_t executable_coalitions{0}; ///< feasible ones that could be set up
  int64_t feasible_two_robot{0};     ///< the above restricted to coalitions of two robots (Table 7.4)
  int64_t executable_two_robot{0};
  int64_t feasible_upto3{0};         ///< restricted to coalitions of at most three robots (Table 7.17)
  int64_t executable_upto3{0};
  /// The member sets counted in executable_coalitions, each as "a,b,c," (sorted ids), so that
  /// tables over several followers can take their union (Table 7.17), not the sum of counts.
  std::vector<std::string> executable_sets;
  int64_t helper_lost_relaxations{0};  ///< relaxed searches started because a helper's heartbeat stopped
  /// Teammates heard with a new incarnation (restarted), and what was released for them:
  /// committed provisions to the dead run, and own coalitions or searches that rested on it.
  int64_t teammate_restarts{0};
  int64_t provisions_released_for_restart{0};
  int64_t coalitions_released_for_restart{0};
  double search_started_s{-1.0};
  double coalition_formed_s{-1.0};
};

/// A teammate heard with a new incarnation (restarted after a crash), and what this robot
/// released because of it (CoalitionAgent::TakeRestarts).
struct TeammateRestart {
  std::string robot;
  int64_t old_incarnation{0};
  int64_t new_incarnation{0};
  double at_s{0.0};                ///< when the first heartbeat of the new run arrived
  double silent_s{0.0};            ///< since the last message of the old run
  int provisions_released{0};      ///< provisions this robot kept for the dead run
  int provisions_timed_out{0};     ///< committed ones its silence had ended before (helper timeout)
  bool coalition_released{false};  ///< this robot's own coalition (or set-up) rested on it
};

/// One way to complete a coalition that lacks exactly one piece of information (Sec. 6.1.2,
/// Fig. 6.1): a potential solution whose every other leaf is available now.
struct MissingAlternative {
  InformationInstance missing;  ///< network naming, e.g. F_R(l3, f3) (l3 seen by f3)
  InformationInstance local;    ///< the same in local naming, e.g. F_R(l3, local)
  double cost{0.0};             ///< the coalition's cost once it is there (PoS + providers')
  double quality{1.0};          ///< the quality of the rest of the coalition (Def. 4.1.1)
  std::set<std::string> members;  ///< the coalition it completes (without the missing source)
  std::string leaf;             ///< the PoS leaf it stands for, e.g. "EPS: F_R(X, local)"
};

class CoalitionAgent : public MessageSink {
 public:
  enum class State { kIdle, kSearching, kSettingUp, kExecuting };

  CoalitionAgent(RobotCapabilities robot, SchemaCosts costs, EntityCatalog entities,
                 ReasoningOptions options, AgentConfig config, Transport& transport);
  ~CoalitionAgent() override;

  /// Replaces what this robot's EPSs currently yield (called at sensor rate).
  void UpdateSensed(std::vector<SensedValue> values, double now_s);
  /// Sets this robot's global pose for heartbeats, when it has one.
  void SetPose(double x, double y, double yaw, bool localized);
  /// Sec. 6.1.2, Fig. 6.1: for each independent part of the MS being searched for that has no
  /// executable solution, the alternative ways to complete one: every checked potential solution
  /// whose leaves are all available now but one, that one a leaf of a type in `types` (what an
  /// IMS can make available, e.g. F_R for find-entity) fully instantiated by the others' binding
  /// (R1 knows F_G(R2) from R2: F_R(R2, R1) sensed by R1, or F_R(R1, R2) sensed by R2 and sent).
  /// One entry per missing instance (the cheapest coalition it completes), in cost order.
  /// Empty for parts that have a solution.
  std::vector<std::vector<MissingAlternative>> MissingAlternatives(double now_s, const std::set<std::string>& types) const;
  /// What this robot's own task goal, "goal" in its local naming, is called in messages: by
  /// default "goal-<robot id>", or the marker entity that stands for it (the same physical goal
  /// then has one name for every robot). A teammate's request about another robot's goal is never
  /// answered with this robot's own goal.
  void SetGoalName(const std::string& network_name);
  /// `info` (local naming) as it is named in messages.
  InformationInstance ToNetwork(const InformationInstance& info) const;
  /// Gives the value of information the robot has a priori (e.g. F_G(goal) of its task).
  void SetAPrioriValue(const InformationInstance& info, std::vector<double> payload);
  /// Overrides the state the heartbeats announce (e.g. "done" when the task is finished);
  /// an empty text goes back to the agent's own state.
  void SetStatus(const std::string& state_text);
  /// The last heartbeat heard from `robot`, if any.
  std::optional<HeartbeatMessage> LastHeartbeat(const std::string& robot) const;
  /// The teammate restarts seen since the last call (for the node's log), oldest first.
  std::vector<TeammateRestart> TakeRestarts();

  /// Starts Alg. 2 (Alg. 6 when `restrict_to` is non-empty: only those robots may help) for an
  /// MS requiring `required` (already a kernel of the MinIIS, split as the caller wants).
  void StartMs(const std::string& ms_name, const Iis& required, double now_s,
               const std::string& task_id = "", const std::set<std::string>& restrict_to = {});
  /// Like StartMs, but only searches (Alg. 12: find the executable coalition to bid with): the
  /// cheapest executable coalition found is offered by Candidate() and set up by Commit().
  void Evaluate(const std::string& ms_name, const Iis& required, double now_s,
                const std::string& task_id = "");
  /// The coalition an Evaluate() search would set up now (members, cost, quality), if any.
  std::optional<Coalition> Candidate() const;
  /// Sets up the candidate of an Evaluate() search (request-and-wait, then executing).
  void Commit(double now_s);
  /// Constraint relaxation (Sec. 4.1.6): searches again among the current coalition's robots;
  /// if that finds nothing within AgentConfig::relax_timeout_s, among all robots.
  void Relax(double now_s);
  /// Releases the coalition and stops the MS.
  void Stop(double now_s);
  /// Timers: PoS checking, re-sends, set-up timeouts, providing information, heartbeats.
  void Step(double now_s);

  // MessageSink.
  void OnInfo(const InfoMessage& m, double now_s) override;
  void OnRequest(const RequestMessage& m, double now_s) override;
  void OnSetup(const SetupMessage& m, double now_s) override;
  void OnHeartbeat(const HeartbeatMessage& m, double now_s) override;

  State state() const;
  const std::optional<Coalition>& coalition() const;
  /// A required instance evaluated now through the chosen coalition's solution tree (the RPSs
  /// by their registered conversions, on the freshest inputs), with its quality now (the
  /// product of its leaves' measures, Def. 4.1.1); nullopt when an input is missing or stale.
  std::optional<EvaluatedInfo> Evaluate(const InformationInstance& required, double now_s) const;
  /// Evaluate's value as a wire payload.
  std::optional<std::vector<double>> Value(const InformationInstance& required, double now_s) const;
  /// Evaluate's quality, 0 when unavailable.
  double Quality(const InformationInstance& required, double now_s) const;
  const ConversionRegistry& conversions() const;
  /// Robots this one currently provides information to (helping).
  std::set<std::string> Helping(double now_s) const;
  /// The sightings of this robot's own sensors that its current provisions (temporarily
  /// activated or committed, for any requester) are built on, e.g. F_R(r1, local): the sensor
  /// constraints this robot keeps for its teammates' coalitions (Alg. 3).
  std::vector<SensorConstraint> ProvidedSightings(double now_s) const;
  const AgentStats& stats() const;
  AgentStats& mutable_stats();
  const AgentConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iq::agent
