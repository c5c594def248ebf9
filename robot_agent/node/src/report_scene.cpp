#include "report_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "iq/core/config.hpp"
#include "iq/sim/world.h"
#include "robot_config.hpp"

namespace iq::node {
namespace {

namespace fs = std::filesystem;

SceneBody FromStatic(const sim::StaticSpec& s, const std::string& kind) {
  SceneBody b;
  b.name = s.name;
  b.kind = kind;
  b.cylinder = s.shape == sim::Shape::kCylinder;
  b.x = s.pose.x;
  b.y = s.pose.y;
  b.yaw = s.pose.yaw;
  b.length = s.size[0];
  b.width = s.size[1];
  return b;
}

void AddWorld(const std::string& world_path, ReportScene* scene) {
  sim::World w;
  try {
    w = sim::LoadWorld(world_path);
  } catch (const sim::WorldError& e) {
    throw SceneError(std::string("world: ") + e.what());
  }
  scene->world_path = world_path;
  scene->world_name = w.name;
  for (const auto& s : w.statics) scene->bodies.push_back(FromStatic(s, s.kind));
  for (const auto& bx : w.boxes) {
    SceneBody b;
    b.name = bx.name;
    b.kind = "box";
    b.x = bx.pose.x;
    b.y = bx.pose.y;
    b.yaw = bx.pose.yaw;
    b.length = bx.size[0];
    b.width = bx.size[1];
    scene->bodies.push_back(b);
  }
  for (const auto& f : w.faults) {
    if (f.kind != sim::FaultSpec::Kind::kObstacleAppears || !f.obstacle) continue;
    SceneBody b = FromStatic(*f.obstacle, "appears");
    b.appears_at_s = f.time;
    scene->bodies.push_back(b);
  }
  for (const auto& r : w.robots) {
    SceneRobot& sr = scene->robots[r.id];
    sr.id = r.id;
    sr.size = {r.size[0], r.size[1]};
    sr.colour_rgb = r.color;
    for (const auto& c : r.Cameras()) {
      SceneCamera sc;
      sc.mount_x = c.mount.x;
      sc.mount_y = c.mount.y;
      sc.yaw = c.mount.yaw;
      sc.fov = c.fiducial_fov > 0 ? c.fiducial_fov : c.hfov;
      sc.range = c.fiducial_range;
      sr.cameras.push_back(sc);
    }
    if (!sr.cameras.empty()) sr.camera_source = world_path;
  }
}

}  // namespace

ReportScene LoadReportScene(const std::string& path) {
  ReportScene scene;
  scene.source = path;
  YAML::Node root;
  try {
    root = ReadYamlFile(path);
  } catch (const ConfigError& e) {
    throw SceneError(e.what());
  } catch (const YAML::Exception& e) {
    throw SceneError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw SceneError(path + ": neither a scenario nor a world (not a YAML mapping)");
  if (!root["world"]) {  // a world file itself
    if (!root["robots"] && !root["walls"] && !root["obstacles"]) {
      throw SceneError(path + ": neither a scenario (no 'world:') nor a world (no robots, walls or obstacles)");
    }
    AddWorld(path, &scene);
    return scene;
  }
  const fs::path base = fs::absolute(path).parent_path();
  std::string world;
  try {
    world = (base / root["world"].as<std::string>()).lexically_normal().string();
  } catch (const YAML::Exception&) {
    throw SceneError(Where(root["world"], path) + ": 'world' must be a file name");
  }
  if (!fs::exists(world)) throw SceneError(Where(root["world"], path) + ": no such world " + world);
  AddWorld(world, &scene);
  const YAML::Node robots = root["robots"];
  if (robots && !robots.IsSequence()) throw SceneError(Where(robots, path) + ": 'robots' must be a list");
  for (const auto& r : robots) {
    if (!r.IsMap() || !r["id"] || !r["config"]) throw SceneError(Where(r, path) + ": a robot needs id and config");
    std::string id, config;
    try {
      id = r["id"].as<std::string>();
      config = (base / r["config"].as<std::string>()).lexically_normal().string();
    } catch (const YAML::Exception&) {
      throw SceneError(Where(r, path) + ": a robot's id and config must be strings");
    }
    if (!fs::exists(config)) throw SceneError(Where(r["config"], path) + ": no such robot config " + config);
    RobotConfig rc;
    try {
      rc = LoadRobotConfig(config, id);
    } catch (const std::exception& e) {  // ConfigError, or YAML errors of included files
      throw SceneError("robot " + id + " of " + path + ": " + e.what());
    }
    SceneRobot& sr = scene.robots[id];
    sr.id = id;
    sr.cameras.clear();
    for (const auto& c : rc.fiducial_cameras) {
      SceneCamera sc;
      sc.mount_x = c.mount.x();
      sc.mount_y = c.mount.y();
      sc.yaw = c.yaw;
      sc.fov = c.fov;
      sc.range = rc.fiducial_range;
      sr.cameras.push_back(sc);
    }
    sr.camera_source = config;
    if (const YAML::Node t = r["task"]) {
      try {
        SceneTask st;
        st.task_id = t["id"].as<std::string>();
        st.robot = id;
        st.ms_class = t["ms_class"] ? t["ms_class"].as<std::string>() : std::string();
        if (const YAML::Node g = t["goal"]) {
          st.goal_x = g[0].as<double>();
          st.goal_y = g[1].as<double>();
          st.has_goal = true;
          if (const YAML::Node o = t["goal_offset"]) {
            st.goal_x += o[0].as<double>();
            st.goal_y += o[1].as<double>();
          }
        }
        scene.tasks.push_back(st);
      } catch (const YAML::Exception&) {
        throw SceneError(Where(t, path) + ": a task needs an id, and goal and goal_offset are [x, y]");
      }
    }
  }
  return scene;
}

}  // namespace iq::node
