#pragma once

/// @file
/// ODE rigid-body physics of a world: a floor, static bodies, pushable boxes and
/// differential-drive robots, stepped at a fixed step. ODE headers stay in physics.cpp.

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

#include "iq/sim/world.h"

namespace iq::sim {

/// State of one body as the physics sees it, with what is needed to draw it.
struct BodyState {
  std::string name;
  std::string kind;  ///< "robot", "box", "wall", "obstacle", "goal" or "target"
  Shape shape{Shape::kBox};
  std::array<double, 3> size{};  ///< box: l, w, h; cylinder: 2r, 2r, h
  Color color{};
  std::vector<TagPlacement> tags;
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< body centre in map
  Eigen::Vector3d linear_velocity{Eigen::Vector3d::Zero()};
  Eigen::Vector3d angular_velocity{Eigen::Vector3d::Zero()};
  bool alive{true};  ///< false for a robot that died
};

/// The physics of one world. Robots are boxes on a frictionless floor, driven by a
/// force-limited velocity controller that stands in for the wheels: it tracks (v, omega) with at
/// most `max_force` of traction and cancels sideways slip, so a robot pushing a heavy box slows
/// down. Boxes slide with Coulomb friction against the floor. Contacts between bodies are real
/// ODE contacts. Not thread-safe.
class Physics {
 public:
  /// Builds the ODE world from `world` (bodies in their start poses).
  explicit Physics(const World& world);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  /// Commands robot `robot` (index into World::robots): forward speed v (m/s), yaw rate w
  /// (rad/s), clamped to its drive limits. Holds until the next command.
  void SetCmdVel(int robot, double v, double w);

  /// Advances one fixed step (World::physics.step).
  void Step();

  /// Simulated time since start, seconds.
  double time() const { return time_; }
  /// The fixed step, seconds.
  double step() const { return step_; }

  /// Number of robots (same order as World::robots).
  int num_robots() const;
  /// Pose of a robot's base_link in map.
  Eigen::Isometry3d RobotPose(int robot) const;
  /// Forward speed and yaw rate of a robot in its own frame.
  Eigen::Vector2d RobotTwist(int robot) const;
  /// True if the robot touched anything but the floor during the last step.
  bool RobotInContact(int robot) const;
  /// Stops a robot for good: it brakes and ignores further commands.
  void KillRobot(int robot);
  /// True unless KillRobot was called.
  bool RobotAlive(int robot) const;

  /// Adds a static body (e.g. an obstacle appearing at run time).
  void AddStatic(const StaticSpec& spec);

  /// Distance to the closest surface along a ray from `origin` in unit direction `dir`, or
  /// +infinity if nothing is hit within `max_range`. The body of robot `ignore_robot` (or none
  /// if negative) is ignored. Cost: O(bodies) per ray.
  double RayCast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double max_range,
                 int ignore_robot) const;

  /// Every body: statics (walls, obstacles, markers, added obstacles), boxes, robots.
  std::vector<BodyState> Bodies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double time_{0.0};
  double step_{0.005};
};

}  // namespace iq::sim
