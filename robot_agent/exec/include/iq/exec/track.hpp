#pragma once
/// @file
/// The `track` MS class (Zhang 2012, Sec. 7.2.2, Table 7.7, Fig. 7.16): a robot keeps a moving
/// target, marked by AprilTags, in its 60 degree camera's view. Two trackers, chosen by name from
/// a registry (TrackerRegistry):
///  - `iq`: IQ-ASyMTRe+, which "simply needs to continuously execute the command vector output
///    by Algorithm 4": the command of the sampled set V with the best predicted IQ measure of
///    F_R(target, local) (sensor quality times the environment weight from the laser's samples);
///  - `vfh`: the baseline, the Vector Field Histogram (Borenstein and Koren 1991) for obstacle
///    avoidance plus minimising the distance and angle errors to the target.
/// Both go to where they last saw the target when it is out of view: the TargetMemory EPS keeps
/// the last sighting in the odometry frame and yields it, carried by odometry, while the target
/// is not seen.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "iq/core/iq_measure.hpp"
#include "iq/core/motion.hpp"
#include "iq/core/se2.hpp"
#include "iq/exec/motor_schemas.hpp"
#include "iq/exec/ms_registry.hpp"

namespace iq::exec {

// --- the last seen position -------------------------------------------------------------------

/// The EPS of the last sighting: F_R(target, local) while the target is seen, then its last
/// seen position carried by odometry (the robot's own motion only; the target's motion is not
/// guessed), for at most `memory_s`, and until the robot has come within `reach_m` of that place
/// (the target is not there: nothing is left to go to).
class TargetMemory {
 public:
  explicit TargetMemory(double memory_s = 20.0, double reach_m = 0.45) : memory_s_(memory_s), reach_m_(reach_m) {}
  /// One step: the robot's odometry pose and, when the target is seen now, where (base_link).
  void Update(double now_s, const Pose2& odom, const std::optional<Eigen::Vector2d>& seen);
  /// The last seen position in base_link now, if it is still to be gone to.
  std::optional<Eigen::Vector2d> Remembered(double now_s, const Pose2& odom) const;
  /// Seconds since the target was last seen (infinity: never).
  double SinceSeen(double now_s) const;
  /// The quality the remembered value is yielded with (a value carried by odometry, like the
  /// box EPS's, push_box.hpp).
  static constexpr double kQuality = 0.5;

 private:
  double memory_s_, reach_m_;
  bool have_{false};
  bool reached_{false};
  Eigen::Vector2d in_odom_{Eigen::Vector2d::Zero()};
  double seen_s_{-1.0};
};

// --- VFH (Borenstein and Koren 1991) ------------------------------------------------------------

/// Parameters of the Vector Field Histogram. Sectors of `sector_deg` around the robot, sector k
/// centred on bearing -pi + (k + 0.5) * sector (radians, 0 ahead, counter-clockwise).
struct VfhParams {
  double sector_deg{5.0};     ///< alpha
  double window_m{2.0};       ///< d_max: points farther than this are not in the active window
  double a{1.0};              ///< magnitude m = c^2 (a - b d), with b = a / window_m and c = 1
  double robot_radius{0.3};   ///< a point enlarges over the sectors within asin(r / d) (VFH+)
  int smoothing{2};           ///< l of the smoothing window
  double threshold{1.0};      ///< tau: sectors whose smoothed density is below it are free
  int wide_sectors{12};       ///< s_max: a valley at least this wide is wide
  double density_max{4.0};    ///< h_m: the density at which the speed is zero
  double desired_range{0.8};  ///< the distance error is measured against this, m
  double range_gain{0.8};     ///< v = range_gain * (range - desired_range)
  double angle_gain{1.5};     ///< omega = angle_gain * (steering direction)
};

/// The primary polar histogram h_k of the laser points (base_link) in the active window.
/// O(points * enlarged sectors).
std::vector<double> PolarHistogram(const std::vector<Eigen::Vector2d>& points, const VfhParams& params);
/// The smoothed histogram h'_k = sum_{i=-l..l} (l + 1 - |i|) h_{k+i} / (2l + 1), circular.
std::vector<double> SmoothHistogram(const std::vector<double>& h, int l);
/// A candidate valley: the sectors first..last (inclusive, circular: last may be below first)
/// whose smoothed density is below the threshold.
struct Valley {
  int first{0};
  int last{0};
  int size{0};
};
/// Every candidate valley of `h` (smoothed); one valley of every sector when all are free.
std::vector<Valley> CandidateValleys(const std::vector<double>& h, double threshold);
/// The sector of a bearing (radians).
int SectorOf(double bearing, const VfhParams& params);
/// The bearing of the centre of sector k.
double BearingOf(int sector, const VfhParams& params);
/// VFH's steering direction (bearing, radians) towards `target_bearing`: the target's own
/// direction when its sector lies in a valley wide enough or where the valley's free sectors
/// extend at least s_max / 2 on both sides; otherwise the valley nearest the target sector, entered
/// at its near border k_n: (k_n + k_f) / 2 with k_f = k_n + s_max into the valley (its far border
/// for a narrow valley, so its centre). nullopt when no sector is free.
std::optional<double> VfhSteering(const std::vector<double>& smoothed, const std::vector<Valley>& valleys,
                                  double target_bearing, const VfhParams& params);

// --- the trackers -------------------------------------------------------------------------------

/// What a tracker needs at one step, base_link.
struct TrackInputs {
  Eigen::Vector2d target;                             ///< F_R(target, local): seen or remembered
  const std::vector<Eigen::Vector2d>* laser_points{nullptr};  ///< F_A(local)
};

/// One tracker: a command from the target's position and the laser.
class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual Command Step(const TrackInputs& in) = 0;
};

