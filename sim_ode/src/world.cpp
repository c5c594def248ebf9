#include "iq/sim/world.h"
#include "iq/yaml/reader.hpp"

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

/// The legs of a path: from the start point through every waypoint (and back to the start for
/// a loop).
struct Leg {
  double x0, y0, x1, y1, speed, wait_s;
};
std::vector<Leg> LegsOf(const Pose2& start, const TargetPath& path) {
  std::vector<Leg> legs;
  double x = start.x, y = start.y;
  for (const auto& w : path.waypoints) {
    legs.push_back({x, y, w.x, w.y, w.speed, w.wait_s});
    x = w.x, y = w.y;
  }
  if (path.loop && !path.waypoints.empty()) {
    legs.push_back({x, y, start.x, start.y, path.waypoints.front().speed, 0.0});
  }
  return legs;
}

}  // namespace

double TargetPathDuration(const Pose2& start, const TargetPath& path) {
  double t = path.loop ? 0.0 : path.start_s;
  for (const auto& l : LegsOf(start, path)) t += std::hypot(l.x1 - l.x0, l.y1 - l.y0) / l.speed + l.wait_s;
  return t;
}

Pose2 TargetPoseAt(const Pose2& start, const TargetPath& path, double t, std::array<double, 2>* velocity) {
  if (velocity) *velocity = {0.0, 0.0};
  const auto legs = LegsOf(start, path);
  if (t <= path.start_s || legs.empty()) return start;
  double rest = t - path.start_s;
  if (path.loop) {
    const double round = TargetPathDuration(start, path);
    if (round > 0) rest = std::fmod(rest, round);
  }
  double yaw = start.yaw;
  for (const auto& l : legs) {
    const double len = std::hypot(l.x1 - l.x0, l.y1 - l.y0);
    if (len > 1e-9) yaw = std::atan2(l.y1 - l.y0, l.x1 - l.x0);
    const double travel = len / l.speed;
    if (rest < travel) {
      const double f = rest / travel;
      if (velocity) *velocity = {(l.x1 - l.x0) / travel, (l.y1 - l.y0) / travel};
      return {l.x0 + f * (l.x1 - l.x0), l.y0 + f * (l.y1 - l.y0), yaw};
    }
    rest -= travel;
    if (rest < l.wait_s) return {l.x1, l.y1, yaw};
    rest -= l.wait_s;
  }
  const Leg& last = legs.back();
  return {last.x1, last.y1, yaw};
}

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr size_t kMaxRigCameras = 8;

using yaml::Node;
using yaml::Range;

