// Unit tests of the explore and monitor MS classes (exec/explore.hpp, Fig. 7.2) on constructed
// sightings and laser points: which sightings are teammates, the search with nobody in view, the
// connectivity constraint (a kept teammate stays in the keep region after the chosen command),
// closing in on a far teammate, obstacles and separation, the seeded wander, and monitor's
// F_G(target) report. Nothing here depends on timing.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "iq/exec/explore.hpp"
#include "iq/exec/iq_execution.hpp"

namespace iq::exec {
namespace {

ExploreParams Params() {
  ExploreParams p;
  p.model.max_range = 3.5;
  p.model.max_angle = M_PI / 6;  // a 60 degree camera
  p.v_max = 0.3;
  p.omega_max = 1.0;
  p.objects = {"target1", "goal"};
  return p;
}

agent::SensedValue Sighting(const std::string& who, double x, double y) {
  agent::SensedValue v;
  v.info = ParseInstance("F_R(" + who + ", local)");
  v.sensor = "fiducial";
  v.payload = {x, y, 0.0};
  v.quality = 0.5;
  return v;
}

/// `at` (base_link now) after executing `u` for `dt`.
Eigen::Vector2d After(const Command& u, double dt, const Eigen::Vector2d& at) {
  const Pose2 q = PredictDiffDrive(Pose2{0, 0, 0}, u, dt);
  const double dx = at.x() - q.x, dy = at.y() - q.y, c = std::cos(q.theta), s = std::sin(q.theta);
  return {c * dx + s * dy, -s * dx + c * dy};
}

TEST(ExploreTest, TeammatesAreTheSightingsOfEntitiesThatAreNotObjects) {
  std::vector<agent::SensedValue> sensed{Sighting("r2", 2, 0), Sighting("target1", 1, 1), Sighting("goal", 3, 0)};
  agent::SensedValue laser;
  laser.info = ParseInstance("F_A(local)");
  sensed.push_back(laser);
  agent::SensedValue nan = Sighting("r3", std::nan(""), 0);
  sensed.push_back(nan);
  const auto t = SeenTeammates(sensed, Params().objects);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].id, "r2");
  EXPECT_DOUBLE_EQ(t[0].at.x(), 2.0);
}

TEST(ExploreTest, WithNobodyInViewItTurnsOnTheSpotTowardsTheLastSighting) {
  const ExploreParams p = Params();
  const auto never = ExploreController::Choose(p, {}, {}, 0.0, 0.0, std::nullopt);
  EXPECT_EQ(never.mode, "search");
  EXPECT_DOUBLE_EQ(never.command.v, 0.0);
  EXPECT_NEAR(never.command.omega, p.search_omega, 1e-12);
  const auto right = ExploreController::Choose(p, {}, {}, 0.0, 0.0, -1.2);  // last seen to the right
  EXPECT_DOUBLE_EQ(right.command.v, 0.0);
  EXPECT_LT(right.command.omega, 0.0);
  const auto left = ExploreController::Choose(p, {}, {}, 0.0, 0.0, 0.05);
  EXPECT_GT(left.command.omega, 0.0);
}

TEST(ExploreTest, ACommandThatWouldLoseTheOnlyKeptTeammateIsNotTaken) {
  const ExploreParams p = Params();
  // r2 2 m ahead, near the left edge of the view; the wander heading points straight right.
  const SeenTeammate r2{"r2", Eigen::Vector2d(2.0 * std::cos(0.4), 2.0 * std::sin(0.4))};
  ASSERT_TRUE(InKeepRegion(p, r2.at));
  const auto c = ExploreController::Choose(p, {r2}, {}, -M_PI / 2, 0.0, std::nullopt);
  EXPECT_EQ(c.mode, "wander");
  EXPECT_TRUE(c.feasible);
  EXPECT_TRUE(InKeepRegion(p, After(c.command, p.predict_dt, r2.at)));
  // With the constraint gone (r2 only a far sighting outside the keep region) a sharp right turn
  // would be free; here it would have lost r2: the chosen turn is gentler than the sharpest.
  EXPECT_GT(c.command.omega, -p.omega_max);
}

TEST(ExploreTest, AFarTeammateIsClosedInOn) {
  const ExploreParams p = Params();
  // r2 at 3.3 m (beyond 0.8 of the 3.5 m range), a little to the left.
  const SeenTeammate r2{"r2", Eigen::Vector2d(3.3 * std::cos(0.3), 3.3 * std::sin(0.3))};
  ASSERT_FALSE(InKeepRegion(p, r2.at));
  const auto c = ExploreController::Choose(p, {r2}, {}, M_PI, 0.0, std::nullopt);  // wander: behind
  EXPECT_EQ(c.mode, "close-in");
  EXPECT_GT(c.command.v, 0.0);
  EXPECT_LT(After(c.command, p.predict_dt, r2.at).norm(), r2.at.norm());
}

