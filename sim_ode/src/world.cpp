#include "iq/sim/world.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace iq::sim {

const char* FaceName(Face face) {
  switch (face) {
    case Face::kFront: return "front";
    case Face::kBack: return "back";
    case Face::kLeft: return "left";
    case Face::kRight: return "right";
  }
  return "?";
}

const RobotSpec* World::FindRobot(const std::string& id) const {
  for (const auto& r : robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

std::vector<CameraSpec> RobotSpec::Cameras() const {
  if (camera) return {*camera};
  return cameras;
}

std::string RobotSpec::CameraName(int i) const {
  return camera ? "camera" : "camera_" + std::to_string(i);
}

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr size_t kMaxRigCameras = 8;

/// Parsing context: the file name for messages.
class Parser {
 public:
  explicit Parser(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    Fail(node.Mark().line + 1, what);
  }
  [[noreturn]] void Fail(int line, const std::string& what) const {
    std::ostringstream os;
    os << path_ << ":" << line << ": " << what;
    throw WorldError(os.str());
  }

  static int Line(const YAML::Node& node) { return node.Mark().line + 1; }

  void CheckKeys(const YAML::Node& map, const std::set<std::string>& allowed,
                 const std::string& where) const {
    if (!map.IsMap()) Fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      const auto key = kv.first.as<std::string>();
      if (!allowed.count(key)) Fail(kv.first, "unknown key '" + key + "' in " + where);
    }
  }

  template <typename T>
  T Get(const YAML::Node& map, const std::string& key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) Fail(map, where + " is missing '" + key + "'");
    return As<T>(n, where + "." + key);
  }

  template <typename T>
  T GetOr(const YAML::Node& map, const std::string& key, T fallback,
          const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    return As<T>(n, where + "." + key);
  }

  template <typename T>
  T As(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, "bad value for " + what);
    }
  }

  double Positive(const YAML::Node& map, const std::string& key, const std::string& where) const {
    const double v = Get<double>(map, key, where);
    if (!(v > 0.0) || !std::isfinite(v)) Fail(map[key], where + "." + key + " must be positive");
    return v;
  }

  double PositiveOr(const YAML::Node& map, const std::string& key, double fallback,
                    const std::string& where) const {
    if (!map[key]) return fallback;
    return Positive(map, key, where);
  }

  double NonNegativeOr(const YAML::Node& map, const std::string& key, double fallback,
                       const std::string& where) const {
    const double v = GetOr<double>(map, key, fallback, where);
    if (!(v >= 0.0) || !std::isfinite(v)) Fail(map[key], where + "." + key + " must be >= 0");
    return v;
  }

  std::array<double, 3> Size3(const YAML::Node& map, const std::string& where) const {
    const YAML::Node n = map["size"];
    if (!n) Fail(map, where + " is missing 'size'");
    if (!n.IsSequence() || n.size() != 3) Fail(n, where + ".size must be [length, width, height]");
    std::array<double, 3> s{};
    for (int i = 0; i < 3; ++i) {
      s[i] = As<double>(n[i], where + ".size");
      if (!(s[i] > 0.0)) Fail(n, where + ".size entries must be positive");
    }
    return s;
  }

  Color ColorOr(const YAML::Node& map, Color fallback, const std::string& where) const {
    const YAML::Node n = map["color"];
    if (!n) return fallback;
    if (!n.IsSequence() || n.size() != 3) Fail(n, where + ".color must be [r, g, b]");
    Color c{};
    for (int i = 0; i < 3; ++i) {
      c[i] = As<double>(n[i], where + ".color");
      if (c[i] < 0.0 || c[i] > 1.0) Fail(n, where + ".color components must be in [0, 1]");
    }
    return c;
  }

  Pose2 Pose(const YAML::Node& map, const std::string& where) const {
    const YAML::Node n = map["pose"];
    if (!n) Fail(map, where + " is missing 'pose'");
    CheckKeys(n, {"x", "y", "yaw_deg"}, where + ".pose");
    Pose2 p;
    p.x = Get<double>(n, "x", where + ".pose");
    p.y = Get<double>(n, "y", where + ".pose");
    p.yaw = GetOr<double>(n, "yaw_deg", 0.0, where + ".pose") * kDeg;
    return p;
  }

  Mount MountOr(const YAML::Node& map, Mount fallback, const std::string& where) const {
    const YAML::Node n = map["mount"];
    if (!n) return fallback;
    CheckKeys(n, {"x", "y", "z", "yaw_deg"}, where + ".mount");
    Mount m;
    m.x = GetOr<double>(n, "x", 0.0, where + ".mount");
    m.y = GetOr<double>(n, "y", 0.0, where + ".mount");
    m.z = GetOr<double>(n, "z", 0.0, where + ".mount");
    m.yaw = GetOr<double>(n, "yaw_deg", 0.0, where + ".mount") * kDeg;
    return m;
  }

  std::vector<TagPlacement> Tags(const YAML::Node& map, const std::string& where) const {
    std::vector<TagPlacement> tags;
    const YAML::Node n = map["tags"];
    if (!n) return tags;
    CheckKeys(n, {"front", "back", "left", "right"}, where + ".tags");
    for (const auto& kv : n) {
      TagPlacement t;
      const auto face = kv.first.as<std::string>();
      t.face = face == "front" ? Face::kFront
               : face == "back" ? Face::kBack
               : face == "left" ? Face::kLeft
                                : Face::kRight;
      t.id = As<int>(kv.second, where + ".tags." + face);
      tags.push_back(t);
    }
    return tags;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

StaticSpec ParseStatic(const Parser& p, const YAML::Node& n, const std::string& kind,
                       const std::string& where) {
  StaticSpec s;
  s.kind = kind;
  s.line = Parser::Line(n);
  s.name = p.Get<std::string>(n, "name", where);
  const std::string w = where + " '" + s.name + "'";
  const auto shape = p.GetOr<std::string>(n, "shape", "box", w);
  if (shape == "box") {
    s.shape = Shape::kBox;
    s.size = p.Size3(n, w);
    if (n["radius"]) p.Fail(n["radius"], w + ": 'radius' is only for cylinders");
  } else if (shape == "cylinder") {
    s.shape = Shape::kCylinder;
    const double r = p.Positive(n, "radius", w);
    const double h = p.Positive(n, "height", w);
    s.size = {2 * r, 2 * r, h};
    if (n["size"]) p.Fail(n["size"], w + ": cylinders take 'radius' and 'height', not 'size'");
  } else {
    p.Fail(n["shape"], w + ": shape must be 'box' or 'cylinder'");
  }
  s.pose = p.Pose(n, w);
  s.color = p.ColorOr(n, kind == "goal"     ? Color{0.2, 0.7, 0.2}
                         : kind == "target" ? Color{0.15, 0.15, 0.15}
                                            : Color{0.5, 0.5, 0.55},
                      w);
  s.tags = p.Tags(n, w);
  if (!s.tags.empty() && s.shape != Shape::kBox) p.Fail(n["tags"], w + ": tags need a box shape");
  return s;
}

CameraSpec ParseCamera(const Parser& p, const YAML::Node& n, const std::string& w) {
  p.CheckKeys(n, {"width", "height", "hfov_deg", "rate", "mount", "noise", "fiducial_range",
                  "fiducial_fov_deg"},
              w);
  CameraSpec c;
  c.width = p.Get<int>(n, "width", w);
  c.height = p.Get<int>(n, "height", w);
  if (c.width < 16 || c.height < 16 || c.width > 4096 || c.height > 4096) {
    p.Fail(n, w + ": width and height must be in 16..4096");
  }
  c.hfov = p.Positive(n, "hfov_deg", w) * kDeg;
  if (c.hfov >= M_PI * 0.95) p.Fail(n["hfov_deg"], w + ".hfov_deg must be below 171");
  c.rate = p.Positive(n, "rate", w);
  c.mount = p.MountOr(n, Mount{}, w);
  c.noise_stddev = p.NonNegativeOr(n, "noise", 0.0, w);
  c.fiducial_range = p.PositiveOr(n, "fiducial_range", 4.0, w);
  c.fiducial_fov = p.PositiveOr(n, "fiducial_fov_deg", c.hfov / kDeg, w) * kDeg;
  return c;
}

LaserSpec ParseLaser(const Parser& p, const YAML::Node& n, const std::string& w) {
  p.CheckKeys(n, {"fov_deg", "beams", "range", "range_min", "rate", "noise", "mount"}, w);
  LaserSpec l;
  l.fov = p.Positive(n, "fov_deg", w) * kDeg;
  if (l.fov > 2 * M_PI + 1e-9) p.Fail(n["fov_deg"], w + ".fov_deg must be at most 360");
  l.beams = p.Get<int>(n, "beams", w);
  if (l.beams < 2 || l.beams > 10000) p.Fail(n["beams"], w + ".beams must be in 2..10000");
  l.range_max = p.Positive(n, "range", w);
  l.range_min = p.PositiveOr(n, "range_min", 0.05, w);
  if (l.range_min >= l.range_max) p.Fail(n, w + ": range_min must be below range");
  l.rate = p.Positive(n, "rate", w);
  l.noise_stddev = p.NonNegativeOr(n, "noise", 0.0, w);
  l.mount = p.MountOr(n, Mount{}, w);
  return l;
}

RobotSpec ParseRobot(const Parser& p, const YAML::Node& n) {
  p.CheckKeys(n, {"id", "pose", "size", "mass", "color", "tags", "drive", "sensors", "odom_rate"},
              "robot");
  RobotSpec r;
  r.line = Parser::Line(n);
  r.id = p.Get<std::string>(n, "id", "robot");
  const std::string w = "robot '" + r.id + "'";
  r.pose = p.Pose(n, w);
  if (n["size"]) r.size = p.Size3(n, w);
  r.mass = p.PositiveOr(n, "mass", r.mass, w);
  r.color = p.ColorOr(n, r.color, w);
  r.tags = p.Tags(n, w);
  r.odom_rate = p.PositiveOr(n, "odom_rate", r.odom_rate, w);
  if (const YAML::Node d = n["drive"]) {
    p.CheckKeys(d, {"max_linear", "max_angular", "max_force"}, w + ".drive");
    r.drive.max_linear = p.PositiveOr(d, "max_linear", r.drive.max_linear, w + ".drive");
    r.drive.max_angular = p.PositiveOr(d, "max_angular", r.drive.max_angular, w + ".drive");
    r.drive.max_force = p.PositiveOr(d, "max_force", r.drive.max_force, w + ".drive");
  }
  if (const YAML::Node s = n["sensors"]) {
    p.CheckKeys(s, {"camera", "cameras", "laser", "gps", "bumper"}, w + ".sensors");
    if (s["camera"]) r.camera = ParseCamera(p, s["camera"], w + ".sensors.camera");
    if (const YAML::Node cs = s["cameras"]) {
      const std::string cw = w + ".sensors.cameras";
      if (s["camera"]) {
        p.Fail(cs, w + ".sensors: 'camera' (one camera) and 'cameras' (a rig) exclude each other");
      }
      if (!cs.IsSequence() || cs.size() == 0 || cs.size() > kMaxRigCameras) {
        p.Fail(cs, cw + " must be a list of 1.." + std::to_string(kMaxRigCameras) + " cameras");
      }
      for (size_t i = 0; i < cs.size(); ++i) {
        r.cameras.push_back(ParseCamera(p, cs[i], cw + "[" + std::to_string(i) + "]"));
        if (r.cameras[i].rate != r.cameras[0].rate) {
          p.Fail(cs[i]["rate"], cw + "[" + std::to_string(i) +
                                    "].rate differs from the rig's first camera: the cameras of a "
                                    "rig are one sensor and share one rate");
        }
      }
    }
    if (s["laser"]) r.laser = ParseLaser(p, s["laser"], w + ".sensors.laser");
    if (const YAML::Node g = s["gps"]) {
      const std::string gw = w + ".sensors.gps";
      p.CheckKeys(g, {"noise", "rate"}, gw);
      GpsSpec gps;
      gps.noise_stddev = p.Get<double>(g, "noise", gw);
      if (gps.noise_stddev < 0) p.Fail(g["noise"], gw + ".noise must be >= 0");
      gps.rate = p.PositiveOr(g, "rate", gps.rate, gw);
      r.gps = gps;
    }
    if (const YAML::Node b = s["bumper"]) {
      const std::string bw = w + ".sensors.bumper";
      BumperSpec bumper;
      if (!b.IsNull()) {
        p.CheckKeys(b, {"rate"}, bw);
        bumper.rate = p.PositiveOr(b, "rate", bumper.rate, bw);
      }
      r.bumper = bumper;
    }
  }
  return r;
}

FaultSpec ParseFaultNode(const Parser& p, const YAML::Node& n, const World& world,
                         bool need_time) {
  p.CheckKeys(n, {"time", "robot", "sensor", "mode", "obstacle"}, "fault");
  FaultSpec f;
  f.line = Parser::Line(n);
  f.time = need_time ? p.Get<double>(n, "time", "fault") : p.GetOr<double>(n, "time", 0.0, "fault");
  if (f.time < 0) p.Fail(n["time"], "fault.time must be >= 0");
  if (n["obstacle"]) {
    f.kind = FaultSpec::Kind::kObstacleAppears;
    if (n["robot"] || n["sensor"] || n["mode"]) {
      p.Fail(n, "an obstacle fault takes only 'time' and 'obstacle'");
    }
    const YAML::Node o = n["obstacle"];
    p.CheckKeys(o, {"name", "shape", "size", "radius", "height", "pose", "color"},
                "fault.obstacle");
    f.obstacle = ParseStatic(p, o, "obstacle", "fault.obstacle");
    return f;
  }
  f.robot = p.Get<std::string>(n, "robot", "fault");
  const RobotSpec* robot = world.FindRobot(f.robot);
  if (!robot) p.Fail(n["robot"], "fault names unknown robot '" + f.robot + "'");
  const auto mode = p.Get<std::string>(n, "mode", "fault");
  if (mode == "die") {
    f.kind = FaultSpec::Kind::kRobotDies;
    if (n["sensor"]) p.Fail(n["sensor"], "mode 'die' takes no sensor");
    return f;
  }
  if (mode == "stop") {
    f.kind = FaultSpec::Kind::kSensorStops;
  } else if (mode == "garbage") {
    f.kind = FaultSpec::Kind::kSensorGarbage;
  } else {
    p.Fail(n["mode"], "fault.mode must be 'stop', 'garbage' or 'die'");
  }
  f.sensor = p.Get<std::string>(n, "sensor", "fault");
  bool has = (f.sensor == "camera" && !robot->Cameras().empty()) || (f.sensor == "laser" && robot->laser) ||
             (f.sensor == "gps" && robot->gps) || (f.sensor == "bumper" && robot->bumper) ||
             f.sensor == "odom";
  // One camera of a rig by its name, camera_<i>.
  for (size_t i = 0; i < robot->cameras.size(); ++i) has = has || f.sensor == robot->CameraName(static_cast<int>(i));
  if (!has) p.Fail(n["sensor"], "robot '" + f.robot + "' has no sensor '" + f.sensor + "'");
  return f;
}

/// A body footprint for the start overlap test: oriented rectangle or circle.
struct Footprint {
  std::string name;
  int line{0};
  bool is_static{false};
  bool circle{false};
  double x{0}, y{0}, yaw{0}, half_l{0}, half_w{0};
};

/// Oriented rectangle corners.
std::array<std::array<double, 2>, 4> Corners(const Footprint& f) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  std::array<std::array<double, 2>, 4> out{};
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const double lx = sx[i] * f.half_l, ly = sy[i] * f.half_w;
    out[i] = {f.x + c * lx - s * ly, f.y + s * lx + c * ly};
  }
  return out;
}

