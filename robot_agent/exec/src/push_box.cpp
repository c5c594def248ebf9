#include "iq/exec/push_box.hpp"

#include <algorithm>
#include <cmath>

namespace iq::exec {

namespace {

double Wrap(double a) { return std::remainder(a, 2 * M_PI); }

/// A face's laser points lie within kFaceBand of their median offset from the predicted face (a
/// tilt of the prediction: 0.13 rad over a 1.2 m face), and within kLineBand of the line fitted
/// to those (noise); what lies farther is something else, m.
constexpr double kFaceBand = 0.08;
constexpr double kLineBand = 0.025;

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
  // Points of something else within the gate (a teammate's side beside the face, Fig. 7.15) are
  // not on the face's line. First those near the median offset along the predicted normal (the
  // face's points are most of them), fitted; then every point of the face near that line, fitted
  // again: the other points do not tilt the fit.
  Eigen::Vector2d mean, normal, tangent;
  const auto fit_line = [&](const std::vector<Eigen::Vector2d>& pts) {
    mean = Eigen::Vector2d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    const double phi = 0.5 * std::atan2(2 * cov(0, 1), cov(0, 0) - cov(1, 1));  // major axis
    tangent = Eigen::Vector2d(std::cos(phi), std::sin(phi));
    normal = Eigen::Vector2d(-tangent.y(), tangent.x());
    if (normal.dot(face->normal) < 0) normal = -normal;  // the face's outward normal, as predicted
    tangent = Eigen::Vector2d(-normal.y(), normal.x());
  };
  std::vector<Eigen::Vector2d> on;
  {
    const Eigen::Vector2d mid = c + face->normal * face->depth;
    std::vector<double> offsets;
    for (const auto& p : face->pts) offsets.push_back((p - mid).dot(face->normal));
    std::vector<double> sorted = offsets;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (size_t i = 0; i < face->pts.size(); ++i)
      if (std::abs(offsets[i] - median) <= kFaceBand) on.push_back(face->pts[i]);
  }
  if (static_cast<int>(on.size()) < min_points) return std::nullopt;
  fit_line(on);
  on.clear();
  for (const auto& p : face->pts)
    if (std::abs((p - mean).dot(normal)) <= kLineBand) on.push_back(p);
  if (static_cast<int>(on.size()) < min_points) return std::nullopt;
  fit_line(on);
  double rms = 0, lo = 1e9, hi = -1e9;
  for (const auto& p : on) {
    const double n = (p - mean).dot(normal);
    rms += n * n;
    const double t = (p - mean).dot(tangent);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  rms = std::sqrt(rms / static_cast<double>(on.size()));
  BoxFit fit;
  fit.points = static_cast<int>(on.size());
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
  // This robot's place on the box's far face: `push_offset` to the left of the line of pushing
  // through the centre (0: the centre; two pushers take a place each, Fig. 7.9).
  const Eigen::Vector2d place = b + n * task_.push_offset;
  const Eigen::Vector2d rel = -b;  // the robot relative to the box centre
  const double along = rel.dot(u), lat = rel.dot(n) - task_.push_offset;
  const double bearing = std::atan2(place.y(), place.x());
  const Eigen::Vector2d approach = place - u * (contact_dist + push_.standoff);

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
        way = b + n * side * (aside + std::abs(task_.push_offset)) - u * (along > 0 ? 0.0 : contact_dist + push_.standoff);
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
      // A robot at a place off the centre (one of two pushers): the box turned counter-clockwise
      // against the line has its left end lagging, so the robot on the left pushes faster and the
      // one on the right slower (the same rule as push-box-in-line's).
      if (task_.push_offset != 0.0) {
        const double e = std::remainder(box.theta - line_bearing, M_PI / 2);
        v *= std::clamp(1.0 + (task_.push_offset > 0 ? 1.0 : -1.0) * push_.angle_gain * e, 0.5, 1.5);
      }
      // Not touching yet (the bumper says so): close the gap gently.
      if (contact && !*contact) v = std::min(v, 0.15);
      v = std::min(v, 0.1 + 0.5 * dist);
      out.command = Command{v, clamp_w(push_.turn_gain * psi)};
      break;
    }
  }
  return out;
}

PushInLineController::PushInLineController(const MsTask& task, const MotorSchemaParams& params,
                                           const ConversionRegistry& conv, PushInLineParams push)
    : task_(task), params_(params), conv_(conv), push_(push) {}

