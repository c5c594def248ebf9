#pragma once
/// @file
/// Typed values of information instances. Every information type has a value kind: an SE(2)
/// pose with covariance (F_G, F_R), a contact (F_B), a torque (F_T, F_I), a geometry (F_O), or
/// none (F_A and F_M: the value stays with the sensor that produced it). On the wire a value is
/// its payload, a list of doubles (info_instance_t); Encode and Decode convert and validate.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iq/core/se2.hpp"

namespace iq {

enum class ValueKind { kNone, kPose, kContact, kTorque, kGeometry };
const char* ValueKindName(ValueKind k);

/// The value of one information instance.
struct InfoValue {
  ValueKind kind{ValueKind::kNone};
  /// kPose: F_G(a) the pose of a in the map, F_R(a, b) the pose of a in b's frame.
  PoseCov pose;
  /// kContact, F_B(a, b): whether a and b touch, and the contact point in b's frame.
  bool contact{false};
  Eigen::Vector2d point{Eigen::Vector2d::Zero()};
  /// kTorque, F_T(a, b) the torque b exerts on a, F_I(a) the net torque on a (N m, CCW > 0).
  double torque{0.0};
  /// kGeometry, F_O(a): a circle of `radius` (half_extents zero) or a box of `half_extents`.
  double radius{0.0};
  Eigen::Vector2d half_extents{Eigen::Vector2d::Zero()};
  /// kNone: the payload as it came.
  std::vector<double> raw;

  static InfoValue Pose(const Pose2& p, const Eigen::Matrix3d& cov = Eigen::Matrix3d::Zero());
  static InfoValue Contact(bool touching, const Eigen::Vector2d& at);
  static InfoValue Torque(double t);
  static InfoValue Circle(double r);
  static InfoValue Box(double half_x, double half_y);
  /// The radius of the smallest circle around the geometry.
  double BoundingRadius() const;
};

/// Which value kind each information type label has: the dissertation's types (F_G, F_R: pose;
/// F_B: contact; F_T, F_I: torque; F_O: geometry; F_A, F_M: none). A type not listed has no value
/// kind (its payload is passed on as it is); a later MS's types are added with Set.
class ValueKinds {
 public:
  ValueKinds();
  void Set(const std::string& label, ValueKind kind) { kinds_[label] = kind; }
  ValueKind Of(const std::string& label) const;

 private:
  std::map<std::string, ValueKind> kinds_;
};

/// Payload layouts:
///   pose: x, y, theta [, cxx, cxy, cxt, cyy, cyt, ctt]  (x, y alone: theta 0)
///   contact: touching (0|1), px, py
///   torque: tau
///   geometry: radius  |  0, half_x, half_y
///   none: as is
std::vector<double> Encode(const InfoValue& v);
/// nullopt when the payload does not fit the kind (wrong size, NaN or infinite numbers, a
/// covariance that is not symmetric positive semi-definite on its diagonal, a negative size).
std::optional<InfoValue> Decode(ValueKind kind, const std::vector<double>& payload);

}  // namespace iq
