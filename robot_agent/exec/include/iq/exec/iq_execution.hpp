#pragma once
/// @file
/// IQ-ASyMTRe+ execution (Zhang 2012, Sec. 4.1.3 and 4.2): the required information of an MS
/// class from its MinIIS (Alg. 5), and Algorithm 7 as a class that monitors the IQ measure of
/// every constrained information instance, executes the MS class's command when it is at least
/// rho1, improves it with Algorithm 4 when below rho1, and relaxes the constraints (Alg. 6
/// through CoalitionAgent::Relax) when below rho2 or when information has disappeared.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/core/iq_measure.hpp"
#include "iq/core/motion.hpp"
#include "iq/core/schema.hpp"
#include "iq/exec/formation_control.hpp"
#include "iq/exec/motor_schemas.hpp"
#include "iq/exec/ms_registry.hpp"

namespace iq::exec {

/// Throws std::invalid_argument unless `ms_class` has a registered controller (MsRegistry).
void CheckMsClass(const std::string& ms_class);

/// Alg. 5 then a kernel (Def. 4.1.7) for an MS class: the approximated MinIIS of its implemented
/// MSs, reduced to a kernel that prefers what the robot's own sensors yield, with the placeholder
/// entity `leader` replaced by `reference` (maintain-formation names its reference robot that way
/// in robot configs), and the placeholder `box` by `box` (push-box-to-goal names the task's box
/// that way). Throws std::invalid_argument if the robot has no such class or the MinIIS is empty.
/// The placeholder `target` (the track MS) is replaced by `target`. With `strategy`
/// "select-one" (Sec. 7.2.2's baseline) the required set is the first implementation's, as
/// listed in the robot config, instead of the MinIIS kernel; any other value but "miniis" throws.
Iis RequiredInformation(const RobotCapabilities& robot, const std::string& ms_class,
                        const std::string& reference = "", const std::string& box = "",
                        const std::string& target = "", const std::string& strategy = "miniis");

/// Throws std::invalid_argument unless `strategy` is "miniis" or "select-one".
void CheckStrategy(const std::string& strategy);

struct ExecutionParams;
/// `task` with what its controller takes from the robot's execution parameters (the track MS's
/// sensor model, sampling and command grid for Algorithm 4).
MsTask WithExecutionParams(MsTask task, const ExecutionParams& params);

/// Parameters of Algorithm 7.
struct ExecutionParams {
  double rho1{0.3};                ///< below this, improve the IQ measure (Alg. 4)
  double rho2{0.05};               ///< below this, relax the constraints (Alg. 6)
  double relax_cooldown_s{3.0};    ///< at most one relaxation per this many seconds
  double restart_after_s{4.0};     ///< an MS whose search ended without a coalition starts again
  double relax_persist_s{0.6};     ///< a measure must stay below rho2 this long before relaxing
  double grace_s{1.5};             ///< no relaxation this soon after a coalition was set up
  /// No livelock: relaxing to a coalition of the same robots this many times in a row, each
  /// without progress (the MS's goal distance fell by less than `progress_m` while it held),
  /// excludes its helpers from the next search; with nobody else to search among, the task fails.
  int max_same_coalition{3};
  double progress_m{0.1};
  MotorSchemaParams schemas;
  SensorModel fiducial;            ///< the constrained sensor's model (Eq. 4.1/4.2)
  LineOfSightRisk risk;
  EnvironmentSampling sampling;
  int uncertainty_samples{6};      ///< M of Alg. 4
  int command_speeds{3};           ///< Alg. 4 command grid
  int command_turns{9};
  double predict_dt{1.0};          ///< Alg. 4 prediction horizon, s
  double target_radius{0.3};       ///< radius of a sighted robot's body (eta of its own samples)
  /// goto-* with a sensor constraint on a helper seen by this robot (F_R(helper, local)): the
  /// speed is scaled down as the helper comes closer than `follow_range_fraction` of its range
  /// when the coalition formed (zero at `follow_min_range`), so the robot does not outrun the
  /// helper that holds its place ahead (MS^Delta, Alg. 3) and the helper stays in view. The
  /// default minimum is where the simulated 320x240 camera (0.3 m up, 45 degree vertical view)
  /// still sees a whole tag on the robot ahead: at 0.9 m the tag's lower edge leaves the image
  /// and the detector loses it (perception_probe, docs/results/execution.md, Fig. 7.3).
  double follow_range_fraction{0.9};
  double follow_min_range{1.0};
  /// MS^Delta (FormationHelper): the place a helper holds is at least follow_min_range + this
  /// from the robot it helps. A place measured closer (after the helper restarted where the
  /// helped robot had come near) is pushed out along its bearing: a helper ahead within
  /// follow_min_range stops the helped robot, which then never comes on, and neither moves.
  double helper_place_margin{0.3};
  /// A helper keeps the sightings its provisions are built on (KeepViews): a command may not
  /// bring the predicted measure of one below min(keep_view_quality, its measure if the robot
  /// stood still): well above rho2, at which the teammate relaxes. 0 turns the guard off.
  double keep_view_quality{0.12};
  /// A sighting of its own coalition that this robot lost (its view turned away, faster than
  /// Alg. 4 could act): while the relaxation is pending and while it searches again, for at most
  /// this long, the robot turns on the spot towards where it last saw the teammate (its bearing
  /// kept up to date with the robot's own turning), so that Alg. 6 can find it again. Only a
  /// sighting that went at the edge of the view (at least 0.8 of the half field of view) is
  /// looked for: a failed camera or an occluder is not helped by turning. 0: off, the default:
  /// in Fig. 7.12 (a 140 degree camera that fails) it turned r2 away from its place and the
  /// relaxation found r3 instead of r4 (e2e_fig7_12_relax, 3 of 3 runs).
  double look_back_s{0.0};
  /// Whether the MS's command also keeps the sightings of the robot's own coalition
  /// (OwnCoalitionViews), not only those it provides. Off by default: it slowed Fig. 7.11 (a)'s
  /// followers, which approach their places at the edge of their localiser's view, past the
  /// scenario's time limit (3 of 3 runs); docs/results/execution/any_solution.md.
  bool keep_own_views{false};
  uint64_t seed{1};
};

/// The IQ measure of one constrained information instance now.
struct ConstraintQuality {
  InformationInstance info;     ///< as the coalition holds it (`local` = this robot)
  bool local_sensor{false};     ///< retrieved by this robot's own sensor (Alg. 4 applies)
  double quality{0.0};
  std::optional<Eigen::Vector2d> target_local;  ///< for F_R(x, local): x in base_link
  /// A required instance evaluated through the coalition (Def. 4.1.1: the product of the
  /// measures of its inputs), not a sensor constraint: its inputs' sensor constraints are
  /// monitored by the robots that sense them (Alg. 7). It triggers a relaxation only when it is
  /// unavailable (0), not when the product of good-enough measures falls below rho2.
  bool derived{false};
};

/// The branch of Algorithm 7 taken.
enum class Alg7Action {
  kWaiting,         ///< no coalition yet (Alg. 6 running)
  kExecuteMs,       ///< every measure >= rho1
  kImproveIq,       ///< a local measure in [rho2, rho1): Algorithm 4
  kRequestImprove,  ///< a remote measure in [rho2, rho1): the sensor robot must improve it
  kRelax,           ///< a measure < rho2 or information gone: Alg. 6 among the coalition
  kDone,
  kFailed,          ///< given up, with a reason (IqExecutor::failure())
};
const char* Alg7ActionName(Alg7Action a);

/// Alg. 7's decision for the measures of the current sensor constraints: the lowest measure
/// decides (below rho2: relax; below rho1: improve, locally or by request); a `derived` measure
/// counts only when it is 0 (information unavailable). O(n).
struct Alg7Decision {
  Alg7Action action{Alg7Action::kExecuteMs};
  int constraint{-1};  ///< the constraint with the lowest measure, -1 if none
};
Alg7Decision DecideAlg7(const std::vector<ConstraintQuality>& qualities, double rho1, double rho2);

/// Environment samples prepared for the IQ measure of F_R(target, local) (Sec. 4.1.2): the
/// uncertainty samples of each, and its likelihood eta_z of being the target. The target is a
/// body of radius `target_radius` around `target` (both base_link), not a point: eta_z is the
/// likelihood that s_z is the point of the body nearest to it (or the body's centre), so the laser
/// returns from the target's own faces count as the target, not as an occluder (eta ~ 1).
std::vector<WeightedSample> PrepareTargetSamples(const SensorModel& model,
                                                 const Eigen::Vector2d& target,
                                                 double target_radius,
                                                 const std::vector<Eigen::Vector2d>& env_samples,
                                                 int uncertainty_samples, std::mt19937_64& rng);

/// A sighting F_R(target, local) of this robot's sensor that a command must not lose: the target
/// in base_link and its prepared samples (PrepareTargetSamples).
struct TargetView {
  Eigen::Vector2d target;
  std::vector<WeightedSample> samples;
  /// The measure a command may not bring it below, while standing still is predicted at least
  /// that (otherwise the view constrains nothing); < 0: KeepsViews' keep_quality, or the
  /// measure of standing still if that is lower.
  double floor{-1.0};
  /// Whether CentreViews turns back towards it near the edge of the view.
  bool centre{true};
};

/// For each candidate command, whether it keeps every view: Alg. 4's predicted measure after `dt`
/// (ChooseCommand's model, the world static) at least min(keep_quality, the predicted measure of
/// standing still) - 1e-3. Standing still always keeps every view. O(|candidates| |views| |S| M).
std::vector<bool> KeepsViews(const SensorModel& model, const std::vector<Command>& candidates,
                             const std::vector<TargetView>& views, double dt,
                             const LineOfSightRisk& risk, double keep_quality);

/// What Algorithm 3 asks of a robot in several coalitions at once (its own and those it helps,
/// Sec. 4.1.1: every sensor constraint of the coalitions it is in is maintained): `u` when it
/// keeps every view; otherwise, among `grid`, the turns on the spot and standing still, the
/// command that keeps every view and is nearest to `u` (speeds scaled by v_max and omega_max), or,
/// when `own` is given (one predicted measure per command of `grid`, Alg. 4 for this robot's own
/// constraint), the one that keeps every view with the best own measure.
/// The result is then centred (CentreViews): Alg. 4's prediction takes the world as static, so a
/// teammate driving across the view would leave it although every prediction kept it.
Command KeepViews(const Command& u, const std::vector<Command>& grid,
                  const std::vector<TargetView>& views, const SensorModel& model, double dt,
                  const LineOfSightRisk& risk, double keep_quality, double v_max, double omega_max,
                  const std::vector<double>* own = nullptr);
/// KeepViews without the centring.
Command ChooseKeepingViews(const Command& u, const std::vector<Command>& grid,
                           const std::vector<TargetView>& views, const SensorModel& model, double dt,
                           const LineOfSightRisk& risk, double keep_quality, double v_max,
                           double omega_max, const std::vector<double>* own = nullptr);
/// `u` with its turn rate raised towards the view nearest the edge of the field of view once it
/// is past `edge_fraction` of the half field of view (up to omega_max at the edge); `u` when
/// every view is inside that or `u` already turns towards it at least as fast.
Command CentreViews(const Command& u, const std::vector<TargetView>& views, const SensorModel& model,
                    double omega_max, double edge_fraction = 0.6);

/// The IQ measure of F_R(target, local) retrieved by the local sensor, from real laser
/// environment samples (base_link): Qual = i(F) w(F | P_Env) (Sec. 4.1.2), with the samples of
/// PrepareTargetSamples.
double MeasureRelativeIq(const SensorModel& model, const Eigen::Vector2d& target,
                         const std::vector<Eigen::Vector2d>& env_samples,
                         const LineOfSightRisk& risk, int uncertainty_samples,
                         std::mt19937_64& rng, double target_radius = 0.3);

/// A first-order low-pass filter of an IQ measure per sighted entity (time constant `tau_s`),
/// because a single measure is a Monte-Carlo estimate; reset when the entity was not seen for
/// `reset_after_s`.
class QualityFilter {
 public:
  explicit QualityFilter(double tau_s = 0.4, double reset_after_s = 0.5)
      : tau_s_(tau_s), reset_after_s_(reset_after_s) {}
  double Update(const std::string& entity, double quality, double now_s);

