#pragma once

/// @file
/// A fiducial sensor made of several cameras (a rig), e.g. three 60 degree cameras at yaw
/// -60, 0 and +60 degrees that together see 180 degrees (Zhang 2012, 7.1: "180-degree FOV,
/// 4 m"). Each camera has its own fiducial EPS with its own extrinsics (camera_in_base,
/// including its yaw) and its own field of view; the rig merges what its cameras see in one
/// frame into one set of detections in base_link. A single camera is a rig of one.

#include <optional>
#include <vector>

#include "iq/perception/fiducial_eps.h"

namespace iq::perception {

/// One camera of a rig.
struct RigCamera {
  /// Camera body frame (REP 103: x along the optical axis) in base_link; its yaw is the
  /// camera's heading on the robot.
  Eigen::Isometry3d camera_in_base{Eigen::Isometry3d::Identity()};
  double fov{M_PI / 3};  ///< this camera's field of view, radians, centred on its axis
};

/// What the rig saw in one frame: every camera's image taken at `stamp`, merged.
struct RigFrame {
  double stamp{0};
  std::vector<FiducialDetection> detections;  ///< one per tag id (MergeRigDetections)
  int cameras_reported{0};  ///< cameras whose image of this stamp arrived (all but lost ones)
};

/// Keeps one detection per tag id: a tag that two cameras see (where their views overlap)
/// keeps the sighting nearest its camera's image centre (smallest off_axis), which has the
/// whole tag well inside the image and the least lens-edge foreshortening. Estimates are not
/// averaged: the two come from one rendered instant and differ by the pose error of one of
/// them. Output is ordered by tag id.
std::vector<FiducialDetection> MergeRigDetections(const std::vector<FiducialDetection>& all);

/// The rig: one FiducialEps per camera, and the assembly of frames from images that arrive one
/// camera at a time (as ROS topics do). Not thread-safe.
class FiducialRig {
 public:
  /// `base` gives the detector settings and the range; its camera_in_base and fov are replaced
  /// by each camera's. Throws std::invalid_argument for an empty rig.
  FiducialRig(const TagMap& tag_map, const FiducialConfig& base, const std::vector<RigCamera>& cameras);

  int size() const { return static_cast<int>(eps_.size()); }

  /// Runs camera `camera`'s EPS on its image; the detections carry `camera`.
  std::vector<FiducialDetection> Detect(int camera, const GrayImageView& image,
                                        const CameraIntrinsics& intrinsics);

  /// Adds camera `camera`'s detections of its image stamped `stamp`. Returns the frame when it
  /// is complete (every camera has reported for `stamp`). When a newer stamp arrives before the
  /// frame is complete (an image was lost), the incomplete frame is returned then, and the new
  /// image starts the next frame. An image of a frame already given out, or older than the frame
  /// being assembled, is dropped.
  std::optional<RigFrame> Add(int camera, double stamp, std::vector<FiducialDetection> detections);

 private:
  RigFrame Flush();

  std::vector<std::unique_ptr<FiducialEps>> eps_;
  double stamp_{-1e300};    ///< the frame being assembled
  double flushed_{-1e300};  ///< the last frame given out
  std::vector<bool> reported_;
  std::vector<FiducialDetection> pending_;
};

}  // namespace iq::perception
