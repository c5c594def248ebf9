#pragma once
/// @file
/// The robot_agent configuration file (config/robots/*.yaml): domain, capabilities, hardware
/// mounts, agent timing and Algorithm 7 parameters. Errors name the file and line.

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "iq/net/auth.hpp"
#include "iq/agent/coalition_agent.hpp"
#include "iq/core/config.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/localization.hpp"
#include "iq/perception/tag_map.h"

namespace iq::node {

/// One camera of the fiducial sensor: hardware.camera itself, or each entry of
/// hardware.camera.rig (several cameras that together make one wider fiducial view).
struct FiducialCamera {
  Eigen::Vector3d mount{0.2, 0.0, 0.3};  ///< optical centre in base_link
  double yaw{0.0};                       ///< radians, the camera's heading on the robot
  double fov{M_PI / 3};                  ///< radians, this camera's own field of view
  std::string topic{"camera"};           ///< "camera" without a rig, "camera_<i>" in one

  /// Camera body frame (REP 103, x along the optical axis) in base_link.
  Eigen::Isometry3d InBase() const;
};

struct RobotConfig {
  std::string file;
  TypeRegistry types;
  SchemaCosts costs;
  EntityCatalog entities;
  ReasoningOptions options;
  RobotCapabilities robot;
  perception::TagMap tag_map;
  exec::MarkerCatalog markers;
  std::vector<FiducialCamera> fiducial_cameras{FiducialCamera{}};  ///< one, or a rig
  double fiducial_range{4.0};
  double fiducial_fov{M_PI / 3};  ///< the whole sensor's (a rig's: the union), for the IQ measure
  Eigen::Vector3d laser_mount{0.15, 0.0, 0.12};
  double laser_max_range{8.0};
  agent::AgentConfig agent;
  exec::ExecutionParams execution;
  double goal_tolerance{0.4};
  double helper_v_max{0.55};      ///< MS^Delta on a helper may drive faster than the helped robot
  double quality_filter_s{0.4};   ///< time constant of the IQ measure's low-pass filter
  /// `auth: {key: FILE, window_s: S}`: the team key of authenticated messages (loaded, never
  /// printed) and its file, relative to the config; none: messages are bare (a warning).
  std::optional<net::AuthKey> auth_key;
  std::string auth_key_file;
  double auth_window_s{30.0};
};

/// Loads a robot config; `id` (if non-empty) replaces robot.id. Throws ConfigError.
RobotConfig LoadRobotConfig(const std::string& path, const std::string& id);

}  // namespace iq::node
