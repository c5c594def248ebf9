#include "iq/core/info_value.hpp"

#include <cmath>

namespace iq {

const char* ValueKindName(ValueKind k) {
  switch (k) {
    case ValueKind::kNone: return "none";
    case ValueKind::kPose: return "pose";
    case ValueKind::kContact: return "contact";
    case ValueKind::kTorque: return "torque";
    case ValueKind::kGeometry: return "geometry";
  }
  return "?";
}

InfoValue InfoValue::Pose(const Pose2& p, const Eigen::Matrix3d& cov) {
  InfoValue v;
  v.kind = ValueKind::kPose;
  v.pose = PoseCov{p, cov};
  return v;
}
InfoValue InfoValue::Contact(bool touching, const Eigen::Vector2d& at) {
  InfoValue v;
  v.kind = ValueKind::kContact;
  v.contact = touching;
  v.point = at;
  return v;
}
InfoValue InfoValue::Torque(double t) {
  InfoValue v;
  v.kind = ValueKind::kTorque;
  v.torque = t;
  return v;
}
InfoValue InfoValue::Circle(double r) {
  InfoValue v;
  v.kind = ValueKind::kGeometry;
  v.radius = r;
  return v;
}
InfoValue InfoValue::Box(double half_x, double half_y) {
  InfoValue v;
  v.kind = ValueKind::kGeometry;
  v.half_extents = Eigen::Vector2d(half_x, half_y);
  return v;
}
double InfoValue::BoundingRadius() const {
  return half_extents.isZero() ? radius : half_extents.norm();
}

ValueKinds::ValueKinds() {
  kinds_ = {{"F_G", ValueKind::kPose},    {"F_R", ValueKind::kPose},   {"F_B", ValueKind::kContact},
            {"F_T", ValueKind::kTorque},  {"F_I", ValueKind::kTorque}, {"F_O", ValueKind::kGeometry},
            {"F_A", ValueKind::kNone},    {"F_M", ValueKind::kNone}};
}

ValueKind ValueKinds::Of(const std::string& label) const {
  const auto it = kinds_.find(label);
  return it == kinds_.end() ? ValueKind::kNone : it->second;
}

std::vector<double> Encode(const InfoValue& v) {
  switch (v.kind) {
    case ValueKind::kPose: {
      std::vector<double> out{v.pose.pose.x, v.pose.pose.y, WrapAngle(v.pose.pose.theta)};
      if (!v.pose.cov.isZero()) {
        const auto& c = v.pose.cov;
        out.insert(out.end(), {c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)});
      }
      return out;
    }
    case ValueKind::kContact: return {v.contact ? 1.0 : 0.0, v.point.x(), v.point.y()};
    case ValueKind::kTorque: return {v.torque};
    case ValueKind::kGeometry:
      if (v.half_extents.isZero()) return {v.radius};
      return {0.0, v.half_extents.x(), v.half_extents.y()};
    case ValueKind::kNone: return v.raw;
  }
  return {};
}

std::optional<InfoValue> Decode(ValueKind kind, const std::vector<double>& p) {
  for (double x : p) {
    if (!std::isfinite(x)) return std::nullopt;
  }
  switch (kind) {
    case ValueKind::kPose: {
      if (p.size() != 2 && p.size() != 3 && p.size() != 9) return std::nullopt;
      InfoValue v = InfoValue::Pose(Pose2{p[0], p[1], p.size() >= 3 ? WrapAngle(p[2]) : 0.0});
      if (p.size() == 9) {
        Eigen::Matrix3d c;
        c << p[3], p[4], p[5], p[4], p[6], p[7], p[5], p[7], p[8];
        if (c(0, 0) < 0 || c(1, 1) < 0 || c(2, 2) < 0) return std::nullopt;
        v.pose.cov = c;
      }
      return v;
    }
    case ValueKind::kContact:
      if (p.size() != 3 || (p[0] != 0.0 && p[0] != 1.0)) return std::nullopt;
      return InfoValue::Contact(p[0] == 1.0, Eigen::Vector2d(p[1], p[2]));
    case ValueKind::kTorque:
      if (p.size() != 1) return std::nullopt;
      return InfoValue::Torque(p[0]);
    case ValueKind::kGeometry:
      if (p.size() == 1 && p[0] > 0) return InfoValue::Circle(p[0]);
      if (p.size() == 3 && p[0] == 0.0 && p[1] > 0 && p[2] > 0) return InfoValue::Box(p[1], p[2]);
      return std::nullopt;
    case ValueKind::kNone: {
      InfoValue v;
      v.raw = p;
      return v;
    }
  }
  return std::nullopt;
}

}  // namespace iq
