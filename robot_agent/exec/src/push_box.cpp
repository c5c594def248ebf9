#include "iq/exec/push_box.hpp"

#include <algorithm>
#include <cmath>

namespace iq::exec {

namespace {

double Wrap(double a) { return std::remainder(a, 2 * M_PI); }

Eigen::Vector2d Rot(double th, const Eigen::Vector2d& v) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The extent of a box of half extents `half` at heading `th` along the unit direction `u`.
double Support(const Eigen::Vector2d& half, double th, const Eigen::Vector2d& u) {
  const Eigen::Vector2d ex(std::cos(th), std::sin(th)), ey(-std::sin(th), std::cos(th));
  return half.x() * std::abs(u.dot(ex)) + half.y() * std::abs(u.dot(ey));
}

}  // namespace

std::optional<BoxFit> FitBoxToLaser(const Pose2& predicted, const Eigen::Vector2d& half,
                                    const std::vector<Eigen::Vector2d>& points, double gate, int min_points) {
  const Eigen::Vector2d c(predicted.x, predicted.y);
  // The four faces in base_link: outward normal, half length along the face, half depth.
  struct Face {
    Eigen::Vector2d normal;
    double half_len, depth;
    std::vector<Eigen::Vector2d> pts;
  };
  std::vector<Face> faces;
  for (int k = 0; k < 4; ++k) {
    const double a = predicted.theta + k * M_PI / 2;
    const bool x_face = k % 2 == 0;
    Face f{Eigen::Vector2d(std::cos(a), std::sin(a)), x_face ? half.y() : half.x(), x_face ? half.x() : half.y(), {}};
    // Only faces that look towards the sensor (the origin) are seen.
    const Eigen::Vector2d mid = c + f.normal * f.depth;
    if (f.normal.dot(-mid) > 0) faces.push_back(f);
  }
  for (const auto& p : points) {
    // Inside the gate around the predicted outline?
    const Eigen::Vector2d q = Rot(-predicted.theta, p - c);
    if (std::abs(q.x()) > half.x() + gate || std::abs(q.y()) > half.y() + gate) continue;
    // The visible face nearest to the point.
    Face* best = nullptr;
    double best_d = 1e9;
    for (auto& f : faces) {
      const Eigen::Vector2d t(-f.normal.y(), f.normal.x());
      const Eigen::Vector2d r = p - (c + f.normal * f.depth);
      const double along = std::max(0.0, std::abs(r.dot(t)) - f.half_len);
      const double d = std::hypot(r.dot(f.normal), along);
      if (d < best_d) {
        best_d = d;
        best = &f;
      }
    }
    if (best && best_d <= gate) best->pts.push_back(p);
  }
  const Face* face = nullptr;
  for (const auto& f : faces) {
    if (!face || f.pts.size() > face->pts.size()) face = &f;
  }
  if (!face || static_cast<int>(face->pts.size()) < min_points) return std::nullopt;
  // Line fit: the principal direction of the face's points.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : face->pts) mean += p;
  mean /= static_cast<double>(face->pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : face->pts) cov += (p - mean) * (p - mean).transpose();
  const double phi = 0.5 * std::atan2(2 * cov(0, 1), cov(0, 0) - cov(1, 1));  // major axis
  Eigen::Vector2d tangent(std::cos(phi), std::sin(phi));
  Eigen::Vector2d normal(-tangent.y(), tangent.x());
  if (normal.dot(face->normal) < 0) normal = -normal;  // the face's outward normal, as predicted
  tangent = Eigen::Vector2d(-normal.y(), normal.x());
  double rms = 0, lo = 1e9, hi = -1e9;
  for (const auto& p : face->pts) {
    const double n = (p - mean).dot(normal);
    rms += n * n;
    const double t = (p - mean).dot(tangent);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  rms = std::sqrt(rms / static_cast<double>(face->pts.size()));
  BoxFit fit;
  fit.points = static_cast<int>(face->pts.size());
  fit.rms = rms;
  // The face's line passes through `mean`; along it, the midpoint of the points when they span the
  // face, else the prediction's position along the face.
  const double predicted_along = (c + face->normal * face->depth - mean).dot(tangent);
  double along = predicted_along;
  if (hi - lo >= 2 * face->half_len - 0.08) {
    along = 0.5 * (lo + hi);
    fit.lateral = true;
  }
  const Eigen::Vector2d centre = mean + tangent * along - normal * face->depth;
  const double face_angle = std::atan2(normal.y(), normal.x());
  const double k = std::round(Wrap(face_angle - predicted.theta) / (M_PI / 2));
  fit.box = Pose2{centre.x(), centre.y(), Wrap(face_angle - k * M_PI / 2)};
  return fit;
}

void BoxTracker::Update(double now_s, const Pose2& odom, const std::optional<Pose2>& sighting,
                        const std::vector<Eigen::Vector2d>& laser) {
  odom_ = odom;
  laser_fitted_ = false;
  if (sighting) {
    box_in_odom_ = ComposePose(odom, *sighting);
    have_ = true;
    measured_s_ = now_s;
  }
  if (!have_) return;
  const Pose2 predicted = ComposePose(InversePose(odom), box_in_odom_);
  if (const auto fit = FitBoxToLaser(predicted, half_, laser); fit && fit->rms < 0.03) {
    box_in_odom_ = ComposePose(odom, fit->box);
    measured_s_ = now_s;
    laser_fitted_ = true;
  }
}

std::optional<Pose2> BoxTracker::Estimate(double now_s) const {
  if (!have_ || now_s - measured_s_ > ttl_s_) return std::nullopt;
  return ComposePose(InversePose(odom_), box_in_odom_);
}

PushBoxController::PushBoxController(const MsTask& task, const MotorSchemaParams& params,
                                     const ConversionRegistry& conv, PushBoxParams push)
    : task_(task), params_(params), conv_(conv), push_(push) {}

MsOutput PushBoxController::Step(const MsInputs& in) {
  MsOutput out;
  const auto box = RelativePose(task_.box, kLocal, *in.values, conv_);
  const auto goal = RelativePose("goal", kLocal, *in.values, conv_);
  if (!box || !goal || box->value.kind != ValueKind::kPose || goal->value.kind != ValueKind::kPose) return out;
  std::optional<bool> contact;
  for (const auto& [inst, v] : *in.values) {
    if (inst.type == "F_B" && inst.referents.size() == 2 && inst.referents[0].name == task_.box &&
        inst.referents[1].IsLocal() && v.value.kind == ValueKind::kContact) {
      contact = v.value.contact;
    }
  }
  const Pose2& g = goal->value.pose.pose;
  return Control(box->value.pose.pose, Eigen::Vector2d(g.x, g.y), contact, *in.laser_points);
}

MsOutput PushBoxController::Control(const Pose2& box, const Eigen::Vector2d& goal_at, std::optional<bool> contact,
                                    const std::vector<Eigen::Vector2d>& laser) {
  MsOutput out;
  out.has_inputs = true;
  const Eigen::Vector2d b(box.x, box.y);
  Eigen::Vector2d to_goal = goal_at - b;
  if (to_goal.norm() < 1e-6) to_goal = Eigen::Vector2d(1, 0);
  const Eigen::Vector2d u = to_goal.normalized();
  // Where the box is to stop: `goal_clearance` short of the goal, on the line from the box.
  const Eigen::Vector2d target = goal_at - u * task_.goal_clearance;
  const double dist = (target - b).dot(u);  // still to go along the line of pushing
  out.goal_distance = std::max(0.0, dist);
  if (dist <= task_.tolerance) {
    out.done = true;
    return out;
  }
  const Eigen::Vector2d n(-u.y(), u.x());
  const double h = Support(task_.box_half, box.theta, u);
  const double contact_dist = h + task_.robot_half;
  const Eigen::Vector2d rel = -b;  // the robot relative to the box centre
  const double along = rel.dot(u), lat = rel.dot(n);
  const double bearing = std::atan2(b.y(), b.x());
  const Eigen::Vector2d approach = b - u * (contact_dist + push_.standoff);

  switch (phase_) {
    case Phase::kPush:
      if (std::abs(lat) > push_.lost_lateral || std::abs(bearing) > push_.lost_bearing || along > -h)
        phase_ = Phase::kApproach;
      break;
    case Phase::kApproach:
      if (along <= -(contact_dist + 0.5 * push_.standoff) && std::abs(lat) < push_.align_lateral)
        phase_ = Phase::kTurn;
      break;
    case Phase::kTurn:
      if (std::abs(lat) > 2 * push_.align_lateral) phase_ = Phase::kApproach;
      else if (std::abs(bearing) < push_.align_heading) phase_ = Phase::kPush;
      break;
  }
  const auto clamp_w = [&](double w) { return std::clamp(w, -params_.omega_max, params_.omega_max); };
  switch (phase_) {
    case Phase::kApproach: {
      // Behind the box: to the approach point, the box itself not an obstacle (the robot is to
      // meet it). Beside or ahead of it: around it first, to a point beside it on the robot's
      // side, avoiding it.
      const bool behind = along <= -contact_dist;
      std::vector<Eigen::Vector2d> pts;
      pts.reserve(laser.size());
      for (const auto& p : laser) {
        const Eigen::Vector2d q = Rot(-box.theta, p - b);
        const bool on_box = std::abs(q.x()) <= task_.box_half.x() + 0.1 && std::abs(q.y()) <= task_.box_half.y() + 0.1;
        if (!(behind && on_box)) pts.push_back(p);
      }
      Eigen::Vector2d way = approach;
      if (!behind) {
        // Ahead of the box's near face: first beside the box on the robot's side (level with it
        // when ahead of it, behind it when beside it), then to the approach point.
        const double side = lat >= 0 ? 1.0 : -1.0;
        const double aside = Support(task_.box_half, box.theta, n) + task_.robot_half + push_.standoff;
        way = b + n * side * aside - u * (along > 0 ? 0.0 : contact_dist + push_.standoff);
      }
      out.command = GotoRelative(way, pts, 0.03, params_);
      if (out.command.v == 0 && out.command.omega == 0) out.command.omega = clamp_w(push_.turn_gain * bearing);
      break;
    }
    case Phase::kTurn:
      out.command = Command{0.0, clamp_w(push_.turn_gain * bearing)};
      break;
    case Phase::kPush: {
      // A flat front pushing a box in sticking contact carries it where the robot goes: head along
      // the line from the box to its goal, and turn towards the box's centre as it slides along
      // the front, so that the push stays through its centre.
      const double line_bearing = std::atan2(u.y(), u.x());
      const double psi = Wrap(line_bearing + push_.steer_gain * bearing);
      double v = push_.push_speed * std::max(0.2, std::cos(psi));
      // Not touching yet (the bumper says so): close the gap gently.
      if (contact && !*contact) v = std::min(v, 0.15);
      v = std::min(v, 0.1 + 0.5 * dist);
      out.command = Command{v, clamp_w(push_.turn_gain * psi)};
      break;
    }
  }
  return out;
}

}  // namespace iq::exec
