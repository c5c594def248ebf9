// Unit tests of the track MS (exec/track.hpp): the last seen position carried by odometry, the
// VFH baseline's polar histogram, valleys and steering on scans recorded with sim_ode's ray-cast
// laser in a Table 7.7 world, the IQ tracker (Algorithm 4) on recorded sightings, the tracker
// registry, and the controller on evaluated inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "iq/exec/iq_execution.hpp"
#include "iq/exec/track.hpp"
#include "iq/sim/simulator.h"

namespace iq::exec {
namespace {

const std::string kConfig = IQ_CONFIG_DIR;

/// A scan of sim_ode's laser (ODE ray casts) from r1 placed at `pose` in Table 7.7's world
/// `config`, with the target standing at `target` (map), as base_link points (what robot_agent
/// makes of the scan topic).
std::vector<Eigen::Vector2d> RecordedScan(int config, const sim::Pose2& pose, const sim::Pose2& target) {
  sim::World w = sim::LoadWorld(kConfig + "/scenarios/worlds/table7_7_config" + std::to_string(config) + ".yaml");
  w.robots[0].pose = pose;
  for (auto& s : w.statics) {
    if (s.kind == "target") s.pose = target, s.path.reset();
  }
  w.robots[0].camera.reset();  // the laser only
  struct Sink : sim::SensorSink {
    sim::Scan scan;
    bool got = false;
    void OnScan(int, const sim::Scan& s) override { scan = s, got = true; }
  } sink;
  sim::Simulator simulator(w);
  for (int i = 0; i < 200 && !sink.got; ++i) simulator.Step(&sink);
  EXPECT_TRUE(sink.got);
  std::vector<Eigen::Vector2d> pts;
  const auto& m = w.robots[0].laser->mount;
  for (size_t i = 0; i < sink.scan.ranges.size(); ++i) {
    const double r = sink.scan.ranges[i];
    if (!std::isfinite(r)) continue;
    const double a = sink.scan.angle_min + static_cast<double>(i) * sink.scan.angle_increment;
    pts.emplace_back(m.x + r * std::cos(a), m.y + r * std::sin(a));
  }
  return pts;
}

// --- TargetMemory ---------------------------------------------------------------------------------

TEST(TargetMemoryTest, LastSeenPositionIsCarriedByOdometryThenReachedOrForgotten) {
  TargetMemory memory(5.0, 0.45);
  EXPECT_FALSE(memory.Remembered(0.0, Pose2{}));
  // Seen 2 m ahead, 1 m to the left, while the robot stands at the odometry origin.
  memory.Update(1.0, Pose2{}, Eigen::Vector2d(2.0, 1.0));
  // Lost: the robot drove 1 m forward and turned left by 90 degrees.
  memory.Update(2.0, Pose2{1.0, 0.0, M_PI / 2}, std::nullopt);
  auto at = memory.Remembered(2.0, Pose2{1.0, 0.0, M_PI / 2});
  ASSERT_TRUE(at);
  EXPECT_NEAR(at->x(), 1.0, 1e-9);   // now 1 m ahead
  EXPECT_NEAR(at->y(), -1.0, 1e-9);  // and 1 m to the right
  EXPECT_NEAR(memory.SinceSeen(2.0), 1.0, 1e-12);
  // Gone to: within reach_m of it, the target is not there; it stays reached.
  EXPECT_FALSE(memory.Remembered(3.0, Pose2{2.0, 0.8, 0.0}));
  EXPECT_FALSE(memory.Remembered(3.1, Pose2{0.0, 0.0, 0.0}));
  // Seen again, then forgotten memory_s after.
  memory.Update(4.0, Pose2{}, Eigen::Vector2d(3.0, 0.0));
  EXPECT_TRUE(memory.Remembered(8.9, Pose2{}));
  EXPECT_FALSE(memory.Remembered(9.1, Pose2{}));
}

// --- VFH ------------------------------------------------------------------------------------------

TEST(VfhTest, HistogramSmoothingAndValleysOnSyntheticDensities) {
  VfhParams p;  // 72 sectors of 5 degrees
  EXPECT_EQ(SectorOf(0.0, p), 36);
  EXPECT_EQ(SectorOf(-M_PI + 1e-6, p), 0);
  EXPECT_NEAR(BearingOf(36, p), 2.5 * M_PI / 180, 1e-12);
  // One point 1 m ahead, no enlargement beyond its own sector at r = 0: magnitude a - b d = 0.5.
  p.robot_radius = 1e-6;
  const auto h = PolarHistogram({{1.0, 0.01}}, p);
  EXPECT_NEAR(h[36], 0.5, 1e-4);  // d = 1.00005
  double total = 0;
  for (double v : h) total += v;
  EXPECT_NEAR(total, 0.5, 1e-4);
  // Smoothing with l = 2 spreads it over five sectors with weights 1 2 3 2 1 / 5.
  const auto s = SmoothHistogram(h, 2);
  EXPECT_NEAR(s[36], 0.3, 1e-4);
  EXPECT_NEAR(s[35], 0.2, 1e-4);
  EXPECT_NEAR(s[38], 0.1, 1e-4);
  EXPECT_NEAR(s[39], 0.0, 1e-12);
  // Two blocked runs make two valleys; the one across index 0 is kept whole.
  std::vector<double> d(72, 0.0);
  for (int k = 10; k <= 20; ++k) d[k] = 2.0;
  for (int k = 50; k <= 60; ++k) d[k] = 2.0;
  const auto valleys = CandidateValleys(d, 1.0);
  ASSERT_EQ(valleys.size(), 2u);
  EXPECT_EQ(valleys[0].first, 21);
  EXPECT_EQ(valleys[0].last, 49);
  EXPECT_EQ(valleys[1].first, 61);
  EXPECT_EQ(valleys[1].last, 9);
  EXPECT_EQ(valleys[1].size, 21);
  EXPECT_EQ(CandidateValleys(std::vector<double>(72, 0.0), 1.0).size(), 1u);
}

TEST(VfhTest, RecordedScanBlocksThePillarAheadAndSteersRoundIt) {
  // Config 1: r1 1 m behind pillar1 (radius 0.25 at (-1.0, -0.8)), facing it; the wall behind
  // is beyond the active window.
  const auto pts = RecordedScan(1, sim::Pose2{-2.0, -0.8, 0.0}, sim::Pose2{0.5, -0.8, 0.0});
  ASSERT_GT(pts.size(), 20u);
  VfhParams p;
  const auto h = SmoothHistogram(PolarHistogram(pts, p), p.smoothing);
  EXPECT_GT(h[SectorOf(0.0, p)], p.threshold);             // the pillar ahead
  EXPECT_LT(h[SectorOf(M_PI / 3, p)], p.threshold);        // free at 60 degrees left
  EXPECT_LT(h[SectorOf(-M_PI / 3, p)], p.threshold);       // and right
  const auto valleys = CandidateValleys(h, p.threshold);
  ASSERT_GE(valleys.size(), 1u);
  for (const auto& v : valleys) EXPECT_GE(std::abs(std::remainder(BearingOf(v.first, p) - 0.0, 2 * M_PI)), 0.2);
  // A target right behind the pillar: VFH steers past the pillar's edge, not into it.
  const auto steer = VfhSteering(h, valleys, 0.0, p);
  ASSERT_TRUE(steer);
  EXPECT_GT(std::abs(*steer), 0.35);  // asin((0.25 + 0.3) / 0.85) ~ 0.7 rad is the blocked half-width
  EXPECT_LT(std::abs(*steer), 1.6);
  // With a target well to the left in free space, VFH heads for the target itself.
  const auto left = VfhSteering(h, valleys, 1.2, p);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, 1.2, 0.15);
}

TEST(VfhTest, TrackerMinimisesDistanceAndAngleErrors) {
  TrackParams tp;
  MotorSchemaParams sp;
  VfhTracker vfh(tp, sp);
  const std::vector<Eigen::Vector2d> none;
  // Far, to the left: forward and turning left.
  Command u = vfh.Step(TrackInputs{{3.0, 1.0}, &none});
  EXPECT_GT(u.v, 0.0);
  EXPECT_GT(u.omega, 0.0);
  // At the desired range ahead: no speed.
  u = vfh.Step(TrackInputs{{tp.min_range, 0.0}, &none});
  EXPECT_NEAR(u.v, 0.0, 1e-9);
  // Behind: turn on the spot.
  u = vfh.Step(TrackInputs{{-2.0, -0.3}, &none});
  EXPECT_NEAR(u.v, 0.0, 1e-9);
  EXPECT_LT(u.omega, 0.0);
}

// --- the IQ tracker (Algorithm 4) ------------------------------------------------------------------

TrackParams Camera60() {
  TrackParams t;
  t.model.max_range = 5.0;
  t.model.max_angle = M_PI / 6;  // 60 degree camera
  t.uncertainty_samples = 10;
  t.seed = 5;
  return t;
}

TEST(IqTrackerTest, TurnsJustEnoughTowardsATargetNearTheEdgeOfTheView) {
  MotorSchemaParams sp;
  sp.v_max = 0.4;
  sp.omega_max = 1.2;
  IqTracker iq(Camera60(), sp);
  const std::vector<Eigen::Vector2d> none;
  // A sighting at 2.5 m, 25 degrees left (the edge of the 30 degree half view).
  const Eigen::Vector2d target(2.5 * std::cos(0.436), 2.5 * std::sin(0.436));
  const Command u = iq.Step(TrackInputs{target, &none});
  EXPECT_GT(u.v, 0.0);
  EXPECT_GT(u.omega, 0.0);
  EXPECT_GT(iq.last_choice().best_quality, 0.0);
  // Every other command predicts at most the chosen measure.
  for (double q : iq.last_choice().qualities) EXPECT_LE(q, iq.last_choice().best_quality + 1e-12);
}

TEST(IqTrackerTest, KeepsTheCameraNearLimitAndGoesToATargetLostBehind) {
  MotorSchemaParams sp;
  IqTracker iq(Camera60(), sp);
  const std::vector<Eigen::Vector2d> none;
  // Inside min_range ahead: does not drive into it.
  Command u = iq.Step(TrackInputs{{0.6, 0.05}, &none});
  EXPECT_NEAR(u.v, 0.0, 1e-9);
  // Last seen behind on the right: no command brings it into view within the horizon, so it
  // goes to it, turning right.
  u = iq.Step(TrackInputs{{-1.5, -1.0}, &none});
  EXPECT_DOUBLE_EQ(iq.last_choice().best_quality, 0.0);
  EXPECT_LT(u.omega, 0.0);
}

TEST(IqTrackerTest, PredictsMoreTurningAwayFromAPillarBesideTheLineOfSightInARecordedScan) {
  // Config 1: pillar1 2 m ahead of r1 and 0.5 m to its right, its near face within the risk
  // radius of the line of sight to the target 3.5 m ahead (the target stands there in the scan).
  const auto pts = RecordedScan(1, sim::Pose2{-3.0, -0.3, 0.0}, sim::Pose2{0.5, -0.3, 0.0});
  MotorSchemaParams sp;
  sp.v_max = 0.4;
  sp.omega_max = 1.2;
  IqTracker iq(Camera60(), sp);
  iq.Step(TrackInputs{{3.5, 0.0}, &pts});
  const auto& c = iq.last_choice();
  ASSERT_GT(c.best_quality, 0.0);
  // At every speed, turning away from the pillar (left) predicts a higher measure than turning
  // as much towards it (Fig. 4.1 (b): "curve a little to reduce the blocking risk"), and
  // standing still is predicted below driving on (the measure grows as the range shrinks).
  const auto quality = [&](double v, double omega) {
    for (size_t k = 0; k < c.commands.size(); ++k) {
      if (std::abs(c.commands[k].v - v) < 1e-9 && std::abs(c.commands[k].omega - omega) < 1e-9) return c.qualities[k];
    }
    ADD_FAILURE() << "no command " << v << ", " << omega;
    return -1.0;
  };
  for (double v : {0.4 / 3, 0.8 / 3, 0.4}) EXPECT_GT(quality(v, 0.3), quality(v, -0.3)) << "v " << v;
  EXPECT_GT(c.best_quality, quality(0.0, 0.0));
  EXPECT_GT(c.best.v, 0.0);
}

// --- registry and controller -------------------------------------------------------------------------

TEST(TrackerRegistryTest, IqAndVfhAreRegisteredAndAnUnknownNameIsAClearError) {
  EXPECT_NO_THROW(CheckTracker("iq"));
  EXPECT_NO_THROW(CheckTracker("vfh"));
  try {
    CheckTracker("potential-fields");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no tracker 'potential-fields' is registered (registered: iq, vfh)");
  }
  EXPECT_TRUE(MsRegistry::Default().Find("track"));
}

TEST(TrackControllerTest, TracksTheTargetOfTheEvaluatedInputs) {
  MsTask task;
  task.ms_class = "track";
  task.track = Camera60();
  task.track.target = "target1";
  task.track.tracker = "iq";
  const ConversionRegistry& conv = ConversionRegistry::Default();
  MotorSchemaParams sp;
  const auto controller = MsRegistry::Default().Make(task, sp, conv);
  EXPECT_TRUE(controller->ImprovesItself());
  EvaluatedInputs values;
  MsInputs in;
  const std::vector<Eigen::Vector2d> none;
  in.values = &values;
  in.laser_points = &none;
  EXPECT_FALSE(controller->Step(in).has_inputs);
  values[ParseInstance("F_R(target1, local)")] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{2.0, -0.5, 0.0}), 0.6};
  const MsOutput out = controller->Step(in);
  EXPECT_TRUE(out.has_inputs);
  EXPECT_FALSE(out.done);
  EXPECT_NEAR(out.goal_distance, std::hypot(2.0, 0.5), 1e-9);
  EXPECT_LT(out.command.omega, 0.0);  // towards the target on the right
}

}  // namespace
}  // namespace iq::exec
