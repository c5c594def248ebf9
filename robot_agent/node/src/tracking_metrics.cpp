#include "tracking_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace iq::node {

namespace {

bool Inside(const SceneBody& b, double x, double y) {
  const double dx = x - b.x, dy = y - b.y;
  if (b.cylinder) return std::hypot(dx, dy) <= b.length / 2;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return std::abs(lx) <= b.length / 2 && std::abs(ly) <= b.width / 2;
}

}  // namespace

bool InTrack(const TimedPose& robot, const SceneCamera& cam, double tx, double ty,
             const std::vector<SceneBody>& occluders) {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  const double cx = robot.x + c * cam.mount_x - s * cam.mount_y;
  const double cy = robot.y + s * cam.mount_x + c * cam.mount_y;
  const double range = std::hypot(tx - cx, ty - cy);
  if (range > cam.range) return false;
  const double bearing = std::remainder(std::atan2(ty - cy, tx - cx) - robot.yaw - cam.yaw, 2 * M_PI);
  if (std::abs(bearing) > cam.fov / 2) return false;
  // The line of sight, every 2 cm, up to the target's near face (0.15 m short of its centre).
  const double until = std::max(0.0, range - 0.15);
  for (double d = 0.02; d < until; d += 0.02) {
    const double x = cx + (tx - cx) * d / range, y = cy + (ty - cy) * d / range;
    for (const auto& b : occluders) {
      if (Inside(b, x, y)) return false;
    }
  }
  return true;
}

TrackingMetrics ComputeTracking(const std::vector<TimedPose>& robot, const std::vector<TimedPose>& target,
                                const SceneCamera& cam, const std::vector<SceneBody>& occluders, double start_s,
                                double goal_radius) {
  TrackingMetrics m;
  m.start_s = start_s;
  if (robot.empty() || target.empty()) return m;
  const TimedPose& goal = target.back();
  // When the target stopped at the end of its path: from then on it stays within 1 cm of it.
  for (auto it = target.rbegin(); it != target.rend(); ++it) {
    if (std::hypot(it->x - goal.x, it->y - goal.y) > 0.01) break;
    m.target_stopped_s = it->t;
  }
  size_t j = 0;
  double last_in = -1, reach_s = -1;
  for (const auto& r : robot) {
    if (r.t < start_s) continue;
    while (j + 1 < target.size() && std::abs(target[j + 1].t - r.t) <= std::abs(target[j].t - r.t)) ++j;
    const bool in = InTrack(r, cam, target[j].x, target[j].y, occluders);
    m.in_track.push_back({r.t, in});
    if (in) last_in = r.t;
    if (reach_s < 0 && m.target_stopped_s >= 0 && r.t >= m.target_stopped_s &&
        std::hypot(r.x - goal.x, r.y - goal.y) <= goal_radius)
      reach_s = r.t;
  }
  m.reached_goal = reach_s >= 0;
  const double end = m.reached_goal ? reach_s : last_in;
  if (end < start_s) return m;
  m.track_time_s = end - start_s;
  for (size_t i = 0; i + 1 < m.in_track.size(); ++i) {
    const double t0 = m.in_track[i].first, t1 = std::min(m.in_track[i + 1].first, end);
    if (t0 >= end) break;
    if (m.in_track[i].second) m.time_in_track_s += t1 - t0;
  }
  m.time_in_track_fraction = m.track_time_s > 0 ? m.time_in_track_s / m.track_time_s : 0.0;
  return m;
}

}  // namespace iq::node