MsOutput PushInLineController::Step(const MsInputs& in) {
  Inputs x;
  bool have_self = false, have_contact = false;
  for (const auto& [inst, v] : *in.values) {
    const auto& r = inst.referents;
    if (inst.type == "F_G" && r.size() == 1 && r[0].IsLocal() && v.value.kind == ValueKind::kPose) {
      x.self = v.value.pose.pose;
      have_self = true;
    } else if (inst.type == "F_B" && r.size() == 2 && r[0].name == task_.box && v.value.kind == ValueKind::kContact) {
      if (r[1].IsLocal()) {
        x.contact = v.value.contact;
        have_contact = true;
      } else {
        x.mate_contact = v.value.contact;
      }
    } else if (inst.type == "F_I" && r.size() == 1 && r[0].name == task_.box && v.value.kind == ValueKind::kTorque) {
      x.torque = v.value.torque;
    }
  }
  if (!have_self || !have_contact || (!x.torque && !x.mate_contact)) return MsOutput{};
  if (const auto b = RelativePose(task_.box, kLocal, *in.values, conv_)) x.box = b->value.pose.pose;
  return Control(x, in.now_s);
}

MsOutput PushInLineController::Control(const Inputs& in, double now_s) {
  MsOutput out;
  out.has_inputs = true;
  const double h = task_.push_heading;
  const Eigen::Vector2d u(std::cos(h), std::sin(h)), n(-u.y(), u.x());
  const Eigen::Vector2d p(in.self.x, in.self.y);
  if (!have_lane_) {
    lane_origin_ = p;
    have_lane_ = true;
  }
  const auto clamp_w = [&](double w) { return std::clamp(w, -params_.omega_max, params_.omega_max); };
  waiting_ = false;
  // The box in the map, and its line of pushing from where it was first seen.
  std::optional<Eigen::Vector2d> box_at;
  double box_theta = 0.0;
  if (in.box) {
    const Pose2 g = ComposePose(in.self, *in.box);
    box_at = Eigen::Vector2d(g.x, g.y);
    box_theta = g.theta;
    if (!have_box_line_) {
      box_origin_ = *box_at;
      have_box_line_ = true;
    }
  }
  if (phase_ == Phase::kAlign) {
    const double e = Wrap(h - in.self.theta);
    if (std::abs(e) >= push_.align_heading) {
      out.command = Command{0.0, clamp_w(push_.turn_gain * e)};
      out.goal_distance = task_.push_distance;
      return out;
    }
    phase_ = Phase::kPush;
  }
  if (in.contact) last_contact_s_ = now_s;
  const bool touching = now_s - last_contact_s_ <= push_.contact_hold_s;
  if (touching && !have_start_) {
    start_ = p;
    have_start_ = true;
  }
  // How far the box has gone: along the line from its first sighting when its pose is an input
  // (both robots measure the same box, so they finish together), else this robot's own way since
  // it first touched the box (an approximated contact registered late makes that one overshoot).
  const double progress = box_at ? (*box_at - box_origin_).dot(u) : have_start_ ? (p - start_).dot(u) : 0.0;
  const double remaining = task_.push_distance - progress;
  out.goal_distance = std::max(0.0, remaining);
  if ((box_at || have_start_) && remaining <= 0.5 * task_.tolerance) {
    out.done = true;
    return out;
  }
  // Pushing alone: the net torque is that of this robot only (the quasi-static estimate counts
  // the pushers in contact); without F_I, the teammate's contact says it.
  const bool alone = touching && (in.torque ? std::abs(*in.torque) > push_.torque_tolerance
                                            : in.mate_contact.has_value() && !*in.mate_contact);
  double v = push_.approach_speed;
  if (touching && alone) {
    v = 0.0;
    waiting_ = true;
  } else if (touching) {
    double scale = 1.0;
    if (box_at) {
      // The box's heading error against the line (a box's faces are a quarter turn apart) and the
      // heading wanted to bring its centre back to the line; the lagging end's robot goes faster.
      const double box_lat = (*box_at - box_origin_).dot(n);
      const double e = std::remainder(box_theta - h, M_PI / 2) + std::atan(push_.line_gain * box_lat);
      const double side = (p - *box_at).dot(n) >= 0 ? 1.0 : -1.0;
      scale = std::clamp(1.0 + side * push_.angle_gain * e, 0.5, 1.5);
    }
    v = push_.push_speed * scale;
  }
  v = std::min(v, 0.08 + 0.5 * std::max(0.0, remaining));
  const double lat = (p - lane_origin_).dot(n);
  const double psi = h + std::clamp(-push_.lane_gain * lat, -push_.max_correction, push_.max_correction);
  out.command = Command{v, clamp_w(push_.turn_gain * Wrap(psi - in.self.theta))};
  return out;
}

}  // namespace iq::exec