/// Separating-axis test for two rectangles; circles use their distance to the rectangle.
/// Bodies that merely touch (within 1 mm) do not overlap.
bool Overlap(const Footprint& a, const Footprint& b) {
  constexpr double kSlack = 1e-3;
  if (a.circle && b.circle) {
    return std::hypot(a.x - b.x, a.y - b.y) < a.half_l + b.half_l - kSlack;
  }
  if (a.circle || b.circle) {
    const Footprint& c = a.circle ? a : b;
    const Footprint& r = a.circle ? b : a;
    const double dx = c.x - r.x, dy = c.y - r.y;
    const double lx = std::cos(r.yaw) * dx + std::sin(r.yaw) * dy;
    const double ly = -std::sin(r.yaw) * dx + std::cos(r.yaw) * dy;
    const double qx = std::max(-r.half_l, std::min(r.half_l, lx));
    const double qy = std::max(-r.half_w, std::min(r.half_w, ly));
    return std::hypot(lx - qx, ly - qy) < c.half_l - kSlack;
  }
  const auto ca = Corners(a), cb = Corners(b);
  const double axes[4][2] = {{std::cos(a.yaw), std::sin(a.yaw)},
                             {-std::sin(a.yaw), std::cos(a.yaw)},
                             {std::cos(b.yaw), std::sin(b.yaw)},
                             {-std::sin(b.yaw), std::cos(b.yaw)}};
  for (const auto& ax : axes) {
    double amin = 1e18, amax = -1e18, bmin = 1e18, bmax = -1e18;
    for (int i = 0; i < 4; ++i) {
      const double pa = ca[i][0] * ax[0] + ca[i][1] * ax[1];
      const double pb = cb[i][0] * ax[0] + cb[i][1] * ax[1];
      amin = std::min(amin, pa), amax = std::max(amax, pa);
      bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
    }
    if (amax <= bmin + kSlack || bmax <= amin + kSlack) return false;
  }
  return true;
}

