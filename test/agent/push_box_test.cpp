// Unit tests of box pushing (exec/push_box.hpp): the box EPS's laser scan matching on synthetic
// scans, the tracker carried by odometry, the push-box-to-goal controller's decisions and a
// closed loop of it against a quasi-static pushing model, and Algorithm 7 executing the MS class
// on a real CoalitionAgent of the pusher robot config.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/memory_bus.hpp"
#include "iq/core/config.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/push_box.hpp"
#include "iq/exec/task_session.hpp"
#include "iq/yaml/reader.hpp"

namespace iq::exec {
namespace {

const std::string kConfig = IQ_CONFIG_DIR;

/// A laser at the origin of base_link (180 beams over 180 degrees, no noise unless given): the
/// points where its beams first meet the box of half extents `half` at `box` (base_link).
std::vector<Eigen::Vector2d> Scan(const Pose2& box, const Eigen::Vector2d& half, double noise = 0.0,
                                  uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise > 0 ? noise : 1e-12);
  std::vector<Eigen::Vector2d> pts;
  const double c = std::cos(box.theta), s = std::sin(box.theta);
  for (int i = 0; i < 180; ++i) {
    const double a = -M_PI / 2 + (i + 0.5) * M_PI / 180;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    // The ray in the box frame; slab intersection.
    const Eigen::Vector2d o(-(c * box.x + s * box.y), -(-s * box.x + c * box.y));
    const Eigen::Vector2d dir(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    double t0 = 0, t1 = 100;
    bool hit = true;
    for (int k = 0; k < 2 && hit; ++k) {
      const double h = k == 0 ? half.x() : half.y();
      const double ok = k == 0 ? o.x() : o.y(), dk = k == 0 ? dir.x() : dir.y();
      if (std::abs(dk) < 1e-12) {
        hit = std::abs(ok) <= h;
        continue;
      }
      double a0 = (-h - ok) / dk, a1 = (h - ok) / dk;
      if (a0 > a1) std::swap(a0, a1);
      t0 = std::max(t0, a0);
      t1 = std::min(t1, a1);
      hit = t0 <= t1;
    }
    if (hit && t0 > 0.02) pts.push_back(d * (t0 + n(rng)));
  }
  return pts;
}

TEST(BoxLaser, FitsTheNearFaceSeenEndToEnd) {
  const Eigen::Vector2d half(0.3, 0.3);
  const Pose2 truth{1.0, 0.1, 0.1};
  const auto pts = Scan(truth, half, 0.005);
  // The prediction is off by 0.1 m and 0.1 rad: the fit recovers the box.
  const auto fit = FitBoxToLaser(Pose2{1.08, 0.17, 0.0}, half, pts);
  ASSERT_TRUE(fit);
  EXPECT_TRUE(fit->lateral);
  EXPECT_NEAR(fit->box.x, truth.x, 0.02);
  EXPECT_NEAR(fit->box.y, truth.y, 0.02);
  EXPECT_NEAR(fit->box.theta, truth.theta, 0.03);
  EXPECT_LT(fit->rms, 0.01);
}

TEST(BoxLaser, AFacePartlyHiddenKeepsThePredictedPositionAlongIt) {
  const Eigen::Vector2d half(0.3, 0.3);
  const Pose2 truth{0.8, 0.0, 0.0};
  auto pts = Scan(truth, half);
  // Something hides the face's left half: the points span less than the face.
  std::vector<Eigen::Vector2d> right;
  for (const auto& p : pts)
    if (p.y() < 0.05) right.push_back(p);
  const auto fit = FitBoxToLaser(Pose2{0.85, 0.08, 0.0}, half, right);
  ASSERT_TRUE(fit);
  EXPECT_FALSE(fit->lateral);
  EXPECT_NEAR(fit->box.x, truth.x, 0.01);      // the distance to the face is measured
  EXPECT_NEAR(fit->box.y, 0.08, 0.01);         // along the face: the prediction's
  // Nothing near the prediction: no fit.
  EXPECT_FALSE(FitBoxToLaser(Pose2{3.0, 2.0, 0.0}, half, pts));
}

// Fig. 7.15: the pusher at the right end of a long box, its teammate beside it at the left end.
// The teammate's side, in front of the face within the gate, hides part of it and is no face:
// the fit keeps to the face's line (before, its points tilted the fit past the rms limit and the
// box EPS lost the box at every push).
TEST(BoxLaser, ATeammatesSideBesideTheFaceIsNotPartOfIt) {
  const Eigen::Vector2d half(0.2, 0.6);
  const Pose2 truth{0.42, 0.35, 0.0};
  std::vector<Eigen::Vector2d> pts;
  const double hidden_from = std::atan2(0.51, 0.22);  // the teammate's side at y = 0.51
  for (const auto& p : Scan(truth, half, 0.005))
    if (std::atan2(p.y(), p.x()) < hidden_from) pts.push_back(p);
  for (double x = 0.03; x <= 0.22; x += 0.01) pts.emplace_back(x, 0.51);
  const auto fit = FitBoxToLaser(Pose2{0.45, 0.38, 0.04}, half, pts);
  ASSERT_TRUE(fit);
  EXPECT_LT(fit->rms, 0.01);
  EXPECT_NEAR(fit->box.x, truth.x, 0.02);
  EXPECT_NEAR(fit->box.theta, truth.theta, 0.03);
}

TEST(BoxTracker, SeededByTheCameraCarriedByOdometryAndTheLaser) {
  const Eigen::Vector2d half(0.3, 0.3);
  BoxTracker tracker(half, 1.0);
  EXPECT_FALSE(tracker.Estimate(0.0));  // nothing seen yet
  // The camera sees the box 1.5 m ahead (the laser is out of range of nothing: no points).
  tracker.Update(0.0, Pose2{0, 0, 0}, Pose2{1.5, 0.0, 0.0}, {});
  ASSERT_TRUE(tracker.Estimate(0.0));
  // The robot drives 0.5 m forward; the camera has lost the box: odometry carries it...
  tracker.Update(0.5, Pose2{0.5, 0, 0}, std::nullopt, {});
  ASSERT_TRUE(tracker.Estimate(0.5));
  EXPECT_NEAR(tracker.Estimate(0.5)->x, 1.0, 1e-9);
  EXPECT_FALSE(tracker.laser_fitted());
  // ...and it expires without a measurement for ttl_s.
  EXPECT_FALSE(tracker.Estimate(1.6));
  // The laser sees the box where it really is (it was pushed 0.1 m to the left): the fit follows.
  tracker.Update(0.6, Pose2{0.5, 0, 0}, std::nullopt, Scan(Pose2{1.0, 0.1, 0.0}, half, 0.005));
  EXPECT_TRUE(tracker.laser_fitted());
  EXPECT_NEAR(tracker.Estimate(0.6)->y, 0.1, 0.02);
  EXPECT_TRUE(tracker.Estimate(1.5));
}

MsTask PushTask() {
  MsTask t;
  t.task_id = "t_push";
  t.ms_class = "push-box-to-goal";
  t.box = "box1";
  t.box_half = {0.3, 0.3};
  t.robot_half = 0.22;
  t.goal_clearance = 0.0;
  t.tolerance = 0.15;
  return t;
}

TEST(PushBoxController, ApproachesBehindTurnsThenPushes) {
  MotorSchemaParams mp;
  PushBoxController c(PushTask(), mp, ConversionRegistry::Default());
  // Box 1.5 m ahead and 0.4 m to the left; goal 3 m beyond it on the same line: the approach point
  // is 0.77 m short of the box on that line, to the left: drive there.
  auto o = c.Control(Pose2{1.5, 0.4, 0.0}, Eigen::Vector2d(4.5, 0.4), false, {});
  EXPECT_EQ(c.phase(), PushBoxController::Phase::kApproach);
  EXPECT_GT(o.command.v, 0.0);
  EXPECT_GT(o.command.omega, 0.0);
  EXPECT_NEAR(o.goal_distance, 3.0, 1e-9);
  // On the line behind the box, facing away from it: turn on the spot towards it.
  o = c.Control(Pose2{-0.8, 0.0, 0.0}, Eigen::Vector2d(-3.8, 0.0), false, {});
  EXPECT_EQ(c.phase(), PushBoxController::Phase::kTurn);
  EXPECT_EQ(o.command.v, 0.0);
  EXPECT_NE(o.command.omega, 0.0);
  // Facing it: push.
  o = c.Control(Pose2{0.8, 0.0, 0.0}, Eigen::Vector2d(3.8, 0.0), true, {});
  EXPECT_EQ(c.phase(), PushBoxController::Phase::kPush);
  EXPECT_GT(o.command.v, 0.0);
  EXPECT_NEAR(o.command.omega, 0.0, 1e-9);
  // The box drifted to the left of the line to the goal: steer left, to come round behind it.
  o = c.Control(Pose2{0.55, 0.08, 0.0}, Eigen::Vector2d(3.0, 0.0), true, {});
  EXPECT_EQ(c.phase(), PushBoxController::Phase::kPush);
  EXPECT_GT(o.command.omega, 0.0);
  // The box at its goal: done, no command.
  o = c.Control(Pose2{0.55, 0.0, 0.0}, Eigen::Vector2d(0.65, 0.0), true, {});
  EXPECT_TRUE(o.done);
  EXPECT_EQ(o.command.v, 0.0);
}

// One of two pushers (Fig. 7.9's L and R): its place is push_offset left of the line through the
// box's centre. Straight behind the centre, the left one approaches to the left and the right one
// to the right; pushing a box turned counter-clockwise (its left end lagging), the left one goes
// faster than the right one.
TEST(PushBoxController, APusherOffTheCentreTakesItsPlaceAndEvensTheBox) {
  MotorSchemaParams mp;
  double omega[2], v[2];
  for (int k = 0; k < 2; ++k) {
    MsTask task = PushTask();
    task.box_half = {0.2, 0.6};
    task.push_offset = k == 0 ? 0.35 : -0.35;
    PushBoxController c(task, mp, ConversionRegistry::Default());
    auto o = c.Control(Pose2{1.5, 0.0, 0.0}, Eigen::Vector2d(4.5, 0.0), false, {});
    EXPECT_EQ(c.phase(), PushBoxController::Phase::kApproach);
    omega[k] = o.command.omega;
    // At its place, touching, facing the line; the box turned 0.1 rad counter-clockwise.
    PushBoxController p(task, mp, ConversionRegistry::Default());
    p.Control(Pose2{0.8, -task.push_offset, 0.0}, Eigen::Vector2d(3.8, -task.push_offset), true, {});
    p.Control(Pose2{0.45, -task.push_offset, 0.0}, Eigen::Vector2d(3.8, -task.push_offset), true, {});
    o = p.Control(Pose2{0.42, -task.push_offset, 0.1}, Eigen::Vector2d(3.8, -task.push_offset), true, {});
    EXPECT_EQ(p.phase(), PushBoxController::Phase::kPush);
    v[k] = o.command.v;
  }
  EXPECT_GT(omega[0], 0.0);
  EXPECT_LT(omega[1], 0.0);
  EXPECT_GT(v[0], v[1]);
}

TEST(PushBoxController, GoesRoundABoxItStandsOnTheGoalSideOf) {
  MotorSchemaParams mp;
  PushBoxController c(PushTask(), mp, ConversionRegistry::Default());
  // The goal is behind the robot, the box ahead: the robot must get to the far side of the box;
  // it heads for a point beside the box, not through it.
  const auto o = c.Control(Pose2{1.0, 0.1, 0.0}, Eigen::Vector2d(-2.0, 0.1), false, Scan(Pose2{1.0, 0.1, 0.0}, {0.3, 0.3}));
  EXPECT_EQ(c.phase(), PushBoxController::Phase::kApproach);
  // The waypoint beside the box on the robot's side (right of it: y < 0.1) is 0.77 m aside.
  EXPECT_LT(o.command.omega, 0.0);
}

/// A quasi-static push: the robot (a unicycle, its front a segment of half width 0.19 at
/// robot_half) moves the box along its heading by as much as its front would overlap the box's
/// near face, and turns the box about the contact with the offset of the contact from the box's
/// centre. Crude, but enough for the controller's loop to have to correct a drifting box.
struct PushWorld {
  Pose2 robot{3.0, 0.6, M_PI};
  Pose2 box{1.5, 0.0, 0.0};
  void Step(const Command& u, double dt) {
    robot.theta = std::remainder(robot.theta + u.omega * dt, 2 * M_PI);
    robot.x += u.v * dt * std::cos(robot.theta);
    robot.y += u.v * dt * std::sin(robot.theta);
    // The robot's front centre in the box frame; overlap with the box.
    const Pose2 front = ComposePose(robot, Pose2{0.22, 0.0, 0.0});
    const Pose2 in_box = ComposePose(InversePose(box), front);
    const double h = 0.3;
    if (std::abs(in_box.x) < h && std::abs(in_box.y) < h + 0.1) {
      // Push out along the robot's heading by the penetration past the nearest face.
      const double pen = h - std::abs(in_box.x);
      const double hx = std::cos(robot.theta), hy = std::sin(robot.theta);
      box.x += pen * hx;
      box.y += pen * hy;
      box.theta = std::remainder(box.theta - 0.5 * pen * in_box.y / h, 2 * M_PI);
    }
  }
  Pose2 BoxInRobot() const { return ComposePose(InversePose(robot), box); }
  Eigen::Vector2d InRobot(const Eigen::Vector2d& map) const {
    const Pose2 p = ComposePose(InversePose(robot), Pose2{map.x(), map.y(), 0.0});
    return {p.x, p.y};
  }
};

TEST(PushBoxController, ClosedLoopPushesTheBoxToTheGoal) {
  MotorSchemaParams mp;
  mp.v_max = 0.3;
  MsTask task = PushTask();
  task.goal_clearance = 0.6;
  PushBoxController c(task, mp, ConversionRegistry::Default());
  PushWorld w;
  const Eigen::Vector2d marker(-1.5, 0.3);
  bool done = false;
  double t = 0;
  for (; t < 120 && !done; t += 0.05) {
    const auto o = c.Control(w.BoxInRobot(), w.InRobot(marker), std::nullopt, {});
    done = o.done;
    w.Step(o.command, 0.05);
  }
  ASSERT_TRUE(done) << "box at " << w.box.x << "," << w.box.y;
  // The box's goal is 0.6 m short of the marker: within the tolerance of it (0.15), plus a margin
  // for its drift off the line.
  const double dx = w.box.x - marker.x(), dy = w.box.y - marker.y();
  EXPECT_NEAR(std::hypot(dx, dy), 0.6, 0.25) << "box at " << w.box.x << "," << w.box.y;
  EXPECT_LT(w.box.x, -0.5);
}

RobotCapabilities LoadKind(const std::string& kind) {
  const std::string path = kConfig + "/robots/" + kind + ".yaml";
  const yaml::Node root = yaml::LoadFile(path);
  const TypeRegistry types = LoadTypes(yaml::LoadFile(kConfig + "/types/navigation.yaml"));
  return LoadRobot(root["robot"], types, kConfig + "/robots");
}

class NoNetwork : public agent::Transport {
 public:
  void Send(const agent::InfoMessage&) override {}
  void Send(const agent::RequestMessage&) override {}
  void Send(const agent::SetupMessage&) override {}
  void Send(const agent::HeartbeatMessage&) override {}
};

agent::SensedValue Sensed(const std::string& info, const std::string& sensor, std::vector<double> payload) {
  return agent::SensedValue{ParseInstance(info), sensor, std::move(payload), 1.0};
}

TEST(PushBoxToGoal, RequiresTheTasksBoxAndExecutesOnThePushersOwnSensors) {
  RobotCapabilities r = LoadKind("pusher");
  r.id = "r1";
  EntityCatalog e;
  e.objects = {"goal", "box", "box1"};
  agent::AgentConfig ac;
  ac.robot_id = "r1";
  NoNetwork net;
  agent::CoalitionAgent ag(r, SchemaCosts{}, e, ReasoningOptions{}, ac, net);
  MsTask task = PushTask();
  task.goal_clearance = 0.6;
  ag.SetAPrioriValue(ParseInstance("F_G(goal)"), {-1.6, 0.0, 0.0});
  IqExecutor ex(ag, r, e, task, ExecutionParams{});
  // The placeholder `box` is the task's box.
  const std::string req = ToString(ex.required());
  EXPECT_NE(req.find("F_R(box1, local)"), std::string::npos) << req;
  EXPECT_EQ(req.find("(box,"), std::string::npos) << req;
  Perception p;
  p.sensed = {Sensed("F_A(local)", "laser", {}), Sensed("F_R(box1, local)", "fiducial", {1.5, 0.3, 0.0}),
              Sensed("F_R(goal, local)", "fiducial", {3.4, 0.3, M_PI}),
              Sensed("F_B(box1, local)", "bumper", Encode(InfoValue::Contact(false, {0.22, 0.0})))};
  double t = 0;
  ag.UpdateSensed(p.sensed, t);
  ex.Start(t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) {
    t += 0.05;
    ag.UpdateSensed(p.sensed, t);
    ag.Step(t);
    s = ex.Step(t, p);
  }
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs) << Alg7ActionName(s.action) << " state " << static_cast<int>(ag.state()) << " feasible " << ag.stats().feasible_coalitions << " required " << req;
  EXPECT_GT(s.command.v, 0.0);
  EXPECT_NEAR(s.goal_distance, 3.4 - 0.6 - 1.5, 1e-6);  // the box's way to its goal
}

// Without a bumper (the third RPS of Table 7.6): F_B(box1, local) is evaluated through the one
// evaluator from F_R(box1, local) and the a-priori geometries the task gives (TaskSession).
TEST(PushBoxToGoal, WithoutABumperTheContactIsApproximatedFromPositionAndGeometry) {
  RobotCapabilities r = LoadKind("pusher_no_bumper");
  r.id = "r1";
  EntityCatalog e;
  e.objects = {"goal", "box", "box1"};
  agent::AgentConfig ac;
  ac.robot_id = "r1";
  NoNetwork net;
  agent::CoalitionAgent ag(r, SchemaCosts{}, e, ReasoningOptions{}, ac, net);
  MsTask task = PushTask();
  task.goal = {-1.6, 0.0};
  TaskSession session(ag, net, r, e, ExecutionParams{}, nullptr, nullptr);
  session.Assign(task);
  const std::string req = ToString(session.executor()->required());
  auto sensing = [](double box_x) {
    Perception p;
    p.sensed = {Sensed("F_A(local)", "laser", {}), Sensed("F_R(box1, local)", "fiducial", {box_x, 0.0, 0.0}),
                Sensed("F_R(goal, local)", "fiducial", {3.4, 0.0, M_PI})};
    return p;
  };
  double t = 0;
  ag.UpdateSensed(sensing(1.5).sensed, t);
  session.Start(t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) {
    t += 0.05;
    ag.UpdateSensed(sensing(1.5).sensed, t);
    ag.Step(t);
    s = session.Step(t, sensing(1.5));
  }
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs) << Alg7ActionName(s.action) << " required " << req;
  ASSERT_TRUE(ag.coalition());
  EXPECT_NE(req.find("F_B(box1, local)"), std::string::npos) << req;  // required, and no bumper yields it
  // The contact is evaluated, not sensed: apart (the box 1.5 m ahead) and touching (its near face
  // at the robot's front, 0.22 + 0.3 m ahead).
  const auto contact = ag.Evaluate(ParseInstance("F_B(box1, local)"), t);
  ASSERT_TRUE(contact) << "required " << req;
  EXPECT_EQ(contact->value.kind, ValueKind::kContact);
  EXPECT_FALSE(contact->value.contact);
  t += 0.05;
  ag.UpdateSensed(sensing(0.52).sensed, t);
  const auto touching = ag.Evaluate(ParseInstance("F_B(box1, local)"), t);
  ASSERT_TRUE(touching);
  EXPECT_TRUE(touching->value.contact);
}

