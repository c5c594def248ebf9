// perception_bench: accuracy of the fiducial EPS over a grid of ranges, bearings and facing
// angles (with heat-map PNGs), and speed of rendering, detection and the whole simulator.
//   perception_bench accuracy --out-dir docs/results/perception
//   perception_bench speed
//   perception_bench rig [--world config/worlds/navigation_clusters_rig180.yaml --robot r1]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>

#include "iq/perception/fiducial_eps.h"
#include "iq/perception/fiducial_rig.h"
#include "iq/sim/simulator.h"

using namespace iq;

namespace {

constexpr double kDeg = M_PI / 180;

double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

/// The target post (target1, 0.32 x 0.32 x 0.6 m) with tag `tag_id` on its front face, turned
/// to `yaw` and placed so that the front face's centre is at `tag_xy`.
sim::BodyState TargetPost(int tag_id, const Eigen::Vector2d& tag_xy, double yaw) {
  sim::BodyState post;
  post.name = "target1";
  post.size = {0.32, 0.32, 0.6};
  post.color = {0.15, 0.15, 0.15};
  post.tags = {{tag_id, sim::Face::kFront}};
  post.pose = Eigen::Isometry3d::Identity();
  post.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d front = post.pose.linear() * Eigen::Vector3d(0.16, 0, 0);
  post.pose.translation() = Eigen::Vector3d(tag_xy.x(), tag_xy.y(), 0.3) - front;
  return post;
}

/// One grid cell's outcome.
struct Cell {
  double range{0}, bearing{0}, facing{0};
  int trials{0}, detected{0};
  double max_range_err{0}, max_bearing_err{0};  // metres, radians
  int region{0};  ///< 1 inside the spec, -1 outside range or FOV, 0 boundary
};

/// Heat map: rows = ranges, columns = bearings, one panel per facing angle.
void WriteHeatMap(const std::vector<Cell>& cells, const std::vector<double>& ranges,
                  const std::vector<double>& bearings, const std::vector<double>& facings,
                  const std::string& title, const std::function<double(const Cell&)>& value,
                  const std::function<std::string(const Cell&)>& label, const std::string& path) {
  const int cw = 46, ch = 24, left = 60, top = 50, gap = 40;
  const int pw = cw * static_cast<int>(bearings.size());
  const int width = left + (pw + gap) * static_cast<int>(facings.size());
  const int height = top + ch * static_cast<int>(ranges.size()) + 60;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_8);
  for (size_t f = 0; f < facings.size(); ++f) {
    const int x0 = left + static_cast<int>(f) * (pw + gap);
    char buf[64];
    std::snprintf(buf, sizeof buf, "facing %.0f deg", facings[f] / kDeg);
    cv::putText(img, buf, {x0, top - 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_8);
    for (size_t b = 0; b < bearings.size(); ++b) {
      std::snprintf(buf, sizeof buf, "%.0f", bearings[b] / kDeg);
      cv::putText(img, buf, {x0 + static_cast<int>(b) * cw + 8, top + ch * int(ranges.size()) + 16},
                  cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_8);
    }
    for (const auto& c : cells) {
      if (std::abs(c.facing - facings[f]) > 1e-9) continue;
      const int bi = int(std::find(bearings.begin(), bearings.end(), c.bearing) - bearings.begin());
      const int ri = int(std::find(ranges.begin(), ranges.end(), c.range) - ranges.begin());
      const cv::Rect r(x0 + bi * cw, top + ri * ch, cw - 1, ch - 1);
      const double v = std::clamp(value(c), 0.0, 1.0);  // 0 good (green) .. 1 bad (red)
      cv::Scalar color(60, 255 * (1 - v) + 60 * v, 60 + 195 * v);
      if (c.region < 0) color = cv::Scalar(225, 225, 225);
      cv::rectangle(img, r, color, cv::FILLED);
      if (c.region == 0) cv::rectangle(img, r, {120, 120, 120}, 1);
      cv::putText(img, label(c), {r.x + 3, r.y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.33, {0, 0, 0}, 1,
                  cv::LINE_8);
    }
  }
  for (size_t ri = 0; ri < ranges.size(); ++ri) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f m", ranges[ri]);
    cv::putText(img, buf, {6, top + int(ri) * ch + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {0, 0, 0}, 1,
                cv::LINE_8);
  }
  cv::putText(img, "bearing (deg); grey: outside configured range/FOV (must be empty), outlined: boundary",
              {10, height - 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_8);
  cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

int Accuracy(const std::string& tag_map_path, const std::string& out_dir, int reps, unsigned seed,
             double noise) {
  const perception::TagMap tags = perception::LoadTagMap(tag_map_path);
  const sim::CameraModel cam = sim::CameraModel::FromFov(640, 480, 60 * kDeg);
  sim::Mount mount{0.2, 0.0, 0.3, 0.0};
  const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d cam_in_base = sim::Simulator::MountTransform(mount);
  perception::FiducialConfig cfg;
  cfg.max_range = 4.0;
  cfg.fov = 60 * kDeg;
  cfg.camera_in_base = cam_in_base;
  perception::FiducialEps eps(tags, cfg);
  sim::Renderer renderer(tags.tag_size());
  renderer.SetFloor(30, 30, {0.55, 0.55, 0.55});
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0, 1);

  const std::vector<double> ranges{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0};
  std::vector<double> bearings;
  for (double b : {-90, -60, -40, -30, -25, -20, -10, 0, 10, 20, 25, 30, 40, 60, 90}) bearings.push_back(b * kDeg);
  const std::vector<double> facings{0, 30 * kDeg, 60 * kDeg, 75 * kDeg};
  const int tag_id = 216;  // target1's front tag
  const double patch_half = tags.tag_size() * 12 / 8 / 2;

  std::vector<Cell> cells;
  int inside_trials = 0, inside_detected = 0, inside_errors_ok = 0, outside_detections = 0,
      occluded_trials = 0, occluded_detections = 0;
  double worst_range_excess = -1e9, worst_bearing = 0;
  auto trial = [&](double range, double bearing, double facing, bool occluded) {
    // Target post centred `range` from the camera at `bearing`, its front tag turned `facing`
    // away from looking straight at the camera.
    const Eigen::Vector3d cam_pos = cam_in_base.translation();
    const Eigen::Vector2d tag_xy(cam_pos.x() + range * std::cos(bearing), range * std::sin(bearing));
    const double to_cam = std::atan2(-tag_xy.y(), cam_pos.x() - tag_xy.x());
    const sim::BodyState post = TargetPost(tag_id, tag_xy, to_cam + facing);
    std::vector<sim::BodyState> bodies{post};
    if (occluded) {
      sim::BodyState wall;
      wall.name = "occluder";
      wall.size = {0.1, 0.8, 0.8};
      wall.color = {0.5, 0.5, 0.55};
      wall.pose = Eigen::Isometry3d::Identity();
      wall.pose.linear() = Eigen::AngleAxisd(bearing, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      wall.pose.translation() =
          Eigen::Vector3d(cam_pos.x() + range / 2 * std::cos(bearing), range / 2 * std::sin(bearing), 0.4);
      bodies.push_back(wall);
    }
    sim::Image img = renderer.Render(bodies, base * cam_in_base, cam);
    for (auto& p : img.rgb) p = static_cast<std::uint8_t>(std::clamp(std::lround(p + noise * unit(rng)), 0L, 255L));
    const auto gray = img.ToGray();
    const auto dets = eps.Detect({img.width, img.height, img.width, gray.data()},
                                 {cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy});
    const Eigen::Vector3d t = post.pose * Eigen::Vector3d(0.16, 0, 0);
    return std::make_tuple(dets, std::hypot(t.x(), t.y()), std::atan2(t.y(), t.x()));
  };

  for (double facing : facings) {
    for (double range : ranges) {
      for (double bearing : bearings) {
        Cell c{range, bearing, facing};
        const double half_width = std::atan2(patch_half, range);
        const bool in_fov = std::abs(bearing) + half_width < cfg.fov / 2;
        const bool out_fov = std::abs(bearing) - half_width > cfg.fov / 2;
        const bool in_range = range < cfg.max_range - 0.05, out_range = range > cfg.max_range + 0.05;
        c.region = (in_fov && in_range) ? 1 : (out_fov || out_range) ? -1 : 0;
        for (int k = 0; k < reps; ++k) {
          const auto [dets, true_range, true_bearing] = trial(range, bearing, facing, false);
          ++c.trials;
          for (const auto& d : dets) {
            if (d.tag_id != tag_id) continue;
            ++c.detected;
            const double re = std::abs(d.range - true_range);
            const double be = std::abs(std::remainder(d.bearing - true_bearing, 2 * M_PI));
            c.max_range_err = std::max(c.max_range_err, re);
            c.max_bearing_err = std::max(c.max_bearing_err, be);
            if (c.region == 1 && facing <= 60 * kDeg + 1e-9) {
              worst_range_excess = std::max(worst_range_excess, re - (0.02 * true_range + 0.01));
              worst_bearing = std::max(worst_bearing, be);
              inside_errors_ok += re <= 0.02 * true_range + 0.01 && be <= kDeg;
            }
          }
          if (c.region == 1 && facing <= 60 * kDeg + 1e-9) ++inside_trials, inside_detected += !dets.empty();
          if (c.region == -1) outside_detections += static_cast<int>(dets.size());
        }
        cells.push_back(c);
      }
    }
    // Occluded: a panel halfway blocks the line of sight (in range and FOV).
    for (double range : {1.5, 2.5, 3.5}) {
      for (double bearing : {-20 * kDeg, 0.0, 20 * kDeg}) {
        const auto [dets, tr, tb] = trial(range, bearing, facing, true);
        ++occluded_trials;
        occluded_detections += static_cast<int>(dets.size());
      }
    }
  }

  nlohmann::json summary{
      {"camera", "640x480, hfov 60 deg, fiducial range 4 m, fov 60 deg"},
      {"tag_size", tags.tag_size()},
      {"pixel_noise_stddev", noise},
      {"trials_per_cell", reps},
      {"inside_spec_trials", inside_trials},
      {"inside_spec_detection_rate", inside_trials ? double(inside_detected) / inside_trials : 0.0},
      {"inside_spec_detections_within_error_bounds", inside_detected ? double(inside_errors_ok) / inside_detected : 0.0},
      {"worst_range_error_minus_bound_m", worst_range_excess},
      {"worst_bearing_error_deg", worst_bearing / kDeg},
      {"outside_fov_or_range_detections", outside_detections},
      {"occluded_trials", occluded_trials},
      {"occluded_detections", occluded_detections}};
  std::cout << summary.dump(2) << "\n";
  if (!out_dir.empty()) {
    WriteHeatMap(cells, ranges, bearings, facings, "Detection rate of tag36h11 (0.2 m) by range, bearing, facing",
                 [](const Cell& c) { return c.trials ? 1.0 - double(c.detected) / c.trials : 1.0; },
                 [](const Cell& c) { return std::to_string(c.trials ? 100 * c.detected / c.trials : 0) + "%"; },
                 out_dir + "/detection_rate.png");
    WriteHeatMap(cells, ranges, bearings, facings, "Max range error in cm (red: above 2 % + 1 cm)",
                 [](const Cell& c) { return c.detected ? c.max_range_err / (0.02 * c.range + 0.01) : 0.0; },
                 [](const Cell& c) {
                   char b[16];
                   std::snprintf(b, sizeof b, c.detected ? "%.1f" : "-", 100 * c.max_range_err);
                   return std::string(b);
                 },
                 out_dir + "/range_error.png");
    WriteHeatMap(cells, ranges, bearings, facings, "Max bearing error in deg (red: above 1 deg)",
                 [](const Cell& c) { return c.detected ? c.max_bearing_err / kDeg : 0.0; },
                 [](const Cell& c) {
                   char b[16];
                   std::snprintf(b, sizeof b, c.detected ? "%.2f" : "-", c.max_bearing_err / kDeg);
                   return std::string(b);
                 },
                 out_dir + "/bearing_error.png");
    std::ofstream(out_dir + "/accuracy_summary.json") << summary.dump(2) << "\n";
  }
  return 0;
}

/// Where a rig sees: a tag facing the robot swept over bearings at several ranges, each camera
/// of the rig rendered and detected, merged by FiducialRig. Reports per range the bearings
/// (in base_link, from the robot's centre) at which the tag is detected, the blind intervals
/// within the rig's view, how often two cameras saw it at once, and the worst bearing error.
int RigSweep(const std::string& world_path, const std::string& robot_id, double noise, unsigned seed) {
  const sim::World world = sim::LoadWorld(world_path);
  const sim::RobotSpec* robot = world.FindRobot(robot_id);
  if (!robot || robot->Cameras().empty()) {
    std::cerr << world_path << ": no robot '" << robot_id << "' with a camera\n";
    return 2;
  }
  const auto cameras = robot->Cameras();
  std::vector<perception::RigCamera> rig_cams;
  for (const auto& c : cameras) rig_cams.push_back({sim::Simulator::MountTransform(c.mount), c.fiducial_fov});
  perception::FiducialConfig base_cfg;
  base_cfg.max_range = cameras[0].fiducial_range;
  perception::FiducialRig rig(world.tag_map, base_cfg, rig_cams);
  sim::Renderer renderer(world.tag_map.tag_size());
  renderer.SetFloor(30, 30, {0.55, 0.55, 0.55});
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  const int tag_id = 216;  // target1's front tag

  nlohmann::json out;
  out["world"] = world.name;
  out["robot"] = robot_id;
  out["cameras"] = nlohmann::json::array();
  for (const auto& c : cameras) {
    out["cameras"].push_back({{"yaw_deg", c.mount.yaw / kDeg}, {"hfov_deg", c.hfov / kDeg},
                              {"width", c.width}, {"height", c.height}});
  }
  out["ranges"] = nlohmann::json::array();
  double stamp = 0;
  for (double range : {1.0, 2.0, 3.0, 3.8}) {
    int seen = 0, total = 0, both = 0;
    double worst_bearing = 0;
    nlohmann::json blind = nlohmann::json::array();
    double blind_from = NAN;
    for (int b = -100; b <= 100; ++b) {
      const double bearing = b * kDeg;
      // The post's front face centre at `range` from base_link's origin, facing it.
      const Eigen::Vector2d tag_xy(range * std::cos(bearing), range * std::sin(bearing));
      const sim::BodyState post = TargetPost(tag_id, tag_xy, bearing + M_PI);
      std::optional<perception::RigFrame> frame;
      int cams_seeing = 0;
      stamp += 1;
      for (int c = 0; c < rig.size(); ++c) {
        const auto model = sim::CameraModel::FromFov(cameras[c].width, cameras[c].height, cameras[c].hfov);
        sim::Image img = renderer.Render({post}, rig_cams[c].camera_in_base, model);
        for (auto& p : img.rgb) p = static_cast<std::uint8_t>(std::clamp(std::lround(p + noise * unit(rng)), 0L, 255L));
        const auto gray = img.ToGray();
        auto dets = rig.Detect(c, {img.width, img.height, img.width, gray.data()},
                               {model.width, model.height, model.fx, model.fy, model.cx, model.cy});
        cams_seeing += !dets.empty();
        frame = rig.Add(c, stamp, std::move(dets));
      }
      const bool in_view = std::abs(b) < 90;
      bool detected = false;
      for (const auto& d : frame.value().detections) {
        if (d.tag_id != tag_id) continue;
        detected = true;
        worst_bearing = std::max(worst_bearing, std::abs(std::remainder(d.bearing - bearing, 2 * M_PI)));
      }
      if (in_view) {
        ++total;
        seen += detected;
        both += cams_seeing > 1;
        if (!detected && std::isnan(blind_from)) blind_from = b;
        if ((detected || b == 89) && !std::isnan(blind_from)) {
          blind.push_back({blind_from, detected ? b - 1 : b});
          blind_from = NAN;
        }
      }
    }
    out["ranges"].push_back({{"range_m", range}, {"bearings_in_view", total}, {"detected", seen},
                             {"blind_deg", blind}, {"seen_by_two_cameras", both},
                             {"max_bearing_error_deg", worst_bearing / kDeg}});
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

struct Stats {
  double mean{0}, median{0}, p95{0};
};
Stats Summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  for (double x : v) s.mean += x / v.size();
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, v.size() * 95 / 100)];
  return s;
}

int Speed(const std::string& world_dir, int frames, double sim_seconds) {
  nlohmann::json out;
  // Render and detect: robot r1 of navigation_clusters (it sees r4 and more), at 640x480 and
  // 320x240.
  for (auto [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
    sim::World world = sim::LoadWorld(world_dir + "/navigation_clusters.yaml");
    world.robots[0].camera->width = w;
    world.robots[0].camera->height = h;
    world.robots[0].camera->noise_stddev = 0;
    sim::Simulator sim(world);
    std::vector<double> render, detect, detect2;
    sim::CameraFrame frame = sim.RenderCamera(0);  // warm-up: textures
    perception::FiducialConfig cfg;
    cfg.camera_in_base = sim::Simulator::MountTransform(world.robots[0].camera->mount);
    perception::FiducialEps eps(world.tag_map, cfg);
    cfg.quad_decimate = 2.0f;
    perception::FiducialEps eps2(world.tag_map, cfg);
    size_t found = 0, found2 = 0;
    for (int i = 0; i < frames; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      frame = sim.RenderCamera(0);
      const auto t1 = std::chrono::steady_clock::now();
      const auto gray = frame.image.ToGray();
      const auto t2 = std::chrono::steady_clock::now();
      const perception::CameraIntrinsics k{w, h, frame.model.fx, frame.model.fy, frame.model.cx, frame.model.cy};
      found += eps.Detect({w, h, w, gray.data()}, k).size();
      const auto t3 = std::chrono::steady_clock::now();
      found2 += eps2.Detect({w, h, w, gray.data()}, k).size();
      const auto t4 = std::chrono::steady_clock::now();
      render.push_back(Ms(t1 - t0));
      detect.push_back(Ms(t3 - t2));
      detect2.push_back(Ms(t4 - t3));
    }
    const std::string key = std::to_string(w) + "x" + std::to_string(h);
    const Stats r = Summarise(render), d = Summarise(detect), d2 = Summarise(detect2);
    out[key] = {{"render_ms", {{"mean", r.mean}, {"median", r.median}, {"p95", r.p95}}},
                {"detect_ms_decimate1", {{"mean", d.mean}, {"median", d.median}, {"p95", d.p95}}},
                {"detect_ms_decimate2", {{"mean", d2.mean}, {"median", d2.median}, {"p95", d2.p95}}},
                {"tags_per_frame_decimate1", double(found) / frames},
                {"tags_per_frame_decimate2", double(found2) / frames}};
  }
  // A 180 degree rig of three 320x240 60 degree cameras (navigation_clusters_rig180, robot r1):
  // one frame of the fiducial sensor is three renders and three detections, merged.
  {
    sim::World world = sim::LoadWorld(world_dir + "/navigation_clusters_rig180.yaml");
    for (auto& c : world.robots[0].cameras) c.noise_stddev = 0;
    sim::Simulator sim(world);
    std::vector<perception::RigCamera> cams;
    for (const auto& c : sim.Cameras(0)) cams.push_back({sim::Simulator::MountTransform(c.mount), c.fiducial_fov});
    perception::FiducialRig rig(world.tag_map, perception::FiducialConfig{}, cams);
    sim.RenderCamera(0);  // warm-up: textures
    std::vector<double> render, detect;
    size_t found = 0;
    for (int i = 0; i < frames; ++i) {
      double r_ms = 0, d_ms = 0;
      for (int c = 0; c < rig.size(); ++c) {
        const auto t0 = std::chrono::steady_clock::now();
        const sim::CameraFrame frame = sim.RenderCamera(0, c);
        const auto t1 = std::chrono::steady_clock::now();
        const auto gray = frame.image.ToGray();
        const perception::CameraIntrinsics k{frame.model.width, frame.model.height, frame.model.fx,
                                             frame.model.fy, frame.model.cx, frame.model.cy};
        auto dets = rig.Detect(c, {frame.image.width, frame.image.height, frame.image.width, gray.data()}, k);
        if (const auto merged = rig.Add(c, i, std::move(dets))) found += merged->detections.size();
        const auto t2 = std::chrono::steady_clock::now();
        r_ms += Ms(t1 - t0);
        d_ms += Ms(t2 - t1);
      }
      render.push_back(r_ms);
      detect.push_back(d_ms);
    }
    const Stats r = Summarise(render), d = Summarise(detect);
    out["rig180_3x320x240"] = {{"render_ms_per_rig_frame", {{"mean", r.mean}, {"median", r.median}, {"p95", r.p95}}},
                               {"detect_ms_per_rig_frame", {{"mean", d.mean}, {"median", d.median}, {"p95", d.p95}}},
                               {"tags_per_rig_frame", double(found) / frames}};
  }
  // The simulator without transport on the Fig. 7.1 world, 9 cameras against 27 (the rig).
  for (const char* name : {"navigation_clusters", "navigation_clusters_rig180"}) {
    sim::Simulator sim(sim::LoadWorld(world_dir + "/" + name + ".yaml"));
    struct Count : sim::SensorSink {
      int images = 0;
      void OnCamera(int, const sim::CameraFrame&) override { ++images; }
    } count;
    const auto t0 = std::chrono::steady_clock::now();
    while (sim.time() < sim_seconds) sim.Step(&count);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out[std::string(name) + "_headless"] = {{"sim_seconds", sim.time()}, {"wall_seconds", wall},
                                            {"real_time_factor", sim.time() / wall}, {"images", count.images}};
  }
  // The whole simulator (no transport): ten robots, 320x240 cameras and 180-beam lasers at 10 Hz.
  {
    sim::World world = sim::LoadWorld(world_dir + "/ten_robots.yaml");
    sim::Simulator sim(world);
    struct Count : sim::SensorSink {
      int images = 0, scans = 0;
      void OnCamera(int, const sim::CameraFrame&) override { ++images; }
      void OnScan(int, const sim::Scan&) override { ++scans; }
    } count;
    const auto t0 = std::chrono::steady_clock::now();
    while (sim.time() < sim_seconds) {
      for (int r = 0; r < 10; ++r) sim.SetCmdVel(r, 0.2, 0.3);
      sim.Step(&count);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out["ten_robots_headless"] = {{"sim_seconds", sim.time()}, {"wall_seconds", wall},
                                  {"real_time_factor", sim.time() / wall},
                                  {"images", count.images}, {"scans", count.scans}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Accuracy and speed benchmarks of the simulator's camera and the fiducial EPS."};
  app.require_subcommand(1);
  std::string tag_map = std::string(IQ_SOURCE_DIR) + "/config/tags/default.yaml";
  std::string worlds = std::string(IQ_SOURCE_DIR) + "/config/worlds";
  std::string out_dir;
  int reps = 2, frames = 200;
  unsigned seed = 11;
  double noise = 2.0, sim_seconds = 20.0;
  auto* acc = app.add_subcommand("accuracy", "sweep a tag over ranges, bearings and facing angles");
  acc->add_option("--tag-map", tag_map, "tag map file");
  acc->add_option("--out-dir", out_dir, "write heat-map PNGs and a JSON summary here");
  acc->add_option("--reps", reps, "noisy renders per grid cell")->check(CLI::PositiveNumber);
  acc->add_option("--seed", seed, "pixel-noise seed");
  acc->add_option("--noise", noise, "pixel noise stddev (grey levels)");
  auto* speed = app.add_subcommand("speed", "time rendering and detection (one camera, the 180 degree rig) and the simulator");
  speed->add_option("--worlds", worlds, "folder with navigation_clusters.yaml, navigation_clusters_rig180.yaml and ten_robots.yaml");
  speed->add_option("--frames", frames, "frames to time")->check(CLI::PositiveNumber);
  speed->add_option("--sim-seconds", sim_seconds, "simulated seconds for the 10-robot run");
  std::string rig_world = std::string(IQ_SOURCE_DIR) + "/config/worlds/navigation_clusters_rig180.yaml";
  std::string rig_robot = "r1";
  auto* rig = app.add_subcommand(
      "rig", "sweep a tag facing the robot over bearings -100..100 deg at 1, 2, 3, 3.8 m through a robot's "
             "rig of cameras (or its one camera): where it is seen, blind bearings, overlaps");
  rig->add_option("--world", rig_world, "world with the robot")->capture_default_str();
  rig->add_option("--robot", rig_robot, "robot whose cameras to use")->capture_default_str();
  rig->add_option("--noise", noise, "pixel noise stddev (grey levels)")->capture_default_str();
  rig->add_option("--seed", seed, "pixel-noise seed");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*acc) return Accuracy(tag_map, out_dir, reps, seed, noise);
    if (*rig) return RigSweep(rig_world, rig_robot, noise, seed);
    return Speed(worlds, frames, sim_seconds);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
