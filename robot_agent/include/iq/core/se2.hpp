#pragma once
/// @file
/// The one SE(2) type of the stack: a planar pose, its composition and inverse, and the
/// first-order propagation of a pose covariance through both (used by the information
/// conversions of Table 3.1, the executor and the motor schemas alike).

#include <Eigen/Core>

namespace iq {

/// A planar pose (x, y in metres, theta in radians), REP 103. As information, F_R(a, b) is the
/// pose of a in b's frame and F_G(a) the pose of a in the map.
struct Pose2 {
  double x{0.0};
  double y{0.0};
  double theta{0.0};
};

/// `a` wrapped to (-pi, pi].
double WrapAngle(double a);

/// Composition a (+) b: b expressed in a's frame, the result in a's parent frame.
Pose2 ComposePose(const Pose2& a, const Pose2& b);
/// The inverse: where the parent's origin is in the pose's frame.
Pose2 InversePose(const Pose2& p);

/// A pose with its 3x3 covariance (x, y, theta). A zero covariance means "not known".
struct PoseCov {
  Pose2 pose;
  Eigen::Matrix3d cov{Eigen::Matrix3d::Zero()};
};

/// a (+) b with cov = Ja Ca Ja^T + Jb Cb Jb^T (a and b independent, first order).
PoseCov Compose(const PoseCov& a, const PoseCov& b);
/// The inverse with cov = J C J^T (first order).
PoseCov Inverse(const PoseCov& p);

}  // namespace iq