// --- Select-one against the MinIIS (Sec. 7.2.2, Fig. 7.17) -------------------------------------

/// A pusher of Fig. 7.17 (b) (pusher_global_first: no GPS, the goal not known a priori, the
/// global implementation first) and a teammate on the in-memory bus in simulated time. The pusher
/// sees the box and the goal marker goal_r (F_R(goal, local): its goal); the teammate sees the
/// pusher, the box and the marker, and localises or not. (Select-one's F_G(box1) of a pusher
/// without GPS is F_G(Q) + F_R(box1, Q) of a teammate Q: the solution space of iq_reason.)
struct PushTeam {
  explicit PushTeam(bool teammate_localises)
      : localises(teammate_localises), types(Types()), p_net(bus, "r1", types), h_net(bus, "r2", types),
        p_caps(Caps("pusher_global_first", "r1")),
        h_caps(Caps(teammate_localises ? "box_helper_gps" : "box_helper", "r2")),
        p(p_caps, SchemaCosts{}, Catalog(), ReasoningOptions{}, Config("r1"), p_net),
        h(h_caps, SchemaCosts{}, Catalog(), ReasoningOptions{}, Config("r2"), h_net) {
    p_net.SetSink(&p);
    h_net.SetSink(&h);
    // The goal marker goal_r stands for the pusher's goal (TaskSession does this for a task
    // with goal_entity goal_r): both robots name it alike on the network.
    p.SetGoalName("goal_r");
  }
  static TypeRegistry Types() { return LoadTypes(yaml::LoadFile(kConfig + "/types/navigation.yaml")); }
  static RobotCapabilities Caps(const std::string& kind, const std::string& id) {
    RobotCapabilities r = LoadKind(kind);
    r.id = id;
    return r;
  }
  static EntityCatalog Catalog() {
    EntityCatalog e;
    e.objects = {"goal", "goal_r", "box", "box1"};
    return e;
  }
  static agent::AgentConfig Config(const std::string& id) {
    agent::AgentConfig c;
    c.robot_id = id;
    c.search_time_s = 0.2;
    return c;
  }
  /// One 50 ms step of both robots (nobody moves: the decision is the search's).
  ExecutionStep Step(IqExecutor& ex) {
    t += 0.05;
    bus.Deliver(t);
    // The teammate at (-1, 1.5) facing the marker at (-1.6, 0) and the pusher at (0.8, 0).
    std::vector<agent::SensedValue> hs = {Sensed("F_A(local)", "laser", {}),
                                          Sensed("F_R(goal_r, local)", "fiducial", {1.5, -0.6, M_PI / 2}),
                                          Sensed("F_R(r1, local)", "fiducial", {1.5, 1.8, -M_PI / 2}),
                                          Sensed("F_R(box1, local)", "fiducial", {1.5, 1.0, -M_PI / 2})};
    if (localises) hs.push_back(Sensed("F_G(local)", "gps", {-1.0, 1.5, -M_PI / 2}));
    h.UpdateSensed(hs, t);
    h.Step(t);
    Perception pp;
    pp.sensed = {Sensed("F_A(local)", "laser", {}), Sensed("F_R(box1, local)", "fiducial", {0.8, 0.0, M_PI}),
                 Sensed("F_R(goal, local)", "fiducial", {2.4, 0.0, M_PI}),
                 Sensed("F_B(box1, local)", "bumper", Encode(InfoValue::Contact(false, {0.22, 0.0})))};
    p.UpdateSensed(pp.sensed, t);
    p.Step(t);
    return ex.Step(t, pp);
  }
  bool localises;
  agent::MemoryBus bus;
  TypeRegistry types;
  agent::BusTransport p_net, h_net;
  RobotCapabilities p_caps, h_caps;
  agent::CoalitionAgent p, h;
  double t{100.0};
};

