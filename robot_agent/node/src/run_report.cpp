#include "run_report.hpp"

#include "report_scene.hpp"
#include "tracking_metrics.hpp"
#include "monitoring_metrics.hpp"

#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <map>
#include <set>
#include <stdexcept>

#include "iq_lcm/channels.hpp"
#include "iq_lcm/safe_decode.hpp"
#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/info_instance_t.hpp"
#include "iq_lcm/info_request_t.hpp"
#include "iq_lcm/task_status_t.hpp"

namespace iq::node {
namespace {

struct Sample {
  double t, x, y, yaw;
};

cv::Scalar Colour(size_t i) {
  static const cv::Scalar k[] = {{40, 40, 220}, {40, 160, 40}, {20, 200, 230}, {200, 80, 40},
                                 {30, 110, 200}, {160, 40, 140}, {160, 160, 20}, {50, 140, 160},
                                 {140, 100, 220}, {90, 90, 90}};
  return k[i % 10];
}

/// A coalition as formed: the robot whose task it serves, its members, when.
struct Snapshot {
  std::string task, robot;
  std::vector<std::string> members;
  double t{0};
};

/// A picture coordinate or label value from a double that came from a log: clamped, so that a
/// corrupt or absurd log (a time of 1e11 s) draws off the picture instead of overflowing an int.
int ToPixel(double v) { return static_cast<int>(std::isfinite(v) ? std::clamp(v, -1e8, 1e8) : 0.0); }

/// Map (metres) to picture (pixels) for trajectories.png.
struct Frame {
  double x0{0}, y1{0}, scale{1};
  int left{0}, top{0};
  cv::Point Px(double x, double y) const {
    return {left + ToPixel(std::round((x - x0) * scale)), top + ToPixel(std::round((y1 - y) * scale))};
  }
};

cv::Scalar Bgr(const std::array<double, 3>& rgb) {
  auto c = [](double v) { return std::clamp(v, 0.0, 1.0) * 255.0; };
  return {c(rgb[2]), c(rgb[1]), c(rgb[0])};
}

/// Fills the union of `polys` over `img` with colour `c` at opacity `alpha` (only inside their
/// bounding box), and draws the union's outline in `c`.
void Blend(cv::Mat& img, const std::vector<std::vector<cv::Point>>& polys, const cv::Scalar& c, double alpha) {
  std::vector<cv::Point> all;
  for (const auto& p : polys) all.insert(all.end(), p.begin(), p.end());
  if (all.empty()) return;
  const cv::Rect box = cv::boundingRect(all) & cv::Rect(0, 0, img.cols, img.rows);
  if (box.empty()) return;
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U);
  std::vector<std::vector<cv::Point>> shifted = polys;
  for (auto& p : shifted)
    for (auto& q : p) q -= box.tl();
  // One polygon at a time: one fillPoly call with all of them would leave their overlaps empty.
  for (const auto& p : shifted) cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{p}, 255);
  cv::Mat roi = img(box), mixed;
  cv::addWeighted(roi, 1 - alpha, cv::Mat(box.size(), img.type(), c), alpha, 0, mixed);
  mixed.copyTo(roi, mask);
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(mask, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  for (auto& p : outline)
    for (auto& q : p) q += box.tl();
  cv::polylines(img, outline, true, c, 1, cv::LINE_AA);
}

/// Diagonal hatching inside `poly` only.
void Hatch(cv::Mat& img, const std::vector<cv::Point>& poly, const cv::Scalar& c) {
  const cv::Rect box = cv::boundingRect(poly) & cv::Rect(0, 0, img.cols, img.rows);
  if (box.empty()) return;
  cv::Mat roi = img(box), lines = roi.clone(), mask = cv::Mat::zeros(box.size(), CV_8U);
  std::vector<cv::Point> shifted = poly;
  for (auto& q : shifted) q -= box.tl();
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{shifted}, 255);
  for (int d = -box.height; d < box.width; d += 8)
    cv::line(lines, {d, box.height}, {d + box.height, 0}, c, 1, cv::LINE_AA);
  lines.copyTo(roi, mask);
}

/// The polygon of one camera's view: apex at the camera, arc at its range (a full circle for 360 degrees).
std::vector<cv::Point> Wedge(const Frame& f, const Sample& s, const SceneCamera& cam) {
  const double cx = s.x + std::cos(s.yaw) * cam.mount_x - std::sin(s.yaw) * cam.mount_y;
  const double cy = s.y + std::sin(s.yaw) * cam.mount_x + std::cos(s.yaw) * cam.mount_y;
  const double fov = std::min(cam.fov, 2 * M_PI);
  const bool full = fov >= 2 * M_PI - 1e-6;
  std::vector<cv::Point> p;
  if (!full) p.push_back(f.Px(cx, cy));
  const int n = std::max(8, ToPixel(fov / (2 * M_PI / 180)));
  for (int k = 0; k <= n; ++k) {
    const double a = s.yaw + cam.yaw - fov / 2 + fov * k / n;
    p.push_back(f.Px(cx + cam.range * std::cos(a), cy + cam.range * std::sin(a)));
  }
  return p;
}

