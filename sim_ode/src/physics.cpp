#include "iq/sim/physics.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace iq::sim {

namespace {

enum class GeomType { kGround, kStatic, kBox, kRobot };

/// What a geom stands for; stored as ODE geom data.
struct GeomInfo {
  GeomType type{GeomType::kStatic};
  int index{-1};             ///< robot or box index, -1 otherwise
  double floor_friction{0};  ///< Coulomb coefficient against the floor
};

void InitOdeOnce() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

void YawMatrix(double yaw, dMatrix3 r) { dRFromAxisAndAngle(r, 0, 0, 1, yaw); }

double YawOf(const dReal* q) {  // q = (w, x, y, z)
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

Eigen::Isometry3d ToIsometry(const dReal* pos, const dReal* quat) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  t.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return t;
}

}  // namespace

struct Physics::Impl {
  struct Robot {
    RobotSpec spec;
    dBodyID body{};
    dGeomID geom{};
    GeomInfo info;
    double v_cmd{0}, w_cmd{0};
    bool alive{true};
    bool contact{false};
  };
  struct Box {
    BoxSpec spec;
    dBodyID body{};
    dGeomID geom{};
    GeomInfo info;
  };
  struct Static {
    StaticSpec spec;
    dGeomID geom{};
    GeomInfo info;
  };

  dWorldID world{};
  dSpaceID space{};
  dJointGroupID contacts{};
  dGeomID ground{};
  dGeomID ray{};
  GeomInfo ground_info{GeomType::kGround, -1, 0};
  double gravity{9.81};
  std::vector<Robot> robots;
  std::vector<Box> boxes;
  std::vector<std::unique_ptr<Static>> statics;  // stable addresses for geom data

  ~Impl() {
    if (ray) dGeomDestroy(ray);
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys the geoms in it
    if (world) dWorldDestroy(world);
  }

  void AddStatic(const StaticSpec& s) {
    auto st = std::make_unique<Static>();
    st->spec = s;
    if (s.shape == Shape::kBox) {
      st->geom = dCreateBox(space, s.size[0], s.size[1], s.size[2]);
    } else {
      st->geom = dCreateCylinder(space, s.size[0] / 2, s.size[2]);
    }
    dGeomSetPosition(st->geom, s.pose.x, s.pose.y, s.size[2] / 2);
    dMatrix3 r;
    YawMatrix(s.pose.yaw, r);
    dGeomSetRotation(st->geom, r);
    st->info = {GeomType::kStatic, static_cast<int>(statics.size()), 0.5};
    statics.push_back(std::move(st));
    // Data pointer set after the move: the Static lives on the heap.
    dGeomSetData(statics.back()->geom, &statics.back()->info);
  }

  static void NearCallback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<Impl*>(data);
    const dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
    if (!b1 && !b2) return;
    constexpr int kMax = 8;
    dContact contact[kMax];
    const int n = dCollide(o1, o2, kMax, &contact[0].geom, sizeof(dContact));
    if (n == 0) return;
    const auto* i1 = static_cast<const GeomInfo*>(dGeomGetData(o1));
    const auto* i2 = static_cast<const GeomInfo*>(dGeomGetData(o2));
    double mu = 0.3;
    if (i1->type == GeomType::kGround) mu = i2->floor_friction;
    if (i2->type == GeomType::kGround) mu = i1->floor_friction;
    for (const GeomInfo* a : {i1, i2}) {
      const GeomInfo* other = a == i1 ? i2 : i1;
      if (a->type == GeomType::kRobot && other->type != GeomType::kGround) {
        self->robots[a->index].contact = true;
      }
    }
    for (int i = 0; i < n; ++i) {
      contact[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      contact[i].surface.mu = mu;
      contact[i].surface.soft_erp = 0.3;
      contact[i].surface.soft_cfm = 1e-4;
      const dJointID j = dJointCreateContact(self->world, self->contacts, &contact[i]);
      dJointAttach(j, b1, b2);
    }
  }

  /// The wheels: a force-limited velocity controller in the robot's plane.
  void Drive(Robot& r, double dt) {
    const dReal* q = dBodyGetQuaternion(r.body);
    const double yaw = YawOf(q);
    const dReal* lv = dBodyGetLinearVel(r.body);
    const dReal* av = dBodyGetAngularVel(r.body);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double v_fwd = c * lv[0] + s * lv[1];
    const double v_lat = -s * lv[0] + c * lv[1];
    const double v_des = r.alive ? r.v_cmd : 0.0;
    const double w_des = r.alive ? r.w_cmd : 0.0;
    const double m = r.spec.mass;
    const double fmax = r.spec.drive.max_force;
    const double f_fwd = std::clamp(m * (v_des - v_fwd) / dt, -fmax, fmax);
    // Wheels do not slip sideways unless pushed harder than the tyres hold.
    const double lat_max = 0.8 * m * gravity;
    const double f_lat = std::clamp(-m * v_lat / dt, -lat_max, lat_max);
    const double iz = m * (r.spec.size[0] * r.spec.size[0] + r.spec.size[1] * r.spec.size[1]) / 12;
    const double tmax = fmax * r.spec.size[1] / 2;
    const double torque = std::clamp(iz * (w_des - av[2]) / dt, -tmax, tmax);
    dBodyAddForce(r.body, c * f_fwd - s * f_lat, s * f_fwd + c * f_lat, 0);
    dBodyAddTorque(r.body, 0, 0, torque);
  }