MsTask SelectTask(const std::string& strategy) {
  MsTask task = PushTask();
  task.goal = {-1.6, 0.0};
  task.goal_clearance = 0.6;
  task.strategy = strategy;
  return task;
}

TEST(Strategy, SelectOneRequiresTheFirstMsOnlyAndTheMinIisTheKernel) {
  const RobotCapabilities r = LoadKind("pusher_global_first");
  const std::string one = ToString(RequiredInformation(r, "push-box-to-goal", "", "box1", "", "select-one"));
  EXPECT_NE(one.find("F_G(local)"), std::string::npos) << one;
  EXPECT_NE(one.find("F_G(box1)"), std::string::npos) << one;
  EXPECT_NE(one.find("F_G(goal)"), std::string::npos) << one;
  const std::string min = ToString(RequiredInformation(r, "push-box-to-goal", "", "box1", "", "miniis"));
  EXPECT_NE(min.find("F_R(goal, local)"), std::string::npos) << min;
  EXPECT_EQ(min.find("F_G("), std::string::npos) << min;
  EXPECT_THROW(RequiredInformation(r, "push-box-to-goal", "", "box1", "", "select-two"), std::invalid_argument);
}

// Fig. 7.17 (b): nobody localises. Select-one's search asks the team for F_G(local) and finds no
// solution: no coalition, never executed. The MinIIS's search finds the pusher's own sensors.
TEST(Strategy, SelectOneFindsNoSolutionWhenNobodyLocalisesTheMinIisDoes) {
  for (const std::string strategy : {"select-one", "miniis"}) {
    PushTeam team(false);
    const MsTask task = SelectTask(strategy);
    IqExecutor ex(team.p, team.p_caps, PushTeam::Catalog(), task, ExecutionParams{});
    ex.Start(team.t);
    ExecutionStep s;
    bool executed = false;
    for (int i = 0; i < 200; ++i) {  // 10 s: more than two restarts of the search (restart_after_s 4 s)
      s = team.Step(ex);
      executed |= s.action == Alg7Action::kExecuteMs;
    }
    if (strategy == "select-one") {
      EXPECT_FALSE(executed);
      EXPECT_FALSE(team.p.coalition());
      EXPECT_EQ(s.action, Alg7Action::kWaiting) << Alg7ActionName(s.action);
    } else {
      EXPECT_TRUE(executed);
      ASSERT_TRUE(team.p.coalition());
      EXPECT_EQ(team.p.coalition()->members, (std::set<std::string>{"r1"}));
    }
  }
}