/// Parsing context: the file name for the messages that name a line, not a key.
class Parser {
 public:
  explicit Parser(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(int line, const std::string& what) const { throw WorldError(path_, line, what); }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// `size: [length, width, height]`, each > 0.
std::array<double, 3> Size3(const Node& map) {
  return map.Required("size").Numbers<3>("[length, width, height]", Range::Positive());
}

Color ColorOr(const Node& map, Color fallback) {
  const Node n = map["color"];
  if (!n) return fallback;
  return n.Numbers<3>("[r, g, b]", Range::Closed(0, 1));
}

Pose2 Pose(const Node& map) {
  const Node n = map.Required("pose");
  n.CheckKeys({"x", "y", "yaw_deg"});
  Pose2 p;
  p.x = n.Get<double>("x");
  p.y = n.Get<double>("y");
  p.yaw = n.Get<double>("yaw_deg", 0.0) * kDeg;
  return p;
}

Mount MountOr(const Node& map, Mount fallback) {
  const Node n = map["mount"];
  if (!n) return fallback;
  n.CheckKeys({"x", "y", "z", "yaw_deg"});
  Mount m;
  m.x = n.Get<double>("x", 0.0);
  m.y = n.Get<double>("y", 0.0);
  m.z = n.Get<double>("z", 0.0);
  m.yaw = n.Get<double>("yaw_deg", 0.0) * kDeg;
  return m;
}

std::vector<TagPlacement> Tags(const Node& map) {
  std::vector<TagPlacement> tags;
  const Node n = map["tags"];
  if (!n) return tags;
  n.CheckKeys({"front", "back", "left", "right"});
  for (const auto& [face, id] : n.Entries()) {
    TagPlacement t;
    t.face = face == "front" ? Face::kFront
             : face == "back" ? Face::kBack
             : face == "left" ? Face::kLeft
                              : Face::kRight;
    t.id = id.As<int>(Range::AtLeast(0));
    tags.push_back(t);
  }
  return tags;
}

/// An obstacle, marker or fault obstacle; `where` ("obstacle") names it with its name in messages.
StaticSpec ParseStatic(const Node& node, const std::string& kind, const std::string& where) {
  StaticSpec s;
  s.kind = kind;
  s.line = node.line();
  s.name = node.Get<std::string>("name");
  const std::string w = where + " '" + s.name + "'";
  const Node n = node.Named(w);
  const auto shape = n.Has("shape") ? n["shape"].OneOf({"box", "cylinder"}) : std::string("box");
  if (shape == "box") {
    s.shape = Shape::kBox;
    s.size = Size3(n);
    if (n.Has("radius")) n["radius"].Fail(w + ": 'radius' is only for cylinders");
  } else {
    s.shape = Shape::kCylinder;
    const double r = n.Get<double>("radius", Range::Positive());
    const double h = n.Get<double>("height", Range::Positive());
    s.size = {2 * r, 2 * r, h};
    if (n.Has("size")) n["size"].Fail(w + ": cylinders take 'radius' and 'height', not 'size'");
  }
  s.pose = Pose(n);
  s.color = ColorOr(n, kind == "goal"     ? Color{0.2, 0.7, 0.2}
                       : kind == "target" ? Color{0.15, 0.15, 0.15}
                                          : Color{0.5, 0.5, 0.55});
  s.tags = Tags(n);
  if (!s.tags.empty() && s.shape != Shape::kBox) n["tags"].Fail(w + ": tags need a box shape");
  return s;
}

/// The half diagonal of a body's footprint: the farthest its floor outline reaches from its centre.
double Reach(const StaticSpec& s) {
  return s.shape == Shape::kCylinder ? s.size[0] / 2 : std::hypot(s.size[0], s.size[1]) / 2;
}

/// `path:` of a target: {start_s, loop, waypoints: [{x, y, speed, wait_s}, ...]}. Every point
/// of the path (straight legs between the waypoints, so its corners) keeps the target's whole
/// footprint on the floor (centred on the origin, `floor` long).
TargetPath ParsePath(const Node& n, const StaticSpec& s, const std::array<double, 2>& floor) {
  n.CheckKeys({"start_s", "loop", "waypoints"});
  TargetPath p;
  p.line = n.line();
  p.start_s = n.Get<double>("start_s", 0.0, Range::NonNegative());
  p.loop = n.Get<bool>("loop", false);
  const Node ws = n.Required("waypoints");
  if (!ws.IsSequence() || ws.size() == 0) ws.Fail("target '" + s.name + "': path.waypoints must be a non-empty list");
  const double reach = Reach(s);
  auto on_floor = [&](double x, double y) {
    return std::abs(x) + reach <= floor[0] / 2 + 1e-9 && std::abs(y) + reach <= floor[1] / 2 + 1e-9;
  };
  if (!on_floor(s.pose.x, s.pose.y)) {
    n.Fail("target '" + s.name + "': its start pose leaves the floor");
  }
  for (size_t i = 0; i < ws.size(); ++i) {
    const Node w = ws[i];
    w.CheckKeys({"x", "y", "speed", "wait_s"});
    Waypoint wp;
    wp.line = w.line();
    wp.x = w.Get<double>("x");
    wp.y = w.Get<double>("y");
    wp.speed = w.Get<double>("speed", Range::Positive());
    wp.wait_s = w.Get<double>("wait_s", 0.0, Range::NonNegative());
    // The legs are straight and the floor is a rectangle: on the floor at both ends, on the
    // floor all along.
    if (!on_floor(wp.x, wp.y)) {
      std::ostringstream m;
      m << "target '" << s.name << "': path waypoint " << i << " (" << wp.x << ", " << wp.y
        << ") leaves the floor (" << floor[0] << " x " << floor[1] << " m, centred on the origin; the target reaches "
        << reach << " m from its centre)";
      w.Fail(m.str());
    }
    p.waypoints.push_back(wp);
  }
  return p;
}

CameraSpec ParseCamera(const Node& n) {
  n.CheckKeys({"width", "height", "hfov_deg", "rate", "mount", "noise", "fiducial_range", "fiducial_fov_deg"});
  CameraSpec c;
  c.width = n.Get<int>("width", Range::Closed(16, 4096));
  c.height = n.Get<int>("height", Range::Closed(16, 4096));
  c.hfov = n.Get<double>("hfov_deg", Range::Open(0, 171)) * kDeg;
  c.rate = n.Get<double>("rate", Range::Positive());
  c.mount = MountOr(n, Mount{});
  c.noise_stddev = n.Get<double>("noise", 0.0, Range::NonNegative());
  c.fiducial_range = n.Get<double>("fiducial_range", 4.0, Range::Positive());
  c.fiducial_fov = n.Get<double>("fiducial_fov_deg", c.hfov / kDeg, Range::Positive()) * kDeg;
  return c;
}

LaserSpec ParseLaser(const Node& n) {
  n.CheckKeys({"fov_deg", "beams", "range", "range_min", "rate", "noise", "mount"});
  LaserSpec l;
  l.fov = n.Get<double>("fov_deg", Range::LeftOpen(0, 360)) * kDeg;
  l.beams = n.Get<int>("beams", Range::Closed(2, 10000));
  l.range_max = n.Get<double>("range", Range::Positive());
  l.range_min = n.Get<double>("range_min", 0.05, Range::Positive());
  if (l.range_min >= l.range_max) n.Fail(n.name() + ": range_min must be below range");
  l.rate = n.Get<double>("rate", Range::Positive());
  l.noise_stddev = n.Get<double>("noise", 0.0, Range::NonNegative());
  l.mount = MountOr(n, Mount{});
  return l;
}

RobotSpec ParseRobot(const Node& node) {
  node.CheckKeys({"id", "pose", "size", "mass", "color", "tags", "drive", "sensors", "odom_rate"}, "robot");
  RobotSpec r;
  r.line = node.line();
  r.id = node.Get<std::string>("id");
  const std::string w = "robot '" + r.id + "'";
  const Node n = node.Named(w);
  r.pose = Pose(n);
  if (n.Has("size")) r.size = Size3(n);
  r.mass = n.Get<double>("mass", r.mass, Range::Positive());
  r.color = ColorOr(n, r.color);
  r.tags = Tags(n);
  r.odom_rate = n.Get<double>("odom_rate", r.odom_rate, Range::Positive());
  if (const Node d = n["drive"]) {
    d.CheckKeys({"max_linear", "max_angular", "max_force"});
    r.drive.max_linear = d.Get<double>("max_linear", r.drive.max_linear, Range::Positive());
    r.drive.max_angular = d.Get<double>("max_angular", r.drive.max_angular, Range::Positive());
    r.drive.max_force = d.Get<double>("max_force", r.drive.max_force, Range::Positive());
  }
  if (const Node s = n["sensors"]) {
    s.CheckKeys({"camera", "cameras", "laser", "gps", "bumper"});
    if (s.Has("camera")) r.camera = ParseCamera(s["camera"]);
    if (const Node cs = s["cameras"]) {
      if (s.Has("camera")) cs.Fail(w + ".sensors: 'camera' (one camera) and 'cameras' (a rig) exclude each other");
      if (!cs.IsSequence() || cs.size() == 0 || cs.size() > kMaxRigCameras) {
        cs.Fail(cs.name() + " must be a list of 1.." + std::to_string(kMaxRigCameras) + " cameras");
      }
      for (size_t i = 0; i < cs.size(); ++i) {
        r.cameras.push_back(ParseCamera(cs[i]));
        if (r.cameras[i].rate != r.cameras[0].rate) {
          cs[i]["rate"].Fail(cs[i].name() +
                             ".rate differs from the rig's first camera: the cameras of a rig are one sensor "
                             "and share one rate");
        }
      }
    }
    if (s.Has("laser")) r.laser = ParseLaser(s["laser"]);
    if (const Node g = s["gps"]) {
      g.CheckKeys({"noise", "rate"});
      GpsSpec gps;
      gps.noise_stddev = g.Get<double>("noise", Range::NonNegative());
      gps.rate = g.Get<double>("rate", gps.rate, Range::Positive());
      r.gps = gps;
    }
    if (const Node b = s["bumper"]) {
      BumperSpec bumper;
      if (!b.IsNull()) {
        b.CheckKeys({"rate"});
        bumper.rate = b.Get<double>("rate", bumper.rate, Range::Positive());
      }
      r.bumper = bumper;
    }
  }
  return r;
}

FaultSpec ParseFaultNode(const Node& node, const World& world, bool need_time) {
  const Node n = node.Named("fault");
  n.CheckKeys({"time", "robot", "sensor", "mode", "obstacle"});
  FaultSpec f;
  f.line = n.line();
  f.time = need_time ? n.Get<double>("time", Range::NonNegative())
                     : n.Get<double>("time", 0.0, Range::NonNegative());
  if (n.Has("obstacle")) {
    f.kind = FaultSpec::Kind::kObstacleAppears;
    if (n.Has("robot") || n.Has("sensor") || n.Has("mode")) {
      n.Fail("an obstacle fault takes only 'time' and 'obstacle'");
    }
    const Node o = n["obstacle"];
    o.CheckKeys({"name", "shape", "size", "radius", "height", "pose", "color"});
    f.obstacle = ParseStatic(o, "obstacle", "fault.obstacle");
    return f;
  }
  f.robot = n.Get<std::string>("robot");
  const RobotSpec* robot = world.FindRobot(f.robot);
  if (!robot) n["robot"].Fail("fault names unknown robot '" + f.robot + "'");
  const auto mode = n.Required("mode").OneOf({"stop", "garbage", "die"});
  if (mode == "die") {
    f.kind = FaultSpec::Kind::kRobotDies;
    if (n.Has("sensor")) n["sensor"].Fail("mode 'die' takes no sensor");
    return f;
  }
  f.kind = mode == "stop" ? FaultSpec::Kind::kSensorStops : FaultSpec::Kind::kSensorGarbage;
  f.sensor = n.Get<std::string>("sensor");
  bool has = (f.sensor == "camera" && !robot->Cameras().empty()) || (f.sensor == "laser" && robot->laser) ||
             (f.sensor == "gps" && robot->gps) || (f.sensor == "bumper" && robot->bumper) ||
             f.sensor == "odom";
  // One camera of a rig by its name, camera_<i>.
  for (size_t i = 0; i < robot->cameras.size(); ++i) has = has || f.sensor == robot->CameraName(static_cast<int>(i));
  if (!has) n["sensor"].Fail("robot '" + f.robot + "' has no sensor '" + f.sensor + "'");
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
  const Node root = yaml::LoadFile(path);
  root.CheckKeys({"name", "tag_map", "seed", "physics", "floor", "walls", "obstacles", "markers", "boxes",
                  "robots", "faults"},
                 "world");
  World w;
  w.path = path;
  w.name = root.Get<std::string>("name");
  w.seed = root.Get<unsigned>("seed", 1u);

  // Tag map, relative to the world file.
  const auto tag_rel = root.Get<std::string>("tag_map");
  w.tag_map_path = (std::filesystem::path(path).parent_path() / tag_rel).lexically_normal().string();
  try {
    w.tag_map = perception::LoadTagMap(w.tag_map_path);
  } catch (const perception::TagMapError& e) {
    root["tag_map"].Fail(std::string("bad tag map: ") + e.what());
  }

  if (const Node ph = root["physics"]) {
    ph.CheckKeys({"step", "gravity"});
    w.physics.step = ph.Get<double>("step", w.physics.step, Range::LeftOpen(0, 0.05));
    w.physics.gravity = ph.Get<double>("gravity", w.physics.gravity, Range::Positive());
  }
  if (const Node f = root["floor"]) {
    f.CheckKeys({"size", "color"});
    const auto size = f.Required("size").Numbers<2>("[x, y]", Range::Positive());
    w.floor_size = {size[0], size[1]};
    w.floor_color = ColorOr(f, w.floor_color);
  }
  int k = 0;
  for (const Node& n : root["walls"].Items()) {
    n.CheckKeys({"name", "from", "to", "thickness", "height", "color"});
    StaticSpec s;
    s.kind = "wall";
    s.line = n.line();
    s.name = n.Get<std::string>("name", "wall" + std::to_string(k++));
    const auto from = n.Required("from").Numbers<2>("[x, y]");
    const auto to = n.Required("to").Numbers<2>("[x, y]");
    const double len = std::hypot(to[0] - from[0], to[1] - from[1]);
    if (len <= 0) n.Fail("wall '" + s.name + "' has zero length");
    const double thick = n.Get<double>("thickness", 0.1, Range::Positive());
    const double height = n.Get<double>("height", 0.5, Range::Positive());
    s.size = {len + thick, thick, height};
    s.pose = {(from[0] + to[0]) / 2, (from[1] + to[1]) / 2, std::atan2(to[1] - from[1], to[0] - from[0])};
    s.color = ColorOr(n, {0.75, 0.72, 0.65});
    w.statics.push_back(s);
  }
  for (const Node& n : root["obstacles"].Items()) {
    n.CheckKeys({"name", "shape", "size", "radius", "height", "pose", "color", "tags"}, "obstacle");
    w.statics.push_back(ParseStatic(n, "obstacle", "obstacle"));
  }
  for (const Node& n : root["markers"].Items()) {
    n.CheckKeys({"name", "kind", "shape", "size", "radius", "height", "pose", "color", "tags", "path"}, "marker");
    const auto kind = n.Required("kind").OneOf({"goal", "target"});
    StaticSpec s = ParseStatic(n, kind, "marker");
    if (const Node path_node = n["path"]) {
      if (kind != "target") path_node.Fail("marker '" + s.name + "': only a target moves ('path' needs kind: target)");
      s.path = ParsePath(path_node, s, w.floor_size);
    }
    if (kind == "target" && s.tags.empty()) {
      n.Fail("target '" + s.name + "' has no tag: a target carries AprilTags (key 'tags') to be tracked");
    }
    w.statics.push_back(s);
  }
  for (const Node& node : root["boxes"].Items()) {
    node.CheckKeys({"name", "size", "mass", "friction", "pose", "color", "tags"}, "box");
    BoxSpec b;
    b.line = node.line();
    b.name = node.Get<std::string>("name");
    const Node n = node.Named("box '" + b.name + "'");
    b.size = Size3(n);
    b.mass = n.Get<double>("mass", Range::Positive());
    b.friction = n.Get<double>("friction", b.friction, Range::NonNegative());
    b.pose = Pose(n);
    b.color = ColorOr(n, b.color);
    b.tags = Tags(n);
    w.boxes.push_back(b);
  }
  for (const Node& n : root["robots"].Items()) w.robots.push_back(ParseRobot(n));
  if (w.robots.empty()) root.Fail("a world needs at least one robot");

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
  for (const Node& n : root["faults"].Items()) w.faults.push_back(ParseFaultNode(n, w, true));
  return w;
}

FaultSpec ParseFault(const std::string& yaml_text, const World& world, const std::string& source) {
  const Node n = yaml::LoadString(yaml_text, source);
  if (!n.IsMap()) n.Fail("a fault must be a mapping");
  return ParseFaultNode(n, world, false);
}

}  // namespace iq::sim