  /// Robots stay upright: roll and pitch are removed after each step.
  static void Upright(Robot& r) {
    const double yaw = YawOf(dBodyGetQuaternion(r.body));
    dMatrix3 rot;
    YawMatrix(yaw, rot);
    dBodySetRotation(r.body, rot);
    const dReal* av = dBodyGetAngularVel(r.body);
    dBodySetAngularVel(r.body, 0, 0, av[2]);
  }
};

Physics::Physics(const World& world) : impl_(std::make_unique<Impl>()) {
  InitOdeOnce();
  step_ = world.physics.step;
  auto& m = *impl_;
  m.gravity = world.physics.gravity;
  m.world = dWorldCreate();
  dWorldSetGravity(m.world, 0, 0, -world.physics.gravity);
  dWorldSetERP(m.world, 0.2);
  dWorldSetCFM(m.world, 1e-5);
  dWorldSetQuickStepNumIterations(m.world, 30);
  dWorldSetAutoDisableFlag(m.world, 0);
  m.space = dHashSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  m.ground = dCreatePlane(m.space, 0, 0, 1, 0);
  dGeomSetData(m.ground, &m.ground_info);
  m.ray = dCreateRay(nullptr, 1.0);

  for (const auto& s : world.statics) m.AddStatic(s);

  m.boxes.resize(world.boxes.size());
  for (size_t i = 0; i < world.boxes.size(); ++i) {
    auto& b = m.boxes[i];
    b.spec = world.boxes[i];
    b.body = dBodyCreate(m.world);
    dMass mass;
    dMassSetBoxTotal(&mass, b.spec.mass, b.spec.size[0], b.spec.size[1], b.spec.size[2]);
    dBodySetMass(b.body, &mass);
    dBodySetPosition(b.body, b.spec.pose.x, b.spec.pose.y, b.spec.size[2] / 2);
    dMatrix3 r;
    YawMatrix(b.spec.pose.yaw, r);
    dBodySetRotation(b.body, r);
    dBodySetLinearDamping(b.body, 0.01);
    dBodySetAngularDamping(b.body, 0.05);
    b.geom = dCreateBox(m.space, b.spec.size[0], b.spec.size[1], b.spec.size[2]);
    dGeomSetBody(b.geom, b.body);
    b.info = {GeomType::kBox, static_cast<int>(i), b.spec.friction};
  }
  m.robots.resize(world.robots.size());
  for (size_t i = 0; i < world.robots.size(); ++i) {
    auto& r = m.robots[i];
    r.spec = world.robots[i];
    r.body = dBodyCreate(m.world);
    dMass mass;
    dMassSetBoxTotal(&mass, r.spec.mass, r.spec.size[0], r.spec.size[1], r.spec.size[2]);
    dBodySetMass(r.body, &mass);
    dBodySetPosition(r.body, r.spec.pose.x, r.spec.pose.y, r.spec.size[2] / 2);
    dMatrix3 rot;
    YawMatrix(r.spec.pose.yaw, rot);
    dBodySetRotation(r.body, rot);
    r.geom = dCreateBox(m.space, r.spec.size[0], r.spec.size[1], r.spec.size[2]);
    dGeomSetBody(r.geom, r.body);
    r.info = {GeomType::kRobot, static_cast<int>(i), 0.0};  // the controller is the traction
  }
  // Geom data after the vectors stopped moving.
  for (auto& b : m.boxes) dGeomSetData(b.geom, &b.info);
  for (auto& r : m.robots) dGeomSetData(r.geom, &r.info);
}

Physics::~Physics() = default;

void Physics::SetCmdVel(int robot, double v, double w) {
  auto& r = impl_->robots.at(robot);
  if (!std::isfinite(v) || !std::isfinite(w)) v = w = 0.0;
  r.v_cmd = std::clamp(v, -r.spec.drive.max_linear, r.spec.drive.max_linear);
  r.w_cmd = std::clamp(w, -r.spec.drive.max_angular, r.spec.drive.max_angular);
}

void Physics::Step() {
  auto& m = *impl_;
  for (auto& r : m.robots) {
    r.contact = false;
    m.Drive(r, step_);
  }
  dSpaceCollide(m.space, impl_.get(), &Impl::NearCallback);
  dWorldQuickStep(m.world, step_);
  dJointGroupEmpty(m.contacts);
  for (auto& r : m.robots) Impl::Upright(r);
  time_ += step_;
  // Moving targets are kinematic: placed on their scripted path at the new time.
  for (auto& st : m.statics) {
    if (!st->spec.path) continue;
    const Pose2 p = TargetPoseAt(st->spec.pose, *st->spec.path, time_);
    dGeomSetPosition(st->geom, p.x, p.y, st->spec.size[2] / 2);
    dMatrix3 r;
    YawMatrix(p.yaw, r);
    dGeomSetRotation(st->geom, r);
  }
}