TEST(ExploreTest, ItNeitherDrivesIntoAnObstacleNorOntoATeammate) {
  const ExploreParams p = Params();
  // A wall 0.45 m ahead across the whole front; r2 in view 2 m ahead-left; wander straight on.
  std::vector<Eigen::Vector2d> wall;
  for (double y = -1.5; y <= 1.5; y += 0.05) wall.push_back({0.45, y});
  const SeenTeammate r2{"r2", Eigen::Vector2d(1.8, 0.6)};
  const auto c = ExploreController::Choose(p, {r2}, wall, 0.0, 0.0, std::nullopt);
  EXPECT_DOUBLE_EQ(c.command.v, 0.0);
  // A teammate 0.6 m straight ahead, wander straight on: it does not go forward onto it.
  const SeenTeammate close{"r3", Eigen::Vector2d(0.6, 0.0)};
  const auto d = ExploreController::Choose(p, {close}, {}, 0.0, 0.0, std::nullopt);
  EXPECT_GE(After(d.command, p.predict_dt, close.at).norm(), 0.6 - 1e-9);
}

TEST(ExploreTest, TheWanderHeadingIsSeededFromTheTask) {
  MsTask t;
  t.ms_class = "explore";
  t.explore = Params();
  t.explore.seed = 7;
  ExploreController a(t), b(t);
  t.explore.seed = 8;
  ExploreController c(t);
  const std::vector<Eigen::Vector2d> none;
  const std::vector<agent::SensedValue> sensed{Sighting("r2", 2.0, 0.0)};
  MsInputs in;
  in.laser_points = &none;
  in.sensed = &sensed;
  for (double now = 0; now < 20; now += 0.1) {
    in.now_s = now;
    const MsOutput oa = a.Step(in), ob = b.Step(in);
    c.Step(in);
    ASSERT_TRUE(oa.has_inputs);
    EXPECT_FALSE(oa.done);
    EXPECT_DOUBLE_EQ(oa.command.v, ob.command.v);
    EXPECT_DOUBLE_EQ(oa.command.omega, ob.command.omega);
    in.last_command = oa.command;
  }
  EXPECT_EQ(a.wander_heading(), b.wander_heading());
  EXPECT_NE(a.wander_heading(), c.wander_heading());
  EXPECT_TRUE(a.ActsWithoutCoalition());
}

TEST(MonitorTest, ReportsTheTargetsGlobalPositionWhenTheCoalitionProvidesIt) {
  MsTask t;
  t.ms_class = "monitor";
  t.track.target = "target1";
  t.explore = Params();
  ConversionRegistry conv;
  MonitorController m(t, conv);
  const std::vector<Eigen::Vector2d> none;
  const std::vector<agent::SensedValue> sensed;
  EvaluatedInputs values;
  MsInputs in;
  in.laser_points = &none;
  in.sensed = &sensed;
  in.values = &values;
  EXPECT_TRUE(m.Step(in).provided.empty());
  values[ParseInstance("F_G(target1)")] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{1.5, -2.0, 0.3}), 0.4};
  values[ParseInstance("F_G(target2)")] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{9, 9, 0}), 0.4};
  in.now_s = 0.1;
  const MsOutput o = m.Step(in);
  ASSERT_EQ(o.provided.size(), 1u);
  EXPECT_EQ(o.provided[0].info, "F_G(target1)");
  EXPECT_DOUBLE_EQ(o.provided[0].x, 1.5);
  EXPECT_DOUBLE_EQ(o.provided[0].y, -2.0);
  EXPECT_DOUBLE_EQ(o.provided[0].quality, 0.4);
  EXPECT_TRUE(o.has_inputs);
}

TEST(MonitorTest, RegisteredAsContinuousClasses) {
  EXPECT_TRUE(MsRegistry::Default().Continuous("explore"));
  EXPECT_TRUE(MsRegistry::Default().Continuous("monitor"));
  EXPECT_TRUE(MsRegistry::Default().Continuous("track"));
  EXPECT_FALSE(MsRegistry::Default().Continuous("goto-global"));
  EXPECT_NO_THROW(CheckMsClass("monitor"));
}

}  // namespace
}  // namespace iq::exec