// The control: when the teammate localises, Select-one's search finds F_G(local), F_G(box1) and
// F_G(goal) through it (F_G(r2) + F_R(r1, r2), F_G(r2) + F_R(box1, r2), ...), and executes.
TEST(Strategy, SelectOneFindsTheGlobalSolutionThroughALocalisingTeammate) {
  PushTeam team(true);
  const MsTask task = SelectTask("select-one");
  IqExecutor ex(team.p, team.p_caps, PushTeam::Catalog(), task, ExecutionParams{});
  ex.Start(team.t);
  ExecutionStep s;
  for (int i = 0; i < 200 && s.action != Alg7Action::kExecuteMs; ++i) s = team.Step(ex);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs) << Alg7ActionName(s.action);
  ASSERT_TRUE(team.p.coalition());
  EXPECT_EQ(team.p.coalition()->members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_NEAR(s.goal_distance, 2.4 - 0.6 - 0.8, 0.05);  // the box's way, through the global positions
}


// --- push-box-in-line (Sec. 7.2.1, Fig. 7.14/7.15) -------------------------------------------

MsTask InLineTask() {
  MsTask t = PushTask();  // the box, the robot, the tolerance
  t.task_id = "t_line";
  t.ms_class = "push-box-in-line";
  t.box_half = {0.2, 0.6};
  t.push_heading = 0.0;
  t.push_distance = 4.0;
  return t;
}