int Physics::num_robots() const { return static_cast<int>(impl_->robots.size()); }

Eigen::Isometry3d Physics::RobotPose(int robot) const {
  const auto& r = impl_->robots.at(robot);
  Eigen::Isometry3d t = ToIsometry(dBodyGetPosition(r.body), dBodyGetQuaternion(r.body));
  // base_link sits on the floor under the body centre (REP 105 base_link, z up).
  t.translation().z() -= r.spec.size[2] / 2;
  return t;
}

Eigen::Vector2d Physics::RobotTwist(int robot) const {
  const auto& r = impl_->robots.at(robot);
  const double yaw = YawOf(dBodyGetQuaternion(r.body));
  const dReal* lv = dBodyGetLinearVel(r.body);
  const dReal* av = dBodyGetAngularVel(r.body);
  return {std::cos(yaw) * lv[0] + std::sin(yaw) * lv[1], av[2]};
}

bool Physics::RobotInContact(int robot) const { return impl_->robots.at(robot).contact; }

void Physics::KillRobot(int robot) { impl_->robots.at(robot).alive = false; }

bool Physics::RobotAlive(int robot) const { return impl_->robots.at(robot).alive; }

void Physics::AddStatic(const StaticSpec& spec) { impl_->AddStatic(spec); }

namespace {
struct RayQuery {
  dGeomID ignore{};
  double best{std::numeric_limits<double>::infinity()};
};
void RayCallback(void* data, dGeomID ray, dGeomID other) {
  auto* q = static_cast<RayQuery*>(data);
  if (other == q->ignore) return;
  dContactGeom c;
  if (dCollide(ray, other, 1, &c, sizeof(dContactGeom)) > 0) q->best = std::min(q->best, double(c.depth));
}
}  // namespace

double Physics::RayCast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                        double max_range, int ignore_robot) const {
  auto& m = *impl_;
  dGeomRaySetLength(m.ray, max_range);
  dGeomRaySet(m.ray, origin.x(), origin.y(), origin.z(), dir.x(), dir.y(), dir.z());
  dGeomRaySetClosestHit(m.ray, 1);
  RayQuery q;
  if (ignore_robot >= 0) q.ignore = m.robots.at(ignore_robot).geom;
  dSpaceCollide2(m.ray, reinterpret_cast<dGeomID>(m.space), &q, &RayCallback);
  return q.best <= max_range ? q.best : std::numeric_limits<double>::infinity();
}

std::vector<BodyState> Physics::Bodies() const {
  const auto& m = *impl_;
  std::vector<BodyState> out;
  out.reserve(m.statics.size() + m.boxes.size() + m.robots.size());
  for (const auto& s : m.statics) {
    BodyState b;
    b.name = s->spec.name;
    b.kind = s->spec.kind;
    b.shape = s->spec.shape;
    b.size = s->spec.size;
    b.color = s->spec.color;
    b.tags = s->spec.tags;
    dQuaternion q;
    dGeomGetQuaternion(s->geom, q);
    b.pose = ToIsometry(dGeomGetPosition(s->geom), q);
    if (s->spec.path) {
      std::array<double, 2> v{};
      TargetPoseAt(s->spec.pose, *s->spec.path, time_, &v);
      b.linear_velocity = {v[0], v[1], 0.0};
    }
    out.push_back(std::move(b));
  }
  for (const auto& x : m.boxes) {
    BodyState b;
    b.name = x.spec.name;
    b.kind = "box";
    b.size = x.spec.size;
    b.color = x.spec.color;
    b.tags = x.spec.tags;
    b.pose = ToIsometry(dBodyGetPosition(x.body), dBodyGetQuaternion(x.body));
    const dReal* lv = dBodyGetLinearVel(x.body);
    const dReal* av = dBodyGetAngularVel(x.body);
    b.linear_velocity = {lv[0], lv[1], lv[2]};
    b.angular_velocity = {av[0], av[1], av[2]};
    out.push_back(std::move(b));
  }
  for (const auto& r : m.robots) {
    BodyState b;
    b.name = r.spec.id;
    b.kind = "robot";
    b.size = r.spec.size;
    b.color = r.spec.color;
    b.tags = r.spec.tags;
    b.alive = r.alive;
    b.pose = ToIsometry(dBodyGetPosition(r.body), dBodyGetQuaternion(r.body));
    const dReal* lv = dBodyGetLinearVel(r.body);
    const dReal* av = dBodyGetAngularVel(r.body);
    b.linear_velocity = {lv[0], lv[1], lv[2]};
    b.angular_velocity = {av[0], av[1], av[2]};
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace iq::sim
