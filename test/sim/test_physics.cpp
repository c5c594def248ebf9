// ODE physics and the simulator loop: driving, odometry, pushing, faults.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "iq/sim/simulator.h"
#include "sim_fixtures.h"

namespace iq::sim {
namespace {

using testing::Box;
using testing::EmptyWorld;
using testing::StaticBox;
using testing::TestRobot;

/// Collects what the simulator produces.
struct Recorder : SensorSink {
  int scans = 0, cameras = 0, odoms = 0, bumpers = 0, faults = 0;
  bool bumped = false;
  OdomState last_odom;
  void OnScan(int, const Scan&) override { ++scans; }
  void OnCamera(int, const CameraFrame&) override { ++cameras; }
  void OnOdom(int, const OdomState& o) override { ++odoms, last_odom = o; }
  void OnBumper(int, const BumperState& b) override { ++bumpers, bumped = bumped || b.pressed; }
  void OnFault(const FaultSpec&) override { ++faults; }
};

/// Counts the frames of each camera of a rig.
struct RigRecorder : SensorSink {
  std::map<int, int> frames;  ///< camera -> frames
  std::map<int, double> stamp;
  bool same_stamp = true;     ///< the cameras of one frame share its stamp
  void OnCamera(int, const CameraFrame& f) override {
    ++frames[f.camera];
    if (f.camera > 0) same_stamp = same_stamp && stamp[0] == f.stamp;
    stamp[f.camera] = f.stamp;
  }
};

/// Robot r1 with a rig of three 60 degree cameras at yaw -60, 0, +60 and a fault on `sensor`
/// that stops it at t = 1 s.
World RigWorldWithStop(const std::string& sensor) {
  World w = EmptyWorld();
  w.robots.push_back(testing::RigRobot(1, 0, 0, 0, M_PI / 3, {-M_PI / 3, 0, M_PI / 3}));
  FaultSpec stop;
  stop.time = 1.0;
  stop.kind = FaultSpec::Kind::kSensorStops;
  stop.robot = "r1";
  stop.sensor = sensor;
  w.faults.push_back(stop);
  return w;
}

World NoCameraWorld() {
  World w = EmptyWorld();
  RobotSpec r = TestRobot(1, 0, 0, 0);
  r.camera.reset();
  w.robots.push_back(r);
  return w;
}

void RunFor(Simulator& sim, double seconds, SensorSink* sink, double v = 0, double w = 0,
         int robot = 0) {
  const int steps = static_cast<int>(std::lround(seconds / sim.physics().step()));
  for (int i = 0; i < steps; ++i) {
    sim.SetCmdVel(robot, v, w);
    sim.Step(sink);
  }
}

TEST(PhysicsTest, RobotRestsOnTheFloor) {
  Simulator sim(NoCameraWorld());
  RunFor(sim, 1.0, nullptr);
  const auto p = sim.physics().RobotPose(0);
  EXPECT_NEAR(p.translation().x(), 0.0, 1e-3);
  EXPECT_NEAR(p.translation().z(), 0.0, 5e-3);  // base_link on the floor
}

TEST(PhysicsTest, CommandedVelocityMovesRobotAsOdometrySays) {
  Simulator sim(NoCameraWorld());
  Recorder rec;
  RunFor(sim, 2.0, &rec, 0.4, 0.0);
  const auto p = sim.physics().RobotPose(0);
  // Accelerating at max_force / mass = 10 m/s^2, the robot loses only a few centimetres.
  EXPECT_NEAR(p.translation().x(), 0.8, 0.03);
  EXPECT_NEAR(p.translation().y(), 0.0, 0.01);
  EXPECT_NEAR(rec.last_odom.pose.x, p.translation().x(), 0.01);
  EXPECT_NEAR(rec.last_odom.v, 0.4, 0.01);
  EXPECT_NEAR(rec.odoms, 40, 1);  // 20 Hz for 2 s
  EXPECT_NEAR(rec.scans, 20, 1);  // 10 Hz
}

TEST(PhysicsTest, TurningInPlace) {
  Simulator sim(NoCameraWorld());
  Recorder rec;
  RunFor(sim, 1.5, &rec, 0.0, 1.0);  // within max_angular = 1.5 rad/s
  const auto p = sim.physics().RobotPose(0);
  const double yaw = std::atan2(p.linear()(1, 0), p.linear()(0, 0));
  EXPECT_NEAR(yaw, 1.5, 0.03);
  EXPECT_NEAR(rec.last_odom.pose.yaw, yaw, 0.02);
  EXPECT_NEAR(p.translation().norm(), 0.0, 0.01);
}

TEST(PhysicsTest, DriveLimitsClampCommands) {
  Simulator sim(NoCameraWorld());
  RunFor(sim, 1.0, nullptr, 5.0, 0.0);
  EXPECT_NEAR(sim.physics().RobotTwist(0).x(), 0.6, 0.01);  // max_linear
}

TEST(PhysicsTest, RobotStopsWithoutFreshCommands) {
  Simulator sim(NoCameraWorld());
  RunFor(sim, 0.5, nullptr, 0.4, 0.0);
  for (int i = 0; i < 300; ++i) sim.Step(nullptr);  // 1.5 s without commands
  EXPECT_NEAR(sim.physics().RobotTwist(0).x(), 0.0, 1e-3);
}

TEST(PhysicsTest, RobotDrivingIntoABoxPushesIt) {
  World w = NoCameraWorld();
  w.boxes.push_back(Box(1, 1.0, 0.0, 3.0, 0.4));
  Simulator sim(w);
  Recorder rec;
  RunFor(sim, 4.0, &rec, 0.4, 0.0);
  const auto bodies = sim.GroundTruth();
  const BodyState* box = nullptr;
  for (const auto& b : bodies) {
    if (b.name == "box1") box = &b;
  }
  ASSERT_NE(box, nullptr);
  // Contact after ~0.3 m; the box then moves ahead of the robot.
  EXPECT_GT(box->pose.translation().x(), 1.8);
  EXPECT_NEAR(box->pose.translation().y(), 0.0, 0.1);
  EXPECT_TRUE(rec.bumped);
}

TEST(PhysicsTest, HeavyBoxWithHighFrictionHoldsTheRobot) {
  World w = NoCameraWorld();
  w.boxes.push_back(Box(1, 1.0, 0.0, 100.0, 0.8));  // 785 N of friction > 120 N of traction
  Simulator sim(w);
  RunFor(sim, 3.0, nullptr, 0.4, 0.0);
  EXPECT_LT(sim.physics().RobotPose(0).translation().x(), 0.55);
}

TEST(PhysicsTest, WallStopsTheRobot) {
  World w = NoCameraWorld();
  w.statics.push_back(StaticBox("wall", 1.0, 0.0, 0.0, 0.1, 4.0, 0.5));
  Simulator sim(w);
  RunFor(sim, 4.0, nullptr, 0.4, 0.0);
  EXPECT_NEAR(sim.physics().RobotPose(0).translation().x(), 0.95 - 0.22, 0.02);
}

/// The range of the laser beam nearest straight ahead.
struct AheadRecorder : SensorSink {
  float ahead = -1;
  void OnScan(int, const Scan& s) override {
    const int i = static_cast<int>(std::lround(-s.angle_min / s.angle_increment));
    ahead = s.ranges.at(i);
  }
};

TEST(PhysicsTest, MovingTargetFollowsItsPathAndTheLaserSeesIt) {
  World w = NoCameraWorld();
  StaticSpec t = StaticBox("target1", 3.0, 2.0, 0.0, 0.32, 0.32, 0.6);
  t.kind = "target";
  TargetPath path;
  path.waypoints = {{3.0, -2.0, 0.5, 0.0, 0}};  // crosses the robot's line of sight at t = 4 s
  t.path = path;
  w.statics.push_back(t);
  Simulator sim(w);
  AheadRecorder rec;
  RunFor(sim, 2.0, &rec);
  const auto at = [&] {
    for (const auto& b : sim.GroundTruth()) {
      if (b.name == "target1") return b;
    }
    return BodyState{};
  };
  EXPECT_NEAR(at().pose.translation().y(), 1.0, 0.01);
  EXPECT_NEAR(at().linear_velocity.y(), -0.5, 1e-9);
  EXPECT_TRUE(std::isinf(rec.ahead)) << rec.ahead;  // nothing ahead yet
  RunFor(sim, 2.0, &rec);
  EXPECT_NEAR(at().pose.translation().y(), 0.0, 0.01);
  // The laser (at x = 0.15) sees the target's near face, 3.0 - 0.16 - 0.15 m ahead.
  EXPECT_NEAR(rec.ahead, 2.69, 0.03);
  RunFor(sim, 6.0, &rec);
  EXPECT_NEAR(at().pose.translation().y(), -2.0, 0.01);
  EXPECT_NEAR(at().pose.translation().x(), 3.0, 1e-9);
}

TEST(FaultTest, StoppedSensorStopsAndDeadRobotStops) {
  World w = NoCameraWorld();
  FaultSpec stop;
  stop.time = 1.0;
  stop.kind = FaultSpec::Kind::kSensorStops;
  stop.robot = "r1";
  stop.sensor = "laser";
  w.faults.push_back(stop);
  Simulator sim(w);
  Recorder rec;
  RunFor(sim, 1.0, &rec, 0.3, 0.0);
  const int before = rec.scans;
  EXPECT_GE(before, 9);
  RunFor(sim, 1.0, &rec, 0.3, 0.0);
  EXPECT_EQ(rec.scans, before);  // no scan after the failure
  EXPECT_EQ(rec.faults, 1);
  EXPECT_EQ(sim.Health(0, "laser"), SensorHealth::kStopped);
  EXPECT_GT(rec.odoms, 30);  // other sensors go on

  FaultSpec die;
  die.time = 0;
  die.kind = FaultSpec::Kind::kRobotDies;
  die.robot = "r1";
  sim.InjectFault(die);
  sim.Step(&rec);
  const int odoms = rec.odoms;
  RunFor(sim, 1.0, &rec, 0.3, 0.0);
  EXPECT_EQ(rec.odoms, odoms);
  EXPECT_NEAR(sim.physics().RobotTwist(0).x(), 0.0, 1e-3);  // it brakes and stays
}

TEST(FaultTest, CameraFaultStopsEveryCameraOfTheRig) {
  Simulator sim(RigWorldWithStop("camera"));
  RigRecorder rec;
  RunFor(sim, 1.0, &rec);
  ASSERT_EQ(rec.frames.size(), 3u);
  for (const auto& [c, n] : rec.frames) EXPECT_GE(n, 9) << c;  // 10 Hz each
  EXPECT_EQ(rec.frames[0], rec.frames[2]);
  EXPECT_TRUE(rec.same_stamp);
  const auto before = rec.frames;
  RunFor(sim, 1.0, &rec);
  EXPECT_EQ(rec.frames, before);  // the whole rig stopped
  EXPECT_EQ(sim.Health(0, "camera"), SensorHealth::kStopped);
}

TEST(FaultTest, OneCameraOfARigCanStopAlone) {
  Simulator sim(RigWorldWithStop("camera_1"));
  RigRecorder rec;
  RunFor(sim, 1.0, &rec);
  const auto before = rec.frames;
  ASSERT_EQ(before.size(), 3u);
  RunFor(sim, 1.0, &rec);
  EXPECT_EQ(rec.frames[1], before.at(1));  // camera_1 stopped
  EXPECT_GE(rec.frames[0], before.at(0) + 9);  // the others go on at 10 Hz
  EXPECT_GE(rec.frames[2], before.at(2) + 9);
  EXPECT_EQ(sim.Health(0, "camera_1"), SensorHealth::kStopped);
  EXPECT_EQ(sim.Health(0, "camera_0"), SensorHealth::kOk);
  EXPECT_EQ(sim.Health(0, "camera"), SensorHealth::kOk);
}

TEST(FaultTest, GarbageLaserReadsNothingLikeTheWorld) {
  World w = NoCameraWorld();
  w.statics.push_back(StaticBox("wall", 3.0, 0.0, 0.0, 0.1, 20.0, 0.5));
  Simulator sim(w);
  const Scan good = sim.CastLaser(0);
  FaultSpec g;
  g.kind = FaultSpec::Kind::kSensorGarbage;
  g.robot = "r1";
  g.sensor = "laser";
  sim.InjectFault(g);
  struct Last : SensorSink {
    Scan scan;
    int n = 0;
    void OnScan(int, const Scan& s) override { scan = s, ++n; }
  } last;
  RunFor(sim, 0.3, &last);
  ASSERT_GT(last.n, 0);
  const size_t mid = good.ranges.size() / 2;
  int far_off = 0;
  for (size_t i = mid - 10; i <= mid + 10; ++i) {
    far_off += std::abs(last.scan.ranges[i] - good.ranges[i]) > 0.2;
  }
  EXPECT_GT(far_off, 15);
}

TEST(FaultTest, ObstacleAppears) {
  World w = NoCameraWorld();
  Simulator sim(w);
  Scan s = sim.CastLaser(0);
  EXPECT_FALSE(std::isfinite(s.ranges[90]));  // nothing ahead
  FaultSpec o;
  o.time = 0.1;
  o.kind = FaultSpec::Kind::kObstacleAppears;
  o.obstacle = StaticBox("blocker", 2.0, 0.0, 0.0, 0.2, 1.0, 0.5);
  sim.InjectFault(o);
  RunFor(sim, 0.2, nullptr);
  s = sim.CastLaser(0);
  EXPECT_NEAR(s.ranges[90], 2.0 - 0.1 - 0.15, 0.01);
}

}  // namespace
}  // namespace iq::sim
