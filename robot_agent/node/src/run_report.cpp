#include "run_report.hpp"

#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <map>
#include <set>
#include <stdexcept>

#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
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

}  // namespace

nlohmann::json BuildReport(const std::string& log_path, const std::string& out_dir,
                           const nlohmann::json* expected) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error("cannot read LCM log " + log_path);
  std::map<std::string, std::vector<Sample>> traj;
  std::map<std::string, std::string> kind_of;
  std::map<std::string, std::pair<double, double>> statics;
  std::map<std::string, nlohmann::json> tasks;
  std::map<std::string, iq_lcm::heartbeat_t> last_hb;
  std::map<std::string, std::vector<std::pair<double, int>>> sent_series, recv_series;
  double t_first_hb = -1;
  double t_end = 0;
  int64_t undecodable = 0;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel == "SIM_GROUND_TRUTH") {
      iq_lcm::ground_truth_t g;
      if (g.decode(ev->data, 0, ev->datalen) < 0) {
        ++undecodable;
        continue;
      }
      const double t = static_cast<double>(g.utime) * 1e-6;
      t_end = std::max(t_end, t);
      for (int i = 0; i < g.num_bodies; ++i) {
        kind_of[g.name[i]] = g.kind[i];
        if (g.kind[i] == "robot") {
          auto& v = traj[g.name[i]];
          if (v.empty() || t - v.back().t >= 0.2) v.push_back({t, g.x[i], g.y[i], g.yaw[i]});
        } else {
          statics[g.name[i]] = {g.x[i], g.y[i]};
        }
      }
    } else if (ev->channel == "IQ_TASK_STATUS") {
      iq_lcm::task_status_t s;
      if (s.decode(ev->data, 0, ev->datalen) < 0) {
        ++undecodable;
        continue;
      }
      const double t = static_cast<double>(s.utime) * 1e-6;
      auto& task = tasks[s.task_id];
      task["task_id"] = s.task_id;
      task["robot"] = s.robot;
      nlohmann::json d = nlohmann::json::parse(s.detail, nullptr, false);
      if (d.is_discarded()) d = nlohmann::json::object();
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
      }
      if (d.contains("livelocks")) task["livelocks"] = d["livelocks"];
      if (event == "coalition" || event == "progress") {
        task["feasible_coalitions"] = d["feasible"];
        task["executable_coalitions"] = d["executable"];
        for (const char* k : {"feasible_two", "executable_two", "feasible_upto3", "executable_upto3"}) {
          if (d.contains(k)) task[std::string(k) + "_coalitions"] = d[k];
        }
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
    } else if (ev->channel == "IQ_HEARTBEAT") {
      iq_lcm::heartbeat_t h;
      if (h.decode(ev->data, 0, ev->datalen) < 0) {
        ++undecodable;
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
  report["undecodable_log_events"] = undecodable;
  if (expected) {
    for (const auto& e : *expected) {
      auto& t = tasks[e["task_id"].get<std::string>()];
      t["task_id"] = e["task_id"];
      t["robot"] = e["robot"];
      if (!t.contains("ms_class")) t["ms_class"] = e["ms_class"];
      if (e.contains("goal")) t["goal"] = e["goal"];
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
    }
    report["robots"][robot] = r;
  }
  // Where each robot really stopped against where its task sent it (ground truth, not its own
  // estimate as goal_distance_m is).
  if (report.contains("tasks")) {
    for (auto& t : report["tasks"]) {
      const std::string robot = t.value("robot", "");
      if (!t.contains("goal") || !traj.count(robot) || traj[robot].empty()) continue;
      const auto& end = traj[robot].back();
      t["end_distance_m"] = std::hypot(end.x - t["goal"][0].get<double>(), end.y - t["goal"][1].get<double>());
    }
  }
  std::filesystem::create_directories(out_dir);
  std::ofstream(out_dir + "/report.json") << report.dump(2) << "\n";

  // --- trajectories.png: top-down, 1 px = 1 cm / scale ----------------------------------------
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& [r, v] : traj)
    for (const auto& s : v) grow(s.x, s.y);
  for (const auto& [n, p] : statics)
    if (kind_of[n] != "wall") grow(p.first, p.second);
  for (const auto& [id, t] : tasks)
    if (t.contains("goal") && t["goal"].is_array() && t["goal"].size() == 2)
      grow(t["goal"][0].get<double>(), t["goal"][1].get<double>());
  if (x0 > x1) {
    x0 = -1;
    x1 = 1;
    y0 = -1;
    y1 = 1;
  }
  x0 -= 1;
  x1 += 1;
  y0 -= 1;
  y1 += 1;
  const double scale = std::min(1400.0 / (x1 - x0), 1000.0 / (y1 - y0));
  const int w = static_cast<int>((x1 - x0) * scale), h = static_cast<int>((y1 - y0) * scale) + 40;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>((x - x0) * scale), static_cast<int>((y1 - y) * scale) + 40);
  };
  for (double gx = std::ceil(x0); gx <= x1; gx += 1) cv::line(img, px(gx, y0), px(gx, y1), {235, 235, 235}, 1);
  for (double gy = std::ceil(y0); gy <= y1; gy += 1) cv::line(img, px(x0, gy), px(x1, gy), {235, 235, 235}, 1);
  for (const auto& [n, p] : statics) {
    if (kind_of[n] == "wall") continue;
    const bool goal = kind_of[n] == "goal";
    cv::rectangle(img, px(p.first - 0.16, p.second + 0.16), px(p.first + 0.16, p.second - 0.16),
                  goal ? cv::Scalar(0, 140, 255) : cv::Scalar(90, 90, 90), cv::FILLED);
    cv::putText(img, n, px(p.first + 0.2, p.second + 0.2), cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1);
  }
  size_t ci = 0;
  std::map<std::string, cv::Scalar> colour;
  for (const auto& [r, v] : traj) {
    colour[r] = Colour(ci++);
    std::vector<cv::Point> pts;
    for (const auto& s : v) pts.push_back(px(s.x, s.y));
    cv::polylines(img, pts, false, colour[r], 2, cv::LINE_AA);
    cv::circle(img, pts.front(), 6, colour[r], 2, cv::LINE_AA);
    cv::circle(img, pts.back(), 6, colour[r], cv::FILLED, cv::LINE_AA);
    cv::putText(img, r, pts.front() + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour[r], 2);
  }
  // Each task's goal (goal + the robot's place there, from the scenario): a cross in the colour
  // of the robot that has the task.
  for (const auto& [id, t] : tasks) {
    if (!t.contains("goal") || !t["goal"].is_array() || t["goal"].size() != 2) continue;
    const std::string robot = t.value("robot", "");
    const cv::Scalar c = colour.count(robot) ? colour[robot] : cv::Scalar(0, 0, 0);
    const cv::Point g = px(t["goal"][0].get<double>(), t["goal"][1].get<double>());
    cv::drawMarker(img, g, c, cv::MARKER_TILTED_CROSS, 16, 2, cv::LINE_AA);
    cv::putText(img, "goal of " + robot, g + cv::Point(9, 16), cv::FONT_HERSHEY_SIMPLEX, 0.42, c, 1);
  }
  // Coalitions: members joined to the robot running the MS at the moment it was formed.
  auto at = [&](const std::string& r, double t) -> std::optional<Sample> {
    const auto it = traj.find(r);
    if (it == traj.end() || it->second.empty()) return std::nullopt;
    const auto& v = it->second;
    auto best = v.front();
    for (const auto& s : v)
      if (std::abs(s.t - t) < std::abs(best.t - t)) best = s;
    return best;
  };
  for (const auto& [id, t] : tasks) {
    const std::string leader = t.value("robot", "");
    for (const auto& c : t["coalitions"]) {
      const double tf = c.value("formed_at_s", 0.0);
      const auto lp = at(leader, tf);
      if (!lp) continue;
      for (const auto& m : c["members"]) {
        const std::string mem = m.get<std::string>();
        if (mem == leader) continue;
        if (const auto mp = at(mem, tf)) {
          cv::line(img, px(lp->x, lp->y), px(mp->x, mp->y), colour[leader], 1, cv::LINE_AA);
          const cv::Point mid = (px(lp->x, lp->y) + px(mp->x, mp->y)) / 2;
          cv::ellipse(img, mid, cv::Size(static_cast<int>(cv::norm(px(lp->x, lp->y) - px(mp->x, mp->y)) / 2 + 14), 18),
                      -std::atan2(mp->y - lp->y, mp->x - lp->x) * 180 / M_PI, 0, 360, colour[leader], 1, cv::LINE_AA);
        }
      }
    }
  }
  cv::putText(img, "trajectories (ground truth from the log); ellipses: coalitions when formed; filled dot: end; x: a task's goal",
              {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  cv::imwrite(out_dir + "/trajectories.png", img);

  // --- timeline.png: messages sent and received per second per robot (Fig. 7.3, lower) --------
  const int tw = 1200, th = 640;
  cv::Mat tl(th, tw, CV_8UC3, cv::Scalar(255, 255, 255));
  const double tmax = std::max(1.0, t_end);
  double rate_max = 1;
  auto rates = [&](const std::vector<std::pair<double, int>>& s) {
    std::vector<std::pair<double, double>> out;
    for (size_t i = 1; i < s.size(); ++i) {
      const double dt = s[i].first - s[i - 1].first;
      if (dt > 1e-3) out.push_back({s[i].first, (s[i].second - s[i - 1].second) / dt});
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
      cv::putText(tl, std::to_string(static_cast<int>(rate_max * k / 5)), {20, y + 4},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1);
      const int x = left + k * width / 5;
      cv::putText(tl, std::to_string(static_cast<int>(tmax * k / 5)) + " s", {x - 10, top + height + 16},
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1);
    }
    int legend = 0;
    for (const auto& [r, s] : series) {
      std::vector<cv::Point> pts;
      for (const auto& p : s)
        pts.push_back({left + static_cast<int>(p.first / tmax * width),
                       top + height - static_cast<int>(p.second / rate_max * height)});
      const cv::Scalar col = colour.count(r) ? colour[r] : Colour(static_cast<size_t>(legend));
      if (pts.size() > 1) cv::polylines(tl, pts, false, col, 1, cv::LINE_AA);
      cv::putText(tl, r, {left + width - 60, top + 16 + 14 * legend}, cv::FONT_HERSHEY_SIMPLEX, 0.4, col, 1);
      ++legend;
    }
    for (const auto& [id, t] : tasks)
      for (const auto& c : t["coalitions"]) {
        const int x = left + static_cast<int>(c.value("formed_at_s", 0.0) / tmax * width);
        cv::line(tl, {x, top}, {x, top + height}, {160, 160, 160}, 1);
      }
  };
  panel(40, sr, "messages sent per second (grey lines: coalitions formed)");
  panel(360, rr, "messages received per second");
  cv::imwrite(out_dir + "/timeline.png", tl);
  return report;
}

}  // namespace iq::node
