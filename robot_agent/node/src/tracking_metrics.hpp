#pragma once
/// @file
/// Table 7.7's measures of one tracking run, from ground truth: the tracker's and the target's
/// poses over time, the tracker's fiducial camera and the world's occluders (report_scene.hpp).
/// "In track": the target's centre is within the camera's range and field of view, and the line
/// from the camera to it crosses no obstacle or wall (their footprints; every occluder of the
/// tracking worlds is taller than the camera). Only standard headers and nlohmann::json here.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report_scene.hpp"

namespace iq::node {

/// A pose at a time, map frame.
struct TimedPose {
  double t, x, y, yaw;
};

struct TrackingMetrics {
  double start_s{0};           ///< tracking started (the task's search started)
  double track_time_s{0};      ///< until the goal was reached, else until the target was last in track
  double time_in_track_s{0};   ///< of track_time_s, the time the target was in track
  double time_in_track_fraction{0};
  bool reached_goal{false};    ///< came within goal_radius of where the target stopped, after it stopped
  double target_stopped_s{-1};  ///< when the target reached the end of its path (-1: never)
  std::vector<std::pair<double, bool>> in_track;  ///< per robot sample
};

/// Whether `target` (map) is in track of the camera `cam` of a robot at `robot`: range, field of
/// view, and no body of `occluders` (walls, obstacles, boxes) on the line of sight.
bool InTrack(const TimedPose& robot, const SceneCamera& cam, double target_x, double target_y,
             const std::vector<SceneBody>& occluders);

/// The measures over `robot` (samples in time order) against `target` (the target's poses, time
/// order; the pose nearest in time is used). The goal is where the target's path ends: its last
/// pose; it stopped there when it came within 1 cm of it for the rest of the run.
TrackingMetrics ComputeTracking(const std::vector<TimedPose>& robot, const std::vector<TimedPose>& target,
                                const SceneCamera& cam, const std::vector<SceneBody>& occluders, double start_s,
                                double goal_radius);

}  // namespace iq::node
