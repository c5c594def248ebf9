#include "monitoring_metrics.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

namespace iq::node {

const TimedPose& NearestInTime(const std::vector<TimedPose>& v, double t) {
  auto it = std::lower_bound(v.begin(), v.end(), t, [](const TimedPose& p, double x) { return p.t < x; });
  if (it == v.end()) return v.back();
  if (it != v.begin() && t - std::prev(it)->t < it->t - t) return *std::prev(it);
  return *it;
}

std::vector<SensingEdge> SensingEdges(const std::map<std::string, TimedPose>& robots,
                                      const std::map<std::string, std::vector<SceneCamera>>& cameras,
                                      const std::vector<SceneBody>& occluders) {
  std::vector<SensingEdge> out;
  for (const auto& [i, pi] : robots) {
    const auto cams = cameras.find(i);
    if (cams == cameras.end()) continue;
    for (const auto& [j, pj] : robots) {
      if (i == j) continue;
      for (const auto& c : cams->second) {
        if (InTrack(pi, c, pj.x, pj.y, occluders)) {
          out.push_back({i, j});
          break;
        }
      }
    }
  }
  return out;
}

bool Connected(const std::vector<std::string>& nodes, const std::vector<SensingEdge>& edges) {
  if (nodes.empty()) return false;
  std::map<std::string, std::set<std::string>> adj;
  for (const auto& n : nodes) adj[n];
  for (const auto& e : edges) {
    if (!adj.count(e.from) || !adj.count(e.to)) continue;
    adj[e.from].insert(e.to);
    adj[e.to].insert(e.from);
  }
  std::set<std::string> seen{nodes.front()};
  std::vector<std::string> stack{nodes.front()};
  while (!stack.empty()) {
    const std::string n = stack.back();
    stack.pop_back();
    for (const auto& m : adj[n])
      if (seen.insert(m).second) stack.push_back(m);
  }
  return seen.size() == adj.size();
}

MonitoringMetrics ComputeMonitoring(const std::map<std::string, std::vector<TimedPose>>& robots,
                                    const std::map<std::string, std::vector<SceneCamera>>& cameras,
                                    const std::vector<SceneBody>& occluders,
                                    const std::map<std::string, std::vector<TimedPose>>& targets,
                                    const std::vector<ProvidedSample>& provided, double period_s) {
  MonitoringMetrics m;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  std::vector<std::string> nodes;
  for (const auto& [id, v] : robots) {
    if (v.empty()) continue;
    nodes.push_back(id);
    t0 = std::max(t0, v.front().t);
    t1 = std::min(t1, v.back().t);
  }
  int connected = 0;
  if (!nodes.empty() && t1 >= t0 && period_s > 0) {
    for (double t = t0; t <= t1 + 1e-9; t += period_s) {
      std::map<std::string, TimedPose> at;
      for (const auto& id : nodes) at[id] = NearestInTime(robots.at(id), t);
      const bool c = Connected(nodes, SensingEdges(at, cameras, occluders));
      m.connected.push_back({t, c});
      connected += c ? 1 : 0;
    }
  }
  m.graph_samples = static_cast<int>(m.connected.size());
  m.connected_fraction = m.connected.empty() ? 0.0 : static_cast<double>(connected) / m.connected.size();
  const double t_end = std::isfinite(t1) ? t1 : 0.0;
  for (const auto& [name, truth] : targets) {
    if (truth.empty()) continue;
    TargetMonitoring tm;
    tm.target = name;
    for (const auto& q : truth) {
      if (std::hypot(q.x - truth.front().x, q.y - truth.front().y) > 0.01) {
        tm.moving_since_s = q.t;
        break;
      }
    }
    std::vector<double> times;
    double sum = 0;
    std::set<std::string> providers;
    for (const auto& p : provided) {
      if (p.target != name) continue;
      const TimedPose& g = NearestInTime(truth, p.t);
      const double e = std::hypot(p.x - g.x, p.y - g.y);
      sum += e;
      tm.max_error_m = std::max(tm.max_error_m, e);
      ++tm.samples;
      tm.errors.push_back({p.t, e, p.x, p.y});
      times.push_back(p.t);
      providers.insert(p.robot);
      if (tm.first_provided_s < 0 || p.t < tm.first_provided_s) tm.first_provided_s = p.t;
    }
    tm.providers.assign(providers.begin(), providers.end());
    std::sort(tm.errors.begin(), tm.errors.end());
    if (tm.samples > 0) {
      tm.mean_error_m = sum / tm.samples;
      std::vector<double> es;
      for (const auto& x : tm.errors) es.push_back(x.error_m);
      std::sort(es.begin(), es.end());
      const size_t n = es.size();
      tm.median_error_m = n % 2 ? es[n / 2] : 0.5 * (es[n / 2 - 1] + es[n / 2]);
      std::sort(times.begin(), times.end());
      // Covered: each provision covers the second after it.
      double covered = 0, until = tm.first_provided_s;
      for (const double t : times) {
        const double from = std::max(t, until), to = std::min(t + 1.0, t_end);
        if (to > from) covered += to - from;
        until = std::max(until, t + 1.0);
      }
      const double span = t_end - tm.first_provided_s;
      tm.provided_fraction = span > 0 ? std::min(1.0, covered / span) : 1.0;
    }
    m.targets.push_back(tm);
  }
  return m;
}

namespace {

cv::Scalar RobotColour(size_t i) {
  static const cv::Scalar k[] = {{40, 40, 200}, {40, 150, 40}, {200, 120, 30}, {30, 160, 200},
                                 {160, 40, 160}, {120, 120, 40}, {40, 100, 160}, {90, 90, 90}};
  return k[i % (sizeof k / sizeof k[0])];
}

}  // namespace

void DrawMonitoringErrors(const std::string& png_path, const std::vector<TargetMonitoring>& targets, double t_end,
                          double clip_m) {
  const int w = 900, h = 440, left = 70, right = 170, top = 60, bottom = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double t1 = std::max(1.0, t_end);
  const auto px = [&](double t, double e) {
    return cv::Point(left + static_cast<int>((w - left - right) * std::clamp(t / t1, 0.0, 1.0)),
                     h - bottom - static_cast<int>((h - top - bottom) * std::clamp(e / clip_m, 0.0, 1.0)));
  };
  const auto text = [&](const std::string& s, cv::Point at, double scale = 0.45, cv::Scalar c = {0, 0, 0}) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
  };
  for (double e = 0; e <= clip_m + 1e-9; e += 1.0) {
    cv::line(img, px(0, e), px(t1, e), {230, 230, 230}, 1);
    char b[16];
    std::snprintf(b, sizeof b, "%.0f", e);
    text(b, px(0, e) + cv::Point(-25, 5));
  }
  for (double t = 0; t <= t1 + 1e-9; t += 10.0) {
    cv::line(img, px(t, 0), px(t, clip_m), {230, 230, 230}, 1);
    char b[16];
    std::snprintf(b, sizeof b, "%.0f", t);
    text(b, px(t, 0) + cv::Point(-8, 20));
  }
  cv::rectangle(img, px(0, clip_m), px(t1, 0), {0, 0, 0}, 1);
  text("simulated time (s)", {left + (w - left - right) / 2 - 70, h - 15});
  text("error (m)", {8, top - 12});
  text("error of each provided F_G(target) against ground truth (clipped at " + std::to_string(static_cast<int>(clip_m)) +
           " m)",
       {left, 24}, 0.5);
  static const cv::Scalar kColour[] = {{200, 80, 30}, {40, 140, 40}, {30, 30, 200}, {160, 40, 160}};
  int k = 0, ly = top + 10;
  for (const auto& tm : targets) {
    const cv::Scalar c = kColour[k++ % 4];
    if (tm.moving_since_s >= 0) {
      for (double e = 0; e < clip_m; e += 0.4) cv::line(img, px(tm.moving_since_s, e), px(tm.moving_since_s, std::min(clip_m, e + 0.2)), c, 1);
    }
    for (size_t i = 0; i < tm.errors.size(); ++i) {
      const double t = tm.errors[i].t, e = tm.errors[i].error_m;
      if (i > 0 && t - tm.errors[i - 1].t <= 1.0)
        cv::line(img, px(tm.errors[i - 1].t, tm.errors[i - 1].error_m), px(t, e), c, 1, cv::LINE_AA);
      cv::circle(img, px(t, e), 2, c, cv::FILLED, cv::LINE_AA);
    }
    char b[96];
    if (tm.samples > 0)
      std::snprintf(b, sizeof b, "median %.2f m", tm.median_error_m);
    else
      std::snprintf(b, sizeof b, "never provided");
    cv::line(img, {w - right + 12, ly - 4}, {w - right + 32, ly - 4}, c, 2);
    text(tm.target, {w - right + 38, ly});
    text(b, {w - right + 38, ly + 16}, 0.4);
    ly += 40;
  }
  text("dashed: the target", {w - right + 12, ly + 4}, 0.4);
  text("starts to move", {w - right + 12, ly + 20}, 0.4);
  bool written = false;
  try {
    written = cv::imwrite(png_path, img);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw std::runtime_error("cannot write " + png_path);
}

nlohmann::json DrawMonitoring(const std::string& png_path, double at_s,
                              const std::map<std::string, std::vector<TimedPose>>& robots,
                              const std::map<std::string, std::vector<SceneCamera>>& cameras,
                              const std::vector<SceneBody>& bodies,
                              const std::map<std::string, std::vector<TimedPose>>& targets,
                              const std::vector<ProvidedSample>& provided, const std::vector<InfoFlow>& flows,
                              double window_s) {
  // The frame: every body, robot and target, with a margin.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  const auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 1e4 || std::abs(y) > 1e4) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto& b : bodies) grow(b.x, b.y);
  std::map<std::string, TimedPose> at;
  for (const auto& [id, v] : robots)
    if (!v.empty()) grow((at[id] = NearestInTime(v, at_s)).x, at[id].y);
  std::map<std::string, TimedPose> tat;
  for (const auto& [id, v] : targets)
    if (!v.empty()) grow((tat[id] = NearestInTime(v, at_s)).x, tat[id].y);
  if (x0 > x1) x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  x0 -= 1, x1 += 1, y0 -= 1, y1 += 1;
  const int width = 1100;
  const double ppm = (width - 40) / (x1 - x0);
  const int height = std::clamp(static_cast<int>((y1 - y0) * ppm) + 90, 200, 2000);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(20 + (x - x0) * ppm), static_cast<int>(height - 70 - (y - y0) * ppm));
  };
  for (const auto& b : bodies) {
    if (b.kind != "wall" && b.kind != "obstacle") continue;
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    if (b.cylinder) {
      cv::circle(img, px(b.x, b.y), static_cast<int>(b.length / 2 * ppm), {110, 110, 110}, cv::FILLED, cv::LINE_AA);
      continue;
    }
    std::vector<cv::Point> poly;
    for (const auto& [u, w] : std::vector<std::pair<double, double>>{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
      poly.push_back(px(b.x + c * u * b.length / 2 - s * w * b.width / 2, b.y + s * u * b.length / 2 + c * w * b.width / 2));
    cv::fillConvexPoly(img, poly, {110, 110, 110}, cv::LINE_AA);
  }
  // Cameras' views, faint.
  cv::Mat views = img.clone();
  size_t k = 0;
  std::map<std::string, cv::Scalar> colour;
  for (const auto& [id, p] : at) {
    colour[id] = RobotColour(k++);
    const auto cams = cameras.find(id);
    if (cams == cameras.end()) continue;
    for (const auto& cam : cams->second) {
      const double c = std::cos(p.yaw), s = std::sin(p.yaw);
      const double cx = p.x + c * cam.mount_x - s * cam.mount_y, cy = p.y + s * cam.mount_x + c * cam.mount_y;
      std::vector<cv::Point> wedge{px(cx, cy)};
      for (int i = 0; i <= 16; ++i) {
        const double a = p.yaw + cam.yaw - cam.fov / 2 + cam.fov * i / 16;
        wedge.push_back(px(cx + cam.range * std::cos(a), cy + cam.range * std::sin(a)));
      }
      cv::fillPoly(views, std::vector<std::vector<cv::Point>>{wedge}, {235, 235, 235}, cv::LINE_AA);
    }
  }
  cv::addWeighted(views, 0.6, img, 0.4, 0, img);
  nlohmann::json drawn{{"at_s", at_s}, {"edges", nlohmann::json::array()}, {"flows", nlohmann::json::array()}};
  std::vector<SceneBody> occluders;
  for (const auto& b : bodies)
    if (b.kind == "wall" || b.kind == "obstacle" || b.kind == "box") occluders.push_back(b);
  for (const auto& e : SensingEdges(at, cameras, occluders)) {
    cv::arrowedLine(img, px(at[e.from].x, at[e.from].y), px(at[e.to].x, at[e.to].y), {40, 40, 220}, 1, cv::LINE_AA, 0,
                    0.04);
    drawn["edges"].push_back({e.from, e.to});
  }
  // Targets: black squares; the last provided position (within 2 s) a cross.
  for (const auto& [id, p] : tat) {
    const cv::Point c = px(p.x, p.y);
    const int h = std::max(4, static_cast<int>(0.16 * ppm));
    cv::rectangle(img, {c.x - h, c.y - h}, {c.x + h, c.y + h}, {0, 0, 0}, cv::FILLED);
    cv::putText(img, id, {c.x + h + 3, c.y + h + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    const ProvidedSample* last = nullptr;
    for (const auto& q : provided)
      if (q.target == id && q.t <= at_s && q.t >= at_s - 2.0 && (!last || q.t > last->t)) last = &q;
    if (last) {
      const cv::Point g = px(last->x, last->y);
      cv::drawMarker(img, g, {0, 140, 255}, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
    }
  }
  // Information flows in the window, once per (from, to, instance), labelled.
  std::set<std::tuple<std::string, std::string, std::string>> shown;
  std::map<std::pair<std::string, std::string>, int> per_pair;
  for (const auto& f : flows) {
    if (f.t < at_s - window_s || f.t > at_s || !at.count(f.from) || !at.count(f.to) || f.from == f.to) continue;
    if (!shown.insert({f.from, f.to, f.info}).second) continue;
    const cv::Point a = px(at[f.from].x, at[f.from].y), b = px(at[f.to].x, at[f.to].y);
    cv::arrowedLine(img, a, b, {200, 120, 20}, 3, cv::LINE_AA, 0, 0.06);
    const int n = per_pair[{f.from, f.to}]++;
    const cv::Point mid((a.x + b.x) / 2 + 4, (a.y + b.y) / 2 - 4 + 14 * n);
    cv::putText(img, f.info, mid, cv::FONT_HERSHEY_SIMPLEX, 0.42, {160, 80, 0}, 1, cv::LINE_AA);
    drawn["flows"].push_back({{"from", f.from}, {"to", f.to}, {"info", f.info}});
  }
  for (const auto& [id, p] : at) {
    const cv::Point c = px(p.x, p.y);
    cv::circle(img, c, std::max(5, static_cast<int>(0.2 * ppm)), colour[id], cv::FILLED, cv::LINE_AA);
    cv::line(img, c, px(p.x + 0.35 * std::cos(p.yaw), p.y + 0.35 * std::sin(p.yaw)), {0, 0, 0}, 2, cv::LINE_AA);
    cv::putText(img, id, {c.x + 8, c.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 2, cv::LINE_AA);
  }
  char title[160];
  std::snprintf(title, sizeof title, "t = %.1f s: thin red = sensing edges (from the sensing robot); wide blue = "
                "information sent in the last %.1f s", at_s, window_s);
  cv::putText(img, title, {20, height - 40}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "black squares: targets (ground truth); orange crosses: their provided global positions",
              {20, height - 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::imwrite(png_path, img);
  return drawn;
}

}  // namespace iq::node
