#include "robot_config.hpp"

#include "iq/exec/ms_registry.hpp"
#include "iq/yaml/reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace iq::node {
namespace {

using yaml::Range;

Eigen::Vector3d Vec3(const yaml::Node& n) {
  const auto v = n.Numbers<3>("[x, y, z]");
  return {v[0], v[1], v[2]};
}

constexpr double kDeg = M_PI / 180.0;

std::string Deg(double rad) {
  std::ostringstream os;
  os << rad / kDeg;
  return os.str();
}

/// hardware.camera.rig: the cameras, and the union of their views (it must be one sector
/// centred on the heading: that is the view the IQ measure models, Sec. 4.1.2).
double LoadRig(const yaml::Node& rig, std::vector<FiducialCamera>* out) {
  if (!rig.IsSequence() || rig.size() == 0) rig.Fail("hardware.camera.rig must be a non-empty list of cameras");
  out->clear();
  for (size_t i = 0; i < rig.size(); ++i) {
    const yaml::Node e = rig[i];
    e.CheckKeys({"mount", "yaw_deg", "fov_deg"});
    FiducialCamera c;
    c.topic = "camera_" + std::to_string(i);
    if (e.Has("mount")) c.mount = Vec3(e["mount"]);
    c.yaw = e.Get<double>("yaw_deg", 0.0, Range::Closed(-180, 180)) * kDeg;
    c.fov = e.Get<double>("fov_deg", Range::Open(0, 171)) * kDeg;  // one pinhole camera
    out->push_back(c);
  }
  // Union of the sectors [yaw - fov/2, yaw + fov/2], in order of their right edges.
  std::vector<std::pair<double, size_t>> order;
  for (size_t i = 0; i < out->size(); ++i) order.push_back({(*out)[i].yaw - (*out)[i].fov / 2, i});
  std::sort(order.begin(), order.end());
  const double lo = order.front().first;
  double hi = lo;
  for (const auto& [right, i] : order) {
    constexpr double kSlack = 1e-9;
    if (right > hi + kSlack) {
      rig[i].Fail("hardware.camera.rig leaves a gap from " + Deg(hi) + " to " + Deg(right) +
                  " deg: the cameras must cover one sector");
    }
    hi = std::max(hi, (*out)[i].yaw + (*out)[i].fov / 2);
  }
  if (hi - lo > 2 * M_PI + 1e-9) {
    rig.Fail("hardware.camera.rig covers more than 360 deg");
  }
  if (std::abs((lo + hi) / 2) > 0.5 * kDeg) {
    rig.Fail("hardware.camera.rig covers " + Deg(lo) + " to " + Deg(hi) +
             " deg, not centred on the heading (the IQ measure models one sector centred on it)");
  }
  return hi - lo;
}

}  // namespace

Eigen::Isometry3d FiducialCamera::InBase() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = mount;
  return t;
}

