// iq_tracking_summary: Table 7.7 and Fig. 7.16 of Zhang 2012 from the report.json of tracking
// runs (iq_run on config/scenarios/table7_7_config*.yaml, `tracking` object). Prints, per world
// and tracker, the median and range of the track time, the time in track (s and %) and how many
// runs reached the goal, as a markdown table; with --figure, draws one configuration's paths of
// both trackers side by side (the obstacles, the target's path, the robot's path with the samples
// where the target was in track).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "report_scene.hpp"

namespace {

struct Run {
  std::string path, world, tracker;
  nlohmann::json tracking;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Fmt(double v, int digits = 1) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

/// "median [min, max]".
std::string Stat(const std::vector<double>& v, int digits = 1, double scale = 1.0) {
  if (v.empty()) return "-";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return Fmt(Median(v) * scale, digits) + " [" + Fmt(*lo * scale, digits) + ", " + Fmt(*hi * scale, digits) + "]";
}

void DrawPanel(cv::Mat& img, const cv::Rect& r, const iq::node::ReportScene& scene, const Run& run, const std::string& title) {
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  for (const auto& b : scene.bodies) {
    if (b.kind != "wall") continue;
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double x = b.x + c * u * b.length / 2 - s * v * b.width / 2, y = b.y + s * u * b.length / 2 + c * v * b.width / 2;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  const double scale = std::min((r.width - 20) / (x1 - x0), (r.height - 50) / (y1 - y0));
  const auto px = [&](double x, double y) {
    return cv::Point(r.x + 10 + static_cast<int>(std::lround((x - x0) * scale)),
                     r.y + 40 + static_cast<int>(std::lround((y1 - y) * scale)));
  };
  cv::putText(img, title, {r.x + 10, r.y + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (const auto& b : scene.bodies) {
    if (b.kind == "target") continue;
    const cv::Scalar grey(150, 150, 150);
    if (b.cylinder) {
      cv::circle(img, px(b.x, b.y), static_cast<int>(std::lround(b.length / 2 * scale)), grey, cv::FILLED, cv::LINE_AA);
      continue;
    }
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    std::vector<cv::Point> poly;
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double lx = u * b.length / 2, ly = v * b.width / 2;
      poly.push_back(px(b.x + c * lx - s * ly, b.y + s * lx + c * ly));
    }
    cv::fillConvexPoly(img, poly, grey, cv::LINE_AA);
  }
  // The target's path: black, its start a square, its goal a cross.
  std::vector<cv::Point> tp;
  for (const auto& q : run.tracking["target_path"]) tp.push_back(px(q[1].get<double>(), q[2].get<double>()));
  if (tp.size() > 1) cv::polylines(img, tp, false, {30, 30, 30}, 2, cv::LINE_AA);
  if (!tp.empty()) {
    cv::rectangle(img, tp.front() - cv::Point(6, 6), tp.front() + cv::Point(6, 6), {30, 30, 30}, cv::FILLED);
    cv::drawMarker(img, tp.back(), {30, 30, 30}, cv::MARKER_TILTED_CROSS, 16, 2);
    const double gr = run.tracking.value("goal_radius_m", 1.5) * scale;
    cv::circle(img, tp.back(), static_cast<int>(gr), {120, 120, 120}, 1, cv::LINE_AA);
  }
  // The robot's path: blue where the target was in track, light blue where it was not.
  const auto& rp = run.tracking["robot_path"];
  for (size_t i = 1; i < rp.size(); ++i) {
    const bool in = rp[i - 1][3].get<int>() != 0;
    cv::line(img, px(rp[i - 1][1].get<double>(), rp[i - 1][2].get<double>()),
             px(rp[i][1].get<double>(), rp[i][2].get<double>()), in ? cv::Scalar(200, 60, 20) : cv::Scalar(240, 190, 150),
             3, cv::LINE_AA);
  }
  if (!rp.empty()) cv::circle(img, px(rp[0][1].get<double>(), rp[0][2].get<double>()), 7, {200, 60, 20}, 2, cv::LINE_AA);
  const auto& t = run.tracking;
  const std::string stats = "track " + Fmt(t.value("track_time_s", 0.0)) + " s, in track " +
                            Fmt(t.value("time_in_track_s", 0.0)) + " s (" +
                            Fmt(100 * t.value("time_in_track_fraction", 0.0), 0) + "%), to goal " +
                            (t.value("reached_goal", false) ? "YES" : "NO");
  cv::putText(img, stats, {r.x + 10, r.y + r.height - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::rectangle(img, r, {0, 0, 0}, 1);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> reports;
  std::string figure, scenario, iq_report, vfh_report;
  CLI::App app{"iq_tracking_summary: Table 7.7 (medians and ranges per world and tracker) from tracking runs' "
               "report.json, and Fig. 7.16 (one configuration's paths for both trackers) as a PNG"};
  app.add_option("reports", reports, "report.json files of iq_run tracking runs");
  app.add_option("--figure", figure, "write Fig. 7.16 to this PNG (needs --scenario, --iq, --vfh)");
  app.add_option("--scenario", scenario, "the scenario of the figure's runs (its obstacles are drawn)");
  app.add_option("--iq", iq_report, "report.json of the figure's iq run");
  app.add_option("--vfh", vfh_report, "report.json of the figure's vfh run");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const auto load = [](const std::string& path, Run* out) {
    std::ifstream f(path);
    const auto j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.contains("tracking")) {
      std::cerr << "iq_tracking_summary: " << path << ": not a report.json with a tracking object\n";
      return false;
    }
    out->path = path;
    out->world = j.value("world_name", "?");
    out->tracking = j["tracking"];
    out->tracker = out->tracking.value("tracker", "?");
    return true;
  };
  std::map<std::pair<std::string, std::string>, std::vector<Run>> groups;
  for (const auto& p : reports) {
    Run r;
    if (!load(p, &r)) return 2;
    groups[{r.world, r.tracker}].push_back(r);
  }
  if (!groups.empty()) {
    std::cout << "| world | tracker | runs | track time (s) | time in track (s) | time in track (%) | to goal |\n"
              << "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& [key, runs] : groups) {
      std::vector<double> tt, tin, frac;
      int goal = 0;
      for (const auto& r : runs) {
        tt.push_back(r.tracking.value("track_time_s", 0.0));
        tin.push_back(r.tracking.value("time_in_track_s", 0.0));
        frac.push_back(r.tracking.value("time_in_track_fraction", 0.0));
        goal += r.tracking.value("reached_goal", false) ? 1 : 0;
      }
      std::cout << "| " << key.first << " | " << key.second << " | " << runs.size() << " | " << Stat(tt) << " | "
                << Stat(tin) << " | " << Stat(frac, 0, 100.0) << " | " << goal << " of " << runs.size() << " |\n";
    }
  }
  if (!figure.empty()) {
    if (scenario.empty() || iq_report.empty() || vfh_report.empty()) {
      std::cerr << "iq_tracking_summary: --figure needs --scenario, --iq and --vfh\n";
      return 2;
    }
    Run iq, vfh;
    if (!load(iq_report, &iq) || !load(vfh_report, &vfh)) return 2;
    iq::node::ReportScene scene;
    try {
      scene = iq::node::LoadReportScene(scenario);
    } catch (const std::exception& e) {
      std::cerr << "iq_tracking_summary: " << e.what() << "\n";
      return 2;
    }
    const int w = 820, h = 620;
    cv::Mat img(h + 40, 2 * w, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(img,
                "Fig. 7.16, " + scene.world_name +
                    ": target path black (start square, goal cross, goal radius circle); robot path blue, light "
                    "where the target was out of track",
                {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
    DrawPanel(img, {0, 40, w, h}, scene, vfh, "(b) VFH approach, run " + std::filesystem::path(vfh.path).parent_path().filename().string());
    DrawPanel(img, {w, 40, w, h}, scene, iq, "(c) IQ-ASyMTRe+ (Algorithm 4), run " + std::filesystem::path(iq.path).parent_path().filename().string());
    if (!cv::imwrite(figure, img)) {
      std::cerr << "iq_tracking_summary: cannot write " << figure << "\n";
      return 2;
    }
    std::cout << "wrote " << figure << "\n";
  }
  return 0;
}
