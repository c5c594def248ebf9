#include "iq/exec/explore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "iq/core/se2.hpp"
#include "iq/exec/iq_execution.hpp"

namespace iq::exec {

namespace {

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// The nearest laser point to the straight or curved path of `u` over `dt` (5 samples along it,
/// the start excluded: a turn on the spot does not move the body).
double PathClearance(const Command& u, double dt, const std::vector<Eigen::Vector2d>& laser) {
  if (std::abs(u.v) < 1e-9) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= 5; ++k) {
    const Pose2 q = PredictDiffDrive(Pose2{0, 0, 0}, u, dt * k / 5.0);
    for (const auto& pt : laser) best = std::min(best, std::hypot(pt.x() - q.x, pt.y() - q.y));
  }
  return best;
}

/// `at` (base_link now) in the frame of pose `q` (base_link now).
Eigen::Vector2d InFrame(const Pose2& q, const Eigen::Vector2d& at) {
  const double dx = at.x() - q.x, dy = at.y() - q.y, c = std::cos(q.theta), s = std::sin(q.theta);
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace

std::vector<SeenTeammate> SeenTeammates(const std::vector<agent::SensedValue>& sensed,
                                        const std::set<std::string>& objects) {
  std::vector<SeenTeammate> out;
  for (const auto& v : sensed) {
    if (v.info.type != "F_R" || v.info.referents.size() != 2 || v.info.referents[1].name != kLocal) continue;
    if (v.payload.size() < 2 || !std::isfinite(v.payload[0]) || !std::isfinite(v.payload[1])) continue;
    const std::string& who = v.info.referents[0].name;
    if (objects.count(who)) continue;
    out.push_back({who, Eigen::Vector2d(v.payload[0], v.payload[1])});
  }
  return out;
}

bool InKeepRegion(const ExploreParams& p, const Eigen::Vector2d& at) {
  const double r = at.norm();
  return r <= p.keep_range_fraction * p.model.max_range &&
         std::abs(std::atan2(at.y(), at.x())) <= p.keep_angle_fraction * p.model.max_angle;
}

ExploreChoice ExploreController::Choose(const ExploreParams& p, const std::vector<SeenTeammate>& teammates,
                                        const std::vector<Eigen::Vector2d>& laser, double wander_heading,
                                        double heading, const std::optional<double>& last_bearing) {
  ExploreChoice out;
  if (teammates.empty()) {
    // Nobody in view: turn towards where a teammate was last seen, else search at search_omega.
    out.mode = "search";
    out.feasible = true;
    double w = p.search_omega;
    if (last_bearing) w = std::abs(*last_bearing) < 0.1 ? std::copysign(p.search_omega, *last_bearing)
                                                        : std::clamp(2.0 * *last_bearing, -p.search_omega, p.search_omega);
    out.command = Command{0.0, std::clamp(w, -p.omega_max, p.omega_max)};
    return out;
  }
  const SeenTeammate* nearest = &teammates.front();
  bool any_kept = false;
  for (const auto& t : teammates) {
    if (t.at.norm() < nearest->at.norm()) nearest = &t;
    any_kept |= InKeepRegion(p, t.at);
  }
  out.mode = any_kept ? "wander" : "close-in";
  const double w_dir = Wrap(wander_heading - heading);
  const Eigen::Vector2d w_unit(std::cos(w_dir), std::sin(w_dir));
  const Eigen::Vector2d to_nearest = nearest->at.normalized();
  const int ns = std::max(1, p.speeds), nt = std::max(1, p.turns);
  bool have = false;
  ExploreChoice fallback;  // the best turn on the spot, whatever its clearance
  fallback.score = -std::numeric_limits<double>::infinity();
  out.score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < ns; ++i) {
    const double v = ns == 1 ? p.v_max : p.v_max * i / (ns - 1);
    for (int j = 0; j < nt; ++j) {
      const double w = nt == 1 ? 0.0 : p.omega_max * (2.0 * j / (nt - 1) - 1.0);
      const Command u{v, w};
      const Pose2 q = PredictDiffDrive(Pose2{0, 0, 0}, u, p.predict_dt);
      const Eigen::Vector2d end(q.x, q.y);
      double score = 0.0;
      bool feasible = true;
      const double clear = PathClearance(u, p.predict_dt, laser);
      if (clear < p.clearance_m) feasible = false;
      if (clear < p.obstacle_m) score -= 1.5 * (p.obstacle_m - clear) / p.obstacle_m;
      bool keeps = false;
      for (const auto& t : teammates) {
        const Eigen::Vector2d after = InFrame(q, t.at);
        keeps |= InKeepRegion(p, after);
        const double d = after.norm();
        if (d < p.separation_m) score -= 6.0 * (p.separation_m - d) / p.separation_m;
      }
      const double scale = std::max(1e-6, p.v_max * p.predict_dt);
      if (any_kept) {
        if (!keeps) feasible = false;  // connectivity: at least one teammate stays sensed
        score += end.dot(w_unit) / scale + 0.2 * std::cos(Wrap(q.theta - w_dir));
      } else {
        // Close in on the nearest teammate, keeping it in view.
        const Eigen::Vector2d after = InFrame(q, nearest->at);
        score += end.dot(to_nearest) / scale -
                 0.5 * std::abs(std::atan2(after.y(), after.x())) / std::max(1e-6, p.model.max_angle);
      }
      if (v == 0.0 && score > fallback.score) fallback = ExploreChoice{u, score, false, out.mode};
      if (!feasible) continue;
      if (!have || score > out.score + 1e-12) {
        have = true;
        out.command = u;
        out.score = score;
      }
    }
  }
  out.feasible = have;
  if (!have) {
    out.command = fallback.command;
    out.score = fallback.score;
  }
  return out;
}

ExploreController::ExploreController(const MsTask& task) : task_(task), rng_(task.explore.seed) {}

MsOutput ExploreController::Step(const MsInputs& in) {
  MsOutput out;
  out.has_inputs = true;  // its own sensing only
  const ExploreParams& p = task_.explore;
  if (last_s_ >= 0) {
    const double dt = std::clamp(in.now_s - last_s_, 0.0, 1.0);
    heading_ = Wrap(heading_ + in.last_command.omega * dt);
    if (last_bearing_) last_bearing_ = Wrap(*last_bearing_ - in.last_command.omega * dt);
  }
  last_s_ = in.now_s;
  if (in.now_s >= next_wander_s_) {
    std::uniform_real_distribution<double> turn(-M_PI, M_PI);
    wander_heading_ = Wrap(heading_ + turn(rng_));
    next_wander_s_ = in.now_s + p.wander_period_s;
  }
  const std::vector<SeenTeammate> seen =
      in.sensed ? SeenTeammates(*in.sensed, p.objects) : std::vector<SeenTeammate>{};
  if (!seen.empty()) {
    const auto nearest = std::min_element(seen.begin(), seen.end(), [](const SeenTeammate& a, const SeenTeammate& b) {
      return a.at.norm() < b.at.norm();
    });
    last_bearing_ = std::atan2(nearest->at.y(), nearest->at.x());
  }
  static const std::vector<Eigen::Vector2d> kNone;
  const ExploreChoice c = Choose(p, seen, in.laser_points ? *in.laser_points : kNone, wander_heading_, heading_,
                                 last_bearing_);
  out.command = c.command;
  return out;
}

MsOutput MonitorController::Step(const MsInputs& in) {
  MsOutput out = ExploreController::Step(in);
  if (!in.values || task_.track.target.empty()) return out;
  InformationInstance g;
  g.type = "F_G";
  g.referents.push_back(Referent::Entity(task_.track.target));
  const auto it = in.values->find(g);
  if (it == in.values->end() || it->second.value.kind != ValueKind::kPose) return out;
  const Pose2& pose = it->second.value.pose.pose;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y)) return out;
  out.provided.push_back({"F_G(" + task_.track.target + ")", pose.x, pose.y, pose.theta, it->second.quality});
  return out;
}

}  // namespace iq::exec