/// Corners of a box of `length` x `width` centred at (x, y) turned by yaw.
std::vector<cv::Point> BoxCorners(const Frame& f, double x, double y, double yaw, double length, double width) {
  std::vector<cv::Point> p;
  for (const auto& [u, v] : std::vector<std::pair<double, double>>{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    const double dx = u * length / 2, dy = v * width / 2;
    p.push_back(f.Px(x + std::cos(yaw) * dx - std::sin(yaw) * dy, y + std::sin(yaw) * dx + std::cos(yaw) * dy));
  }
  return p;
}

std::string Fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

/// box_errors.png (Fig. 7.15): per box a task pushes, its angle error (deg, against its start
/// heading) and its lateral error (m, from the line of pushing) over simulated time.
struct BoxErrorSeries {
  std::string box, task;
  std::vector<Sample> errors;  ///< t, angle error (deg) in x, lateral error (m) in y
};

void DrawBoxErrors(const std::string& png, const std::vector<BoxErrorSeries>& series, double t_end) {
  const int w = 900, panel_h = 220, left = 70, right = 170, top = 50, gap = 70;
  const int h = top + 2 * panel_h + gap + 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double t1 = std::max(1.0, t_end);
  double amax = 2.0, lmax = 0.05;
  for (const auto& b : series)
    for (const auto& e : b.errors) {
      amax = std::max(amax, std::abs(e.x));
      lmax = std::max(lmax, std::abs(e.y));
    }
  amax = std::ceil(amax);
  lmax = std::ceil(lmax * 20) / 20;
  const auto text = [&](const std::string& str, cv::Point at, double scale = 0.45) {
    cv::putText(img, str, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
  };
  static const cv::Scalar kColour[] = {{200, 80, 30}, {40, 140, 40}, {30, 30, 200}, {160, 40, 160}};
  for (int p = 0; p < 2; ++p) {
    const int y0 = top + p * (panel_h + gap);
    const double vmax = p == 0 ? amax : lmax;
    const auto px = [&](double t, double v) {
      return cv::Point(left + static_cast<int>((w - left - right) * std::clamp(t / t1, 0.0, 1.0)),
                       y0 + panel_h / 2 - static_cast<int>(panel_h / 2 * std::clamp(v / vmax, -1.0, 1.0)));
    };
    cv::rectangle(img, px(0, vmax), px(t1, -vmax), {0, 0, 0}, 1);
    cv::line(img, px(0, 0), px(t1, 0), {200, 200, 200}, 1);
    char b[64];
    for (int k = -2; k <= 2; ++k) {
      std::snprintf(b, sizeof b, p == 0 ? "%.1f" : "%.2f", vmax * k / 2);
      text(b, px(0, vmax * k / 2) + cv::Point(-55, 5), 0.4);
    }
    for (double t = 0; t <= t1 + 1e-9; t += 10.0) {
      std::snprintf(b, sizeof b, "%.0f", t);
      text(b, px(t, -vmax) + cv::Point(-8, 18), 0.4);
    }
    text(p == 0 ? "angle error of the box (deg, against its start heading)"
                : "lateral error of the box (m, from the line of pushing)",
         {left, y0 - 10}, 0.5);
    int k = 0;
    for (const auto& bs : series) {
      const cv::Scalar c = kColour[k++ % 4];
      for (size_t i = 1; i < bs.errors.size(); ++i) {
        const auto& a = bs.errors[i - 1];
        const auto& z = bs.errors[i];
        cv::line(img, px(a.t, p == 0 ? a.x : a.y), px(z.t, p == 0 ? z.x : z.y), c, 2, cv::LINE_AA);
      }
      if (p == 0) {
        cv::line(img, {w - right + 12, top + 10 + 30 * (k - 1)}, {w - right + 32, top + 10 + 30 * (k - 1)}, c, 2);
        text(bs.box + " (" + bs.task + ")", {w - right + 38, top + 14 + 30 * (k - 1)}, 0.4);
      }
    }
  }
  text("simulated time (s)", {left + (w - left - right) / 2 - 70, h - 12});
  if (!cv::imwrite(png, img)) throw std::runtime_error("cannot write " + png);
}

/// trajectories.png: top-down view of the run. Returns the picture's frame (for report.json).
nlohmann::json DrawTrajectories(const std::map<std::string, std::vector<Sample>>& traj,
                                const std::map<std::string, std::string>& kind_of,
                                const std::map<std::string, Sample>& statics,
                                const std::map<std::string, nlohmann::json>& tasks,
                                const std::vector<Snapshot>& snaps, const ReportScene* scene,
                                const std::string& log_path, const std::string& png, const std::string& warning,
                                std::map<std::string, cv::Scalar>* colour_out) {
  auto kind = [&](const std::string& n) {
    const auto it = kind_of.find(n);
    return it == kind_of.end() ? std::string() : it->second;
  };
  auto robot_of_scene = [&](const std::string& r) -> const SceneRobot* {
    if (!scene) return nullptr;
    const auto it = scene->robots.find(r);
    return it == scene->robots.end() ? nullptr : &it->second;
  };
  // Colours: the world's, if every robot has its own; else a fixed palette.
  std::map<std::string, cv::Scalar>& colour = *colour_out;
  {
    std::set<std::array<double, 3>> seen;
    bool world_colours = scene != nullptr;
    for (const auto& [r, v] : traj) {
      const SceneRobot* sr = robot_of_scene(r);
      if (!sr || sr->colour_rgb[0] < 0 || !seen.insert(sr->colour_rgb).second) world_colours = false;
    }
    size_t ci = 0;
    for (const auto& [r, v] : traj) colour[r] = world_colours ? Bgr(robot_of_scene(r)->colour_rgb) : Colour(ci++);
  }

  // --- extent: trajectories, bodies, goals ---
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& [r, v] : traj)
    for (const auto& s : v) grow(s.x, s.y);
  if (scene) {
    for (const auto& b : scene->bodies) {
      for (const double u : {-0.5, 0.5})
        for (const double v : {-0.5, 0.5})
          grow(b.x + std::cos(b.yaw) * u * b.length - std::sin(b.yaw) * v * b.width,
               b.y + std::sin(b.yaw) * u * b.length + std::cos(b.yaw) * v * b.width);
    }
  }
  for (const auto& [n, p] : statics)
    if (kind(n) != "wall") grow(p.x, p.y);
  for (const auto& [id, t] : tasks)
    if (t.contains("goal") && t["goal"].is_array() && t["goal"].size() == 2)
      grow(t["goal"][0].get<double>(), t["goal"][1].get<double>());
  if (x0 > x1) {
    x0 = -1;
    x1 = 1;
    y0 = -1;
    y1 = 1;
  }
  const double margin = 0.6;
  x0 -= margin;
  x1 += margin;
  y0 -= margin;
  y1 += margin;
  const double scale = std::min(1400.0 / (x1 - x0), 1000.0 / (y1 - y0));
  const int top = 52, legend_w = 360;
  const int map_w = ToPixel((x1 - x0) * scale), map_h = ToPixel((y1 - y0) * scale);
  const int legend_h = 40 * static_cast<int>(traj.size()) + 380;  // robots (up to two lines each), symbols
  const int w = map_w + legend_w, h = std::max(map_h + top + 24, top + legend_h);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const Frame f{x0, y1, scale, 0, top};
  const cv::Rect map_rect(0, top, map_w, map_h);

  // --- grid, one line a metre, numbered along the bottom and left ---
  // A log with poses far out (a corrupt one) would make a line a metre a million lines: the grid
  // step grows by tens until at most 200 lines span the picture (found by fuzz.replay_log).
  double step = 1.0;
  while (std::max(x1 - x0, y1 - y0) / step > 200.0) step *= 10.0;
  const int every = step > 1.0 ? 1 : (scale >= 40 ? 1 : (scale >= 15 ? 2 : 5));
  for (double gx = std::ceil(x0 / step) * step; gx <= x1; gx += step) {
    cv::line(img, f.Px(gx, y0), f.Px(gx, y1), {235, 235, 235}, 1);
    if (std::llround(gx / step) % every == 0)
      cv::putText(img, Fixed(gx, 0), f.Px(gx, y0) + cv::Point(2, 14), cv::FONT_HERSHEY_SIMPLEX, 0.38, {150, 150, 150}, 1);
  }
  for (double gy = std::ceil(y0 / step) * step; gy <= y1; gy += step) {
    cv::line(img, f.Px(x0, gy), f.Px(x1, gy), {235, 235, 235}, 1);
    if (std::llround(gy / step) % every == 0)
      cv::putText(img, Fixed(gy, 0), f.Px(x0, gy) + cv::Point(3, -3), cv::FONT_HERSHEY_SIMPLEX, 0.38, {150, 150, 150}, 1);
  }

  auto pose_at = [&](const std::string& r, double t) -> std::optional<Sample> {
    const auto it = traj.find(r);
    if (it == traj.end() || it->second.empty()) return std::nullopt;
    const auto& v = it->second;
    auto best = v.front();
    for (const auto& s : v)
      if (std::abs(s.t - t) < std::abs(best.t - t)) best = s;
    return best;
  };
  auto cameras_of = [&](const std::string& r) {
    const SceneRobot* sr = robot_of_scene(r);
    return sr ? sr->cameras : std::vector<SceneCamera>{};
  };
  auto view = [&](const std::string& r, const Sample& s, double alpha) {
    std::vector<std::vector<cv::Point>> polys;
    for (const auto& cam : cameras_of(r)) polys.push_back(Wedge(f, s, cam));
    if (polys.empty()) return;
    cv::Mat m = img(map_rect);  // keep the legend clear
    for (auto& p : polys)
      for (auto& q : p) q.y -= top;
    Blend(m, polys, colour[r], alpha);  // a rig: one view, the union of its cameras
  };

  // --- camera views: faint at the start, stronger when the robot's coalition forms; a view
  // at (nearly) the same pose as one drawn already is left out ---
  std::map<std::string, std::vector<Sample>> viewed;
  auto fresh = [&](const std::string& r, const Sample& s) {
    for (const auto& q : viewed[r])
      if (std::hypot(q.x - s.x, q.y - s.y) < 0.15 &&
          std::abs(std::remainder(q.yaw - s.yaw, 2 * M_PI)) < 10 * M_PI / 180)
        return false;
    viewed[r].push_back(s);
    return true;
  };
  for (const auto& sn : snaps)
    if (const auto p = pose_at(sn.robot, sn.t))
      if (fresh(sn.robot, *p)) view(sn.robot, *p, 0.22);
  for (const auto& [r, v] : traj)
    if (!v.empty() && fresh(r, v.front())) view(r, v.front(), 0.10);

  // --- the world: walls and obstacles grey, markers, boxes, obstacles a fault adds ---
  const cv::Scalar grey(150, 150, 150), dark(80, 80, 80);
  auto body_poly = [&](const SceneBody& b, double x, double y, double yaw) {
    if (!b.cylinder) return BoxCorners(f, x, y, yaw, b.length, b.width);
    std::vector<cv::Point> p;
    cv::ellipse2Poly(f.Px(x, y), cv::Size(std::max(1, ToPixel(b.length / 2 * scale)), std::max(1, ToPixel(b.width / 2 * scale))),
                     0, 0, 360, 5, p);
    return p;
  };
  if (scene) {
    for (const auto& b : scene->bodies) {
      if (b.kind == "box") {  // movable: outline at the start, filled where the log last saw it
        const auto start = body_poly(b, b.x, b.y, b.yaw);
        cv::polylines(img, std::vector<std::vector<cv::Point>>{start}, true, {150, 90, 150}, 1, cv::LINE_AA);
        const auto it = statics.find(b.name);
        const auto end = it == statics.end() ? start : body_poly(b, it->second.x, it->second.y, it->second.yaw);
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{end}, {190, 140, 190});
        cv::polylines(img, std::vector<std::vector<cv::Point>>{end}, true, {120, 60, 120}, 1, cv::LINE_AA);
        cv::putText(img, b.name, end.front() + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4, {120, 60, 120}, 1);
        continue;
      }
      const auto poly = body_poly(b, b.x, b.y, b.yaw);
      if (b.kind == "appears") {  // not there from the start: hatched outline
        Hatch(img, poly, grey);
        cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, dark, 2, cv::LINE_AA);
        const cv::Rect r = cv::boundingRect(poly);
        cv::putText(img, b.name + " (from " + Fixed(b.appears_at_s, 0) + " s)", r.tl() + cv::Point(0, -4),
                    cv::FONT_HERSHEY_SIMPLEX, 0.4, dark, 1);
        continue;
      }
      const bool marker = b.kind == "goal" || b.kind == "target";
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly},
                   b.kind == "goal" ? cv::Scalar(120, 200, 120) : (b.kind == "target" ? cv::Scalar(60, 60, 60) : grey));
      cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, dark, 1, cv::LINE_AA);
      if (marker || b.kind == "obstacle") {
        const cv::Rect r = cv::boundingRect(poly);
        cv::putText(img, b.name, {r.x + r.width + 3, r.y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {60, 60, 60}, 1);
      }
    }
  } else {
    for (const auto& [n, p] : statics) {  // no world file: a mark where the log has each body
      if (kind(n) == "wall") continue;
      const bool goal = kind(n) == "goal";
      cv::rectangle(img, f.Px(p.x - 0.16, p.y + 0.16), f.Px(p.x + 0.16, p.y - 0.16),
                    goal ? cv::Scalar(0, 140, 255) : cv::Scalar(90, 90, 90), cv::FILLED);
      cv::putText(img, n, f.Px(p.x + 0.2, p.y + 0.2), cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1);
    }
  }

  // Labels clear of a robot's body outline.
  const int off = std::max(8, ToPixel(0.3 * scale));
  // --- trajectories, start (open circle) and end (filled), ids at both ---
  for (const auto& [r, v] : traj) {
    if (v.empty()) continue;
    std::vector<cv::Point> pts;
    for (const auto& s : v) pts.push_back(f.Px(s.x, s.y));
    cv::polylines(img, pts, false, colour[r], 2, cv::LINE_AA);
    cv::circle(img, pts.front(), 6, colour[r], 2, cv::LINE_AA);
    cv::circle(img, pts.back(), 6, colour[r], cv::FILLED, cv::LINE_AA);
    int base = 0;
    const cv::Size ts = cv::getTextSize(r, cv::FONT_HERSHEY_SIMPLEX, 0.6, 2, &base);
    // At the start left of the robot, at the end right of it (robots mostly drive away from the start).
    cv::putText(img, r, pts.front() + cv::Point(-off - 4 - ts.width, ts.height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                colour[r], 2, cv::LINE_AA);
    if (cv::norm(pts.back() - pts.front()) > 20)
      cv::putText(img, r, pts.back() + cv::Point(10, ts.height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.6, colour[r], 2, cv::LINE_AA);
  }
  // --- a robot's pose: body outline and heading arrow ---
  auto pose = [&](const std::string& r, const Sample& s) {
    const SceneRobot* sr = robot_of_scene(r);
    const std::array<double, 2> size = sr ? sr->size : std::array<double, 2>{{0.44, 0.38}};
    cv::polylines(img, std::vector<std::vector<cv::Point>>{BoxCorners(f, s.x, s.y, s.yaw, size[0], size[1])}, true,
                  colour[r], 1, cv::LINE_AA);
    const double len = std::max(0.6, 28 / scale);
    cv::arrowedLine(img, f.Px(s.x, s.y), f.Px(s.x + len * std::cos(s.yaw), s.y + len * std::sin(s.yaw)), colour[r], 2,
                    cv::LINE_AA, 0, 0.3);
  };
  for (const auto& [r, v] : traj)
    if (!v.empty()) pose(r, v.front());
  // --- coalitions: a line from the robot to each member where they were when it formed ---
  for (const auto& sn : snaps) {
    const auto lp = pose_at(sn.robot, sn.t);
    if (!lp) continue;
    for (const auto& m : sn.members) {
      if (m == sn.robot) continue;
      const auto mp = pose_at(m, sn.t);
      if (!mp) continue;
      const cv::Point a = f.Px(lp->x, lp->y), b = f.Px(mp->x, mp->y);
      const double d = cv::norm(b - a);
      for (double u = 0; u < d; u += 12)  // dashed, so that it is not read as a path
        cv::line(img, a + (b - a) * (u / d), a + (b - a) * (std::min(d, u + 7) / d), colour[sn.robot], 2, cv::LINE_AA);
      pose(m, *mp);
    }
    pose(sn.robot, *lp);
    cv::putText(img, Fixed(sn.t, 1) + " s", f.Px(lp->x, lp->y) + cv::Point(-off, off + 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                colour[sn.robot], 1, cv::LINE_AA);
  }
  // --- each task's goal (the goal plus the robot's place there, from the scenario) ---
  for (const auto& [id, t] : tasks) {
    if (!t.contains("goal") || !t["goal"].is_array() || t["goal"].size() != 2) continue;
    const std::string robot = t.value("robot", "");
    const cv::Scalar c = colour.count(robot) ? colour[robot] : cv::Scalar(0, 0, 0);
    const cv::Point g = f.Px(t["goal"][0].get<double>(), t["goal"][1].get<double>());
    cv::drawMarker(img, g, c, cv::MARKER_TILTED_CROSS, 16, 2, cv::LINE_AA);
    cv::putText(img, "goal of " + robot, g + cv::Point(9, 16), cv::FONT_HERSHEY_SIMPLEX, 0.42, c, 1, cv::LINE_AA);
  }

  // --- title and legend ---
  const std::string world_name = scene ? scene->world_name : "";
  cv::putText(img, "Trajectories, ground truth from " + std::filesystem::path(log_path).filename().string() +
                       (world_name.empty() ? "" : ", world " + world_name),
              {10, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  if (!warning.empty()) cv::putText(img, warning, {10, top - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 220}, 1, cv::LINE_AA);
  const int lx = map_w + 14;
  int ly = top + 10;
  cv::rectangle(img, {map_w + 4, top}, {w - 4, h - 8}, {200, 200, 200}, 1);
  auto text = [&](const std::string& s, int x, const cv::Scalar& c = cv::Scalar(0, 0, 0), double size = 0.45) {
    cv::putText(img, s, {x, ly + 5}, cv::FONT_HERSHEY_SIMPLEX, size, c, 1, cv::LINE_AA);
  };
  for (const auto& [r, v] : traj) {
    ly += 22;
    cv::circle(img, {lx + 8, ly}, 7, colour[r], cv::FILLED, cv::LINE_AA);
    const auto cams = cameras_of(r);
    std::string cam;
    if (cams.size() == 1) {
      cam = "camera " + Fixed(cams[0].fov * 180 / M_PI, 0) + " deg, " + Fixed(cams[0].range, 1) + " m";
    } else if (cams.size() > 1) {
      double lo = 1e9, hi = -1e9;
      for (const auto& c : cams) {
        lo = std::min(lo, c.yaw - c.fov / 2);
        hi = std::max(hi, c.yaw + c.fov / 2);
      }
      cam = "rig of " + std::to_string(cams.size()) + " cameras, " + Fixed((hi - lo) * 180 / M_PI, 0) + " deg, " +
            Fixed(cams[0].range, 1) + " m";
    } else {
      cam = scene ? "no fiducial camera" : "camera unknown";
    }
    size_t n = 0;
    for (const auto& sn : snaps) n += sn.robot == r;
    const std::string line = r + ": " + cam, more = n ? std::to_string(n) + " coalition" + (n > 1 ? "s" : "") : "";
    int base = 0;
    if (more.empty() || cv::getTextSize(line + ", " + more, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base).width < legend_w - 40) {
      text(line + (more.empty() ? "" : ", " + more), lx + 22, colour[r]);
    } else {  // two lines
      text(line + ",", lx + 22, colour[r]);
      ly += 16;
      text(more, lx + 34, colour[r]);
    }
  }
  ly += 34;
  const cv::Scalar k(60, 60, 60);
  const int sx = lx + 30;  // symbols centred here, text after
  cv::circle(img, {sx - 12, ly}, 6, k, 2, cv::LINE_AA);
  cv::circle(img, {sx + 8, ly}, 6, k, cv::FILLED, cv::LINE_AA);
  text("start, end (robot id at both)", lx + 52);
  ly += 26;
  cv::arrowedLine(img, {sx - 22, ly}, {sx + 14, ly}, k, 2, cv::LINE_AA, 0, 0.3);
  text("heading, robot body: at the start", lx + 52);
  ly += 16;
  text("and when the robot's coalition forms", lx + 52);
  ly += 26;
  {
    std::vector<std::vector<cv::Point>> w1{{{sx - 22, ly + 8}, {sx + 14, ly - 6}, {sx + 14, ly + 22}}};
    Blend(img, w1, k, 0.10);
    text("camera view at the start", lx + 52);
    ly += 32;
    std::vector<std::vector<cv::Point>> w2{{{sx - 22, ly + 8}, {sx + 14, ly - 6}, {sx + 14, ly + 22}}};
    Blend(img, w2, k, 0.22);
    text("camera view when the robot's", lx + 52);
    ly += 16;
    text("coalition forms (time beside it)", lx + 52);
  }
  ly += 28;
  for (int u = -22; u < 14; u += 12) cv::line(img, {sx + u, ly}, {sx + std::min(14, u + 7), ly}, k, 2, cv::LINE_AA);
  text("coalition: robot to its members", lx + 52);
  ly += 26;
  cv::drawMarker(img, {sx - 4, ly}, k, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
  text("goal of a robot's task", lx + 52);
  ly += 26;
  cv::rectangle(img, {sx - 22, ly - 7}, {sx + 14, ly + 7}, grey, cv::FILLED);
  cv::rectangle(img, {sx - 22, ly - 7}, {sx + 14, ly + 7}, dark, 1);
  text(scene ? "walls and obstacles" : "walls not drawn (no world:", lx + 52);
  if (!scene) {
    ly += 16;
    text("iq_replay --scenario FILE)", lx + 52);
  }
  auto has = [&](const char* what) {
    return scene && std::any_of(scene->bodies.begin(), scene->bodies.end(), [&](const SceneBody& b) { return b.kind == what; });
  };
  if (has("goal") || has("target")) {
    ly += 24;
    cv::rectangle(img, {sx - 12, ly - 7}, {sx + 2, ly + 7}, {120, 200, 120}, cv::FILLED);
    cv::rectangle(img, {sx + 6, ly - 7}, {sx + 20, ly + 7}, {60, 60, 60}, cv::FILLED);
    text("goal, target markers", lx + 52);
  }
  if (has("box")) {
    ly += 24;
    cv::rectangle(img, {sx - 22, ly - 7}, {sx - 6, ly + 7}, {150, 90, 150}, 1);
    cv::rectangle(img, {sx - 2, ly - 7}, {sx + 14, ly + 7}, {190, 140, 190}, cv::FILLED);
    text("movable box: start, end", lx + 52);
  }
  if (has("appears")) {
    ly += 24;
    Hatch(img, {{sx - 22, ly - 7}, {sx + 14, ly - 7}, {sx + 14, ly + 7}, {sx - 22, ly + 7}}, grey);
    cv::rectangle(img, {sx - 22, ly - 7}, {sx + 14, ly + 7}, dark, 2);
    text("obstacle a fault adds", lx + 52);
  }
  ly += 30;
  const int bar = ToPixel(std::round(scale * every));
  cv::line(img, {lx + 8, ly}, {lx + 8 + bar, ly}, {0, 0, 0}, 2);
  cv::line(img, {lx + 8, ly - 5}, {lx + 8, ly + 5}, {0, 0, 0}, 2);
  cv::line(img, {lx + 8 + bar, ly - 5}, {lx + 8 + bar, ly + 5}, {0, 0, 0}, 2);
  text(std::to_string(every) + " m", lx + 16 + bar);
  if (scene) {
    ly += 26;
    text("from " + std::filesystem::path(scene->source).filename().string(), lx + 8, {110, 110, 110}, 0.4);
  }
  if (!cv::imwrite(png, img)) throw std::runtime_error("cannot write " + png);
  return {{"file", std::filesystem::path(png).filename().string()},
          {"px_per_m", scale},
          {"origin_px", {f.left - x0 * scale, f.top + y1 * scale}}};
}

}  // namespace

nlohmann::json BuildReport(const std::string& log_path, const std::string& out_dir,
                           const nlohmann::json* expected, const std::string& scenario_path,
                           const std::optional<net::AuthKey>& auth_key, double auth_window_s) {
  // The scene first: a scenario or world that does not parse stops here, before anything is written.
  std::optional<ReportScene> scene;
  if (!scenario_path.empty()) scene = LoadReportScene(scenario_path);
  if (!std::filesystem::exists(log_path)) throw std::runtime_error("no such LCM log " + log_path);
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error("cannot read LCM log " + log_path);
  std::map<std::string, std::vector<Sample>> traj;
  std::map<std::string, std::string> kind_of;
  std::map<std::string, Sample> statics;
  std::map<std::string, std::vector<Sample>> box_traj;  ///< movable boxes, every 0.2 s
  std::map<std::string, std::vector<Sample>> target_traj;  ///< targets (moving or not), every sample
  std::map<std::string, nlohmann::json> tasks;
  std::map<std::string, iq_lcm::heartbeat_t> last_hb;
  std::map<std::string, std::vector<std::pair<double, int>>> sent_series, recv_series;
  double t_first_hb = -1;
  double t_end = 0;
  int64_t undecodable = 0;
  std::map<std::string, int64_t> undecodable_by_channel;
  std::string world_in_log;
  // The monitoring task (Fig. 7.2): what monitor tasks provided, and the information sent
  // between robots (an IQ_INFO answering an IQ_REQUEST goes from its source to the requester).
  std::vector<ProvidedSample> provided_samples;
  struct LoggedRequest {
    double t;
    std::string requester, type;
    std::vector<std::pair<bool, std::string>> referents;
  };
  std::map<int32_t, std::vector<LoggedRequest>> requests_by_id;
  std::vector<InfoFlow> info_flows;
  // One receiver for the whole log (the replay state spans it); it never sends.
  net::AuthReceiver auth({auth_key, auth_window_s});
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    const void* data = ev->data;
    std::size_t size = ev->datalen > 0 ? static_cast<std::size_t>(ev->datalen) : 0;
    if (ev->channel != iq::kGroundTruthChannel && ev->channel.rfind("IQ_", 0) == 0) {
      const net::Opened o = auth.Open(ev->channel, static_cast<const uint8_t*>(ev->data), size, ev->timestamp);
      if (!o.ok) continue;  // counted by reason and channel in report["auth"]
      data = o.payload;
      size = o.size;
    }
    if (ev->channel == iq::kRequestChannel) {
      iq_lcm::info_request_t r{};
      if (!iq_lcm::SafeDecode(data, size, r)) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
        continue;
      }
      LoggedRequest lr{static_cast<double>(r.utime) * 1e-6, r.requester, r.type_label, {}};
      for (const auto& ref : r.referents) lr.referents.push_back({ref.instantiated, ref.name});
      requests_by_id[r.request_id].push_back(std::move(lr));
      continue;
    }
    if (ev->channel == iq::kInfoChannel) {
      iq_lcm::info_instance_t m{};
      if (!iq_lcm::SafeDecode(data, size, m)) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
        continue;
      }
      if (m.request_id < 0) continue;  // unsolicited (Alg. 3): no addressee
      const auto it = requests_by_id.find(m.request_id);
      if (it == requests_by_id.end()) continue;
      const double t = static_cast<double>(m.utime) * 1e-6;
      // The latest request with this id whose type and instantiated referents match.
      const LoggedRequest* match = nullptr;
      for (const auto& r : it->second) {
        if (r.type != m.type_label || r.referents.size() != m.referents.size() || r.requester == m.source_robot) continue;
        bool ok = true;
        for (size_t i = 0; i < r.referents.size(); ++i)
          ok &= !r.referents[i].first || r.referents[i].second == m.referents[i].name;
        if (ok && (!match || r.t > match->t)) match = &r;
      }
      if (!match) continue;
      std::string label = m.type_label + "(";
      for (size_t i = 0; i < m.referents.size(); ++i) label += (i ? ", " : "") + m.referents[i].name;
      info_flows.push_back({t, m.source_robot, match->requester, label + ")"});
      continue;
    }
    if (ev->channel == iq::kGroundTruthChannel) {
      iq_lcm::ground_truth_t g{};
      if (!iq_lcm::SafeDecode(ev->data, static_cast<std::size_t>(ev->datalen), g)) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
        continue;
      }
      const double t = static_cast<double>(g.utime) * 1e-6;
      t_end = std::max(t_end, t);
      world_in_log = g.world;
      for (int i = 0; i < g.num_bodies; ++i) {
        kind_of[g.name[i]] = g.kind[i];
        if (g.kind[i] == "robot") {
          auto& v = traj[g.name[i]];
          if (v.empty() || t - v.back().t >= 0.2) v.push_back({t, g.x[i], g.y[i], g.yaw[i]});
        } else {
          statics[g.name[i]] = {t, g.x[i], g.y[i], g.yaw[i]};
          if (g.kind[i] == "target") target_traj[g.name[i]].push_back({t, g.x[i], g.y[i], g.yaw[i]});
          if (g.kind[i] == "box") {
            auto& v = box_traj[g.name[i]];
            if (v.empty() || t - v.back().t >= 0.2) v.push_back({t, g.x[i], g.y[i], g.yaw[i]});
          }
        }
      }
    } else if (ev->channel == iq::kStatusChannel) {
      iq_lcm::task_status_t s{};
      if (!iq_lcm::SafeDecode(data, size, s)) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
        continue;
      }
      // The detail is a robot's JSON: a field of the wrong type counts the event as undecodable.
      try {
      const double t = static_cast<double>(s.utime) * 1e-6;
      auto& task = tasks[s.task_id];
      task["task_id"] = s.task_id;
      task["robot"] = s.robot;
      nlohmann::json d = nlohmann::json::parse(s.detail, nullptr, false);
      if (!d.is_object()) d = nlohmann::json::object();
      const std::string event = d.value("event", "");
      if (event == "search") {
        task["started_s"] = t;
        task["ms_class"] = d.value("ms_class", "");
      } else if (event == "coalition") {
        nlohmann::json c{{"members", d["members"]}, {"cost", d["cost"]}, {"quality", d["quality"]},
                         {"formed_at_s", d["formed_at"]}, {"leaves", d["leaves"]},
                         {"solution", d.value("solution", nlohmann::json::array())}};
        const double started = d.value("search_started", -1.0);
        c["time_to_coalition_s"] = started >= 0 ? d.value("formed_at", 0.0) - started : -1.0;
        task["coalitions"].push_back(c);
      } else if (event == "progress") {
        task["relaxations"] = d["relaxations"];
      } else if (event == "provided" && d.contains("provided") && d["provided"].is_array()) {
        for (const auto& v : d["provided"]) {
          const std::string info = v.value("info", "");
          if (info.rfind("F_G(", 0) != 0 || info.back() != ')') continue;
          provided_samples.push_back({t, s.robot, s.task_id, info.substr(4, info.size() - 5), v.value("x", 0.0),
                                      v.value("y", 0.0), v.value("quality", 0.0)});
        }
        continue;  // not a status change
      }
      if (d.contains("livelocks")) task["livelocks"] = d["livelocks"];
      if (event == "coalition" || event == "progress") {
        task["feasible_coalitions"] = d["feasible"];
        task["executable_coalitions"] = d["executable"];
        for (const char* k : {"feasible_two", "executable_two", "feasible_upto3", "executable_upto3"}) {
          if (d.contains(k)) task[std::string(k) + "_coalitions"] = d[k];
        }
        // The member sets behind "executable": at the first coalition, else the last reported.
        if (d.contains("executable_sets") && (event == "coalition" || !task.contains("first_coalition_sets")))
          task["executable_sets"] = d["executable_sets"];
        if (event == "coalition" && !task.contains("first_coalition_sets") && d.contains("executable_sets"))
          task["first_coalition_sets"] = d["executable_sets"];
      }
      if (s.progress >= 0) task["goal_distance_m"] = s.progress;
      if (s.status == iq_lcm::task_status_t::DONE && !task.contains("done_s")) {
        task["done_s"] = t;
        task["outcome"] = "done";
        if (d.contains("relaxations")) task["relaxations"] = d["relaxations"];
      }
      if (s.status == iq_lcm::task_status_t::FAILED && !task.contains("outcome")) {
        task["failed_s"] = t;
        task["outcome"] = "failed";
        task["reason"] = d.value("reason", "");
      }
      } catch (const nlohmann::json::exception&) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
      }
    } else if (ev->channel == iq::kHeartbeatChannel) {
      iq_lcm::heartbeat_t h{};
      if (!iq_lcm::SafeDecode(data, size, h)) {
        ++undecodable;
        ++undecodable_by_channel[ev->channel];
        continue;
      }
      const double t = static_cast<double>(h.utime) * 1e-6;
      if (t_first_hb < 0) t_first_hb = t;
      last_hb[h.robot] = h;
      sent_series[h.robot].push_back({t, h.messages_sent});
      recv_series[h.robot].push_back({t, h.messages_received});
    }
  }

  nlohmann::json report;
  report["log"] = log_path;
  report["duration_s"] = t_end;
  report["auth"] = nlohmann::json::parse(net::AuthCountsJson(auth.counts(), auth.keyed()));
  report["undecodable_log_events"] = undecodable;
  report["undecodable_log_events_by_channel"] = undecodable_by_channel;
  if (scene) {
    report["scenario"] = std::filesystem::absolute(scene->source).lexically_normal().string();
    report["world"] = std::filesystem::absolute(scene->world_path).lexically_normal().string();
  }
  if (!world_in_log.empty()) report["world_name"] = world_in_log;
  if (scene && !world_in_log.empty() && scene->world_name != world_in_log) {
    report["warnings"].push_back("the log's world is '" + world_in_log + "' but " + scene->source + " gives world '" +
                                 scene->world_name + "': the walls drawn may not be the run's");
  }
  // The tasks the run was to do: the caller's, else the scenario's (iq_replay --scenario).
  nlohmann::json from_scene = nlohmann::json::array();
  if (!expected && scene) {
    for (const auto& st : scene->tasks) {
      nlohmann::json e{{"task_id", st.task_id}, {"robot", st.robot}, {"ms_class", st.ms_class}};
      if (st.has_goal) e["goal"] = {st.goal_x, st.goal_y};
      from_scene.push_back(e);
    }
    if (!from_scene.empty()) expected = &from_scene;
  }
  if (expected) {
    for (const auto& e : *expected) {
      auto& t = tasks[e["task_id"].get<std::string>()];
      t["task_id"] = e["task_id"];
      t["robot"] = e["robot"];
      if (!t.contains("ms_class")) t["ms_class"] = e["ms_class"];
      if (e.contains("goal")) t["goal"] = e["goal"];
      if (e.contains("box")) t["box"] = e["box"];
      if (e.contains("target")) t["target"] = e["target"];
      if (e.contains("tracker")) t["tracker"] = e["tracker"];
      if (e.contains("strategy")) t["strategy"] = e["strategy"];
    }
  }
  for (auto& [id, t] : tasks) {
    if (!t.contains("outcome")) t["outcome"] = "not finished";
    if (t.contains("done_s") && t.contains("started_s")) {
      t["time_s"] = t["done_s"].get<double>() - t["started_s"].get<double>();
    }
    if (!t.contains("coalitions")) t["coalitions"] = nlohmann::json::array();
    report["tasks"].push_back(t);
    nlohmann::json f{{"feasible_coalitions", t.value("feasible_coalitions", nlohmann::json(0))},
                     {"executable_coalitions", t.value("executable_coalitions", nlohmann::json(0))}};
    for (const char* k : {"feasible_two_coalitions", "executable_two_coalitions", "feasible_upto3_coalitions",
                          "executable_upto3_coalitions"}) {
      if (t.contains(k)) f[k] = t[k];
    }
    if (t.contains("first_coalition_sets")) f["executable_sets"] = t["first_coalition_sets"];
    else if (t.contains("executable_sets")) f["executable_sets"] = t["executable_sets"];
    report["followers"][t.value("robot", id)] = f;
  }
  for (const auto& [robot, v] : traj) {
    double len = 0;
    for (size_t i = 1; i < v.size(); ++i) len += std::hypot(v[i].x - v[i - 1].x, v[i].y - v[i - 1].y);
    nlohmann::json r{{"path_length_m", len},
                     {"start", {v.front().x, v.front().y}},
                     {"end", {v.back().x, v.back().y}}};
    if (last_hb.count(robot)) {
      const auto& h = last_hb[robot];
      r["messages_sent"] = h.messages_sent;
      r["messages_received"] = h.messages_received;
      r["messages_dropped"] = h.messages_dropped;
      r["messages_resent"] = h.messages_resent;
    }
    report["robots"][robot] = r;
  }
  // Where each robot really stopped against where its task sent it (ground truth, not its own
  // estimate as goal_distance_m is).
  if (report.contains("tasks")) {
    for (auto& t : report["tasks"]) {
      const std::string robot = t.value("robot", "");
      if (!t.contains("goal") || t.contains("box") || !traj.count(robot) || traj[robot].empty()) continue;
      const auto& end = traj[robot].back();
      t["end_distance_m"] = std::hypot(end.x - t["goal"][0].get<double>(), end.y - t["goal"][1].get<double>());
    }
  }
  // Every movable box by ground truth: where it started and ended, how far it went, and, for a box
  // a push task names, its goal (push-box-to-goal: `goal_clearance` short of the task's goal on the
  // line from the box's start; push-box-in-line: the end of its line), the final distance to it,
  // the largest turn of the box from its start heading and the largest distance from the line of
  // pushing (start to goal), and both over time in box_errors.png.
  std::vector<BoxErrorSeries> box_errors;
  for (const auto& [name, v] : box_traj) {
    if (v.empty()) continue;
    double len = 0, max_angle = 0;
    for (size_t i = 1; i < v.size(); ++i) {
      len += std::hypot(v[i].x - v[i - 1].x, v[i].y - v[i - 1].y);
    }
    for (const auto& q : v) max_angle = std::max(max_angle, std::abs(std::remainder(q.yaw - v.front().yaw, 2 * M_PI)));
    nlohmann::json b{{"id", name},
                     {"start", {v.front().x, v.front().y}},
                     {"end", {v.back().x, v.back().y}},
                     {"path_length_m", len},
                     {"max_angle_error_deg", max_angle * 180 / M_PI}};
    // The first task naming the box measures it (push-box-in-line's two robots share one box).
    const nlohmann::json* first = nullptr;
    if (expected)
      for (const auto& e : *expected)
        if (!first && e.value("box", "") == name && e.contains("goal")) first = &e;
    if (first) {
      const nlohmann::json& e = *first;
      const double gx = e["goal"][0].get<double>(), gy = e["goal"][1].get<double>();
      const double clearance = e.value("goal_clearance", 0.0);
      const double dx = gx - v.front().x, dy = gy - v.front().y, d = std::hypot(dx, dy);
      const double ux = d > 1e-9 ? dx / d : 1.0, uy = d > 1e-9 ? dy / d : 0.0;
      const double tx = gx - ux * clearance, ty = gy - uy * clearance;
      double max_lateral = 0;
      BoxErrorSeries es{name, e["task_id"].get<std::string>(), {}};
      for (const auto& q : v) {
        const double lateral = -(q.x - v.front().x) * uy + (q.y - v.front().y) * ux;
        max_lateral = std::max(max_lateral, std::abs(lateral));
        es.errors.push_back(Sample{q.t, std::remainder(q.yaw - v.front().yaw, 2 * M_PI) * 180 / M_PI, lateral, 0.0});
      }
      box_errors.push_back(std::move(es));
      b["task_id"] = e["task_id"];
      b["goal"] = {tx, ty};
      b["final_distance_m"] = std::hypot(v.back().x - tx, v.back().y - ty);
      b["max_lateral_error_m"] = max_lateral;
      for (auto& t : report["tasks"]) {
        if (t.value("box", "") != name) continue;
        t["box_end_distance_m"] = b["final_distance_m"];
        // A push task done with its box where it was (a wrong goal, e.g. evaluated through a
        // teammate's wrong heading) is flagged: "done" alone would hide it.
        if (t.value("outcome", "") == "done" && len < 0.1) {
          t["box_unmoved"] = true;
          std::cerr << "warning: task " << t.value("task_id", "") << " is done but its box " << name << " moved "
                    << len << " m\n";
        }
        // The picture marks where the box is to go as the task's goal.
        const std::string id = t.value("task_id", "");
        if (tasks.count(id)) tasks[id]["goal"] = b["goal"];
      }
    }
    report["boxes"].push_back(b);
  }
  if (!box_errors.empty()) {
    DrawBoxErrors(out_dir + "/box_errors.png", box_errors, t_end);
    report["box_errors_png"] = out_dir + "/box_errors.png";
  }
  // Table 7.7: a track task's measures by ground truth (tracking_metrics.hpp), with both paths.
  if (report.contains("tasks")) {
    for (auto& t : report["tasks"]) {
      if (t.value("ms_class", "") != "track" || !t.contains("target")) continue;
      const std::string robot = t.value("robot", ""), target = t.value("target", "");
      if (!traj.count(robot) || !target_traj.count(target)) continue;
      SceneCamera cam;
      std::vector<SceneBody> occluders;
      if (scene) {
        if (scene->robots.count(robot) && !scene->robots.at(robot).cameras.empty())
          cam = scene->robots.at(robot).cameras.front();
        for (const auto& b : scene->bodies)
          if (b.kind == "wall" || b.kind == "obstacle" || b.kind == "box") occluders.push_back(b);
      }
      std::vector<TimedPose> rp, tp;
      for (const auto& q : traj[robot]) rp.push_back({q.t, q.x, q.y, q.yaw});
      for (const auto& q : target_traj[target]) tp.push_back({q.t, q.x, q.y, q.yaw});
      constexpr double kGoalRadius = 1.5;
      const TrackingMetrics m = ComputeTracking(rp, tp, cam, occluders, t.value("started_s", 0.0), kGoalRadius);
      nlohmann::json j{{"robot", robot},
                       {"target", target},
                       {"tracker", t.value("tracker", "iq")},
                       {"start_s", m.start_s},
                       {"track_time_s", m.track_time_s},
                       {"time_in_track_s", m.time_in_track_s},
                       {"time_in_track_fraction", m.time_in_track_fraction},
                       {"reached_goal", m.reached_goal},
                       {"goal", {tp.back().x, tp.back().y}},
                       {"goal_radius_m", kGoalRadius},
                       {"target_stopped_s", m.target_stopped_s}};
      nlohmann::json path = nlohmann::json::array(), tpath = nlohmann::json::array();
      for (size_t i = 0; i < m.in_track.size(); ++i) {
        const auto& q = *std::find_if(rp.begin(), rp.end(), [&](const TimedPose& p) { return p.t == m.in_track[i].first; });
        path.push_back({q.t, q.x, q.y, m.in_track[i].second ? 1 : 0});
      }
      double last = -1e9;
      for (const auto& q : tp) {
        if (q.t - last < 0.2) continue;
        last = q.t;
        tpath.push_back({q.t, q.x, q.y});
      }
      j["robot_path"] = path;  // [t, x, y, in track (0/1)]
      j["target_path"] = tpath;
      t["tracking"] = j;
      if (!report.contains("tracking")) report["tracking"] = j;
    }
  }
  std::filesystem::create_directories(out_dir);

  // Fig. 7.2: the monitoring task's measures (monitoring_metrics.hpp), when monitor tasks ran.
  bool monitoring = false;
  for (const auto& [id, t] : tasks) monitoring |= t.value("ms_class", "") == "monitor";
  if (monitoring) {
    std::map<std::string, std::vector<TimedPose>> rp, tp;
    for (const auto& [id, v] : traj)
      for (const auto& q : v) rp[id].push_back({q.t, q.x, q.y, q.yaw});
    for (const auto& [id, v] : target_traj)
      for (const auto& q : v) tp[id].push_back({q.t, q.x, q.y, q.yaw});
    std::map<std::string, std::vector<SceneCamera>> cams;
    std::vector<SceneBody> occluders, bodies;
    if (scene) {
      for (const auto& [id, r] : scene->robots) cams[id] = r.cameras;
      bodies = scene->bodies;
      for (const auto& b : scene->bodies)
        if (b.kind == "wall" || b.kind == "obstacle" || b.kind == "box") occluders.push_back(b);
    }
    const MonitoringMetrics mm = ComputeMonitoring(rp, cams, occluders, tp, provided_samples);
    nlohmann::json j{{"connected_fraction", mm.connected_fraction}, {"graph_samples", mm.graph_samples},
                     {"graph_period_s", 0.5}, {"targets", nlohmann::json::object()}};
    if (!scene) j["warning"] = "no scenario: no cameras, the sensing graph has no edges";
    double picture_at = -1;
    for (const auto& tm : mm.targets) {
      nlohmann::json errors = nlohmann::json::array();  // [t, error_m, x, y] per provided sample
      for (const auto& e : tm.errors) errors.push_back({e.t, e.error_m, e.x, e.y});
      std::vector<std::string> tasks_of;
      for (const auto& [id, t] : tasks)
        if (t.value("ms_class", "") == "monitor" && t.value("target", "") == tm.target) tasks_of.push_back(id);
      j["targets"][tm.target] = {{"moving_since_s", tm.moving_since_s},
                                 {"first_provided_s", tm.first_provided_s},
                                 {"first_provided_after_moving_s", tm.first_provided_s >= 0 && tm.moving_since_s >= 0
                                                                       ? tm.first_provided_s - tm.moving_since_s
                                                                       : -1.0},
                                 {"mean_error_m", tm.mean_error_m},
                                 {"max_error_m", tm.max_error_m},
                                 {"median_error_m", tm.median_error_m},
                                 {"samples", tm.samples},
                                 {"errors", errors},
                                 {"provided_fraction", tm.provided_fraction},
                                 {"providers", tm.providers},
                                 {"tasks", tasks_of}};
      picture_at = std::max(picture_at, tm.first_provided_s);
    }
    // The picture at the first time every target's position was provided within the last second
    // (both coalitions at work); else a second after the last first provision; else at the end.
    {
      std::set<std::string> names;
      for (const auto& tm : mm.targets) names.insert(tm.target);
      std::vector<double> times;
      for (const auto& p : provided_samples) times.push_back(p.t);
      std::sort(times.begin(), times.end());
      double both = -1;
      for (const double t : times) {
        std::set<std::string> recent;
        for (const auto& p : provided_samples)
          if (p.t <= t && p.t >= t - 1.0) recent.insert(p.target);
        if (recent == names) {
          both = t;
          break;
        }
      }
      picture_at = both >= 0 ? both : picture_at >= 0 ? std::min(t_end, picture_at + 1.0) : t_end;
    }
    // The coalitions' information: a flow between two members of a monitor task's coalition
    // while it held (from its forming to the task's next coalition).
    struct Held {
      double from, to;
      std::set<std::string> members;
    };
    std::vector<Held> held;
    for (const auto& [id, t] : tasks) {
      if (t.value("ms_class", "") != "monitor" || !t.contains("coalitions")) continue;
      const auto& cs = t["coalitions"];
      for (size_t i = 0; i < cs.size(); ++i) {
        Held h{cs[i].value("formed_at_s", 0.0), i + 1 < cs.size() ? cs[i + 1].value("formed_at_s", 0.0) : t_end, {}};
        if (cs[i].contains("members") && cs[i]["members"].is_array())
          for (const auto& m : cs[i]["members"])
            if (m.is_string()) h.members.insert(m.get<std::string>());
        held.push_back(std::move(h));
      }
    }
    std::vector<InfoFlow> coalition_flows;
    for (const auto& f : info_flows)
      for (const auto& h : held)
        if (f.t >= h.from && f.t <= h.to && h.members.count(f.from) && h.members.count(f.to)) {
          coalition_flows.push_back(f);
          break;
        }
    std::map<std::string, int> flow_count;
    for (const auto& f : coalition_flows) ++flow_count[f.from + " -> " + f.to + ": " + f.info];
    j["coalition_info_flows"] = flow_count;  // messages between coalition members, counted
    j["info_messages_answering_requests"] = info_flows.size();
    // The picture labels what builds a target's global position: global positions (F_G) and
    // sightings of a target (F_R(target, X)) sent between members (the rest: coalition_info_flows).
    std::vector<InfoFlow> drawn_flows;
    for (const auto& f : coalition_flows) {
      bool of_target = f.info.rfind("F_G(", 0) == 0;
      for (const auto& [name, v] : tp) of_target |= f.info.rfind("F_R(" + name + ",", 0) == 0;
      if (of_target) drawn_flows.push_back(f);
    }
    j["picture"] = DrawMonitoring(out_dir + "/monitoring.png", picture_at, rp, cams, bodies, tp, provided_samples,
                                  drawn_flows, 1.0);
    j["picture"]["png"] = out_dir + "/monitoring.png";
    DrawMonitoringErrors(out_dir + "/monitoring_error.png", mm.targets, t_end);
    j["error_png"] = out_dir + "/monitoring_error.png";
    report["monitoring"] = j;
  }

  // --- trajectories.png ---------------------------------------------------------------------
  std::vector<Snapshot> snaps;
  for (const auto& [id, t] : tasks) {
    for (const auto& c : t["coalitions"]) {
      Snapshot sn;
      sn.task = id;
      sn.robot = t.value("robot", "");
      sn.t = c.value("formed_at_s", 0.0);
      if (c.contains("members") && c["members"].is_array())
        for (const auto& m : c["members"])
          if (m.is_string()) sn.members.push_back(m.get<std::string>());
      snaps.push_back(sn);
    }
  }
  std::sort(snaps.begin(), snaps.end(), [](const Snapshot& a, const Snapshot& b) { return a.t < b.t; });
  std::map<std::string, cv::Scalar> colour;
  report["trajectories_png"] = DrawTrajectories(traj, kind_of, statics, tasks, snaps, scene ? &*scene : nullptr,
                                                log_path, out_dir + "/trajectories.png",
                                                scene && !world_in_log.empty() && scene->world_name != world_in_log
                                                    ? "not the run's world: the log's is '" + world_in_log + "'"
                                                    : "",
                                                &colour);

  // --- timeline.png: messages sent and received per second per robot (Fig. 7.3, lower) --------
  const int tw = 1200, th = 640;
  cv::Mat tl(th, tw, CV_8UC3, cv::Scalar(255, 255, 255));
  const double tmax = std::max(1.0, t_end);
  double rate_max = 1;
  auto rates = [&](const std::vector<std::pair<double, int>>& s) {
    std::vector<std::pair<double, double>> out;
    for (size_t i = 1; i < s.size(); ++i) {
      const double dt = s[i].first - s[i - 1].first;
      if (dt > 1e-3) out.push_back({s[i].first, (static_cast<double>(s[i].second) - s[i - 1].second) / dt});
    }
    return out;
  };
  std::map<std::string, std::vector<std::pair<double, double>>> sr, rr;
  for (const auto& [r, s] : sent_series) {
    sr[r] = rates(s);
    for (const auto& p : sr[r]) rate_max = std::max(rate_max, p.second);
  }
  for (const auto& [r, s] : recv_series) {
    rr[r] = rates(s);
    for (const auto& p : rr[r]) rate_max = std::max(rate_max, p.second);
  }
  auto panel = [&](int top, const std::map<std::string, std::vector<std::pair<double, double>>>& series,
                   const std::string& title) {
    const int left = 70, height = 260, width = tw - 100;
    cv::rectangle(tl, {left, top}, {left + width, top + height}, {0, 0, 0}, 1);
    cv::putText(tl, title, {left, top - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
    for (int k = 0; k <= 5; ++k) {
      const int y = top + height - k * height / 5;
      cv::putText(tl, std::to_string(ToPixel(rate_max * k / 5)), {20, y + 4},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1);
      const int x = left + k * width / 5;
      cv::putText(tl, std::to_string(ToPixel(tmax * k / 5)) + " s", {x - 10, top + height + 16},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1);
    }
    int legend = 0;
    for (const auto& [r, s] : series) {
      std::vector<cv::Point> pts;
      for (const auto& p : s)
        pts.push_back({left + ToPixel(p.first / tmax * width),
                       top + height - ToPixel(p.second / rate_max * height)});
      const cv::Scalar col = colour.count(r) ? colour[r] : Colour(static_cast<size_t>(legend));
      if (pts.size() > 1) cv::polylines(tl, pts, false, col, 1, cv::LINE_AA);
      cv::putText(tl, r, {left + width - 60, top + 16 + 14 * legend}, cv::FONT_HERSHEY_SIMPLEX, 0.4, col, 1);
      ++legend;
    }
    for (const auto& [id, t] : tasks)
      for (const auto& c : t["coalitions"]) {
        const int x = left + ToPixel(c.value("formed_at_s", 0.0) / tmax * width);
        cv::line(tl, {x, top}, {x, top + height}, {160, 160, 160}, 1);
      }
  };
  panel(40, sr, "messages sent per second (grey lines: coalitions formed)");
  panel(360, rr, "messages received per second");
  cv::imwrite(out_dir + "/timeline.png", tl);
  // Strings from the log (robot and task ids) may hold bytes that are not UTF-8: replaced, not thrown.
  std::ofstream(out_dir + "/report.json") << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return report;
}

}  // namespace iq::node
