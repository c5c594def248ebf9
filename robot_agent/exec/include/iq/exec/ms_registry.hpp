#pragma once
/// @file
/// MS classes as plug-ins (Sec. 4.1.4): a registry maps an MS class name to a controller that
/// consumes the class's required information as evaluated through the coalition (typed values,
/// CoalitionAgent::Evaluate) and produces the command vector of Alg. 7 ("execute the command
/// vector of the MS class"). The implementations an MS class has (their required IISs) come from
/// the robot config; what the controller is comes from here. Registered by default: goto-global,
/// goto-relative, maintain-formation, push-box-to-goal (push_box.hpp), track (track.hpp), explore
/// and monitor (explore.hpp) and the IMS find-entity
/// (Sec. 6.1.2: turn on the spot until one of the task's entities is in view). A new class (box pushing, tracking, find-entity) is one
/// more Register call: the agent and the executor stay as they are.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/core/conversions.hpp"
#include "iq/core/iq_measure.hpp"
#include "iq/core/motion.hpp"
#include "iq/exec/motor_schemas.hpp"

namespace iq::exec {

/// track: the target, the tracker (TrackerRegistry, track.hpp) and what Algorithm 4 needs, taken
/// from the robot's ExecutionParams when the executor is built (WithExecutionParams).
struct TrackParams {
  std::string target;        ///< the target entity (standing for the placeholder `target`)
  std::string tracker{"iq"}; ///< a registered tracker: iq (Algorithm 4) or vfh (the baseline)
  SensorModel model;         ///< the camera's sensor quality and uncertainty model
  LineOfSightRisk risk;
  EnvironmentSampling sampling;
  int uncertainty_samples{6};
  int command_speeds{3};
  int command_turns{9};
  double predict_dt{1.0};
  double target_radius{0.2};
  double min_range{0.8};     ///< closer than this the camera no longer sees the target's tags, m
  double clearance{0.33};    ///< a predicted arc this close to a laser point collides, m
  uint64_t seed{1};
};

/// explore and monitor (explore.hpp): the robot's own sensing only. The sensor's range and half
/// field of view come from the robot's fiducial model (WithExecutionParams), the speeds from its
/// motor schemas.
struct ExploreParams {
  SensorModel model;              ///< the fiducial sensor (range, half field of view)
  double v_max{0.3};
  double omega_max{1.0};
  double separation_m{1.6};       ///< teammates closer than this push the robot away
  double obstacle_m{0.7};         ///< obstacles closer than this to the predicted path are penalised
  double clearance_m{0.35};       ///< a predicted path this close to a laser point is not taken
  double keep_range_fraction{0.8};  ///< a kept teammate stays within this fraction of the range
  double keep_angle_fraction{0.85}; ///< and of the half field of view
  double wander_period_s{6.0};    ///< a new wander heading this often
  double search_omega{0.6};       ///< turning on the spot with no teammate ever seen, rad/s
  double predict_dt{1.0};         ///< the candidates' prediction horizon, s
  int speeds{3};
  int turns{7};
  uint64_t seed{1};
  std::set<std::string> objects;  ///< sensed entities that are not teammates (the robot config's objects)
};

/// An MS class assigned to this robot (by the scenario or by the auctioneer).
struct MsTask {
  std::string task_id;
  std::string ms_class;
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};  ///< goto-*: F_G(goal), map frame
  /// goto-*: this robot's place at the goal, relative to it in the goal's frame (the map's axes
  /// for the a-priori F_G(goal); a sighted goal marker's own axes). A team sent to one goal
  /// (Fig. 7.11, 7.13) shares F_G(goal), and each member's destination is its formation place
  /// there, goal + goal_offset; zero for a robot that goes to the goal point itself.
  Eigen::Vector2d goal_offset{Eigen::Vector2d::Zero()};
  std::string goal_entity{"goal"};                ///< the marker entity standing for `goal`
  std::string reference;                          ///< maintain-formation: reference robot id
  Eigen::Vector2d offset{Eigen::Vector2d::Zero()};  ///< maintain-formation: place in reference frame
  double tolerance{0.35};                         ///< goal reached within this, metres
  /// push-box-to-goal: the box (its entity, standing for the placeholder `box` of the robot
  /// config's implementations), its half extents and this robot's half length (F_O, from the
  /// marker file), and how far short of the goal the box is to stop, on the line from the box to
  /// the goal (a goal marker is a body the box cannot reach).
  std::string box;
  Eigen::Vector2d box_half{Eigen::Vector2d::Zero()};
  double robot_half{0.22};
  double goal_clearance{0.0};
  /// push-box-to-goal: this robot's place on the box's far face, metres to the left of the line of
  /// pushing through the box's centre (two robots pushing one box take a place each, Fig. 7.9).
  double push_offset{0.0};
  /// push-box-in-line: the direction of pushing (map frame, rad) and how far, metres.
  double push_heading{0.0};
  double push_distance{0.0};
  /// Which information the MS requires (Sec. 7.2.2, Fig. 7.17): "miniis", the kernel of the
  /// approximated MinIIS of all its implementations (Alg. 5, the default), or "select-one", the
  /// first implementation's required set only (iq_run --strategy).
  std::string strategy{"miniis"};
  /// find-entity (an IMS, Sec. 6.1.2): the entities to bring into view of this robot's own
  /// sensor (any one of them: F_R(entity, local)), within `search_time_s`, turning on the spot at
  /// `search_omega` rad/s (the bounded region is the robot's place: it does not drive).
  std::vector<std::string> find_entities;
  double search_time_s{30.0};
  double search_omega{0.5};
  /// find-entity: a sighting counts when its measure is at least this, for `confirm_s`.
  double find_quality{0.3};
  double confirm_s{0.5};
  TrackParams track;  ///< track: the target and the tracker (monitor: track.target is its target)
  ExploreParams explore;  ///< explore and monitor
};

