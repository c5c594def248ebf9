// perception_probe: load a world, render one camera frame and cast one scan for one robot, run
// the fiducial and laser EPSs on them, and print each detection next to ground truth.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "iq/perception/fiducial_eps.h"
#include "iq/perception/laser_eps.h"
#include "iq/sim/simulator.h"

using namespace iq;

namespace {
double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Render one camera frame and one laser scan of a robot in a world, run the fiducial EPS "
      "(AprilTag) and the laser EPS (PCL clusters, k-means samples), and compare with ground "
      "truth."};
  std::string world_path, robot_id, save_image;
  bool json = false;
  double settle = 0.2;
  int camera = 0;
  app.add_option("--world", world_path, "world YAML file")->required();
  app.add_option("--robot", robot_id, "robot id")->required();
  app.add_flag("--json", json, "print JSON instead of a table");
  app.add_option("--camera", camera, "which camera of a robot with a rig (sensors.cameras), from 0")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--save-image", save_image, "write the rendered frame as PNG");
  app.add_option("--settle", settle, "simulated seconds to step before sensing (bodies settle)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  sim::World world;
  try {
    world = sim::LoadWorld(world_path);
  } catch (const sim::WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const sim::RobotSpec* spec = world.FindRobot(robot_id);
  if (!spec) {
    std::cerr << world_path << ": no robot '" << robot_id << "'\n";
    return 2;
  }
  const auto cameras = spec->Cameras();
  if (!cameras.empty() && camera >= static_cast<int>(cameras.size())) {
    std::cerr << world_path << ": robot '" << robot_id << "' has " << cameras.size()
              << " camera(s), no camera " << camera << "\n";
    return 2;
  }
  sim::Simulator sim(world);
  const int r = sim.RobotIndex(robot_id);
  while (sim.time() < settle) sim.Step(nullptr);
  const auto truth = sim.GroundTruth();
  const Eigen::Isometry3d base = sim.physics().RobotPose(r);

  nlohmann::json out;
  out["world"] = world.name;
  out["robot"] = robot_id;
  out["fiducials"] = nlohmann::json::array();
  out["clusters"] = nlohmann::json::array();

  if (!cameras.empty()) {
    const sim::CameraSpec& cam = cameras[camera];
    const auto t0 = std::chrono::steady_clock::now();
    const sim::CameraFrame frame = sim.RenderCamera(r, camera);
    const auto t1 = std::chrono::steady_clock::now();
    perception::FiducialConfig cfg;
    cfg.max_range = cam.fiducial_range;
    cfg.fov = cam.fiducial_fov;
    cfg.camera_in_base = sim::Simulator::MountTransform(cam.mount);
    perception::FiducialEps eps(world.tag_map, cfg);
    const auto gray = frame.image.ToGray();
    const auto t2 = std::chrono::steady_clock::now();
    const auto dets = eps.Detect({frame.image.width, frame.image.height, frame.image.width, gray.data()},
                                 {frame.model.width, frame.model.height, frame.model.fx,
                                  frame.model.fy, frame.model.cx, frame.model.cy});
    const auto t3 = std::chrono::steady_clock::now();
    out["render_ms"] = Ms(t1 - t0);
    out["detect_ms"] = Ms(t3 - t2);
    out["image"] = {{"width", frame.image.width}, {"height", frame.image.height}, {"camera", camera}};
    for (const auto& d : dets) {
      nlohmann::json j{{"entity", d.entity},
                       {"tag_id", d.tag_id},
                       {"range", d.range},
                       {"bearing", d.bearing},
                       {"decision_margin", d.decision_margin}};
      if (const auto tp = sim.TagPose(d.tag_id)) {
        const Eigen::Vector3d p = base.inverse() * tp->translation();
        j["true_range"] = std::hypot(p.x(), p.y());
        j["true_bearing"] = std::atan2(p.y(), p.x());
      }
      out["fiducials"].push_back(j);
    }
    if (!save_image.empty() && !sim::WritePng(frame.image, save_image)) {
      std::cerr << "cannot write " << save_image << "\n";
      return 1;
    }
  }
  if (spec->laser) {
    const auto t0 = std::chrono::steady_clock::now();
    const sim::Scan scan = sim.CastLaser(r);
    const auto t1 = std::chrono::steady_clock::now();
    perception::LaserEpsConfig lcfg;
    lcfg.seed = world.seed;
    const perception::LaserEps eps(lcfg);
    const auto result = eps.Process(sim::ScanToPoints(scan));
    const auto t2 = std::chrono::steady_clock::now();
    out["laser_ms"] = Ms(t1 - t0);
    out["cluster_ms"] = Ms(t2 - t1);
    const Eigen::Isometry3d laser = sim.LaserPose(r);
    const Eigen::Isometry3d laser_in_base = sim::Simulator::MountTransform(spec->laser->mount);
    for (const auto& c : result.clusters) {
      const Eigen::Vector3d in_base = laser_in_base * Eigen::Vector3d(c.centroid.x(), c.centroid.y(), 0);
      const Eigen::Vector3d in_map = laser * Eigen::Vector3d(c.centroid.x(), c.centroid.y(), 0);
      nlohmann::json j{{"centroid", {in_base.x(), in_base.y()}},
                       {"size", {c.extent.x(), c.extent.y()}},
                       {"points", c.num_points},
                       {"robot_candidate", c.robot_candidate}};
      const std::string match = sim::NearestBody(truth, in_map.head<2>(), 0.25, robot_id);
      j["true_entity"] = match.empty() ? nlohmann::json(nullptr) : nlohmann::json(match);
      out["clusters"].push_back(j);
    }
    out["environment_samples"] = nlohmann::json::array();
    for (const auto& s : result.samples) {
      const Eigen::Vector3d in_base = laser_in_base * Eigen::Vector3d(s.position.x(), s.position.y(), 0);
      out["environment_samples"].push_back({{"position", {in_base.x(), in_base.y()}}, {"weight", s.weight}});
    }
  }

  if (json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("world %s, robot %s (frame base_link; range m, bearing deg)\n", world.name.c_str(),
              robot_id.c_str());
  if (out.contains("render_ms")) {
    std::printf("camera %dx%d: render %.2f ms, detect %.2f ms\n", int(out["image"]["width"]),
                int(out["image"]["height"]), double(out["render_ms"]), double(out["detect_ms"]));
  }
  std::printf("%-10s %6s %8s %8s %10s %10s %8s\n", "entity", "tag", "range", "bearing",
              "true_rng", "true_brg", "margin");
  for (const auto& f : out["fiducials"]) {
    std::printf("%-10s %6d %8.3f %8.2f %10.3f %10.2f %8.1f\n",
                f["entity"].get<std::string>().c_str(), int(f["tag_id"]), double(f["range"]),
                double(f["bearing"]) * 180 / M_PI, f.value("true_range", NAN),
                f.value("true_bearing", NAN) * 180 / M_PI, double(f["decision_margin"]));
  }
  std::printf("%-22s %-14s %6s %6s %-12s\n", "cluster centroid", "size", "points", "robot?",
              "true entity");
  for (const auto& c : out["clusters"]) {
    std::printf("(%7.3f, %7.3f)     %5.2f x %4.2f  %6d %6s %-12s\n", double(c["centroid"][0]),
                double(c["centroid"][1]), double(c["size"][0]), double(c["size"][1]),
                int(c["points"]), c["robot_candidate"].get<bool>() ? "yes" : "no",
                c["true_entity"].is_null() ? "-" : c["true_entity"].get<std::string>().c_str());
  }
  if (out.contains("environment_samples")) {
    std::printf("%zu environment samples (k-means)\n", out["environment_samples"].size());
  }
  return 0;
}