/// Checks the tags of one entity against the world-wide set and the tag map.
void CheckTags(const Parser& p, const World& w, const std::string& entity,
               const std::vector<TagPlacement>& tags, const std::array<double, 3>& size, int line,
               std::map<int, std::string>* used) {
  // The printed tag is 12 cells wide: 8 for the black square, a white border cell and a
  // quiet-zone cell on each side.
  const double patch = w.tag_map.tag_size() * 12.0 / 8.0;
  std::set<Face> faces;
  for (const auto& t : tags) {
    if (!faces.insert(t.face).second) p.Fail(line, entity + ": two tags on one face");
    const auto [it, fresh] = used->emplace(t.id, entity);
    if (!fresh) {
      p.Fail(line, "tag id " + std::to_string(t.id) + " used twice (on '" + it->second +
                       "' and on '" + entity + "')");
    }
    const auto owner = w.tag_map.EntityOf(t.id);
    if (!owner) {
      p.Fail(line, "tag id " + std::to_string(t.id) + " of '" + entity + "' is not in tag map " +
                       w.tag_map_path);
    }
    if (*owner != entity) {
      p.Fail(line, "tag id " + std::to_string(t.id) + " is on '" + entity + "' but tag map " +
                       w.tag_map_path + " gives it to '" + *owner + "'");
    }
    const double face_width =
        (t.face == Face::kFront || t.face == Face::kBack) ? size[1] : size[0];
    if (face_width < patch - 1e-9 || size[2] < patch - 1e-9) {
      p.Fail(line, entity + ": its " + FaceName(t.face) + " face is too small for a tag of " +
                       std::to_string(patch) + " m (tag size plus border and quiet zone)");
    }
  }
}

}  // namespace

