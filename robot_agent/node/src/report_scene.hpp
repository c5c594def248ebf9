#pragma once
/// @file
/// What the run report draws besides the log: the world's static bodies (walls, obstacles,
/// markers, movable boxes at their start) with their real sizes, each robot's body and colour,
/// and each robot's fiducial camera(s) (hardware.camera or hardware.camera.rig of its robot
/// config). Loaded from a scenario (config/scenarios/*.yaml: its world and robot configs) or from
/// a world file alone (cameras then from the world's sensors). Only standard headers here: the
/// world and robot-config parsers stay in report_scene.cpp.

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace iq::node {

/// A scenario or world that cannot be read; what() names the file (and line when known).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A body seen from above, map frame (metres, radians).
struct SceneBody {
  std::string name;
  std::string kind;      ///< "wall", "obstacle", "goal", "target", "box", "appears" (a fault's obstacle)
  bool cylinder{false};  ///< else a box
  double x{0}, y{0}, yaw{0};
  double length{1}, width{1};  ///< box: along its x and y; cylinder: the diameter twice
  double appears_at_s{-1};     ///< kind "appears": when the fault adds it
};

/// One camera of a robot's fiducial sensor, in base_link.
struct SceneCamera {
  double mount_x{0.2}, mount_y{0};
  double yaw{0};           ///< the camera's heading on the robot, radians
  double fov{1.0471975512};  ///< radians
  double range{4.0};       ///< metres
};

struct SceneRobot {
  std::string id;
  std::array<double, 2> size{{0.44, 0.38}};     ///< length, width
  std::array<double, 3> colour_rgb{{-1, -1, -1}};  ///< [0, 1]; negative: none given
  std::vector<SceneCamera> cameras;             ///< empty: no fiducial camera
  std::string camera_source;                    ///< file the cameras come from
};

/// A task a scenario gives a robot (not an auction's tasks).
struct SceneTask {
  std::string task_id, robot, ms_class;
  bool has_goal{false};
  double goal_x{0}, goal_y{0};  ///< where the robot is to stop: goal + goal_offset, map frame
};

struct ReportScene {
  std::string source;      ///< the file given (scenario or world)
  std::string world_path;
  std::string world_name;
  std::vector<SceneBody> bodies;
  std::map<std::string, SceneRobot> robots;
  std::vector<SceneTask> tasks;  ///< a scenario's robots' tasks (empty for a world file)
};

/// Reads a scenario (has a `world:` key) or a world file. Throws SceneError naming the file.
ReportScene LoadReportScene(const std::string& path);

}  // namespace iq::node