/// The required instances evaluated now, by instance in local naming ("local" is this robot).
using EvaluatedInputs = std::map<InformationInstance, agent::EvaluatedInfo>;

/// What an MS controller consumes at each control step.
struct MsInputs {
  double now_s{0.0};
  const EvaluatedInputs* values{nullptr};
  const std::vector<Eigen::Vector2d>* laser_points{nullptr};  ///< F_A, base_link
  Command last_command;                                        ///< what the robot executed last
  /// What this robot's own EPSs yield now (find-entity looks for its entities among them).
  const std::vector<agent::SensedValue>* sensed{nullptr};
};

/// What an MS controller produces.
struct MsOutput {
  Command command;
  bool has_inputs{false};     ///< its inputs were all available (else the command is zero)
  bool done{false};           ///< the MS reached its end (goal reached)
  double goal_distance{-1.0}; ///< progress measure for reports (-1: none)
  /// The MS gave up (e.g. find-entity's search time is over): the task fails with `failure`.
  bool failed{false};
  std::string failure;
  /// What an IMS made available when done (e.g. "F_R(l3, local)"): its output is information.
  std::string result;
  /// Information the MS provides while it runs (monitor: F_G(target)), for reports.
  struct Provided {
    std::string info;       ///< e.g. "F_G(target1)"
    double x{0}, y{0}, theta{0};
    double quality{0};
  };
  std::vector<Provided> provided;
};

class MsController {
 public:
  virtual ~MsController() = default;
  virtual MsOutput Step(const MsInputs& in) = 0;
  /// Whether the controller improves the IQ measure itself (the track MS's Algorithm 4): then
  /// Algorithm 7 executes it also when a measure is in [rho2, rho1), instead of its own Alg. 4.
  virtual bool ImprovesItself() const { return false; }
  /// Whether its command needs nothing from a coalition (explore, monitor: the robot's own
  /// sensing): then Algorithm 7 executes it also while it waits for one (Alg. 6 searching, or
  /// no solution yet), with the values the coalition does not provide missing.
  virtual bool ActsWithoutCoalition() const { return false; }
};

using MsFactory = std::function<std::unique_ptr<MsController>(const MsTask&, const MotorSchemaParams&,
                                                              const ConversionRegistry&)>;

class MsRegistry {
 public:
  /// goto-global, goto-relative, maintain-formation, push-box-to-goal, find-entity.
  static MsRegistry& Default();
  /// `continuous`: the MS has no end of its own (track, explore, monitor): its task runs until
  /// the scenario's timeout, which is no failure.
  void Register(const std::string& name, MsFactory factory, std::string description, bool continuous = false);
  /// Whether `name` is registered as continuous.
  bool Continuous(const std::string& name) const;
  /// nullptr when no such class is registered.
  const MsFactory* Find(const std::string& name) const;
  /// Throws std::invalid_argument naming the registered classes when `name` is not one.
  std::unique_ptr<MsController> Make(const MsTask& task, const MotorSchemaParams& params,
                                     const ConversionRegistry& conversions) const;
  std::vector<std::string> Names() const;

 private:
  struct Entry {
    MsFactory factory;
    std::string description;
    bool continuous{false};
  };
  std::map<std::string, Entry> entries_;
};

/// find-entity, the IMS of Sec. 6.1.2 and Fig. 6.1: the robot turns on the spot (its bounded
/// region is its place) until its own sensor yields F_R(e, local) for one of the task's
/// find_entities with a measure of at least find_quality for confirm_s; then it stops and is done,
/// its output the information F_R(e, local) (MsOutput::result), not a motion goal. It fails when
/// search_time_s passes first, or when it has no entity to find.
class FindEntityController : public MsController {
 public:
  explicit FindEntityController(const MsTask& task) : task_(task) {}
  MsOutput Step(const MsInputs& in) override;
  /// The entity in view when done ("" before).
  const std::string& found() const { return found_; }

 private:
  MsTask task_;
  double started_s_{-1.0};
  std::string candidate_;
  double candidate_since_s_{-1.0};
  std::string found_;
};

/// The pose of entity `a` in the frame of entity `b` from evaluated values, whichever form the
/// requirement took: F_R(a, b) itself, F_R(b, a) (inverted), or F_G(a) and F_G(b) (global +
/// global), each derived with the registered conversions of Table 3.1. Its quality is the
/// product of the inputs' (Def. 4.1.1).
std::optional<agent::EvaluatedInfo> RelativePose(const std::string& a, const std::string& b,
                                                 const EvaluatedInputs& values,
                                                 const ConversionRegistry& conversions);

}  // namespace iq::exec
