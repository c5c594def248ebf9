#pragma once

/// @file
/// The whole simulator without any transport: physics, sensors on their schedules, odometry,
/// faults. The ROS node (ros_bridge.cpp) and perception_probe drive it.

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "iq/sim/physics.h"
#include "iq/sim/renderer.h"
#include "iq/sim/world.h"

namespace iq::sim {

/// One laser scan, REP 117: a beam without a return reads +infinity.
struct Scan {
  double stamp{0};
  double angle_min{0};
  double angle_increment{0};
  double range_min{0};
  double range_max{0};
  std::vector<float> ranges;
};

/// Points (x, y, 0) in the laser frame of the finite ranges of a scan.
std::vector<Eigen::Vector3d> ScanToPoints(const Scan& scan);

/// One rendered camera frame.
struct CameraFrame {
  int camera{0};  ///< index in RobotSpec::Cameras() (0 for a robot with one camera)
  double stamp{0};
  Image image;
  CameraModel model;
};

/// Wheel odometry in the robot's odom frame (its start pose).
struct OdomState {
  double stamp{0};
  Pose2 pose;
  double v{0};  ///< forward speed, m/s
  double w{0};  ///< yaw rate, rad/s
};

/// A GPS fix in the map frame.
struct GpsFix {
  double stamp{0};
  double x{0}, y{0};
  double stddev{0};
};

/// Bumper state.
struct BumperState {
  double stamp{0};
  bool pressed{false};
};

/// Health of one sensor.
enum class SensorHealth { kOk, kStopped, kGarbage };

/// Receives what the simulator produces. Default implementations ignore everything.
class SensorSink {
 public:
  virtual ~SensorSink() = default;
  virtual void OnCamera(int robot, const CameraFrame& frame) {}
  virtual void OnScan(int robot, const Scan& scan) {}
  virtual void OnGps(int robot, const GpsFix& fix) {}
  virtual void OnBumper(int robot, const BumperState& bumper) {}
  virtual void OnOdom(int robot, const OdomState& odom) {}
  virtual void OnFault(const FaultSpec& fault) {}
};

/// Distance in the floor plane from `point` (map) to the footprint of `body` (0 inside).
double FootprintDistance(const BodyState& body, const Eigen::Vector2d& point);

/// Name of the body (other than `ignore`) whose footprint is nearest to `point` (map), if within
/// `tolerance` metres; empty otherwise. Walls count. For matching detections to ground truth.
std::string NearestBody(const std::vector<BodyState>& bodies, const Eigen::Vector2d& point,
                        double tolerance, const std::string& ignore = "");

/// Runs a world. Sensors fire on their configured rates in simulated time, each robot's
/// sensors phase-shifted so that frames of different robots do not all fall on one step.
/// Random draws (pixel noise, range noise, GPS noise, garbage) come from one engine seeded with
/// World::seed.
class Simulator {
 public:
  /// Builds physics (and a renderer if any robot has a camera). Throws std::runtime_error if
  /// the renderer cannot be created.
  explicit Simulator(World world);
  ~Simulator();

  const World& world() const { return world_; }
  double time() const { return physics_->time(); }
  const Physics& physics() const { return *physics_; }

  /// Index of a robot in World::robots, or -1.
  int RobotIndex(const std::string& id) const;

  /// Sets a robot's velocity command. Without a new command for `cmd_timeout` seconds of
  /// simulated time, the robot stops (as a real base driver does).
  void SetCmdVel(int robot, double v, double w);
  void set_cmd_timeout(double seconds) { cmd_timeout_ = seconds; }

  /// One physics step; then due faults are applied and due sensors are produced into `sink`
  /// (which may be null).
  void Step(SensorSink* sink);

  /// Schedules a fault; one whose time has passed applies on the next step.
  void InjectFault(const FaultSpec& fault);

  /// Health of a sensor ("camera", "laser", "gps", "bumper", "odom") of a robot. A rig of
  /// cameras is one sensor, "camera": a fault on it stops (or garbles) all its cameras; one
  /// camera of a rig is "camera_<i>" (its own health; the rig's applies as well).
  SensorHealth Health(int robot, const std::string& sensor) const;

  /// The robot's cameras (RobotSpec::Cameras()): one, a rig of several, or none.
  const std::vector<CameraSpec>& Cameras(int robot) const;
  /// Renders camera `camera` of the robot now, with configured noise (no fault handling).
  CameraFrame RenderCamera(int robot, int camera = 0);
  /// Casts the robot's laser now, with configured noise (no fault handling).
  Scan CastLaser(int robot);

  /// Optical centre of camera `camera` in map (x along the optical axis, REP 103 body axes).
  Eigen::Isometry3d CameraPose(int robot, int camera = 0) const;
  /// Laser origin in map.
  Eigen::Isometry3d LaserPose(int robot) const;
  /// Mount of a sensor relative to base_link as an isometry.
  static Eigen::Isometry3d MountTransform(const Mount& mount);

  /// Ground truth of every body.
  std::vector<BodyState> GroundTruth() const { return physics_->Bodies(); }
  /// Ground-truth pose in map of a tag's centre (x = outward normal), if the tag is in the world.
  std::optional<Eigen::Isometry3d> TagPose(int tag_id) const;

 private:
  struct RobotState;
  void ApplyFault(const FaultSpec& fault, SensorSink* sink);
  /// Index of the rig camera named `sensor` ("camera_<i>"), or -1.
  int RigCameraIndex(int robot, const std::string& sensor) const;
  void ProduceSensors(int robot, SensorSink* sink);

  World world_;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<RobotState> robots_;
  std::vector<FaultSpec> pending_faults_;
  std::mt19937_64 rng_;
  std::vector<float> noise_table_;  ///< unit Gaussian samples for pixel noise
  double cmd_timeout_{0.5};
};

}  // namespace iq::sim
