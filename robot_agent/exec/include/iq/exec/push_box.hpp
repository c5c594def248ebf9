#pragma once
/// @file
/// Box pushing (Zhang 2012, Sec. 7.1.2 / 7.2.2, Fig. 7.4 and 7.9): the push-box-to-goal MS
/// class's controller and the box EPS it rests on.
///
/// - `BoxTracker`: F_R(box, local) as the dissertation's physical robots had it, "retrieved using
///   laser scan matching" (Sec. 7.2.2), seeded by the camera: a sighting of the box's AprilTag
///   names the box and gives its pose; the laser's points on the box's near face (its geometry
///   F_O(box) known from config) refine it and keep it while the camera cannot see the box (a
///   pusher at the box sees over it, not its tags). Between both it is carried by odometry.
/// - `PushBoxController`: approaches the box on its far side from the goal, turns to it and
///   pushes it towards the goal, steering so that the box stays between the robot and the goal;
///   done when the box is within the tolerance of the goal. Its inputs are F_R(box, local) and
///   the goal relative to the robot, derived from whichever form the implementation required
///   ({F_R(box, local), F_R(goal, local)} or {F_G(local), F_G(box), F_G(goal)}) with the registered
///   conversions (RelativePose), and the contact F_B(box, local) when it was required.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "iq/core/se2.hpp"
#include "iq/exec/ms_registry.hpp"

namespace iq::exec {

/// The laser's fit of a box's near face.
struct BoxFit {
  Pose2 box;            ///< the box centre and heading in base_link
  int points{0};        ///< laser points on the fitted face
  double rms{0.0};      ///< their distance to the fitted line, m
  bool lateral{false};  ///< the face was seen end to end: its position along the face is measured too
};

/// Fits the box of half extents `half` (F_O(box)) to the laser points (base_link) near its
/// predicted pose `predicted` (base_link): the visible face with the most points within `gate` of
/// the predicted outline is fitted as a line (its normal offset and direction); its midpoint gives
/// the position along the face when the points span the face's length (within 0.08 m), else the
/// prediction's is kept. nullopt with fewer than `min_points` points on a face. O(n).
std::optional<BoxFit> FitBoxToLaser(const Pose2& predicted, const Eigen::Vector2d& half,
                                    const std::vector<Eigen::Vector2d>& points, double gate = 0.12,
                                    int min_points = 6);

/// The box EPS: F_R(box, local) from camera sightings and laser scan matching, carried between
/// them by odometry. Feed it every control step; `Estimate` gives the box in base_link.
class BoxTracker {
 public:
  /// `half`: the box's half extents (F_O(box)); the estimate expires `ttl_s` after the last
  /// camera sighting or laser fit.
  BoxTracker(Eigen::Vector2d half, double ttl_s = 1.0) : half_(std::move(half)), ttl_s_(ttl_s) {}
  /// One step at `now_s`: `odom` the robot's odometry pose; `sighting` the camera's F_R(box,
  /// local) if it sees the box now; `laser` the laser's points in base_link (empty: none).
  void Update(double now_s, const Pose2& odom, const std::optional<Pose2>& sighting,
              const std::vector<Eigen::Vector2d>& laser);
  /// The box in base_link at the last update, if it is not older than ttl_s.
  std::optional<Pose2> Estimate(double now_s) const;
  /// Whether the last update's pose came from the laser (else the camera or odometry).
  bool laser_fitted() const { return laser_fitted_; }

 private:
  Eigen::Vector2d half_;
  double ttl_s_;
  bool have_{false};
  Pose2 box_in_odom_;
  Pose2 odom_;
  double measured_s_{-1e9};
  bool laser_fitted_{false};
};

/// Gains of push-box-to-goal.
struct PushBoxParams {
  double standoff{0.25};       ///< the approach point is this far behind the box's face, m
  double align_lateral{0.1};   ///< pushing starts within this of the line of pushing, m
  double align_heading{0.15};  ///< and facing the box centre within this, rad
  double lost_lateral{0.3};    ///< pushing stops (approach again) beyond this off the line, m
  double lost_bearing{0.7};    ///< or with the box this far off the heading, rad
  double push_speed{0.25};     ///< m/s
  double steer_gain{0.5};      ///< heading = line to the goal + steer_gain * bearing of the box
  double turn_gain{2.0};       ///< omega per rad of heading error
  /// At a place off the centre (MsTask::push_offset): speed change per rad of the box's angle
  /// error against the line of pushing (the robot at the lagging end pushes faster).
  double angle_gain{2.0};
};

/// push-box-to-goal (Sec. 7.1.2): the geometry comes from the task (F_O of the box and of the
/// robot, from the marker file: MsTask::box_half, robot_half).
class PushBoxController : public MsController {
 public:
  enum class Phase { kApproach, kTurn, kPush };
  PushBoxController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv,
                    PushBoxParams push = {});
  MsOutput Step(const MsInputs& in) override;
  Phase phase() const { return phase_; }
  /// The command for the box and the goal point in base_link (the part of Step after its inputs).
  MsOutput Control(const Pose2& box, const Eigen::Vector2d& goal, std::optional<bool> contact,
                   const std::vector<Eigen::Vector2d>& laser);