// Alg. 5 on the robot config's two protocols with Table 7.6: the MinIIS of the text,
// {F_I(box), F_B(box, local), F_B(box, X)}, with what both protocols share (the lane's F_G(local)
// and the box's pose); neither protocol's own inputs (F_T, the teammate's F_G) are left.
TEST(PushInLine, RequiresTheNetTorqueAndBothContacts) {
  for (const std::string kind : {"pusher_inline", "pusher_inline_no_bumper"}) {
    const RobotCapabilities r = LoadKind(kind);
    const std::string req = ToString(RequiredInformation(r, "push-box-in-line", "", "box1"));
    EXPECT_NE(req.find("F_I(box1)"), std::string::npos) << req;
    EXPECT_NE(req.find("F_B(box1, local)"), std::string::npos) << req;
    EXPECT_NE(req.find("F_B(box1, X)"), std::string::npos) << req;
    EXPECT_NE(req.find("F_G(local)"), std::string::npos) << req;
    EXPECT_TRUE(req.find("F_G(box1)") != std::string::npos || req.find("F_R(box1, local)") != std::string::npos) << req;
    EXPECT_EQ(req.find("F_T("), std::string::npos) << req;
    EXPECT_EQ(req.find("F_G(X)"), std::string::npos) << req;
    const std::string one = ToString(RequiredInformation(r, "push-box-in-line", "", "box1", "", "select-one"));
    EXPECT_NE(one.find("F_T(box1, local)"), std::string::npos) << one;  // the first protocol's own
  }
}

