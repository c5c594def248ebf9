#pragma once

/// @file
/// The world description a simulation starts from, and its YAML loader.
/// Units and axes follow REP 103: metres, radians, x forward, y left, z up. In the YAML file
/// angles are written in degrees (keys end in `_deg`); the loader converts them to radians.

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "iq/perception/tag_map.h"
#include "iq/yaml/reader.hpp"

namespace iq::sim {

/// Error in a world file; what() reads "FILE:LINE: problem" (the shared reader's error type).
using WorldError = yaml::Error;

/// Planar pose in the map frame.
struct Pose2 {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};  ///< radians, counter-clockwise from +x
};

/// RGB colour, components in [0, 1].
using Color = std::array<double, 3>;

/// Face of a box-shaped body, in the body frame: front = +x, back = -x, left = +y, right = -y.
enum class Face { kFront, kBack, kLeft, kRight };

/// Name of a face as written in world files ("front", ...).
const char* FaceName(Face face);

/// An AprilTag on one vertical face of a body, centred on it.
struct TagPlacement {
  int id{0};
  Face face{Face::kFront};
};

/// A pose of a sensor on its robot, relative to base_link.
struct Mount {
  double x{0.0};
  double y{0.0};
  double z{0.0};
  double yaw{0.0};
};

/// A pinhole camera rendered with OSMesa, with the fiducial EPS limits that go with it.
struct CameraSpec {
  int width{0};
  int height{0};
  double hfov{0.0};          ///< horizontal field of view, radians
  double rate{0.0};          ///< frames per second (simulated time)
  Mount mount;               ///< optical centre; looks along the mount's +x
  double noise_stddev{0.0};  ///< Gaussian pixel noise, grey levels (0..255)
  double fiducial_range{4.0};  ///< the fiducial sensor's configured range, metres
  double fiducial_fov{0.0};    ///< the fiducial sensor's configured field of view, radians
};

/// A planar laser range finder simulated by ODE ray casts.
struct LaserSpec {
  double fov{0.0};    ///< radians, centred on the mount's +x
  int beams{0};
  double range_min{0.05};
  double range_max{0.0};
  double rate{0.0};
  double noise_stddev{0.0};  ///< metres
  Mount mount;
};

/// A global position sensor; only robots that have one get a gps topic.
struct GpsSpec {
  double noise_stddev{0.0};  ///< metres, per axis
  double rate{1.0};
};

/// Contact sensing on the robot body.
struct BumperSpec {
  double rate{10.0};
};

/// Differential-drive limits.
struct DriveSpec {
  double max_linear{0.5};   ///< m/s
  double max_angular{1.5};  ///< rad/s
  double max_force{80.0};   ///< N, traction limit of the wheels
};

/// One robot.
struct RobotSpec {
  std::string id;
  Pose2 pose;
  std::array<double, 3> size{{0.44, 0.38, 0.25}};  ///< length, width, height
  double mass{10.0};
  Color color{{0.8, 0.2, 0.2}};
  std::vector<TagPlacement> tags;
  DriveSpec drive;
  std::optional<CameraSpec> camera;  ///< `camera:`: one camera, topics camera/...
  /// `cameras:`: a rig of several cameras that make one fiducial sensor (e.g. three 60 degree
  /// cameras at yaw -60, 0, +60 for a 180 degree view). They share one rate and fire together;
  /// topics camera_<i>/... A robot has `camera` or `cameras`, not both.
  std::vector<CameraSpec> cameras;
  std::optional<LaserSpec> laser;
  std::optional<GpsSpec> gps;
  std::optional<BumperSpec> bumper;
  double odom_rate{20.0};
  int line{0};  ///< line in the world file, for messages

  /// Every camera of the robot: the one of `camera`, or those of `cameras` (empty: none).
  std::vector<CameraSpec> Cameras() const;
  /// Topic namespace and frame prefix of camera `i`: "camera" for `camera:`, "camera_<i>" for
  /// a rig (`cameras:`).
  std::string CameraName(int i) const;
};

/// Shape of a static obstacle or marker.
enum class Shape { kBox, kCylinder };

/// One waypoint of a moving target's path: the target goes there in a straight line from the
/// previous point (the start pose for the first) at `speed`, facing where it goes, then waits.
struct Waypoint {
  double x{0.0};
  double y{0.0};
  double speed{0.2};   ///< m/s, > 0
  double wait_s{0.0};  ///< pause at the waypoint, seconds
  int line{0};
};