World LoadWorld(const std::string& path) {
  Parser p(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw WorldError(path + ":0: cannot open world file");
  } catch (const YAML::Exception& e) {
    throw WorldError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) p.Fail(root, "a world file must be a mapping");
  p.CheckKeys(root, {"name", "tag_map", "seed", "physics", "floor", "walls", "obstacles",
                     "markers", "boxes", "robots", "faults"},
              "world");
  World w;
  w.path = path;
  w.name = p.Get<std::string>(root, "name", "world");
  w.seed = p.GetOr<unsigned>(root, "seed", 1u, "world");

  // Tag map, relative to the world file.
  const auto tag_rel = p.Get<std::string>(root, "tag_map", "world");
  w.tag_map_path = (std::filesystem::path(path).parent_path() / tag_rel).lexically_normal().string();
  try {
    w.tag_map = perception::LoadTagMap(w.tag_map_path);
  } catch (const perception::TagMapError& e) {
    p.Fail(root["tag_map"], std::string("bad tag map: ") + e.what());
  }

  if (const YAML::Node ph = root["physics"]) {
    p.CheckKeys(ph, {"step", "gravity"}, "physics");
    w.physics.step = p.PositiveOr(ph, "step", w.physics.step, "physics");
    if (w.physics.step > 0.05) p.Fail(ph["step"], "physics.step must be at most 0.05 s");
    w.physics.gravity = p.PositiveOr(ph, "gravity", w.physics.gravity, "physics");
  }
  if (const YAML::Node f = root["floor"]) {
    p.CheckKeys(f, {"size", "color"}, "floor");
    const YAML::Node s = f["size"];
    if (!s || !s.IsSequence() || s.size() != 2) p.Fail(f, "floor.size must be [x, y]");
    w.floor_size = {p.As<double>(s[0], "floor.size"), p.As<double>(s[1], "floor.size")};
    w.floor_color = p.ColorOr(f, w.floor_color, "floor");
  }
  if (const YAML::Node walls = root["walls"]) {
    int k = 0;
    for (const auto& n : walls) {
      p.CheckKeys(n, {"name", "from", "to", "thickness", "height", "color"}, "wall");
      StaticSpec s;
      s.kind = "wall";
      s.line = Parser::Line(n);
      s.name = p.GetOr<std::string>(n, "name", "wall" + std::to_string(k++), "wall");
      const auto from = p.Get<std::vector<double>>(n, "from", "wall");
      const auto to = p.Get<std::vector<double>>(n, "to", "wall");
      if (from.size() != 2 || to.size() != 2) p.Fail(n, "wall 'from' and 'to' must be [x, y]");
      const double len = std::hypot(to[0] - from[0], to[1] - from[1]);
      if (len <= 0) p.Fail(n, "wall '" + s.name + "' has zero length");
      const double thick = p.PositiveOr(n, "thickness", 0.1, "wall");
      const double height = p.PositiveOr(n, "height", 0.5, "wall");
      s.size = {len + thick, thick, height};
      s.pose = {(from[0] + to[0]) / 2, (from[1] + to[1]) / 2,
                std::atan2(to[1] - from[1], to[0] - from[0])};
      s.color = p.ColorOr(n, {0.75, 0.72, 0.65}, "wall");
      w.statics.push_back(s);
    }
  }
  if (const YAML::Node obs = root["obstacles"]) {
    for (const auto& n : obs) {
      p.CheckKeys(n, {"name", "shape", "size", "radius", "height", "pose", "color", "tags"},
                  "obstacle");
      w.statics.push_back(ParseStatic(p, n, "obstacle", "obstacle"));
    }
  }
  if (const YAML::Node markers = root["markers"]) {
    for (const auto& n : markers) {
      p.CheckKeys(n, {"name", "kind", "shape", "size", "radius", "height", "pose", "color", "tags"},
                  "marker");
      const auto kind = p.Get<std::string>(n, "kind", "marker");
      if (kind != "goal" && kind != "target") p.Fail(n["kind"], "marker kind must be goal or target");
      w.statics.push_back(ParseStatic(p, n, kind, "marker"));
    }
  }
  if (const YAML::Node boxes = root["boxes"]) {
    for (const auto& n : boxes) {
      p.CheckKeys(n, {"name", "size", "mass", "friction", "pose", "color", "tags"}, "box");
      BoxSpec b;
      b.line = Parser::Line(n);
      b.name = p.Get<std::string>(n, "name", "box");
      const std::string bw = "box '" + b.name + "'";
      b.size = p.Size3(n, bw);
      b.mass = p.Positive(n, "mass", bw);
      b.friction = p.NonNegativeOr(n, "friction", b.friction, bw);
      b.pose = p.Pose(n, bw);
      b.color = p.ColorOr(n, b.color, bw);
      b.tags = p.Tags(n, bw);
      w.boxes.push_back(b);
    }
  }
  if (const YAML::Node robots = root["robots"]) {
    for (const auto& n : robots) w.robots.push_back(ParseRobot(p, n));
  }
  if (w.robots.empty()) p.Fail(root, "a world needs at least one robot");

  // Names are unique across all entities.
  {
    std::map<std::string, int> names;
    auto add = [&](const std::string& name, int line) {
      if (name.empty()) p.Fail(line, "empty entity name");
      const auto [it, fresh] = names.emplace(name, line);
      if (!fresh) {
        p.Fail(line, "name '" + name + "' already used at line " + std::to_string(it->second));
      }
    };
    for (const auto& s : w.statics) add(s.name, s.line);
    for (const auto& b : w.boxes) add(b.name, b.line);
    for (const auto& r : w.robots) add(r.id, r.line);
  }
  // Tags: each id once in the world, and owned by the entity carrying it.
  {
    std::map<int, std::string> used;
    for (const auto& s : w.statics) CheckTags(p, w, s.name, s.tags, s.size, s.line, &used);
    for (const auto& b : w.boxes) CheckTags(p, w, b.name, b.tags, b.size, b.line, &used);
    for (const auto& r : w.robots) CheckTags(p, w, r.id, r.tags, r.size, r.line, &used);
  }
  // Overlaps at start: every movable body against every other body.
  {
    std::vector<Footprint> fp;
    for (const auto& s : w.statics) {
      fp.push_back({s.name, s.line, true, s.shape == Shape::kCylinder, s.pose.x, s.pose.y,
                    s.pose.yaw, s.size[0] / 2, s.size[1] / 2});
    }
    for (const auto& b : w.boxes) {
      fp.push_back({b.name, b.line, false, false, b.pose.x, b.pose.y, b.pose.yaw, b.size[0] / 2,
                    b.size[1] / 2});
    }
    for (const auto& r : w.robots) {
      fp.push_back({r.id, r.line, false, false, r.pose.x, r.pose.y, r.pose.yaw, r.size[0] / 2,
                    r.size[1] / 2});
    }
    for (size_t i = 0; i < fp.size(); ++i) {
      for (size_t j = i + 1; j < fp.size(); ++j) {
        if (fp[i].is_static && fp[j].is_static) continue;
        if (Overlap(fp[i], fp[j])) {
          p.Fail(fp[j].line, "'" + fp[j].name + "' overlaps '" + fp[i].name + "' (line " +
                                 std::to_string(fp[i].line) + ") at start");
        }
      }
    }
  }
  if (const YAML::Node faults = root["faults"]) {
    for (const auto& n : faults) w.faults.push_back(ParseFaultNode(p, n, w, true));
  }
  return w;
}

FaultSpec ParseFault(const std::string& yaml_text, const World& world, const std::string& source) {
  Parser p(source);
  YAML::Node n;
  try {
    n = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!n.IsMap()) p.Fail(n, "a fault must be a mapping");
  return ParseFaultNode(p, n, world, false);
}

}  // namespace iq::sim