RobotConfig LoadRobotConfig(const std::string& path, const std::string& id) {
  RobotConfig c;
  c.file = path;
  const std::string base = std::filesystem::path(path).parent_path().string();
  const yaml::Node root = yaml::LoadFile(path);
  root.CheckKeys({"types", "costs", "objects", "tag_map", "markers", "robot", "hardware", "agent", "execution",
                  "reasoning", "auth"},
                 "robot config");
  for (const char* k : {"types", "tag_map", "markers", "robot"}) root.Required(k);
  c.types = LoadTypes(yaml::LoadFile(ResolvePath(base, root.Get<std::string>("types"))));
  c.costs = LoadCosts(root["costs"]);
  LoadObjects(root["objects"], &c.entities);
  c.tag_map = perception::LoadTagMap(ResolvePath(base, root.Get<std::string>("tag_map")));
  c.markers = exec::LoadMarkers(ResolvePath(base, root.Get<std::string>("markers")));
  c.robot = LoadRobot(root["robot"], c.types, base);
  // Every MS class the robot has must have a controller to execute it with (MsRegistry).
  for (const auto& cls : root["robot"]["ms_classes"].Items()) {
    const std::string name = cls.Get<std::string>("name", "");
    if (exec::MsRegistry::Default().Find(name)) continue;
    std::string names;
    for (const auto& n : exec::MsRegistry::Default().Names()) names += (names.empty() ? "" : ", ") + n;
    cls.Fail("MS class '" + name + "' has no registered controller (registered: " + names + ")");
  }
  if (!id.empty()) c.robot.id = id;
  if (const auto h = root["hardware"]) {
    h.CheckKeys({"camera", "laser"});
    if (const auto cam = h["camera"]) {
      cam.CheckKeys({"mount", "range", "fov_deg", "rig"});
      if (cam.Has("mount")) c.fiducial_cameras[0].mount = Vec3(cam["mount"]);
      cam.Read("range", &c.fiducial_range, Range::Positive());
      if (cam.Has("fov_deg")) c.fiducial_fov = cam["fov_deg"].As<double>(Range::LeftOpen(0, 360)) * kDeg;
      c.fiducial_cameras[0].fov = c.fiducial_fov;
      if (const auto rig = cam["rig"]) {
        if (cam.Has("mount")) cam["mount"].Fail("hardware.camera has a 'rig': each camera of it has its own 'mount'");
        const double view = LoadRig(rig, &c.fiducial_cameras);
        if (cam.Has("fov_deg") && std::abs(c.fiducial_fov - view) > 1e-6 * kDeg) {
          cam["fov_deg"].Fail("hardware.camera.fov_deg " + Deg(c.fiducial_fov) +
                              " is not the union of the rig's cameras (" + Deg(view) + " deg)");
        }
        c.fiducial_fov = view;
      }
    }
    if (const auto l = h["laser"]) {
      l.CheckKeys({"mount", "max_range"});
      if (l.Has("mount")) c.laser_mount = Vec3(l["mount"]);
      l.Read("max_range", &c.laser_max_range, Range::Positive());
    }
  }
  c.agent.robot_id = c.robot.id;
  if (const auto a = root["agent"]) {
    a.CheckKeys({"t_g", "t_c", "search_time_s", "request_expiry_s", "resend_initial_s", "resend_max_s",
                 "info_ttl_s", "heartbeat_period_s", "helper_timeout_s", "communication_scale",
                 "provide_period_s", "temporary_provide_period_s", "unsolved_period_s", "reevaluate_period_s", "provision_hold_s", "predict_horizon_s", "predict_window_s"});
    const auto time = Range::NonNegative();
    a.Read("t_g", &c.agent.t_g, time);
    a.Read("t_c", &c.agent.t_c, time);
    a.Read("search_time_s", &c.agent.search_time_s, time);
    a.Read("request_expiry_s", &c.agent.request_expiry_s, time);
    a.Read("resend_initial_s", &c.agent.resend_initial_s, Range::Positive());
    a.Read("resend_max_s", &c.agent.resend_max_s, Range::Positive());
    a.Read("info_ttl_s", &c.agent.info_ttl_s, time);
    a.Read("heartbeat_period_s", &c.agent.heartbeat_period_s, Range::Positive());
    a.Read("helper_timeout_s", &c.agent.helper_timeout_s, Range::Positive());
    a.Read("communication_scale", &c.agent.communication_scale, Range::Closed(0, 1));
    a.Read("provide_period_s", &c.agent.provide_period_s, Range::Positive());
    a.Read("unsolved_period_s", &c.agent.unsolved_period_s, Range::Closed(0, 10));
    a.Read("temporary_provide_period_s", &c.agent.temporary_provide_period_s, Range::Closed(0, 2));
    if ((a.Has("temporary_provide_period_s") || a.Has("info_ttl_s")) &&
        c.agent.temporary_provide_period_s >= c.agent.info_ttl_s)
    {
      char ttl[32];
      std::snprintf(ttl, sizeof ttl, "%g", c.agent.info_ttl_s);
      a.Fail(std::string("temporary_provide_period_s must be below info_ttl_s (") + ttl +
             " s): a temporary answer would lapse at its requester between two sends");
    }
    a.Read("reevaluate_period_s", &c.agent.reevaluate_period_s, Range::Closed(0, 10));
    a.Read("provision_hold_s", &c.agent.provision_hold_s, time);
    a.Read("predict_horizon_s", &c.agent.predict_horizon_s, Range::Closed(0, 2));
    a.Read("predict_window_s", &c.agent.predict_window_s, Range::Closed(0.05, 5));
  }
  auto& e = c.execution;
  if (const auto x = root["execution"]) {
    x.CheckKeys({"rho1", "rho2", "v_max", "omega_max", "goal_tolerance", "uncertainty_samples", "seed",
                 "relax_cooldown_s", "avoid_radius", "helper_v_max", "quality_filter_s", "relax_persist_s",
                 "restart_after_s", "formation_gain", "keep_view_quality", "follow_min_range",
                 "helper_place_margin",
                 "max_same_coalition", "progress_m", "look_back_s", "keep_own_views", "reverse_radius",
                 "reverse_speed_fraction"});
    x.Read("rho1", &e.rho1, Range::Closed(0, 1));
    x.Read("rho2", &e.rho2, Range::Closed(0, 1));
    if (!(e.rho2 < e.rho1)) x.Fail("need 0 <= rho2 < rho1 <= 1");
    x.Read("v_max", &e.schemas.v_max, Range::Positive());
    x.Read("omega_max", &e.schemas.omega_max, Range::Positive());
    x.Read("avoid_radius", &e.schemas.avoid_radius, Range::NonNegative());
    x.Read("formation_gain", &e.schemas.formation_gain, Range::Positive());
    x.Read("reverse_radius", &e.schemas.reverse_radius, Range::NonNegative());
    x.Read("reverse_speed_fraction", &e.schemas.reverse_speed_fraction, Range::Closed(0, 1));
    x.Read("goal_tolerance", &c.goal_tolerance, Range::Positive());
    x.Read("uncertainty_samples", &e.uncertainty_samples, Range::Closed(1, 1000));
    x.Read("seed", &e.seed);
    x.Read("helper_v_max", &c.helper_v_max, Range::Positive());
    x.Read("quality_filter_s", &c.quality_filter_s, Range::NonNegative());
    x.Read("relax_persist_s", &e.relax_persist_s, Range::NonNegative());
    x.Read("restart_after_s", &e.restart_after_s, Range::NonNegative());
    x.Read("follow_min_range", &e.follow_min_range, Range::NonNegative());
    x.Read("helper_place_margin", &e.helper_place_margin, Range::NonNegative());
    x.Read("keep_view_quality", &e.keep_view_quality, Range::Closed(0, 1));
    x.Read("max_same_coalition", &e.max_same_coalition, Range::Closed(1, 100));
    x.Read("progress_m", &e.progress_m, Range::NonNegative());
    x.Read("look_back_s", &e.look_back_s, Range::NonNegative());
    x.Read("keep_own_views", &e.keep_own_views);
    x.Read("relax_cooldown_s", &e.relax_cooldown_s, Range::NonNegative());
  }
  e.fiducial.max_range = c.fiducial_range;
  e.fiducial.max_angle = c.fiducial_fov / 2;
  if (const auto a = root["auth"]) {
    a.CheckKeys({"key", "window_s"}, "auth");
    const auto k = a.Required("key");
    c.auth_key_file = ResolvePath(base, k.As<std::string>());
    try {
      c.auth_key = net::LoadAuthKey(c.auth_key_file);
    } catch (const std::runtime_error& err) {
      k.Fail(std::string("auth.key: ") + err.what());
    }
    a.Read("window_s", &c.auth_window_s, Range::Positive());
  }
  return c;
}

}  // namespace iq::node