 private:
  MsTask task_;
  MotorSchemaParams params_;
  const ConversionRegistry& conv_;
  PushBoxParams push_;
  Phase phase_{Phase::kApproach};
};

/// Gains of push-box-in-line.
struct PushInLineParams {
  double push_speed{0.2};        ///< m/s, while no robot pushes alone
  double approach_speed{0.12};   ///< m/s, closing the gap to the box
  /// |F_I(box)| above this (the quasi-static torque of unit pushing forces, m) means a robot pushes
  /// alone: it waits for its teammate to touch. Two pushers 0.7 m apart give 0.35 alone.
  double torque_tolerance{0.1};
  double contact_hold_s{0.3};    ///< the own contact counts this long after the last F_B true, s
  double lane_gain{1.5};         ///< heading correction per m of the robot's lateral error, rad/m
  double max_correction{0.35};   ///< rad
  /// Speed change per rad of the box's angle error, by side (the robot whose end of the box lags
  /// pushes faster), and the box heading wanted per m of its lateral error.
  double angle_gain{2.0};
  double line_gain{0.5};
  double turn_gain{2.0};         ///< omega per rad of heading error
  double align_heading{0.1};     ///< pushing starts facing the line of pushing within this, rad
};

/// push-box-in-line (Sec. 7.2.1, Fig. 7.14 and 7.15), one robot of two that push the box in a
/// given direction (MsTask::push_heading, map frame) for MsTask::push_distance, a protocol of
/// Donald et al. (1997) for quasi-static pushing: the robots coordinate by the net torque on the
/// box F_I(box) (from both robots' torques F_T, or from both positions and contacts, Table 7.6)
/// and by the own contact F_B(box, local): a robot touching the box while the net torque says it
/// pushes alone waits; one not touching closes the gap; both push when both touch. Each robot
/// keeps its own lane (the line through its start along the direction, from F_G(local)); the box's
/// angle error, when the box's pose is among the inputs (F_R(box, local) or the F_G pair), speeds
/// up the robot at the lagging end. Done when the box has gone push_distance (less half the
/// tolerance) along the line from where it was first seen (without the box's pose: when the robot
/// has gone that far since it first touched the box).
class PushInLineController : public MsController {
 public:
  enum class Phase { kAlign, kPush };
  struct Inputs {
    Pose2 self;                  ///< F_G(local), map frame
    std::optional<Pose2> box;    ///< the box in base_link, when available
    bool contact{false};         ///< F_B(box, local)
    std::optional<double> torque;  ///< F_I(box)
    std::optional<bool> mate_contact;  ///< F_B(box, X), when required (used without F_I)
  };
  PushInLineController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv,
                       PushInLineParams push = {});
  MsOutput Step(const MsInputs& in) override;
  /// The command for these inputs at `now_s` (the part of Step after reading its inputs).
  MsOutput Control(const Inputs& in, double now_s);
  Phase phase() const { return phase_; }
  /// Whether the last command waited for the teammate (touching, pushing alone).
  bool waiting() const { return waiting_; }

 private:
  MsTask task_;
  MotorSchemaParams params_;
  const ConversionRegistry& conv_;
  PushInLineParams push_;
  Phase phase_{Phase::kAlign};
  bool have_lane_{false}, have_start_{false}, have_box_line_{false}, waiting_{false};
  Eigen::Vector2d lane_origin_, start_, box_origin_;
  double last_contact_s_{-1e9};
};

}  // namespace iq::exec
