#pragma once
/// @file
/// The robot_agent configuration file (config/robots/*.yaml): domain, capabilities, hardware
/// mounts, agent timing and Algorithm 7 parameters. Errors name the file and line.

#include <string>

#include "iq/agent/coalition_agent.hpp"
#include "iq/core/config.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/localization.hpp"
#include "iq/perception/tag_map.h"

namespace iq::node {

struct RobotConfig {
  std::string file;
  TypeRegistry types;
  SchemaCosts costs;
  EntityCatalog entities;
  ReasoningOptions options;
  RobotCapabilities robot;
  perception::TagMap tag_map;
  exec::MarkerCatalog markers;
  Eigen::Vector3d camera_mount{0.2, 0.0, 0.3};
  double fiducial_range{4.0};
  double fiducial_fov{M_PI / 3};
  Eigen::Vector3d laser_mount{0.15, 0.0, 0.12};
  double laser_max_range{8.0};
  agent::AgentConfig agent;
  exec::ExecutionParams execution;
  double goal_tolerance{0.4};
  double helper_v_max{0.55};      ///< MS^Delta on a helper may drive faster than the helped robot
  double quality_filter_s{0.4};   ///< time constant of the IQ measure's low-pass filter
};

/// Loads a robot config; `id` (if non-empty) replaces robot.id. Throws ConfigError.
RobotConfig LoadRobotConfig(const std::string& path, const std::string& id);

}  // namespace iq::node
