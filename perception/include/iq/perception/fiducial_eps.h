#pragma once

/// @file
/// The fiducial environmental perceptual schema (EPS): camera image in, AprilTag detections
/// out, as F_R relative-position information about the entities the tags belong to. It finds
/// tag36h11 tags with libapriltag, estimates each tag's pose (apriltag's orthogonal-iteration
/// pose estimation), and keeps only what lies within the sensor's configured range and field of
/// view (Zhang 2012, 7.1: "180-degree FOV, 4 m"). apriltag headers stay in fiducial_eps.cpp.

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "iq/perception/tag_map.h"

namespace iq::perception {

/// Pinhole intrinsics as in sensor_msgs/CameraInfo (OpenCV convention), no distortion.
struct CameraIntrinsics {
  int width{0};
  int height{0};
  double fx{0}, fy{0}, cx{0}, cy{0};
};

/// A non-owning view of an 8-bit grey image, rows top to bottom.
struct GrayImageView {
  int width{0};
  int height{0};
  int stride{0};  ///< bytes per row
  const std::uint8_t* data{nullptr};
};

/// Parameters of the fiducial EPS.
struct FiducialConfig {
  double max_range{4.0};  ///< sensor's configured range, metres (from the sensor origin)
  double fov{M_PI};       ///< sensor's configured field of view, radians, centred on its axis
  /// Camera body frame (REP 103: x along the optical axis, y left, z up) in base_link.
  Eigen::Isometry3d camera_in_base{Eigen::Isometry3d::Identity()};
  float quad_decimate{1.0f};       ///< apriltag quad_decimate
  int threads{1};                  ///< apriltag nthreads
  double min_decision_margin{25};  ///< weaker detections are dropped
  int max_hamming{1};              ///< detections with more corrected bits are dropped
};

/// One tag seen in one image.
struct FiducialDetection {
  int tag_id{-1};
  std::string entity;  ///< from the tag map; empty if the id is not in it
  /// Planar range and bearing of the tag centre in base_link (x forward, y left).
  double range{0};
  double bearing{0};
  /// Tag pose in base_link; x is the tag's outward normal, y its right edge seen from the
  /// front, z up.
  Eigen::Isometry3d tag_in_base{Eigen::Isometry3d::Identity()};
  double decision_margin{0};
  int hamming{0};
  double pose_error{0};  ///< apriltag object-space error of the pose
  std::array<Eigen::Vector2d, 4> corners{};  ///< pixels
  /// Angle between the tag centre and the camera's optical axis, seen from the camera (0 at the
  /// image centre, fov / 2 at its edge); a rig keeps the sighting with the smallest.
  double off_axis{0};
  int camera{0};  ///< which camera of a rig saw it (FiducialRig); 0 for a single camera
};

/// An F_R(entity, local) information instance (the relative position of `entity` in the local
/// robot's frame) as the reasoning core consumes it: type label, referents and payload.
struct RelativePositionInfo {
  std::string type_label{"F_R"};
  std::array<std::string, 2> referents{};  ///< {entity, "local"}
  double x{0}, y{0}, yaw{0};  ///< tag centre and its facing in base_link
  double range{0}, bearing{0};
  double decision_margin{0};
};

/// The fiducial EPS. Owns an apriltag detector; not thread-safe.
class FiducialEps {
 public:
  FiducialEps(TagMap tag_map, FiducialConfig config);
  ~FiducialEps();
  FiducialEps(const FiducialEps&) = delete;
  FiducialEps& operator=(const FiducialEps&) = delete;

  /// Detects tags, estimates their pose, filters by range, field of view, margin and hamming.
  /// Tags whose id is not in the tag map are dropped. Cost: O(pixels) plus O(quads).
  std::vector<FiducialDetection> Detect(const GrayImageView& image,
                                        const CameraIntrinsics& camera);

  /// Detections as F_R(entity, local) instances.
  static std::vector<RelativePositionInfo> ToInformation(
      const std::vector<FiducialDetection>& detections);

  /// Detections the last Detect call dropped for lying outside range or field of view.
  int last_out_of_view() const { return last_out_of_view_; }

  const FiducialConfig& config() const { return config_; }
  const TagMap& tag_map() const { return tag_map_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TagMap tag_map_;
  FiducialConfig config_;
  int last_out_of_view_{0};
};

}  // namespace iq::perception