PushInLineController::Inputs InLine(double x, double y, double th, bool contact, double torque) {
  PushInLineController::Inputs in;
  in.self = Pose2{x, y, th};
  in.contact = contact;
  in.torque = torque;
  return in;
}

// The protocol on recorded inputs: turn to the direction, close the gap, wait while pushing alone
// (the quasi-static net torque of one pusher), push when both touch (zero net torque), and be done
// after the push distance since the first contact.
TEST(PushInLineController, TurnsClosesTheGapWaitsAloneAndPushesWithBoth) {
  const ConversionRegistry& conv = ConversionRegistry::Default();
  PushInLineController c(InLineTask(), MotorSchemaParams{}, conv);
  MsOutput o = c.Control(InLine(0, 0.35, 0.5, false, 0.0), 0.0);
  EXPECT_EQ(c.phase(), PushInLineController::Phase::kAlign);
  EXPECT_EQ(o.command.v, 0.0);
  EXPECT_LT(o.command.omega, 0.0);  // turning right, to heading 0
  o = c.Control(InLine(0, 0.35, 0.02, false, 0.0), 0.1);
  EXPECT_EQ(c.phase(), PushInLineController::Phase::kPush);
  EXPECT_NEAR(o.command.v, PushInLineParams{}.approach_speed, 1e-9);  // not touching: close the gap
  o = c.Control(InLine(0.3, 0.35, 0.0, true, -0.35), 1.0);              // touching, alone
  EXPECT_EQ(o.command.v, 0.0);
  EXPECT_TRUE(c.waiting());
  o = c.Control(InLine(0.3, 0.35, 0.0, true, 0.0), 1.5);  // the teammate touches too
  EXPECT_FALSE(c.waiting());
  EXPECT_NEAR(o.command.v, PushInLineParams{}.push_speed, 1e-9);
  // A contact lost for less than the hold still counts; the lane pulls a robot off it back.
  o = c.Control(InLine(1.3, 0.45, 0.0, false, 0.0), 1.6);
  EXPECT_NEAR(o.command.v, PushInLineParams{}.push_speed, 1e-9);
  EXPECT_LT(o.command.omega, 0.0);
  EXPECT_FALSE(o.done);
  EXPECT_NEAR(o.goal_distance, 3.0, 1e-9);
  o = c.Control(InLine(4.3 - 0.07, 0.35, 0.0, true, 0.0), 30.0);
  EXPECT_TRUE(o.done);
}

