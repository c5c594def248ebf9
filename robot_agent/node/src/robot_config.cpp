#include "robot_config.hpp"

#include "iq/exec/ms_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace iq::node {
namespace {

std::string Resolve(const std::string& base, const std::string& p) {
  return std::filesystem::path(p).is_absolute() ? p : (std::filesystem::path(base) / p).string();
}

double Num(const YAML::Node& n, const std::string& file, const std::string& what) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(Where(n, file) + ": " + what + " must be a number");
  }
}

Eigen::Vector3d Vec3(const YAML::Node& n, const std::string& file, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) throw ConfigError(Where(n, file) + ": " + what + " must be [x, y, z]");
  return {Num(n[0], file, what), Num(n[1], file, what), Num(n[2], file, what)};
}

constexpr double kDeg = M_PI / 180.0;

std::string Deg(double rad) {
  std::ostringstream os;
  os << rad / kDeg;
  return os.str();
}

/// hardware.camera.rig: the cameras, and the union of their views (it must be one sector
/// centred on the heading: that is the view the IQ measure models, Sec. 4.1.2).
double LoadRig(const YAML::Node& rig, const std::string& path, std::vector<FiducialCamera>* out) {
  if (!rig.IsSequence() || rig.size() == 0) {
    throw ConfigError(Where(rig, path) + ": hardware.camera.rig must be a non-empty list of cameras");
  }
  out->clear();
  for (size_t i = 0; i < rig.size(); ++i) {
    const YAML::Node& e = rig[i];
    const std::string what = "hardware.camera.rig[" + std::to_string(i) + "]";
    CheckKeys(e, {"mount", "yaw_deg", "fov_deg"}, path, what);
    FiducialCamera c;
    c.topic = "camera_" + std::to_string(i);
    if (e["mount"]) c.mount = Vec3(e["mount"], path, what + ".mount");
    if (e["yaw_deg"]) c.yaw = Num(e["yaw_deg"], path, what + ".yaw_deg") * kDeg;
    if (!e["fov_deg"]) throw ConfigError(Where(e, path) + ": " + what + " is missing 'fov_deg'");
    c.fov = Num(e["fov_deg"], path, what + ".fov_deg") * kDeg;
    if (!(c.fov > 0 && c.fov < 171 * kDeg)) {
      throw ConfigError(Where(e["fov_deg"], path) + ": " + what +
                        ".fov_deg must be in (0, 171) (one pinhole camera)");
    }
    if (!(std::abs(c.yaw) <= M_PI)) {
      throw ConfigError(Where(e["yaw_deg"], path) + ": " + what + ".yaw_deg must be in [-180, 180]");
    }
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
      throw ConfigError(Where(rig[i], path) + ": hardware.camera.rig leaves a gap from " + Deg(hi) +
                        " to " + Deg(right) + " deg: the cameras must cover one sector");
    }
    hi = std::max(hi, (*out)[i].yaw + (*out)[i].fov / 2);
  }
  if (hi - lo > 2 * M_PI + 1e-9) {
    throw ConfigError(Where(rig, path) + ": hardware.camera.rig covers more than 360 deg");
  }
  if (std::abs((lo + hi) / 2) > 0.5 * kDeg) {
    throw ConfigError(Where(rig, path) + ": hardware.camera.rig covers " + Deg(lo) + " to " + Deg(hi) +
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
  const YAML::Node root = ReadYamlFile(path);
  CheckKeys(root, {"types", "costs", "objects", "tag_map", "markers", "robot", "hardware", "agent",
                   "execution", "reasoning"},
            path, "robot config");
  for (const char* k : {"types", "tag_map", "markers", "robot"}) {
    if (!root[k]) throw ConfigError(path + ": missing '" + k + "'");
  }
  const std::string types_path = Resolve(base, root["types"].as<std::string>());
  c.types = LoadTypes(ReadYamlFile(types_path), types_path);
  c.costs = LoadCosts(root["costs"], path);
  if (root["objects"]) {
    c.entities.objects.clear();
    for (const auto& o : root["objects"]) c.entities.objects.insert(o.as<std::string>());
  }
  try {
    c.tag_map = perception::LoadTagMap(Resolve(base, root["tag_map"].as<std::string>()));
  } catch (const perception::TagMapError& e) {
    throw ConfigError(e.what());
  }
  c.markers = exec::LoadMarkers(Resolve(base, root["markers"].as<std::string>()));
  c.robot = LoadRobot(root["robot"], c.types, path, base);
  // Every MS class the robot has must have a controller to execute it with (MsRegistry).
  if (const auto& classes = root["robot"]["ms_classes"]) {
    for (const auto& cls : classes) {
      const std::string name = cls["name"] ? cls["name"].as<std::string>() : "";
      if (exec::MsRegistry::Default().Find(name)) continue;
      std::string names;
      for (const auto& n : exec::MsRegistry::Default().Names()) names += (names.empty() ? "" : ", ") + n;
      throw ConfigError(Where(cls, path) + ": MS class '" + name + "' has no registered controller (registered: " +
                        names + ")");
    }
  }
  if (!id.empty()) c.robot.id = id;
  bool has_fiducial = false;
  for (const auto& s : c.robot.sensors) has_fiducial |= s.name == "fiducial";
  if (const auto& h = root["hardware"]) {
    CheckKeys(h, {"camera", "laser"}, path, "hardware");
    if (const auto& cam = h["camera"]) {
      CheckKeys(cam, {"mount", "range", "fov_deg", "rig"}, path, "hardware.camera");
      if (cam["mount"]) c.fiducial_cameras[0].mount = Vec3(cam["mount"], path, "camera mount");
      if (cam["range"]) c.fiducial_range = Num(cam["range"], path, "camera range");
      if (cam["fov_deg"]) c.fiducial_fov = Num(cam["fov_deg"], path, "fov_deg") * kDeg;
      if (!(c.fiducial_range > 0) || !(c.fiducial_fov > 0 && c.fiducial_fov <= 2 * M_PI)) {
        throw ConfigError(Where(cam, path) + ": camera range must be > 0 and fov_deg in (0, 360]");
      }
      c.fiducial_cameras[0].fov = c.fiducial_fov;
      if (const auto& rig = cam["rig"]) {
        if (cam["mount"]) {
          throw ConfigError(Where(cam["mount"], path) +
                            ": hardware.camera has a 'rig': each camera of it has its own 'mount'");
        }
        const double view = LoadRig(rig, path, &c.fiducial_cameras);
        if (cam["fov_deg"] && std::abs(c.fiducial_fov - view) > 1e-6 * kDeg) {
          throw ConfigError(Where(cam["fov_deg"], path) + ": hardware.camera.fov_deg " + Deg(c.fiducial_fov) +
                            " is not the union of the rig's cameras (" + Deg(view) + " deg)");
        }
        c.fiducial_fov = view;
      }
    }
    if (const auto& l = h["laser"]) {
      CheckKeys(l, {"mount", "max_range"}, path, "hardware.laser");
      if (l["mount"]) c.laser_mount = Vec3(l["mount"], path, "laser mount");
      if (l["max_range"]) c.laser_max_range = Num(l["max_range"], path, "max_range");
    }
  }
  (void)has_fiducial;
  c.agent.robot_id = c.robot.id;
  if (const auto& a = root["agent"]) {
    CheckKeys(a, {"t_g", "t_c", "search_time_s", "request_expiry_s", "resend_initial_s",
                  "resend_max_s", "info_ttl_s", "heartbeat_period_s", "helper_timeout_s",
                  "communication_scale", "provide_period_s", "provision_hold_s"},
              path, "agent");
    auto get = [&](const char* k, double& v) {
      if (a[k]) v = Num(a[k], path, k);
    };
    get("t_g", c.agent.t_g);
    get("t_c", c.agent.t_c);
    get("search_time_s", c.agent.search_time_s);
    get("request_expiry_s", c.agent.request_expiry_s);
    get("resend_initial_s", c.agent.resend_initial_s);
    get("resend_max_s", c.agent.resend_max_s);
    get("info_ttl_s", c.agent.info_ttl_s);
    get("heartbeat_period_s", c.agent.heartbeat_period_s);
    get("helper_timeout_s", c.agent.helper_timeout_s);
    get("communication_scale", c.agent.communication_scale);
    get("provide_period_s", c.agent.provide_period_s);
    get("provision_hold_s", c.agent.provision_hold_s);
  }
  auto& e = c.execution;
  if (const auto& x = root["execution"]) {
    CheckKeys(x, {"rho1", "rho2", "v_max", "omega_max", "goal_tolerance", "uncertainty_samples",
                  "seed", "relax_cooldown_s", "avoid_radius", "helper_v_max", "quality_filter_s",
                  "relax_persist_s", "restart_after_s", "formation_gain", "keep_view_quality", "follow_min_range",
                  "max_same_coalition", "progress_m"},
              path, "execution");
    if (x["rho1"]) e.rho1 = Num(x["rho1"], path, "rho1");
    if (x["rho2"]) e.rho2 = Num(x["rho2"], path, "rho2");
    if (!(e.rho2 >= 0 && e.rho2 < e.rho1 && e.rho1 <= 1)) {
      throw ConfigError(Where(x, path) + ": need 0 <= rho2 < rho1 <= 1");
    }
    if (x["v_max"]) e.schemas.v_max = Num(x["v_max"], path, "v_max");
    if (x["omega_max"]) e.schemas.omega_max = Num(x["omega_max"], path, "omega_max");
    if (x["avoid_radius"]) e.schemas.avoid_radius = Num(x["avoid_radius"], path, "avoid_radius");
    if (x["formation_gain"]) e.schemas.formation_gain = Num(x["formation_gain"], path, "formation_gain");
    if (x["goal_tolerance"]) c.goal_tolerance = Num(x["goal_tolerance"], path, "goal_tolerance");
    if (x["uncertainty_samples"]) e.uncertainty_samples = x["uncertainty_samples"].as<int>();
    if (x["seed"]) e.seed = x["seed"].as<uint64_t>();
    if (x["helper_v_max"]) c.helper_v_max = Num(x["helper_v_max"], path, "helper_v_max");
    if (x["quality_filter_s"]) c.quality_filter_s = Num(x["quality_filter_s"], path, "quality_filter_s");
    if (x["relax_persist_s"]) e.relax_persist_s = Num(x["relax_persist_s"], path, "relax_persist_s");
    if (x["restart_after_s"]) e.restart_after_s = Num(x["restart_after_s"], path, "restart_after_s");
    if (x["follow_min_range"]) {
      e.follow_min_range = Num(x["follow_min_range"], path, "follow_min_range");
      if (!(e.follow_min_range >= 0)) throw ConfigError(Where(x["follow_min_range"], path) + ": follow_min_range must be >= 0");
    }
    if (x["keep_view_quality"]) {
      e.keep_view_quality = Num(x["keep_view_quality"], path, "keep_view_quality");
      if (!(e.keep_view_quality >= 0 && e.keep_view_quality <= 1))
        throw ConfigError(Where(x["keep_view_quality"], path) + ": keep_view_quality must be in [0, 1]");
    }
    if (e.uncertainty_samples < 1 || e.uncertainty_samples > 1000)
      throw ConfigError(Where(x, path) + ": uncertainty_samples must be in [1, 1000]");
    if (x["max_same_coalition"]) {
      e.max_same_coalition = x["max_same_coalition"].as<int>();
      if (e.max_same_coalition < 1 || e.max_same_coalition > 100)
        throw ConfigError(Where(x["max_same_coalition"], path) + ": max_same_coalition must be in [1, 100]");
    }
    if (x["progress_m"]) {
      e.progress_m = Num(x["progress_m"], path, "progress_m");
      if (!(e.progress_m >= 0)) throw ConfigError(Where(x["progress_m"], path) + ": progress_m must be >= 0");
    }
    if (x["relax_cooldown_s"]) e.relax_cooldown_s = Num(x["relax_cooldown_s"], path, "relax_cooldown_s");
  }
  e.fiducial.max_range = c.fiducial_range;
  e.fiducial.max_angle = c.fiducial_fov / 2;
  return c;
}

}  // namespace iq::node
