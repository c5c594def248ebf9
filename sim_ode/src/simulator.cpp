#include "iq/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace iq::sim {

std::vector<Eigen::Vector3d> ScanToPoints(const Scan& scan) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    pts.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return pts;
}

double FootprintDistance(const BodyState& body, const Eigen::Vector2d& point) {
  const Eigen::Vector3d local = body.pose.inverse() * Eigen::Vector3d(point.x(), point.y(), body.pose.translation().z());
  if (body.shape == Shape::kCylinder) {
    return std::max(0.0, local.head<2>().norm() - body.size[0] / 2);
  }
  const double dx = std::max(0.0, std::abs(local.x()) - body.size[0] / 2);
  const double dy = std::max(0.0, std::abs(local.y()) - body.size[1] / 2);
  return std::hypot(dx, dy);
}

std::string NearestBody(const std::vector<BodyState>& bodies, const Eigen::Vector2d& point,
                        double tolerance, const std::string& ignore) {
  std::string best;
  double best_d = tolerance;
  for (const auto& b : bodies) {
    if (b.name == ignore) continue;
    const double d = FootprintDistance(b, point);
    if (d <= best_d) best_d = d, best = b.name;
  }
  return best;
}

namespace {
const char* const kSensors[] = {"camera", "laser", "gps", "bumper", "odom"};
int SensorIndex(const std::string& s) {
  for (int i = 0; i < 5; ++i) {
    if (s == kSensors[i]) return i;
  }
  return -1;
}
}  // namespace

struct Simulator::RobotState {
  std::vector<CameraSpec> cameras;  ///< RobotSpec::Cameras(); a rig shares one schedule and health
  std::vector<SensorHealth> camera_health;  ///< each camera's own ("camera_<i>" faults)
  double next_due[5]{};  ///< camera, laser, gps, bumper, odom
  SensorHealth health[5]{SensorHealth::kOk, SensorHealth::kOk, SensorHealth::kOk,
                         SensorHealth::kOk, SensorHealth::kOk};
  double last_cmd{-1e9};
  OdomState odom;
  bool contact_since_last{false};
};

Simulator::Simulator(World world)
    : world_(std::move(world)),
      physics_(std::make_unique<Physics>(world_)),
      rng_(world_.seed) {
  robots_.resize(world_.robots.size());
  const double n = std::max<double>(1.0, static_cast<double>(robots_.size()));
  bool any_camera = false;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const auto& spec = world_.robots[i];
    const double phase = static_cast<double>(i) / n;
    auto& st = robots_[i];
    st.cameras = spec.Cameras();
    st.camera_health.assign(st.cameras.size(), SensorHealth::kOk);
    // First frames go out after a fraction of a period, staggered by robot.
    st.next_due[0] = st.cameras.empty() ? 0 : phase / st.cameras[0].rate;
    st.next_due[1] = spec.laser ? phase / spec.laser->rate : 0;
    st.next_due[2] = spec.gps ? phase / spec.gps->rate : 0;
    st.next_due[3] = spec.bumper ? phase / spec.bumper->rate : 0;
    st.next_due[4] = phase / spec.odom_rate;
    any_camera = any_camera || !st.cameras.empty();
  }
  if (any_camera) {
    renderer_ = std::make_unique<Renderer>(world_.tag_map.tag_size());
    renderer_->SetFloor(world_.floor_size[0], world_.floor_size[1], world_.floor_color);
  }
  std::normal_distribution<float> unit(0.0f, 1.0f);
  noise_table_.resize(1 << 16);
  for (auto& v : noise_table_) v = unit(rng_);
  for (const auto& f : world_.faults) pending_faults_.push_back(f);
}

Simulator::~Simulator() = default;