// With the box's pose among the inputs, the push ends when the box has gone the distance along the
// line from where it was first seen, whatever this robot's own way (both robots measure the one
// box, so both end together; a contact registered late would make the robot's own count overshoot).
TEST(PushInLineController, DoneWhenTheBoxHasGoneThePushDistance) {
  const ConversionRegistry& conv = ConversionRegistry::Default();
  PushInLineController c(InLineTask(), MotorSchemaParams{}, conv);
  auto in = InLine(0.0, 0.35, 0.0, false, 0.0);
  in.box = Pose2{0.62, -0.35, 0.0};  // first seen at (0.62, 0) in the map
  EXPECT_FALSE(c.Control(in, 0.0).done);
  in = InLine(3.0, 0.35, 0.0, true, 0.0);
  in.box = Pose2{0.42, -0.35, 0.0};  // at (3.42, 0): 2.8 m gone
  MsOutput o = c.Control(in, 20.0);
  EXPECT_FALSE(o.done);
  EXPECT_NEAR(o.goal_distance, 4.0 - 2.8, 1e-9);
  in = InLine(4.2, 0.35, 0.0, true, 0.0);
  in.box = Pose2{0.38, -0.35, 0.0};  // at (4.58, 0): 3.96 m gone, within half the tolerance
  EXPECT_TRUE(c.Control(in, 30.0).done);
}

// The box turned counter-clockwise: its left end lags, so the left robot pushes faster and the
// right one slower. The side is the robot's, relative to the box's centre.
TEST(PushInLineController, TheRobotAtTheLaggingEndPushesFaster) {
  const ConversionRegistry& conv = ConversionRegistry::Default();
  const double turned = 0.1;
  double v[2];
  for (int side = 0; side < 2; ++side) {
    PushInLineController c(InLineTask(), MotorSchemaParams{}, conv);
    const double y = side == 0 ? 0.35 : -0.35;
    auto in = InLine(0.0, y, 0.0, true, 0.0);
    in.box = Pose2{0.42, -y, turned};  // the box centre ahead, in base_link
    c.Control(in, 0.0);                // the box's line starts here
    in.box = Pose2{0.42, -y, turned};
    v[side] = c.Control(in, 0.1).command.v;
  }
  EXPECT_GT(v[0], PushInLineParams{}.push_speed);
  EXPECT_LT(v[1], PushInLineParams{}.push_speed);
}