/// A scripted path of a moving target (`path:` of a marker of kind target).
struct TargetPath {
  double start_s{0.0};  ///< the target stands at its start pose until then
  /// After the last waypoint it goes back to its start point and round again, for ever
  /// (otherwise it stops at the last waypoint).
  bool loop{false};
  std::vector<Waypoint> waypoints;  ///< at least one
  int line{0};
};

/// Where a target on `path` from `start` is at simulated time `t` (seconds), and its velocity
/// (m/s, map frame). The heading is the direction of the current (or last) leg; before start_s
/// it is the start pose. O(waypoints).
Pose2 TargetPoseAt(const Pose2& start, const TargetPath& path, double t,
                   std::array<double, 2>* velocity = nullptr);

/// The time (s) a non-looping path ends at its last waypoint (start_s + legs + waits); for a loop
/// the time of one round.
double TargetPathDuration(const Pose2& start, const TargetPath& path);

/// A static body: wall segment, obstacle, goal marker or target.
struct StaticSpec {
  std::string name;
  std::string kind;  ///< "wall", "obstacle", "goal" or "target"
  Shape shape{Shape::kBox};
  Pose2 pose;
  std::array<double, 3> size{{1.0, 1.0, 1.0}};  ///< box: l, w, h; cylinder: 2r, 2r, h
  Color color{{0.5, 0.5, 0.55}};
  std::vector<TagPlacement> tags;
  /// A moving target (kind "target" only): its scripted path. The body is kinematic: it goes
  /// through its path whatever it meets (robots are pushed aside by its contacts).
  std::optional<TargetPath> path;
  int line{0};
};

/// A movable box that robots can push.
struct BoxSpec {
  std::string name;
  Pose2 pose;
  std::array<double, 3> size{{0.5, 0.5, 0.4}};
  double mass{5.0};
  double friction{0.5};  ///< Coulomb coefficient against the floor
  Color color{{0.6, 0.3, 0.7}};
  std::vector<TagPlacement> tags;
  int line{0};
};

/// A fault to inject: a sensor fails, an obstacle appears, or a robot dies.
struct FaultSpec {
  enum class Kind { kSensorStops, kSensorGarbage, kObstacleAppears, kRobotDies };
  double time{0.0};  ///< simulated seconds
  Kind kind{Kind::kSensorStops};
  std::string robot;   ///< for sensor faults and deaths
  /// "camera" (a rig: all its cameras), "camera_<i>" (one camera of a rig), "laser", "gps",
  /// "bumper", "odom"
  std::string sensor;
  std::optional<StaticSpec> obstacle;
  int line{0};
};

/// Physics parameters.
struct PhysicsSpec {
  double step{0.005};  ///< fixed step, simulated seconds
  double gravity{9.81};
};

/// A whole world.
struct World {
  std::string name;
  std::string path;  ///< file it was loaded from
  std::string tag_map_path;
  perception::TagMap tag_map;
  unsigned seed{1};
  PhysicsSpec physics;
  std::array<double, 2> floor_size{{20.0, 20.0}};
  Color floor_color{{0.55, 0.55, 0.55}};
  std::vector<StaticSpec> statics;  ///< walls, obstacles, goal markers, targets
  std::vector<BoxSpec> boxes;
  std::vector<RobotSpec> robots;
  std::vector<FaultSpec> faults;

  /// The robot with this id, or nullptr.
  const RobotSpec* FindRobot(const std::string& id) const;
};

/// Loads and validates a world file. The tag map path in it is relative to the world file.
/// Rejects, with WorldError "FILE:LINE: problem": YAML syntax errors, unknown keys, missing or
/// invalid values, sensors without the parameters they need, bodies overlapping at start,
/// a tag id used twice, and tags that the tag map does not give to the entity carrying them.
World LoadWorld(const std::string& path);

/// Parses one fault from YAML text (the same syntax as an entry of the world's `faults` list),
/// for run-time injection. `source` names the origin in error messages. Checks that the robot
/// and sensor exist in `world`. Throws WorldError.
FaultSpec ParseFault(const std::string& yaml_text, const World& world,
                     const std::string& source = "<fault>");

}  // namespace iq::sim