/// The `iq` tracker: Algorithm 4 over the command set (SampleCommands plus the turns on the spot
/// and standing still): environment sampling of the laser (k-means), likelihoods and uncertainty
/// samples (PrepareTargetSamples), and the command with the best predicted IQ measure after
/// `predict_dt` (ChooseCommand). A command whose predicted pose is closer to the target than the
/// camera's `min_range` (the tags no longer fit its image) predicts nothing (0), and so does one
/// whose arc comes within `clearance` of a laser point (a collision). When no command predicts a
/// measure above 0 (the target is out of every reachable view: lost behind the robot), the
/// robot goes to it (GotoRelative) or, inside min_range, turns towards it on the spot.
class IqTracker : public Tracker {
 public:
  IqTracker(const TrackParams& params, const MotorSchemaParams& schemas);
  Command Step(const TrackInputs& in) override;
  /// What Algorithm 4 predicted at the last step, per command (for tests and reports).
  const CommandChoice& last_choice() const { return last_; }

 private:
  TrackParams params_;
  MotorSchemaParams schemas_;
  std::vector<Command> commands_;
  std::mt19937_64 rng_;
  CommandChoice last_;
};

/// The `vfh` tracker: VFH's steering direction towards the target, omega = angle_gain times
/// that direction, v = range_gain (range - desired_range) >= 0 slowed by the density ahead
/// (1 - min(h'_ahead, h_m) / h_m) and by the turn (1 - |omega| / (2 omega_max)).
class VfhTracker : public Tracker {
 public:
  VfhTracker(const TrackParams& params, const MotorSchemaParams& schemas);
  Command Step(const TrackInputs& in) override;

 private:
  VfhParams vfh_;
  MotorSchemaParams schemas_;
};

/// Trackers by name (`iq`, `vfh` registered by default).
class TrackerRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Tracker>(const TrackParams&, const MotorSchemaParams&)>;
  static TrackerRegistry& Default();
  void Register(const std::string& name, Factory factory);
  bool Has(const std::string& name) const { return factories_.count(name) > 0; }
  std::vector<std::string> Names() const;
  /// Throws std::invalid_argument naming the registered trackers when `name` is not one.
  std::unique_ptr<Tracker> Make(const std::string& name, const TrackParams& params,
                                const MotorSchemaParams& schemas) const;

 private:
  std::map<std::string, Factory> factories_;
};

/// Throws std::invalid_argument ("no tracker 'x' is registered (registered: iq, vfh)").
void CheckTracker(const std::string& name);

/// The `track` MS class's controller: the task's tracker on F_R(target, local) and F_A(local)
/// (RelativePose: F_R(target, local), its inverse, or the F_G pair). Never done: the target is
/// tracked until the run ends. Goal distance: the range to the target (seen or remembered).
class TrackController : public MsController {
 public:
  TrackController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv);
  MsOutput Step(const MsInputs& in) override;
  /// The tracker computes its own command from the measure (`iq`, Algorithm 4) or does not use
  /// it (`vfh`): Algorithm 7's improve branch runs this controller too.
  bool ImprovesItself() const override { return true; }

 private:
  MsTask task_;
  const ConversionRegistry& conv_;
  std::unique_ptr<Tracker> tracker_;
};

}  // namespace iq::exec