// Two pushers on the in-memory bus in simulated time, each assigned push-box-in-line (TaskSession:
// the geometries a priori). Each forms a coalition with the other (it needs the other's F_B(box1,
// X)) and evaluates the net torque F_I(box1) through the position RPS from both robots' positions
// and contacts; the second robot with no bumper provides its contact through the third RPS of
// Table 7.6. While only r1 touches, r1 waits and r2 closes the gap; when both touch both push.
TEST(PushInLine, TwoPushersCoordinateByTheNetTorqueOverTheBus) {
  for (const std::string mate : {"pusher_inline", "pusher_inline_no_bumper"}) {
    SCOPED_TRACE(mate);
    agent::MemoryBus bus;
    const TypeRegistry types = LoadTypes(yaml::LoadFile(kConfig + "/types/navigation.yaml"));
    agent::BusTransport n1(bus, "r1", types), n2(bus, "r2", types);
    RobotCapabilities c1 = LoadKind("pusher_inline"), c2 = LoadKind(mate);
    c1.id = "r1";
    c2.id = "r2";
    EntityCatalog e;
    e.objects = {"box", "box1"};
    agent::AgentConfig a1, a2;
    a1.robot_id = "r1";
    a2.robot_id = "r2";
    a1.search_time_s = a2.search_time_s = 0.2;
    agent::CoalitionAgent g1(c1, SchemaCosts{}, e, ReasoningOptions{}, a1, n1),
        g2(c2, SchemaCosts{}, e, ReasoningOptions{}, a2, n2);
    n1.SetSink(&g1);
    n2.SetSink(&g2);
    TaskSession s1(g1, n1, c1, e, ExecutionParams{}, nullptr, nullptr), s2(g2, n2, c2, e, ExecutionParams{}, nullptr, nullptr);
    MsTask t1 = InLineTask(), t2 = InLineTask();
    t1.task_id = "t_r1";
    t2.task_id = "t_r2";
    s1.Assign(t1);
    s2.Assign(t2);
    const bool mate_bumper = mate == "pusher_inline";
    // The box at (0.62, 0) in the map, heading 0; r1 at (0, 0.35) touching it, r2 at (r2x, -0.35).
    auto sensing = [&](double x, double y, bool bumper, bool touching) {
      Perception p;
      p.sensed = {Sensed("F_A(local)", "laser", {}), Sensed("F_G(local)", "gps", {x, y, 0.0}),
                  Sensed("F_R(box1, local)", "fiducial", {0.62 - x, -y, 0.0})};
      if (bumper) p.sensed.push_back(Sensed("F_B(box1, local)", "bumper", Encode(InfoValue::Contact(touching, {0.22, 0.0}))));
      return p;
    };
    double t = 0, r2x = 0.0;
    s1.Start(t);
    s2.Start(t);
    ExecutionStep e1, e2;
    auto step = [&](double r2_at) {
      t += 0.05;
      bus.Deliver(t);
      const Perception p1 = sensing(0.62 - 0.2 - 0.22, 0.35, true, true);
      const Perception p2 = sensing(r2_at, -0.35, mate_bumper, r2_at >= 0.62 - 0.2 - 0.22 - 1e-9);
      g1.UpdateSensed(p1.sensed, t);
      g2.UpdateSensed(p2.sensed, t);
      g1.Step(t);
      g2.Step(t);
      e1 = s1.Step(t, p1);
      e2 = s2.Step(t, p2);
    };
    for (int i = 0; i < 200 && !(e1.action == Alg7Action::kExecuteMs && e2.action == Alg7Action::kExecuteMs &&
                                 e1.command.v == 0.0 && e2.command.v > 0.0);
         ++i)
      step(r2x);
    ASSERT_EQ(e1.action, Alg7Action::kExecuteMs) << Alg7ActionName(e1.action);
    ASSERT_EQ(e2.action, Alg7Action::kExecuteMs) << Alg7ActionName(e2.action);
    ASSERT_TRUE(g1.coalition());
    ASSERT_TRUE(g2.coalition());
    // r1 touches alone: the net torque is its own, clockwise (it pushes left of the centre).
    const auto tau = g1.Evaluate(ParseInstance("F_I(box1)"), t);
    ASSERT_TRUE(tau);
    EXPECT_LT(tau->value.torque, -0.2);
    EXPECT_EQ(e1.command.v, 0.0);  // waits
    EXPECT_GT(e2.command.v, 0.0);  // closes the gap
    // r2 touches: both push.
    r2x = 0.62 - 0.2 - 0.22;
    for (int i = 0; i < 60 && !(e1.command.v > 0.0 && e2.command.v > 0.0); ++i) step(r2x);
    EXPECT_GT(e1.command.v, 0.0);
    EXPECT_GT(e2.command.v, 0.0);
    const auto both = g1.Evaluate(ParseInstance("F_I(box1)"), t);
    ASSERT_TRUE(both);
    EXPECT_NEAR(both->value.torque, 0.0, 0.05);
  }
}

}  // namespace
}  // namespace iq::exec
