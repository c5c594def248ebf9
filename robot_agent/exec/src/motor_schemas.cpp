#include "iq/exec/motor_schemas.hpp"

#include <algorithm>
#include <cmath>

namespace iq::exec {

Eigen::Vector2d AvoidObstacles(const std::vector<Eigen::Vector2d>& points_local,
                               const MotorSchemaParams& params) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const double span = std::max(1e-6, params.avoid_radius - params.body_radius);
  for (const auto& p : points_local) {
    const double d = p.norm();
    if (d >= params.avoid_radius || d < 1e-6 || p.x() < -0.1) continue;
    const double strength = std::min(1.0, (params.avoid_radius - d) / span);
    sum -= p / d * params.avoid_gain * strength;
  }
  // Many points of one wall must not outweigh the goal without bound: saturate at 1.5.
  const double n = sum.norm();
  if (n > 1.5) sum *= 1.5 / n;
  return sum;
}

Command VectorToCommand(const Eigen::Vector2d& vector, const MotorSchemaParams& params) {
  Command u;
  const double mag = vector.norm();
  if (mag < 1e-6) return u;
  const double heading = std::atan2(vector.y(), vector.x());
  u.omega = std::clamp(params.heading_gain * heading, -params.omega_max, params.omega_max);
  const double forward = std::max(0.0, std::cos(heading)) * std::min(mag, 1.0);
  u.v = params.v_max * forward;
  return u;
}

Command GotoRelative(const Eigen::Vector2d& goal_local,
                     const std::vector<Eigen::Vector2d>& points_local, double tolerance,
                     const MotorSchemaParams& params) {
  const double d = goal_local.norm();
  if (d <= tolerance) return Command{};
  // Close behind: back up, turning the tail towards the goal (reversing, a turn to the right
  // swings the tail to the left).
  const double tail_bearing = std::atan2(-goal_local.y(), -goal_local.x());
  if (d < params.reverse_radius && goal_local.x() < 0.0 && std::abs(tail_bearing) <= params.reverse_cone) {
    Command u;
    u.omega = std::clamp(params.heading_gain * tail_bearing, -params.omega_max, params.omega_max);
    const double speed = std::min(1.0, d / std::max(1e-6, params.slow_radius)) * std::cos(tail_bearing);
    u.v = -params.reverse_speed_fraction * params.v_max * std::min(1.0, speed * params.goal_gain);
    return u;
  }
  const double scale = params.goal_gain * std::min(1.0, d / std::max(1e-6, params.slow_radius));
  Eigen::Vector2d v = goal_local / d * scale;
  // Points near the goal itself (a goal marker) do not repel.
  std::vector<Eigen::Vector2d> obstacles;
  obstacles.reserve(points_local.size());
  for (const auto& p : points_local) {
    if ((p - goal_local).norm() > 0.45) obstacles.push_back(p);
  }
  v += AvoidObstacles(obstacles, params);
  return VectorToCommand(v, params);
}

Command GotoGlobal(const Pose2& self_in_map, const Eigen::Vector2d& goal_in_map,
                   const std::vector<Eigen::Vector2d>& points_local, double tolerance,
                   const MotorSchemaParams& params) {
  return GotoRelative(ToFrame(self_in_map, goal_in_map), points_local, tolerance, params);
}

Command MaintainFormation(const Pose2& reference_local, const Eigen::Vector2d& offset,
                          const std::vector<Eigen::Vector2d>& points_local,
                          const MotorSchemaParams& params) {
  const double c = std::cos(reference_local.theta), s = std::sin(reference_local.theta);
  const Eigen::Vector2d desired(reference_local.x + c * offset.x() - s * offset.y(),
                                reference_local.y + s * offset.x() + c * offset.y());
  const double err = desired.norm();
  if (err < params.formation_deadband) {
    Command u;
    u.omega = std::clamp(params.heading_gain * std::remainder(reference_local.theta, 2 * M_PI),
                         -params.omega_max, params.omega_max);
    return u;
  }
  const Eigen::Vector2d ref_pos(reference_local.x, reference_local.y);
  std::vector<Eigen::Vector2d> obstacles;
  obstacles.reserve(points_local.size());
  for (const auto& p : points_local) {
    if ((p - ref_pos).norm() > 0.45) obstacles.push_back(p);  // the reference itself
  }
  Eigen::Vector2d v = desired / err * std::min(1.0, params.formation_gain * err);
  v += AvoidObstacles(obstacles, params);
  // Behind the desired spot and nearly there: blend in the reference heading.
  Command u = VectorToCommand(v, params);
  // A spot this close is not worth a spin: the turn towards it shrinks with the error (sensor
  // noise moves a spot 0.1 m beside the robot from one side to the other, and the full turn
  // rate swung Fig. 7.12's position 4 by +-1 rad/s, out of view of the robot it helped).
  if (err < params.formation_turn_radius) u.omega *= err / params.formation_turn_radius;
  if (desired.x() < 0.0 && err < 0.4) {
    u.v = 0.0;
    u.omega = std::clamp(params.heading_gain * std::remainder(reference_local.theta, 2 * M_PI),
                         -params.omega_max, params.omega_max);
  }
  return u;
}

}  // namespace iq::exec
