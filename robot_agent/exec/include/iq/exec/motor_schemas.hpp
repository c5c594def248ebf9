#pragma once
/// @file
/// Motor schemas of the navigation and formation tasks (Zhang 2012, 7.2.1), as reactive vector
/// summation in the style of [Arkin 1989; Balch and Arkin 1998]: a move-to-goal vector plus an
/// avoid-obstacle vector from F_A (laser points around the robot), turned into a differential
/// drive command. Everything is in the robot's own frame (base_link, REP 103: x forward, y left).

#include <Eigen/Core>
#include <vector>

#include "iq/core/motion.hpp"

namespace iq::exec {

/// Gains and limits shared by the motor schemas.
struct MotorSchemaParams {
  double v_max{0.4};            ///< m/s
  double omega_max{1.2};        ///< rad/s
  double heading_gain{1.8};     ///< omega = heading_gain * heading error
  double goal_gain{1.0};        ///< magnitude of the move-to-goal vector (saturated at 1)
  double slow_radius{0.6};      ///< the goal vector shrinks linearly inside this distance, m
  double avoid_radius{0.7};     ///< obstacle points closer than this push the robot away, m
  double avoid_gain{0.8};
  double body_radius{0.28};     ///< points inside this are treated as touching
  double formation_gain{0.9};   ///< maintain-formation: speed per metre of position error
  double formation_turn_radius{0.3};  ///< maintain-formation: closer than this, turn less (omega * err / radius)
  double formation_deadband{0.08};  ///< position error below which only the heading is aligned, m
  /// goto: a goal behind the robot closer than this (and within reverse_cone of straight behind)
  /// is reached by backing up instead of turning round, m; 0 turns it off. An overshoot is the
  /// usual case: turning round would lose what the camera sees ahead (a teammate it localises by).
  double reverse_radius{1.0};
  double reverse_cone{0.7};            ///< rad, half angle behind the robot in which it backs up
  double reverse_speed_fraction{0.5};  ///< backing-up speed limit, a fraction of v_max
};

/// The avoid-obstacle schema: sum over the points p within avoid_radius of
/// -p/|p| * avoid_gain * (avoid_radius - |p|) / (avoid_radius - body_radius), only for points in
/// the half plane the robot is heading into (x > -0.1 m). O(n) for n points.
Eigen::Vector2d AvoidObstacles(const std::vector<Eigen::Vector2d>& points_local,
                               const MotorSchemaParams& params);

/// Turns a desired motion vector (base_link) into a command: turn towards it, drive forward with
/// the vector's projection on the heading (never backwards), both saturated.
Command VectorToCommand(const Eigen::Vector2d& vector, const MotorSchemaParams& params);

/// goto-relative: move to a goal given relative to the robot (F_R(goal, local)), avoiding the
/// obstacles of F_A. Returns zero velocity once the goal is within `tolerance`. A goal close
/// behind (params.reverse_radius, reverse_cone) is backed up to, slowly and nearly straight; the
/// laser looks ahead, so the backing up is short and slow by design.
Command GotoRelative(const Eigen::Vector2d& goal_local,
                     const std::vector<Eigen::Vector2d>& points_local, double tolerance,
                     const MotorSchemaParams& params);

/// goto-global: move to a goal in the map frame given the robot's global pose (F_G(local),
/// F_G(goal)); the goal is expressed in the robot frame and handed to GotoRelative.
Command GotoGlobal(const Pose2& self_in_map, const Eigen::Vector2d& goal_in_map,
                   const std::vector<Eigen::Vector2d>& points_local, double tolerance,
                   const MotorSchemaParams& params);

/// maintain-formation (MS^Delta of Sec. 4.1.1, leader-reference as in [Balch and Arkin 1998]):
/// keep this robot at `offset` in the frame of a reference robot whose pose in this robot's
/// frame is `reference_local` (from F_R(reference, local)). Drives towards the desired spot with
/// a speed proportional to the error and, inside the dead band, aligns with the reference's
/// heading.
Command MaintainFormation(const Pose2& reference_local, const Eigen::Vector2d& offset,
                          const std::vector<Eigen::Vector2d>& points_local,
                          const MotorSchemaParams& params);

// The one SE(2) type's operations (iq/core/se2.hpp).
using iq::ComposePose;
using iq::InversePose;

}  // namespace iq::exec
