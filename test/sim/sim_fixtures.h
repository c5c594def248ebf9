// Worlds built in code for the unit tests, with geometry known exactly.
#pragma once

#include <string>
#include <vector>

#include "iq/sim/world.h"

namespace iq::sim::testing {

/// An empty world with the default tag map and no robots.
inline World EmptyWorld() {
  World w;
  w.name = "test";
  w.tag_map_path = std::string(IQ_WORLDS_DIR) + "/../tags/default.yaml";
  w.tag_map = perception::LoadTagMap(w.tag_map_path);
  w.seed = 3;
  return w;
}

/// Robot r<k> at a pose with the four tags of the default map, a 640x480 60-degree camera and
/// a 180-beam laser.
inline RobotSpec TestRobot(int k, double x, double y, double yaw) {
  RobotSpec r;
  r.id = "r" + std::to_string(k);
  r.pose = {x, y, yaw};
  r.size = {0.44, 0.38, 0.35};
  r.mass = 12;
  r.drive.max_force = 120;
  r.drive.max_linear = 0.6;
  const int b = 4 * (k - 1);
  r.tags = {{b, Face::kFront}, {b + 1, Face::kBack}, {b + 2, Face::kLeft}, {b + 3, Face::kRight}};
  CameraSpec c;
  c.width = 640;
  c.height = 480;
  c.hfov = 60 * M_PI / 180;
  c.rate = 10;
  c.mount = {0.2, 0.0, 0.3, 0.0};
  c.fiducial_range = 4.0;
  c.fiducial_fov = c.hfov;
  r.camera = c;
  LaserSpec l;
  l.fov = M_PI;
  l.beams = 181;
  l.range_max = 8.0;
  l.rate = 10;
  l.mount = {0.15, 0.0, 0.12, 0.0};
  r.laser = l;
  r.bumper = BumperSpec{};
  return r;
}

/// Robot r<k> like TestRobot, but its fiducial sensor is a rig (`cameras:`): one 320x240
/// camera of `hfov` per entry of `yaws` (radians, the camera's heading on the robot), all at the
/// single camera's mount point, fiducial range 4 m.
inline RobotSpec RigRobot(int k, double x, double y, double yaw, double hfov,
                          const std::vector<double>& yaws) {
  RobotSpec r = TestRobot(k, x, y, yaw);
  CameraSpec c = *r.camera;
  r.camera.reset();
  c.width = 320;
  c.height = 240;
  c.hfov = hfov;
  c.fiducial_fov = hfov;
  for (const double a : yaws) {
    c.mount.yaw = a;
    r.cameras.push_back(c);
  }
  return r;
}

/// A static box.
inline StaticSpec StaticBox(const std::string& name, double x, double y, double yaw, double l,
                            double w, double h) {
  StaticSpec s;
  s.name = name;
  s.kind = "obstacle";
  s.shape = Shape::kBox;
  s.pose = {x, y, yaw};
  s.size = {l, w, h};
  return s;
}

/// A pushable box box<k> with its tags.
inline BoxSpec Box(int k, double x, double y, double mass, double friction) {
  BoxSpec b;
  b.name = "box" + std::to_string(k);
  b.pose = {x, y, 0};
  b.size = {0.5, 0.5, 0.4};
  b.mass = mass;
  b.friction = friction;
  const int t = 100 + 4 * (k - 1);
  b.tags = {{t, Face::kFront}, {t + 1, Face::kBack}, {t + 2, Face::kLeft}, {t + 3, Face::kRight}};
  return b;
}

}  // namespace iq::sim::testing
