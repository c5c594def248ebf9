#include "report_scene.hpp"

#include <filesystem>

#include "iq/core/config.hpp"
#include "iq/sim/world.h"
#include "robot_config.hpp"
#include "iq/yaml/reader.hpp"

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
  try {
    const yaml::Node root = yaml::LoadFile(path);
    if (!root.IsMap()) root.Fail("neither a scenario nor a world (not a YAML mapping)");
    if (!root.Has("world")) {  // a world file itself
      if (!root.Has("robots") && !root.Has("walls") && !root.Has("obstacles")) {
        root.Fail("neither a scenario (no 'world:') nor a world (no robots, walls or obstacles)");
      }
      AddWorld(path, &scene);
      return scene;
    }
    // Only what the picture needs; iq_run --check validates the whole scenario.
    const fs::path base = fs::absolute(path).parent_path();
    const std::string world = (base / root.Get<std::string>("world")).lexically_normal().string();
    if (!fs::exists(world)) root["world"].Fail("no such world " + world);
    AddWorld(world, &scene);
    for (const auto& r : root["robots"].Items()) {
      r.ExpectMap();
      const std::string id = r.Get<std::string>("id");
      const std::string config = (base / r.Get<std::string>("config")).lexically_normal().string();
      if (!fs::exists(config)) r["config"].Fail("no such robot config " + config);
      RobotConfig rc;
      try {
        rc = LoadRobotConfig(config, id);
      } catch (const std::exception& e) {  // ConfigError, of the config or the files it names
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
      if (const yaml::Node t = r["task"]) {
        SceneTask st;
        st.task_id = t.Get<std::string>("id");
        st.robot = id;
        st.ms_class = t.Get<std::string>("ms_class", "");
        if (const yaml::Node g = t["goal"]) {
          const auto goal = g.Numbers<2>("[x, y]");
          st.goal_x = goal[0];
          st.goal_y = goal[1];
          st.has_goal = true;
          if (const yaml::Node o = t["goal_offset"]) {
            const auto offset = o.Numbers<2>("[x, y]");
            st.goal_x += offset[0];
            st.goal_y += offset[1];
          }
        }
        scene.tasks.push_back(st);
      }
    }
  } catch (const yaml::Error& e) {
    throw SceneError(e.what());
  }
  return scene;
}

}  // namespace iq::node
