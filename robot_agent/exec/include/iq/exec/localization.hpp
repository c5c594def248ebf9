#pragma once
/// @file
/// From raw sensing to the payloads of the information model (messages.hpp conventions):
/// the pose of a marked entity from one of its fiducial tags (the tag is on a known face of a
/// body of known size), and the global pose of a GPS robot by registering GPS fixes against
/// odometry (GPS gives position only; the heading comes from the track).

#include <Eigen/Core>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "iq/core/motion.hpp"

namespace iq::exec {

/// Which face of which body carries a tag, and the body's footprint.
struct TagMount {
  std::string entity;
  double face_angle{0.0};  ///< direction of the face normal in the body frame (front 0, left pi/2)
  double face_depth{0.0};  ///< distance from the body centre to the face, metres
  double height{0.0};      ///< the body's height, metres (0: not given)
};

/// The team's physical markers (config/robots/markers.yaml).
class MarkerCatalog {
 public:
  void Add(int tag_id, TagMount mount) { mounts_[tag_id] = std::move(mount); }
  const TagMount* Find(int tag_id) const;
  size_t size() const { return mounts_.size(); }
  /// F_O(entity) from the marker file: the half extents [length / 2, width / 2] of the body
  /// carrying its tags (from the faces' depths); nullopt for an entity without a front or back
  /// and a left or right tag.
  std::optional<Eigen::Vector2d> HalfExtents(const std::string& entity) const;

 private:
  std::map<int, TagMount> mounts_;
};

/// Loads a marker file:
/// ```yaml
/// bodies:
///   - {entity: r1, size: [0.44, 0.38], height: 0.35, tags: {front: 0, back: 1, left: 2, right: 3}}
/// ```
/// (`height` optional: a body lower than a robot's camera is seen over, no occluder of its
/// sightings in the IQ measure.)
/// Throws iq::ConfigError "FILE:LINE: problem".
MarkerCatalog LoadMarkers(const std::string& path);

/// The pose of the body carrying a tag, in the frame the tag pose is given in: the tag centre at
/// `tag_xy` with outward normal at angle `tag_normal_yaw`.
Pose2 BodyPoseFromTag(const TagMount& mount, const Eigen::Vector2d& tag_xy, double tag_normal_yaw);

/// Global pose from GPS and odometry: the map <- odom transform is the least-squares rigid fit
/// (2-D Umeyama, no scale) of the odometry positions to the GPS fixes over a sliding window,
/// with a prior heading of weight `prior_weight` (in square metres of track spread) so that a
/// robot that has not moved yet keeps its configured start heading. O(window) per fix.
class GpsOdomLocalizer {
 public:
  GpsOdomLocalizer(double prior_yaw, double prior_weight, size_t window = 200);
  void AddOdom(double t, const Pose2& odom);
  void AddGps(double t, double x, double y);
  /// Pose in map now (latest odometry through the fitted transform), once a fix has arrived.
  std::optional<Pose2> Pose() const;
  /// Age of the last fix at time t (infinity before the first).
  double FixAge(double t) const;
  double heading_offset() const { return theta_; }

 private:
  void Fit();
  double prior_yaw_;
  double prior_weight_;
  size_t window_;
  std::deque<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs_;  ///< odom, gps
  std::optional<Pose2> last_odom_;
  double last_fix_t_{-1.0};
  double theta_{0.0};
  Eigen::Vector2d t_{Eigen::Vector2d::Zero()};
  bool fitted_{false};
};

}  // namespace iq::exec