 private:
  double tau_s_, reset_after_s_;
  std::map<std::string, std::pair<double, double>> state_;  ///< entity -> (time, filtered)
};

/// The heading of a sighted robot relative to this one, filtered: a planar tag seen nearly
/// face-on has two pose solutions mirrored about the line of sight (AprilTag's pose ambiguity),
/// so single frames flip the heading by tens of degrees. A reading more than `gate_rad` from the
/// estimate is ignored until such readings persist for `persist_s` (then the estimate jumps to
/// it); the rest are low-passed with time constant `tau_s`. The robot's own turning (`own_omega`,
/// the last command) is predicted out between readings. Reset after `reset_after_s` unseen.
class HeadingFilter {
 public:
  HeadingFilter(double tau_s = 0.3, double gate_rad = 0.45, double persist_s = 0.8,
                double reset_after_s = 1.0)
      : tau_s_(tau_s), gate_rad_(gate_rad), persist_s_(persist_s), reset_after_s_(reset_after_s) {}
  double Update(double measured, double now_s, double own_omega);

 private:
  double tau_s_, gate_rad_, persist_s_, reset_after_s_;
  bool init_{false};
  double estimate_{0.0};
  double last_s_{0.0};
  double outlier_since_s_{-1.0};
};

/// Information a teammate sent over LCM (as the network names it, e.g. F_G(r1)).
struct ReceivedValue {
  std::string source;
  InformationInstance info;
  std::vector<double> payload;
  double quality{0.0};
  double at_s{0.0};
};

/// What the robot perceives now, in base_link.
struct Perception {
  std::vector<agent::SensedValue> sensed;         ///< what the EPSs yield (with IQ measures)
  std::vector<Eigen::Vector2d> laser_points;       ///< F_A: range points
  std::vector<Eigen::Vector2d> env_samples;        ///< k-means environment samples of the laser
  std::optional<Pose2> self_in_map;                ///< the robot's own localisation, if any
  std::vector<ReceivedValue> received;             ///< fresh information from teammates
};

/// The sightings this robot provides to teammates (CoalitionAgent::ProvidedSightings: the own
/// sensor leaves of its provisions) that it sees now, prepared for KeepViews.
std::vector<TargetView> ProvidedViews(const agent::CoalitionAgent& agent, double now_s,
                                      const Perception& p, const ExecutionParams& params,
                                      std::mt19937_64& rng);

/// The sightings of this robot's own coalition that its own sensor makes (the coalition's
/// F_R(x, local) sensor constraints, x a teammate or a marker) and that it sees now, prepared for
/// KeepViews: Alg. 3 maintains every sensor constraint of the coalitions a robot is in, its own
/// as well as those it helps (Sec. 4.1.1). Empty without a coalition.
std::vector<TargetView> OwnCoalitionViews(const agent::CoalitionAgent& agent, const Perception& p,
                                          const ExecutionParams& params, std::mt19937_64& rng);

/// KeepViews on ProvidedViews (and `extra`, e.g. OwnCoalitionViews) with the parameters' sensor
/// model, horizon and floor: what a robot executes instead of `u` (its own MS, Alg. 4 or
/// MS^Delta) so that no command loses a sighting a coalition rests on.
Command KeepProvidedViews(const Command& u, const agent::CoalitionAgent& agent, double now_s,
                          const Perception& p, const ExecutionParams& params,
                          const std::vector<Command>& grid, std::mt19937_64& rng,
                          const std::vector<double>* own = nullptr,
                          const std::vector<TargetView>& extra = {});

/// What one step of Algorithm 7 produced.
struct ExecutionStep {
  Command command;
  Alg7Action action{Alg7Action::kWaiting};
  std::vector<ConstraintQuality> qualities;
  std::vector<Activation> activations;  ///< Alg. 3 for the current coalition
  double goal_distance{-1.0};
  bool relaxed{false};
  /// The MS's or Alg. 4's command was changed so that a sighting this robot provides to a
  /// teammate stays in view (KeepViews).
  bool kept_views{false};
  /// What the MS provided this step (MsOutput::provided: monitor's F_G(target)).
  std::vector<MsOutput::Provided> provided;
};

/// Algorithm 7 for one MS class on one robot: invokes Alg. 6 (CoalitionAgent::StartMs on the
/// MinIIS kernel) and Alg. 3, then monitors and acts at every Step. Not thread-safe.
class IqExecutor {
 public:
  IqExecutor(agent::CoalitionAgent& agent, const RobotCapabilities& robot,
             EntityCatalog entities, MsTask task, ExecutionParams params);