int Simulator::RobotIndex(const std::string& id) const {
  for (size_t i = 0; i < world_.robots.size(); ++i) {
    if (world_.robots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

void Simulator::SetCmdVel(int robot, double v, double w) {
  physics_->SetCmdVel(robot, v, w);
  robots_.at(robot).last_cmd = time();
}

void Simulator::InjectFault(const FaultSpec& fault) { pending_faults_.push_back(fault); }

SensorHealth Simulator::Health(int robot, const std::string& sensor) const {
  const int s = SensorIndex(sensor);
  if (s >= 0) return robots_.at(robot).health[s];
  const int c = RigCameraIndex(robot, sensor);
  return c < 0 ? SensorHealth::kStopped : robots_.at(robot).camera_health[c];
}

int Simulator::RigCameraIndex(int robot, const std::string& sensor) const {
  const auto& spec = world_.robots.at(robot);
  for (size_t c = 0; c < spec.cameras.size(); ++c) {
    if (sensor == spec.CameraName(static_cast<int>(c))) return static_cast<int>(c);
  }
  return -1;
}

void Simulator::ApplyFault(const FaultSpec& f, SensorSink* sink) {
  switch (f.kind) {
    case FaultSpec::Kind::kObstacleAppears:
      physics_->AddStatic(*f.obstacle);
      break;
    case FaultSpec::Kind::kRobotDies: {
      const int r = RobotIndex(f.robot);
      if (r < 0) return;
      physics_->KillRobot(r);
      for (auto& h : robots_[r].health) h = SensorHealth::kStopped;
      break;
    }
    case FaultSpec::Kind::kSensorStops:
    case FaultSpec::Kind::kSensorGarbage: {
      const int r = RobotIndex(f.robot);
      if (r < 0) return;
      const SensorHealth h =
          f.kind == FaultSpec::Kind::kSensorStops ? SensorHealth::kStopped : SensorHealth::kGarbage;
      if (const int s = SensorIndex(f.sensor); s >= 0) {
        robots_[r].health[s] = h;
      } else if (const int c = RigCameraIndex(r, f.sensor); c >= 0) {
        robots_[r].camera_health[c] = h;
      } else {
        return;
      }
      break;
    }
  }
  if (sink) sink->OnFault(f);
}

void Simulator::Step(SensorSink* sink) {
  for (size_t i = 0; i < robots_.size(); ++i) {
    if (time() - robots_[i].last_cmd > cmd_timeout_) physics_->SetCmdVel(static_cast<int>(i), 0, 0);
  }
  physics_->Step();
  const double dt = physics_->step();
  for (size_t i = 0; i < robots_.size(); ++i) {
    auto& st = robots_[i];
    // Dead reckoning from the body's own velocities (ideal encoders).
    const Eigen::Vector2d tw = physics_->RobotTwist(static_cast<int>(i));
    const double mid_yaw = st.odom.pose.yaw + 0.5 * tw.y() * dt;
    st.odom.pose.x += tw.x() * std::cos(mid_yaw) * dt;
    st.odom.pose.y += tw.x() * std::sin(mid_yaw) * dt;
    st.odom.pose.yaw = std::remainder(st.odom.pose.yaw + tw.y() * dt, 2 * M_PI);
    st.odom.v = tw.x();
    st.odom.w = tw.y();
    st.contact_since_last = st.contact_since_last || physics_->RobotInContact(static_cast<int>(i));
  }
  // Faults whose time has come.
  for (auto it = pending_faults_.begin(); it != pending_faults_.end();) {
    if (it->time <= time() + 1e-9) {
      const FaultSpec f = *it;
      it = pending_faults_.erase(it);
      ApplyFault(f, sink);
    } else {
      ++it;
    }
  }
  for (size_t i = 0; i < robots_.size(); ++i) ProduceSensors(static_cast<int>(i), sink);
}

Eigen::Isometry3d Simulator::MountTransform(const Mount& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(m.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(m.x, m.y, m.z);
  return t;
}

const std::vector<CameraSpec>& Simulator::Cameras(int robot) const {
  return robots_.at(robot).cameras;
}

Eigen::Isometry3d Simulator::CameraPose(int robot, int camera) const {
  return physics_->RobotPose(robot) * MountTransform(Cameras(robot).at(camera).mount);
}

Eigen::Isometry3d Simulator::LaserPose(int robot) const {
  return physics_->RobotPose(robot) * MountTransform(world_.robots.at(robot).laser.value().mount);
}

CameraFrame Simulator::RenderCamera(int robot, int camera) {
  const auto& spec = world_.robots.at(robot);
  const CameraSpec& cam = Cameras(robot).at(camera);
  CameraFrame f;
  f.camera = camera;
  f.stamp = time();
  f.model = CameraModel::FromFov(cam.width, cam.height, cam.hfov);
  f.image = renderer_->Render(physics_->Bodies(), CameraPose(robot, camera), f.model, spec.id);
  if (cam.noise_stddev > 0) {
    // Gaussian pixel noise from a seeded table, indexed by a seeded xorshift stream: cheap
    // enough for every frame, and deterministic.
    std::uint64_t x = rng_() | 1;
    const size_t mask = noise_table_.size() - 1;
    for (auto& p : f.image.rgb) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      const double v = p + cam.noise_stddev * noise_table_[x & mask];
      p = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return f;
}

Scan Simulator::CastLaser(int robot) {
  const LaserSpec& l = world_.robots.at(robot).laser.value();
  Scan s;
  s.stamp = time();
  s.range_min = l.range_min;
  s.range_max = l.range_max;
  const bool full = l.fov >= 2 * M_PI - 1e-9;
  s.angle_increment = full ? l.fov / l.beams : l.fov / (l.beams - 1);
  s.angle_min = full ? -M_PI : -l.fov / 2;
  const Eigen::Isometry3d pose = LaserPose(robot);
  std::normal_distribution<double> noise(0.0, l.noise_stddev);
  s.ranges.resize(l.beams);
  for (int i = 0; i < l.beams; ++i) {
    const double a = s.angle_min + s.angle_increment * i;
    const Eigen::Vector3d dir = pose.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    double r = physics_->RayCast(pose.translation(), dir, l.range_max, robot);
    if (std::isfinite(r) && l.noise_stddev > 0) r = std::max(0.0, r + noise(rng_));
    if (r < l.range_min || r > l.range_max) r = std::numeric_limits<double>::infinity();
    s.ranges[i] = static_cast<float>(r);
  }
  return s;
}

void Simulator::ProduceSensors(int robot, SensorSink* sink) {
  auto& st = robots_[robot];
  const auto& spec = world_.robots[robot];
  const double now = time() + 1e-9;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto due = [&](int s, double rate) {
    if (st.next_due[s] > now) return false;
    st.next_due[s] += 1.0 / rate;
    if (st.next_due[s] <= now) st.next_due[s] = now + 1.0 / rate;  // fell behind: skip
    return st.health[s] != SensorHealth::kStopped;
  };
  // The cameras of a rig fire together: one frame of the fiducial sensor, one stamp.
  if (!st.cameras.empty() && due(0, st.cameras[0].rate)) {
    for (int c = 0; c < static_cast<int>(st.cameras.size()); ++c) {
      if (st.camera_health[c] == SensorHealth::kStopped) continue;
      const CameraSpec& cam = st.cameras[c];
      CameraFrame f;
      if (st.health[0] == SensorHealth::kGarbage || st.camera_health[c] == SensorHealth::kGarbage) {
        f.camera = c;
        f.stamp = time();
        f.model = CameraModel::FromFov(cam.width, cam.height, cam.hfov);
        f.image.width = cam.width;
        f.image.height = cam.height;
        f.image.rgb.resize(static_cast<size_t>(f.image.width) * f.image.height * 3);
        std::uint64_t x = rng_() | 1;
        for (auto& p : f.image.rgb) x ^= x << 13, x ^= x >> 7, x ^= x << 17, p = x & 0xff;
      } else {
        f = RenderCamera(robot, c);
      }
      if (sink) sink->OnCamera(robot, f);
    }
  }
  if (spec.laser && due(1, spec.laser->rate)) {
    Scan s = CastLaser(robot);
    if (st.health[1] == SensorHealth::kGarbage) {
      for (auto& r : s.ranges) {
        r = static_cast<float>(s.range_min + unit(rng_) * (s.range_max - s.range_min));
      }
    }
    if (sink) sink->OnScan(robot, s);
  }
  if (spec.gps && due(2, spec.gps->rate)) {
    const Eigen::Isometry3d p = physics_->RobotPose(robot);
    std::normal_distribution<double> n(0.0, spec.gps->noise_stddev);
    GpsFix g{time(), p.translation().x() + n(rng_), p.translation().y() + n(rng_),
             spec.gps->noise_stddev};
    if (st.health[2] == SensorHealth::kGarbage) {
      g.x = (unit(rng_) - 0.5) * world_.floor_size[0];
      g.y = (unit(rng_) - 0.5) * world_.floor_size[1];
    }
    if (sink) sink->OnGps(robot, g);
  }
  if (spec.bumper && due(3, spec.bumper->rate)) {
    BumperState b{time(), st.contact_since_last};
    if (st.health[3] == SensorHealth::kGarbage) b.pressed = unit(rng_) < 0.5;
    st.contact_since_last = false;
    if (sink) sink->OnBumper(robot, b);
  }
  if (due(4, spec.odom_rate)) {
    OdomState o = st.odom;
    o.stamp = time();
    if (st.health[4] == SensorHealth::kGarbage) {
      o.pose = {(unit(rng_) - 0.5) * 20, (unit(rng_) - 0.5) * 20, (unit(rng_) - 0.5) * 2 * M_PI};
    }
    if (sink) sink->OnOdom(robot, o);
  }
}

std::optional<Eigen::Isometry3d> Simulator::TagPose(int tag_id) const {
  for (const auto& b : physics_->Bodies()) {
    for (const auto& t : b.tags) {
      if (t.id == tag_id) return b.pose * Renderer::TagInBody(b.size, t.face);
    }
  }
  return std::nullopt;
}

}  // namespace iq::sim
