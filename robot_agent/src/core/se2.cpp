#include "iq/core/se2.hpp"

#include <cmath>

namespace iq {

double WrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

Pose2 ComposePose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return Pose2{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, WrapAngle(a.theta + b.theta)};
}

Pose2 InversePose(const Pose2& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return Pose2{-c * p.x - s * p.y, s * p.x - c * p.y, WrapAngle(-p.theta)};
}

PoseCov Compose(const PoseCov& a, const PoseCov& b) {
  const double c = std::cos(a.pose.theta), s = std::sin(a.pose.theta);
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * b.pose.x - c * b.pose.y;
  ja(1, 2) = c * b.pose.x - s * b.pose.y;
  Eigen::Matrix3d jb = Eigen::Matrix3d::Identity();
  jb(0, 0) = c;
  jb(0, 1) = -s;
  jb(1, 0) = s;
  jb(1, 1) = c;
  return PoseCov{ComposePose(a.pose, b.pose), ja * a.cov * ja.transpose() + jb * b.cov * jb.transpose()};
}

PoseCov Inverse(const PoseCov& p) {
  const double c = std::cos(p.pose.theta), s = std::sin(p.pose.theta);
  Eigen::Matrix3d j;
  j << -c, -s, s * p.pose.x - c * p.pose.y,  //
      s, -c, c * p.pose.x + s * p.pose.y,    //
      0, 0, -1;
  return PoseCov{InversePose(p.pose), j * p.cov * j.transpose()};
}

}  // namespace iq