  /// Alg. 7, line 1: forms the initial coalition (Alg. 6).
  void Start(double now_s);
  /// Alg. 7 on a coalition set up elsewhere: the one this robot bid and won (Alg. 12,
  /// CoalitionAgent::Commit). Starts monitoring without a new search; if that coalition cannot
  /// be set up, the loop searches again as after Start.
  void StartWithCoalition(double now_s) { started_s_ = now_s; }
  /// One pass of the loop of Alg. 7.
  ExecutionStep Step(double now_s, const Perception& perception);
  /// Tells a maintain-formation task that its reference finished (the task ends with it).
  void ReferenceFinished() { reference_finished_ = true; }

  /// Whether every EPS leaf of this robot's own part of the current coalition (its sensor
  /// constraints) yields now; false without a coalition. A leaf that stopped yielding is a
  /// failed sensor (Alg. 7 relaxes), and no value is taken through the coalition meanwhile.
  bool OwnLeavesPresent(const Perception& perception) const;

  const Iis& required() const { return required_; }
  const MsTask& task() const { return task_; }
  bool done() const { return done_; }
  bool failed() const { return !failure_.empty(); }
  /// Why the task failed ("" while it has not).
  const std::string& failure() const { return failure_; }
  /// What an IMS made available (MsOutput::result, e.g. "F_R(l3, local)"); "" for other MSs.
  const std::string& result() const { return result_; }
  /// Times the same coalition was re-formed max_same_coalition times without progress.
  int livelocks() const { return livelocks_; }
  /// Constraint relaxations: those of Alg. 7 here and those the agent started itself when a
  /// helper's heartbeat stopped (whichever notices a lost helper first relaxes).
  int relaxations() const {
    return relaxations_ + static_cast<int>(agent_.stats().helper_lost_relaxations - helper_losses_before_);
  }

 private:
  /// Every required instance evaluated now through the coalition's solution tree.
  EvaluatedInputs EvaluateRequired(double now_s) const;
  /// The measure of a required instance now (0 when unavailable).
  double RequiredQuality(const InformationInstance& r, const EvaluatedInputs& values) const;
  /// Alg. 7, a relaxation: coalitions of very low IQ measure are excluded from consideration
  /// (Sec. 7.2.1, Fig. 7.11). When this robot sees some robot now with a measure below rho2 while
  /// the sensor model alone (i(F), range and bearing) gives at least rho2, i.e. the environment
  /// makes it very low, the robots among which to search alternative solutions: the coalition's
  /// robots, the robots it sees with a measure of at least rho2 and those it hears from, without
  /// those robots, itself included. Empty (relax among the coalition's robots,
  /// CoalitionAgent::Relax) when it sees no such robot, or if no other robot is left.
  std::set<std::string> AlternativesTo(const agent::Coalition& coalition, const Perception& p) const;
  Command MsCommand(double now_s, const Perception& p, const EvaluatedInputs& values,
                    double* goal_distance);
  ExecutionStep Decide(double now_s, const Perception& p);  ///< Step without the bookkeeping

  agent::CoalitionAgent& agent_;
  int64_t helper_losses_before_;  ///< the agent's helper-lost relaxations before this task
  RobotCapabilities robot_;
  EntityCatalog entities_;
  MsTask task_;
  ExecutionParams params_;
  std::unique_ptr<MsController> controller_;
  Iis required_;
  std::vector<MsOutput::Provided> provided_;  ///< what the MS provided in this step
  std::mt19937_64 rng_;
  std::vector<Command> commands_;
  double started_s_{-1.0};
  double formed_at_s_{-1.0};
  std::map<std::string, double> formed_range_;  ///< helper -> its range when the coalition formed
  double last_relax_s_{-1e9};
  // No livelock (ExecutionParams::max_same_coalition).
  std::set<std::string> last_members_;  ///< the members of the coalition before this one
  bool relaxed_since_formed_{false};    ///< this coalition ended by a relaxation of Alg. 7
  double formed_distance_{-1.0};        ///< goal distance when the current coalition formed
  double best_distance_{-1.0};          ///< and the least since
  bool last_progressed_{true};          ///< the previous coalition made progress
  int same_reforms_{0};
  int livelocks_{0};
  std::string failure_;
  std::string result_;
  Command last_command_;
  /// Alg. 7's look back: where this robot last saw each teammate of its coalition's own
  /// sightings (bearing in base_link, turned with the robot since), and when.
  struct LastSeen {
    double bearing{0.0};
    double seen_s{-1.0};
    double lost_s{-1.0};  ///< when the sighting went (-1 while seen)
    /// Whether it went at the edge of the view (the robot turned it out of view): only then is it
    /// looked for; one lost inside the view (a failed camera, an occluder) is not.
    bool left_view{false};
  };
  std::map<std::string, LastSeen> last_seen_;
  double last_step_s_{-1.0};
  /// Updates last_seen_ from this step's sightings of the coalition's own constraints.
  void TrackOwnSightings(double now_s, const Perception& p);
  /// The command that turns towards the most recently lost sighting, if one is to be looked for.
  std::optional<Command> LookBack(double now_s) const;
  double low_since_s_{-1.0};
  double idle_since_s_{-1.0};
  bool done_{false};
  bool reference_finished_{false};
  int relaxations_{0};
};

/// MS^Delta on a helper (Alg. 3): a robot that provides information to `helped` and runs no MS
/// of its own keeps its place in `helped`'s frame as it was when it started helping, from its own
/// sighting F_R(helped, local) or from F_R(self, helped) that `helped` sends.
class FormationHelper {
 public:
  explicit FormationHelper(MotorSchemaParams params, double min_range = 0.0)
      : params_(params), min_range_(min_range) {}
  /// `helped_in_local`: the helped robot's pose in base_link now, if known. Its heading is
  /// filtered (HeadingFilter). The place to hold relative to a robot is measured while standing
  /// still over the first `kMeasureSteps` poses of it (a single frame's heading error would
  /// rotate the place for the whole coalition: 0.6 m sideways at 1.3 m for a 0.5 rad flip) and
  /// kept for that robot: switching to another helped robot and back does not measure it again
  /// (it would measure the place where the robot has come closer in the meantime), unless the
  /// robot was not helped for `kForgetAfterS`. A place measured closer than `min_range` to the
  /// helped robot is held at `min_range` along the same bearing.
  Command Step(const std::string& helped, const std::optional<Pose2>& helped_in_local,
               const std::vector<Eigen::Vector2d>& laser_points, double now_s);
  /// The command actually executed after Step (it may have been changed, e.g. by KeepViews).
  void Executed(const Command& u) { last_ = u; }
  /// Nobody to help: the robot stands still (the places measured so far are kept).
  void Reset() { last_ = Command{}; }
  static constexpr int kMeasureSteps = 10;
  static constexpr double kForgetAfterS = 10.0;

 private:
  struct Place {
    Eigen::Vector2d offset{Eigen::Vector2d::Zero()};  ///< own place in the helped robot's frame
    int measured{0};
    double last_s{0.0};
    HeadingFilter heading;
  };
  MotorSchemaParams params_;
  double min_range_;
  std::map<std::string, Place> places_;  ///< per helped robot
  Command last_;
};

}  // namespace iq::exec
