// Unit tests of the execution layer (iq_exec): motor schemas, Algorithm 3, Algorithm 7's
// decisions on synthetic IQ values, the IQ measure from laser samples, MinIIS kernels of the
// configured MS classes, marker geometry, GPS/odometry registration, and Algorithm 7 driving a
// real CoalitionAgent of a single robot.
#include <gtest/gtest.h>

#include <memory>

#include <cmath>
#include <fstream>
#include <iostream>

#include "iq/agent/coalition_agent.hpp"
#include "iq/core/config.hpp"
#include "iq/exec/formation_control.hpp"
#include "iq/agent/memory_bus.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/robot_io.hpp"
#include "iq/exec/task_session.hpp"
#include "iq/exec/localization.hpp"
#include "iq/exec/motor_schemas.hpp"
#include "iq/yaml/reader.hpp"

namespace iq::exec {
namespace {

const std::string kConfig = IQ_CONFIG_DIR;

TEST(MotorSchemas, GotoRelativeTurnsTowardsGoalAndStopsThere) {
  MotorSchemaParams p;
  const Command ahead = GotoRelative({3.0, 0.0}, {}, 0.3, p);
  EXPECT_NEAR(ahead.v, p.v_max, 1e-9);
  EXPECT_NEAR(ahead.omega, 0.0, 1e-9);
  const Command left = GotoRelative({0.5, 2.0}, {}, 0.3, p);
  EXPECT_GT(left.omega, 0.5);
  const Command behind = GotoRelative({-2.0, -0.1}, {}, 0.3, p);
  EXPECT_EQ(behind.v, 0.0);  // turn on the spot first
  EXPECT_LT(behind.omega, 0.0);
  const Command there = GotoRelative({0.2, 0.1}, {}, 0.3, p);
  EXPECT_EQ(there.v, 0.0);
  EXPECT_EQ(there.omega, 0.0);
}

// A goal close behind (an overshoot: the robot's estimate lagged while it drove) is reached by
// backing up, heading kept, so that whatever its camera sees ahead stays in view; a goal far
// behind, or behind and well to the side, is still turned to first.
TEST(MotorSchemas, GotoRelativeBacksUpToAGoalCloseBehind) {
  MotorSchemaParams p;
  const Command back = GotoRelative({-0.45, 0.0}, {}, 0.1, p);
  EXPECT_LT(back.v, 0.0);
  EXPECT_GE(back.v, -p.reverse_speed_fraction * p.v_max - 1e-9);
  EXPECT_NEAR(back.omega, 0.0, 1e-9);
  // Behind and a little to the left: the tail turns towards it (the robot turns right).
  const Command back_left = GotoRelative({-0.6, 0.15}, {}, 0.1, p);
  EXPECT_LT(back_left.v, 0.0);
  EXPECT_LT(back_left.omega, 0.0);
  // Executed, the backing-up command brings the robot closer.
  const Pose2 after = PredictDiffDrive(Pose2{0, 0, 0}, back_left, 0.5);
  EXPECT_LT((Eigen::Vector2d(-0.6, 0.15) - Eigen::Vector2d(after.x, after.y)).norm(),
            Eigen::Vector2d(-0.6, 0.15).norm());
  // Beyond the reverse radius, or behind at the side: turn on the spot as before.
  EXPECT_EQ(GotoRelative({-p.reverse_radius - 0.2, 0.0}, {}, 0.1, p).v, 0.0);
  EXPECT_EQ(GotoRelative({-0.3, -0.5}, {}, 0.1, p).v, 0.0);
  // With reversing off (reverse_radius 0), never backwards.
  MotorSchemaParams no_reverse = p;
  no_reverse.reverse_radius = 0.0;
  EXPECT_EQ(GotoRelative({-0.45, 0.0}, {}, 0.1, no_reverse).v, 0.0);
}

TEST(MotorSchemas, ObstacleOnTheWayIsAvoided) {
  MotorSchemaParams p;
  // A wall segment straight ahead, slightly to the right: the robot must veer left and slow down.
  std::vector<Eigen::Vector2d> wall;
  for (double y = -0.5; y <= 0.1; y += 0.05) wall.emplace_back(0.45, y);
  const Command free = GotoRelative({4.0, 0.0}, {}, 0.3, p);
  const Command blocked = GotoRelative({4.0, 0.0}, wall, 0.3, p);
  EXPECT_GT(blocked.omega, 0.1);
  EXPECT_LT(blocked.v, free.v);
  // Points behind the robot do not matter.
  std::vector<Eigen::Vector2d> behind{{-0.4, 0.0}, {-0.3, 0.1}};
  const Command b = GotoRelative({4.0, 0.0}, behind, 0.3, p);
  EXPECT_NEAR(b.v, free.v, 1e-9);
}

TEST(MotorSchemas, GotoGlobalUsesThePose) {
  MotorSchemaParams p;
  // Robot at (1, 1) facing +y; goal at (1, 4) is straight ahead.
  const Command u = GotoGlobal(Pose2{1, 1, M_PI / 2}, {1.0, 4.0}, {}, 0.3, p);
  EXPECT_NEAR(u.omega, 0.0, 1e-9);
  EXPECT_GT(u.v, 0.0);
  // Facing -y, the same goal is behind: turn.
  const Command t = GotoGlobal(Pose2{1, 1, -M_PI / 2 + 0.1}, {1.0, 4.0}, {}, 0.3, p);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_GT(std::abs(t.omega), 0.5);
}

TEST(MotorSchemas, MaintainFormationHoldsTheOffset) {
  MotorSchemaParams p;
  // Reference 1.5 m ahead, same heading; keep 1.2 m behind it: the desired spot is 0.3 m ahead.
  const Command follow = MaintainFormation(Pose2{1.5, 0.0, 0.0}, {-1.2, 0.0}, {}, p);
  EXPECT_GT(follow.v, 0.0);
  EXPECT_NEAR(follow.omega, 0.0, 1e-9);
  // Already in place: only the heading is aligned with the reference.
  const Command hold = MaintainFormation(Pose2{1.2 * std::cos(0.3), 1.2 * std::sin(0.3), 0.3}, {-1.2, 0.0}, {}, p);
  EXPECT_EQ(hold.v, 0.0);
  EXPECT_GT(hold.omega, 0.0);
  // Too close (desired spot behind): do not drive into the reference.
  const Command close = MaintainFormation(Pose2{1.0, 0.0, 0.0}, {-1.2, 0.0}, {}, p);
  EXPECT_EQ(close.v, 0.0);
  // A spot 0.15 m away beside the robot: a gentle turn, not a spin at omega_max.
  const Command near = MaintainFormation(Pose2{1.2, 0.15, 0.0}, {-1.2, 0.0}, {}, p);
  EXPECT_GT(near.omega, 0.0);
  EXPECT_LE(near.omega, 0.5 * p.omega_max + 1e-9);
  // Reference at our position turned left by 90 deg: its right-hand side (0, -1) is our (1, 0).
  const Command side = MaintainFormation(Pose2{0.0, 0.0, M_PI / 2}, {0.0, -1.0}, {}, p);
  EXPECT_GT(side.v, 0.0);
  EXPECT_NEAR(side.omega, 0.0, 1e-9);
}

TEST(MotorSchemas, PoseInverseAndComposition) {
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 id = ComposePose(a, InversePose(a));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  const Pose2 b{0.5, 0.5, -1.0};
  const Pose2 ab = ComposePose(a, b);
  const Pose2 back = ComposePose(InversePose(a), ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
}

InformationInstance Fr(const std::string& a, const std::string& b) {
  return ParseInstance("F_R(" + a + ", " + b + ")");
}

TEST(Algorithm3, BreadthFirstFromTheLeader) {
  // L sees A (L's sensor), B sees A (B's sensor), C and D are linked only to each other, E tracks
  // a moving target.
  std::vector<ConstraintLink> c{
      {Fr("A", "L"), "L", {"L", "A"}, false},
      {Fr("A", "B"), "B", {"A", "B"}, false},
      {Fr("D", "C"), "C", {"C", "D"}, false},
      {ParseInstance("F_R(target1, E)"), "E", {"E"}, true},
  };
  const auto acts = MaintainConstraints("L", c, {}, [](const std::string& r, const InformationInstance&) {
    return r == "B";
  });
  ASSERT_EQ(acts.size(), 4u);
  EXPECT_EQ(acts[0].robot, "L");
  EXPECT_FALSE(acts[0].ms_delta);
  EXPECT_EQ(acts[1].robot, "A");
  EXPECT_TRUE(acts[1].ms_delta);
  EXPECT_EQ(acts[1].info_from, "L");  // A cannot retrieve F_R(A, L): L sends it
  EXPECT_EQ(acts[1].linked_to, "L");
  EXPECT_EQ(acts[2].robot, "B");
  EXPECT_EQ(acts[2].linked_to, "A");
  EXPECT_EQ(acts[2].info_from, "");  // B's own sensor
  EXPECT_EQ(acts[3].robot, "E");     // R^N with a mobile non-robot referent
  EXPECT_EQ(acts[3].linked_to, "");
}

TEST(Algorithm3, RobotsWithTheirOwnMsAreNotGivenMsDelta) {
  std::vector<ConstraintLink> c{{Fr("A", "L"), "L", {"L", "A"}, false},
                                {Fr("B", "A"), "A", {"A", "B"}, false}};
  const auto acts = MaintainConstraints("L", c, {"A"}, nullptr);
  // A runs its own MS, so it is not activated and the search does not continue through it.
  ASSERT_EQ(acts.size(), 1u);
  EXPECT_EQ(acts[0].robot, "L");
}

TEST(Algorithm3, LinkOfNamesTheSensorRobot) {
  EntityCatalog e;
  const auto own = LinkOf(Fr("r2", "local"), "r5", e);
  EXPECT_EQ(own.sensor_robot, "r5");
  EXPECT_EQ(own.robots, (std::set<std::string>{"r2", "r5"}));
  EXPECT_EQ(own.info, Fr("r2", "r5"));
  const auto goal = LinkOf(Fr("goal", "local"), "r5", e);
  EXPECT_EQ(goal.robots, (std::set<std::string>{"r5"}));
  EXPECT_FALSE(goal.mobile_non_robot);
  const auto remote = LinkOf(Fr("r1", "r3"), "r5", e);
  EXPECT_EQ(remote.sensor_robot, "r3");
}

ConstraintQuality Q(double q, bool local) {
  ConstraintQuality c;
  c.info = Fr("r2", "local");
  c.local_sensor = local;
  c.quality = q;
  if (local) c.target_local = Eigen::Vector2d(1.0, 0.0);
  return c;
}

TEST(Algorithm7, DecisionFollowsTheThresholds) {
  EXPECT_EQ(DecideAlg7({}, 0.3, 0.05).action, Alg7Action::kExecuteMs);
  EXPECT_EQ(DecideAlg7({Q(0.8, true), Q(0.31, false)}, 0.3, 0.05).action, Alg7Action::kExecuteMs);
  auto d = DecideAlg7({Q(0.8, false), Q(0.2, true)}, 0.3, 0.05);
  EXPECT_EQ(d.action, Alg7Action::kImproveIq);
  EXPECT_EQ(d.constraint, 1);
  EXPECT_EQ(DecideAlg7({Q(0.2, false)}, 0.3, 0.05).action, Alg7Action::kRequestImprove);
  // Below rho2 anywhere relaxes, whatever else is good.
  d = DecideAlg7({Q(0.9, true), Q(0.04, false), Q(0.2, true)}, 0.3, 0.05);
  EXPECT_EQ(d.action, Alg7Action::kRelax);
  EXPECT_EQ(d.constraint, 1);
  // Information gone (quality 0) relaxes.
  EXPECT_EQ(DecideAlg7({Q(0.0, true)}, 0.3, 0.05).action, Alg7Action::kRelax);
  // Exactly rho1 is good enough; exactly rho2 is not a relaxation.
  EXPECT_EQ(DecideAlg7({Q(0.3, true)}, 0.3, 0.05).action, Alg7Action::kExecuteMs);
  EXPECT_EQ(DecideAlg7({Q(0.05, true)}, 0.3, 0.05).action, Alg7Action::kImproveIq);
}

// Fig. 7.12: position 4 runs its own formation MS and provides its sightings of r1 and r2 to the
// faulted r2. A command that turns it so far that r2 leaves its view is replaced by the nearest
// one that keeps r2 in view; a command that keeps every view is left alone.
TEST(KeepViews, AHelperDoesNotTurnAwayFromTheRobotItProvidesFor) {
  SensorModel model;
  model.max_range = 4.0;
  model.max_angle = 70.0 * M_PI / 180.0;  // a 140 degree view
  const LineOfSightRisk risk;
  const auto grid = SampleCommands(0.3, 1.0, 3, 9);
  // r2 ahead-left at 18 degrees, 1.6 m: measure 0.45 (Sec. 7.2's product form).
  const std::vector<TargetView> r2{{Eigen::Vector2d(1.5, 0.5), {}}};
  // Turning right at 1 rad/s for 1 s puts r2 at 76 degrees: out of view.
  const Command away{0.0, -1.0};
  const auto keeps = KeepsViews(model, {away, Command{}, Command{0.0, -0.5}}, r2, 1.0, risk, 0.12);
  EXPECT_FALSE(keeps[0]);
  EXPECT_TRUE(keeps[1]);  // standing still always keeps
  EXPECT_TRUE(keeps[2]);  // 29 degrees to the right: r2 at 47 degrees, measure 0.2
  const Command kept = KeepViews(away, grid, r2, model, 1.0, risk, 0.12, 0.3, 1.0);
  EXPECT_GT(kept.omega, away.omega + 0.1);
  const Polar after = ToPolar(ToFrame(PredictDiffDrive(Pose2{}, kept, 1.0), r2[0].target));
  EXPECT_LT(std::abs(after.bearing), model.max_angle);
  // Among the commands that keep the view, the one nearest the MS's: still turning right.
  EXPECT_LT(kept.omega, 0.0);
  // A gentle command keeps the view and is not touched.
  const Command gentle{0.2, -0.1};
  const Command same = KeepViews(gentle, grid, r2, model, 1.0, risk, 0.12, 0.3, 1.0);
  EXPECT_EQ(same.v, gentle.v);
  EXPECT_EQ(same.omega, gentle.omega);
  // No views: nothing to keep.
  EXPECT_EQ(KeepViews(away, grid, {}, model, 1.0, risk, 0.12, 0.3, 1.0).omega, away.omega);
}

// Algorithm 4 for the robot's own constraint (its target far to the right) picks, among the
// commands that keep the view it provides (left), the one with the best own measure.
TEST(KeepViews, Algorithm4ChoosesTheBestOwnMeasureThatKeepsTheProvidedView) {
  SensorModel model;
  model.max_range = 4.0;
  model.max_angle = 60.0 * M_PI / 180.0;
  const LineOfSightRisk risk;
  const auto grid = SampleCommands(0.3, 1.0, 3, 9);
  const Eigen::Vector2d own_target(1.0, -1.0);                         // 45 degrees right
  const std::vector<TargetView> provided{{Eigen::Vector2d(1.0, 1.2), {}}};  // 50 degrees left
  const auto own = ChooseCommand(model, own_target, {}, grid, 1.0, risk);
  ASSERT_LT(own.best.omega, -0.2);  // alone, Alg. 4 turns right
  const Command kept = KeepViews(own.best, grid, provided, model, 1.0, risk, 0.12, 0.3, 1.0, &own.qualities);
  const auto keeps = KeepsViews(model, {kept}, provided, 1.0, risk, 0.12);
  EXPECT_TRUE(keeps[0]);
  EXPECT_GT(kept.omega, own.best.omega);
  // Nothing in the grid that keeps the view does better for the own target.
  const auto all = KeepsViews(model, grid, provided, 1.0, risk, 0.12);
  const auto kept_own = ChooseCommand(model, own_target, {}, {kept}, 1.0, risk).best_quality;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (all[i]) {
      EXPECT_LE(own.qualities[i], kept_own + 1e-12) << i;
    }
  }
}

// Fig. 7.12's position 4 saw r1's tag face-on at 1.9 m: single frames flipped r1's heading by
// 30-60 degrees either way (AprilTag's mirrored pose solution), and the formation MS turned it
// at 1 rad/s after each. The filter keeps the heading through isolated flips, follows a real
// change once it persists, and predicts the robot's own turning.
TEST(HeadingFilter, IgnoresIsolatedFlipsAndFollowsARealChange) {
  HeadingFilter f(0.3, 0.45, 0.8);
  double t = 0.0, h = 0.0;
  for (int i = 0; i < 60; ++i, t += 0.1) {
    const double measured = i % 3 == 2 ? (i % 2 ? 0.9 : -0.8) : 0.1;  // every third frame flipped
    h = f.Update(measured, t, 0.0);
    if (i > 5) {
      EXPECT_NEAR(h, 0.1, 0.03) << "frame " << i;
    }
  }
  // The other robot really turns by 0.8 rad: followed within persist_s plus a frame.
  double changed_at = -1.0;
  for (int i = 0; i < 20; ++i, t += 0.1) {
    h = f.Update(0.9, t, 0.0);
    if (changed_at < 0 && std::abs(h - 0.9) < 0.05) changed_at = i * 0.1;
  }
  EXPECT_GE(changed_at, 0.7);
  EXPECT_LE(changed_at, 1.0);
  // This robot turns left at 0.5 rad/s and the readings say so; nothing is gated away.
  double reading = h;
  for (int i = 0; i < 20; ++i, t += 0.1) {
    reading -= 0.05;
    h = f.Update(reading, t, 0.5);
    EXPECT_NEAR(h, reading, 0.02) << "frame " << i;
  }
  // Unseen for longer than reset_after_s: starts again from the next reading.
  EXPECT_NEAR(f.Update(-2.0, t + 2.0, 0.0), -2.0, 1e-12);
}

// The column's front robot holds its place ahead of r2 by MS^Delta from r2's sightings of it,
// whose heading flips now and then. The place is measured over the first frames with the filtered
// heading: a flipped first frame does not send the helper sideways for the rest of the run.
TEST(FormationHelper, AFlippedFirstFrameDoesNotRotateThePlace) {
  FormationHelper helper(MotorSchemaParams{});
  double t = 0.0;
  // r2 1.3 m straight behind, same heading; the first reading is flipped by 0.5 rad.
  Command u = helper.Step("r2", Pose2{-1.3, 0.0, 0.5}, {}, t);
  EXPECT_EQ(u.v, 0.0);  // measuring
  for (int i = 1; i < FormationHelper::kMeasureSteps; ++i) {
    t += 0.05;
    u = helper.Step("r2", Pose2{-1.3, 0.0, i % 4 == 0 ? -0.5 : 0.0}, {}, t);
    EXPECT_EQ(u.v, 0.0);
    EXPECT_EQ(u.omega, 0.0);
  }
  // r2 drives 0.4 m closer: the helper drives straight ahead to keep 1.3 m.
  t += 0.05;
  u = helper.Step("r2", Pose2{-0.9, 0.0, 0.0}, {}, t);
  EXPECT_GT(u.v, 0.1);
  EXPECT_LT(std::abs(u.omega), 0.15);
  // A flipped frame now changes nothing much either.
  t += 0.05;
  const Command flipped = helper.Step("r2", Pose2{-0.9, 0.0, 0.6}, {}, t);
  EXPECT_LT(std::abs(flipped.omega), 0.15);
  // Helping r3 for a while and then r2 again (a column: every robot behind names this one): the
  // place behind r2 is not measured again where r2 has come closer; it still drives ahead.
  for (int i = 0; i < 3; ++i) helper.Step("r3", Pose2{-2.6, 0.0, 0.0}, {}, t += 0.05);
  u = helper.Step("r2", Pose2{-0.9, 0.0, 0.0}, {}, t += 0.05);
  EXPECT_GT(u.v, 0.1);
}

// A helper restarted where its follower had come on to 0.8 m measures its place there. Held at
// 0.8 m, it would stand while the follower (which stops within follow_min_range of a helper
// ahead) stands too; with a minimum range it moves out to it, and holds it from then on.
TEST(FormationHelper, APlaceMeasuredTooCloseIsHeldAtTheMinimumRange) {
  FormationHelper close_ok(MotorSchemaParams{});
  FormationHelper helper(MotorSchemaParams{}, 1.3);
  double t = 0.0;
  for (int i = 0; i < FormationHelper::kMeasureSteps; ++i, t += 0.05) {
    EXPECT_EQ(close_ok.Step("r2", Pose2{-0.8, 0.0, 0.0}, {}, t).v, 0.0);
    EXPECT_EQ(helper.Step("r2", Pose2{-0.8, 0.0, 0.0}, {}, t).v, 0.0);  // measuring
  }
  // The follower still 0.8 m behind: without the minimum the place is kept and nobody moves.
  EXPECT_EQ(close_ok.Step("r2", Pose2{-0.8, 0.0, 0.0}, {}, t).v, 0.0);
  const Command u = helper.Step("r2", Pose2{-0.8, 0.0, 0.0}, {}, t);
  EXPECT_GT(u.v, 0.1);  // drives ahead, straight
  EXPECT_LT(std::abs(u.omega), 0.05);
  // At 1.3 m behind it stands; a place measured farther than the minimum is kept as it is.
  EXPECT_LT(helper.Step("r2", Pose2{-1.3, 0.0, 0.0}, {}, t += 0.05).v, 0.01);
  for (int i = 0; i < FormationHelper::kMeasureSteps; ++i) helper.Step("r3", Pose2{0.0, 1.6, 0.0}, {}, t += 0.05);
  EXPECT_LT(std::abs(helper.Step("r3", Pose2{0.0, 1.6, 0.0}, {}, t += 0.05).v), 0.01);
  // Off to the side at 1.0 m: pushed out sideways to 1.3 m, not ahead.
  FormationHelper side(MotorSchemaParams{}, 1.3);
  for (int i = 0; i < FormationHelper::kMeasureSteps; ++i) side.Step("r2", Pose2{0.0, -1.0, 0.0}, {}, t += 0.05);
  const Command s = side.Step("r2", Pose2{0.0, -1.0, 0.0}, {}, t += 0.05);
  EXPECT_GT(s.omega, 0.3);  // turns left, away from r2 on its right
}

TEST(IqMeasure, ObstacleOnTheLineOfSightLowersTheMeasure) {
  SensorModel m;
  m.max_range = 4.0;
  m.max_angle = M_PI / 6;
  LineOfSightRisk risk;
  std::mt19937_64 rng(3);
  const Eigen::Vector2d target(2.0, 0.0);
  const double clear = MeasureRelativeIq(m, target, {{2.0, 0.05}, {1.0, 2.5}}, risk, 8, rng);
  const double blocked = MeasureRelativeIq(m, target, {{2.0, 0.05}, {1.0, 0.05}, {1.1, -0.05}}, risk, 8, rng);
  EXPECT_GT(clear, 0.3);
  EXPECT_LT(blocked, 0.5 * clear);
  // Outside the field of view the measure is 0.
  EXPECT_EQ(MeasureRelativeIq(m, {1.0, 2.0}, {}, risk, 8, rng), 0.0);
}

RobotCapabilities LoadKind(const std::string& kind) {
  const std::string path = kConfig + "/robots/" + kind + ".yaml";
  const yaml::Node root = yaml::LoadFile(path);
  const TypeRegistry types = LoadTypes(yaml::LoadFile(kConfig + "/types/navigation.yaml"));
  return LoadRobot(root["robot"], types, kConfig + "/robots");
}

TEST(MinIis, KernelsOfTheConfiguredMsClasses) {
  const RobotCapabilities f = LoadKind("follower");
  // goto-relative: the MinIIS of its two MSs reduces to the relative position of the goal.
  const Iis rel = RequiredInformation(f, "goto-relative");
  EXPECT_NE(std::find(rel.begin(), rel.end(), ParseInstance("F_A(local)")), rel.end()) << ToString(rel);
  bool has_goal_relative = false;
  for (const auto& i : rel) has_goal_relative |= (i == Fr("goal", "local") || i == Fr("local", "goal"));
  EXPECT_TRUE(has_goal_relative) << ToString(rel);
  // maintain-formation: the placeholder becomes the reference robot.
  const Iis form = RequiredInformation(f, "maintain-formation", "r1");
  bool names_r1 = false;
  for (const auto& i : form) {
    for (const auto& r : i.referents) names_r1 |= r.name == "r1";
    for (const auto& r : i.referents) EXPECT_NE(r.name, "leader");
  }
  EXPECT_TRUE(names_r1) << ToString(form);
  EXPECT_THROW(RequiredInformation(f, "push-box"), std::invalid_argument);
  std::cout << "goto-global: " << ToString(RequiredInformation(f, "goto-global"))
            << "\ngoto-relative: " << ToString(rel) << "\nmaintain-formation: " << ToString(form) << "\n";
}

TEST(Markers, BodyPoseFromAnyFace) {
  const MarkerCatalog cat = LoadMarkers(kConfig + "/robots/markers.yaml");
  ASSERT_NE(cat.Find(4), nullptr);
  EXPECT_EQ(cat.Find(4)->entity, "r2");
  // r2 at (2, 1) facing us (yaw pi): we see its front tag at (2 - 0.22, 1) with normal pi.
  Pose2 p = BodyPoseFromTag(*cat.Find(4), {1.78, 1.0}, M_PI);
  EXPECT_NEAR(p.x, 2.0, 1e-9);
  EXPECT_NEAR(p.y, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(p.theta), M_PI, 1e-9);
  // r2 at (2, 1) facing +y: we see its right face (normal -y points to... ) from below? We
  // see its right tag when standing to its right: tag at (2, 1 - 0.19), normal -pi/2.
  p = BodyPoseFromTag(*cat.Find(7), {2.0, 0.81}, -M_PI / 2);
  EXPECT_NEAR(p.x, 2.0, 1e-9);
  EXPECT_NEAR(p.y, 1.0, 1e-9);
  EXPECT_NEAR(p.theta, 0.0, 1e-9);
  EXPECT_EQ(cat.Find(999), nullptr);
}

// A body's height (optional): the box-pushing markers give the robots' and the boxes' (a body
// lower than a camera is seen over); a negative height is an error naming the line.
TEST(Markers, HeightIsOptionalAndChecked) {
  const MarkerCatalog plain = LoadMarkers(kConfig + "/robots/markers.yaml");
  EXPECT_EQ(plain.Find(4)->height, 0.0);
  const MarkerCatalog pushing = LoadMarkers(kConfig + "/robots/markers_box_pushing.yaml");
  EXPECT_NEAR(pushing.Find(4)->height, 0.35, 1e-12);
  EXPECT_NEAR(pushing.Find(108)->height, 0.3, 1e-12);
  const std::string path = ::testing::TempDir() + "/bad_height.yaml";
  std::ofstream(path) << "bodies:\n  - {entity: r1, size: [0.4, 0.3], height: -1, tags: {front: 0}}\n";
  try {
    LoadMarkers(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_height.yaml:2"), std::string::npos) << e.what();
  }
}

TEST(Markers, BadFileNamesLine) {
  const std::string path = ::testing::TempDir() + "/bad_markers.yaml";
  std::ofstream(path) << "bodies:\n  - {entity: r1, size: [0.4], tags: {front: 0}}\n";
  try {
    LoadMarkers(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_markers.yaml:2: key 'bodies[0].size': must be [length, width]"),
              std::string::npos)
        << e.what();
  }
}

TEST(Localization, HeadingFromTheTrack) {
  // Start at (1, 2) with heading 0.5 rad; the prior says 0 (a wrong start heading).
  const double yaw0 = 0.5;
  GpsOdomLocalizer loc(0.0, 0.05);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  loc.AddOdom(0.0, Pose2{0, 0, 0});
  loc.AddGps(0.0, 1.0 + noise(rng), 2.0 + noise(rng));
  ASSERT_TRUE(loc.Pose());
  EXPECT_NEAR(loc.Pose()->theta, 0.0, 1e-9);  // not moved yet: the prior
  for (int i = 1; i <= 60; ++i) {
    const double s = 0.05 * i;  // 3 m straight
    loc.AddOdom(i * 0.2, Pose2{s, 0, 0});
    loc.AddGps(i * 0.2, 1.0 + s * std::cos(yaw0) + noise(rng), 2.0 + s * std::sin(yaw0) + noise(rng));
  }
  const Pose2 p = *loc.Pose();
  EXPECT_NEAR(p.theta, yaw0, 0.1);
  EXPECT_NEAR(p.x, 1.0 + 3.0 * std::cos(yaw0), 0.15);
  EXPECT_NEAR(p.y, 2.0 + 3.0 * std::sin(yaw0), 0.15);
}

/// Drops what it is given: one robot alone needs no network.
class NoNetwork : public agent::Transport {
 public:
  void Send(const agent::InfoMessage&) override { ++sent; }
  void Send(const agent::RequestMessage&) override { ++sent; }
  void Send(const agent::SetupMessage&) override { ++sent; }
  void Send(const agent::HeartbeatMessage&) override { ++sent; }
  int sent{0};
};

agent::SensedValue Sensed(const std::string& info, const std::string& sensor,
                          std::vector<double> payload, double q = 1.0) {
  return agent::SensedValue{ParseInstance(info), sensor, std::move(payload), q};
}

/// One 20 Hz control step: the agent gets the perception `p`, reasons, and the executor steps.
ExecutionStep Tick(agent::CoalitionAgent& ag, IqExecutor& ex, double& t, const Perception& p) {
  t += 0.05;
  ag.UpdateSensed(p.sensed, t);
  ag.Step(t);
  return ex.Step(t, p);
}

/// Starts `ex` at t and steps it on `sensing()` until it executes its MS (at most 2 s).
template <typename Sensing>
ExecutionStep StartUntilExecuting(agent::CoalitionAgent& ag, IqExecutor& ex, double& t, Sensing sensing) {
  ag.UpdateSensed(sensing().sensed, t);
  ex.Start(t);
  ExecutionStep s;
  for (int i = 0; i < 40 && s.action != Alg7Action::kExecuteMs; ++i) s = Tick(ag, ex, t, sensing());
  return s;
}

/// One robot's agent and what it needs, without a network: the robot of `kind` (leader or
/// follower) with id `id`.
struct OfflineRobot {
  OfflineRobot(const std::string& kind, const std::string& id) : r(LoadKind(kind)) {
    r.id = id;
    ac.robot_id = id;
    agent = std::make_unique<agent::CoalitionAgent>(r, SchemaCosts{}, e, ReasoningOptions{}, ac, net);
  }
  RobotCapabilities r;
  EntityCatalog e;
  NoNetwork net;
  agent::AgentConfig ac;
  std::unique_ptr<agent::CoalitionAgent> agent;
};

/// A GPS robot's goto-global task to (5, 0); the goal is set as the agent's a-priori F_G(goal).
MsTask GotoFiveMetres(agent::CoalitionAgent& ag) {
  MsTask task;
  task.task_id = "t1";
  task.ms_class = "goto-global";
  task.goal = {5.0, 0.0};
  ag.SetAPrioriValue(ParseInstance("F_G(goal)"), {5.0, 0.0, 0.0});
  return task;
}

/// What a GPS robot senses: its laser, and its GPS fix at `pose` unless the GPS is out.
Perception GpsSensing(bool gps, const Pose2& pose = Pose2{}) {
  Perception p;
  p.sensed.push_back(Sensed("F_A(local)", "laser", {}));
  if (gps) p.sensed.push_back(Sensed("F_G(local)", "gps", {pose.x, pose.y, pose.theta}));
  return p;
}

TEST(Algorithm7, LeaderDrivesToGoalAndRelaxesWhenGpsGoes) {
  OfflineRobot robot("leader", "r1");
  agent::CoalitionAgent& ag = *robot.agent;
  IqExecutor ex(ag, robot.r, robot.e, GotoFiveMetres(ag), ExecutionParams{});
  double t = 0.0;
  auto sensing = [](bool gps) { return GpsSensing(gps); };
  ExecutionStep s = StartUntilExecuting(ag, ex, t, [&] { return sensing(true); });
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  EXPECT_GT(s.command.v, 0.0);
  EXPECT_NEAR(s.goal_distance, 5.0, 1e-6);
  EXPECT_EQ(ex.relaxations(), 0);
  // The GPS stops: the information disappears, Algorithm 7 relaxes.
  for (int i = 0; i < 80 && ex.relaxations() == 0; ++i) {
    s = Tick(ag, ex, t, sensing(false));
  }
  EXPECT_GE(ex.relaxations(), 1);
}

// Fig. 7.12's position 4 saw r1 only past r2 and r3 (measure 0.01, below rho2). Until Algorithm 7
// relaxes (grace_s after the set-up, relax_persist_s below rho2) the robot must not drive on that
// sighting: doing so turned it away from every teammate, after which no search found anything.
TEST(Algorithm7, NoMsIsExecutedOnASightingBelowRho2) {
  OfflineRobot robot("follower", "r4");
  const RobotCapabilities& r = robot.r;
  const EntityCatalog& e = robot.e;
  agent::CoalitionAgent& ag = *robot.agent;
  MsTask task;
  task.task_id = "t4";
  task.ms_class = "maintain-formation";
  task.reference = "r1";
  task.offset = {-2.2, 0.0};
  ExecutionParams params;
  IqExecutor ex(ag, r, e, task, params);
  double quality = 0.8;
  auto sensing = [&] {
    Perception p;
    p.sensed.push_back(Sensed("F_A(local)", "laser", {}));
    // r1 ahead and to the left: the formation's place is behind-left, a sharp turn.
    p.sensed.push_back(Sensed("F_R(r1, local)", "fiducial", {1.0, 1.5, 0.0}, quality));
    return p;
  };
  double t = 0.0;
  ExecutionStep s = StartUntilExecuting(ag, ex, t, sensing);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  EXPECT_GT(std::abs(s.command.omega) + std::abs(s.command.v), 0.05);  // a good sighting is driven on
  quality = 0.01;
  int low_steps = 0;
  for (int i = 0; i < 20 && ex.relaxations() == 0; ++i) {
    s = Tick(ag, ex, t, sensing());
    if (s.action != Alg7Action::kRelax) continue;
    ++low_steps;
    EXPECT_EQ(s.command.v, 0.0) << "t=" << t;
    EXPECT_EQ(s.command.omega, 0.0) << "t=" << t;
  }
  EXPECT_GT(low_steps, 5);
}

TEST(Algorithm7, GoalOffsetIsThisRobotsPlaceAtTheCommonGoal) {
  OfflineRobot robot("leader", "r1");
  agent::CoalitionAgent& ag = *robot.agent;
  MsTask task = GotoFiveMetres(ag);
  task.goal_offset = {-2.0, 1.0};  // its place: 2 m behind and 1 m left of the goal (map axes)
  task.tolerance = 0.4;
  IqExecutor ex(ag, robot.r, robot.e, task, ExecutionParams{});
  double t = 0.0;
  Pose2 pose{0.0, 0.0, 0.5};
  auto sensing = [&] { return GpsSensing(true, pose); };
  ExecutionStep s = StartUntilExecuting(ag, ex, t, sensing);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  EXPECT_NEAR(s.goal_distance, std::hypot(3.0, 1.0), 1e-6);  // to (3, 1), not to the goal
  // Standing on the goal point itself is not this robot's place.
  pose = Pose2{5.0, 0.0, 0.0};
  s = Tick(ag, ex, t, sensing());
  EXPECT_NEAR(s.goal_distance, std::hypot(2.0, 1.0), 1e-6);
  EXPECT_FALSE(ex.done());
  // Within half the tolerance of its place, the task is done.
  pose = Pose2{3.1, 0.95, 0.0};
  s = Tick(ag, ex, t, sensing());
  EXPECT_TRUE(ex.done());
  EXPECT_EQ(s.action, Alg7Action::kDone);
}

// Within the tolerance but not within half of it, the goto is done only once it stops getting
// closer (a teammate holding the spot ahead), not while it still approaches.
TEST(Algorithm7, GotoInsideTheToleranceIsDoneOnceItStopsGettingCloser) {
  OfflineRobot robot("leader", "r1");
  agent::CoalitionAgent& ag = *robot.agent;
  MsTask task = GotoFiveMetres(ag);
  task.tolerance = 0.4;
  IqExecutor ex(ag, robot.r, robot.e, task, ExecutionParams{});
  double t = 0.0;
  Pose2 pose{0.0, 0.0, 0.0};
  auto sensing = [&] { return GpsSensing(true, pose); };
  ExecutionStep s = StartUntilExecuting(ag, ex, t, sensing);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  pose = Pose2{4.7, 0.0, 0.0};  // 0.3 m short: inside the tolerance, outside half of it
  for (int i = 0; i < 20; ++i) {  // 1 s standing there
    s = Tick(ag, ex, t, sensing());
    ASSERT_FALSE(ex.done()) << "done after " << i << " steps";
  }
  for (int i = 0; i < 30 && !ex.done(); ++i) s = Tick(ag, ex, t, sensing());  // 1.5 s more
  EXPECT_TRUE(ex.done());
  EXPECT_EQ(s.action, Alg7Action::kDone);
}


// --- Any geometry: the same executor whoever localises and wherever it stands ------------------

/// Two robots on the in-memory bus in simulated time: a follower (no localisation) with a
/// goto-global task and a GPS localiser that only helps. Each robot's fiducial sees the other when
/// it is within 4 m and the 60 degree field of view (true relative pose, quality 0.8).
struct Pair {
  explicit Pair(const Pose2& follower, const Pose2& localiser)
      : f_pose(follower), l_pose(localiser),
        f_net(bus, "r2", Types()), l_net(bus, "r1", Types()),
        f_caps(Caps("follower", "r2")), l_caps(Caps("leader", "r1")),
        f(f_caps, SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config("r2"), f_net),
        l(l_caps, SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config("r1"), l_net),
        l_relay(l, "r1"), ms_delta(Params(), 0.55, 5) {
    f_net.SetSink(&f);
    l_net.SetSink(&l_relay);
  }
  /// The execution parameters with the sensor model of the simulated camera (60 degrees, 4 m).
  static ExecutionParams Params() {
    ExecutionParams p;
    p.fiducial.max_angle = M_PI / 6;
    p.fiducial.max_range = 4.0;
    return p;
  }
  static TypeRegistry Types() {
    TypeRegistry t;
    t.Add({"F_G", 1});
    t.Add({"F_R", 2});
    t.Add({"F_A", 1});
    t.Add({"F_M", 0});
    return t;
  }
  static RobotCapabilities Caps(const std::string& kind, const std::string& id) {
    RobotCapabilities r = LoadKind(kind);
    r.id = id;
    return r;
  }
  static agent::AgentConfig Config(const std::string& id) {
    agent::AgentConfig c;
    c.robot_id = id;
    c.search_time_s = 0.2;
    return c;
  }
  /// What `self` at `at` sees of `other` at `them`, if anything.
  static std::vector<agent::SensedValue> Sees(const Pose2& at, const std::string& other, const Pose2& them) {
    const Pose2 rel = ComposePose(InversePose(at), them);
    const double range = std::hypot(rel.x, rel.y), bearing = std::atan2(rel.y, rel.x);
    if (range > 4.0 || std::abs(bearing) > M_PI / 6) return {};
    return {Sensed("F_R(" + other + ", local)", "fiducial", {rel.x, rel.y, rel.theta}, 0.8)};
  }
  Perception FollowerSensing() const {
    Perception p;
    p.sensed.push_back(Sensed("F_A(local)", "laser", {}));
    if (!follower_blind)
      for (auto& v : Sees(f_pose, "r1", l_pose)) p.sensed.push_back(v);
    return p;
  }
  bool follower_blind{false};  ///< the follower's camera has failed
  std::vector<agent::SensedValue> LocaliserSensing() const {
    auto v = localiser_sees ? Sees(l_pose, "r2", f_pose) : std::vector<agent::SensedValue>{};
    v.push_back(Sensed("F_A(local)", "laser", {}));
    v.push_back(Sensed("F_G(local)", "gps", {l_pose.x, l_pose.y, l_pose.theta}));
    return v;
  }
  /// One 50 ms step of both robots; the follower executes `u` (the localiser stands).
  ExecutionStep Step(IqExecutor& ex) {
    t += 0.05;
    bus.Deliver(t);
    Perception lp;
    lp.sensed = LocaliserSensing();
    l.UpdateSensed(lp.sensed, t);
    l.Step(t);
    if (localiser_moves) {
      const Command u = ms_delta.Run(l, l_relay, lp, "r1", t).command;
      l_pose = PredictDiffDrive(l_pose, u, 0.05);
      l_path += std::hypot(u.v * 0.05, 0.0);
    }
    const Perception p = FollowerSensing();
    f.UpdateSensed(p.sensed, t);
    f.Step(t);
    ExecutionStep s = ex.Step(t, p);
    if (!stuck) f_pose = PredictDiffDrive(f_pose, s.command, 0.05);
    return s;
  }
  bool localiser_sees{true};  ///< the localiser's fiducial sees the follower (when in view)
  bool localiser_moves{false};  ///< the localiser runs MS^Delta (MsDeltaDriver)
  double l_path{0.0};           ///< how far it drove
  bool stuck{false};          ///< the follower's wheels do not move it
  agent::MemoryBus bus;
  Pose2 f_pose, l_pose;
  agent::BusTransport f_net, l_net;
  RobotCapabilities f_caps, l_caps;
  agent::CoalitionAgent f, l;
  TeammateRelay l_relay;
  MsDeltaDriver ms_delta;
  double t{1000.0};
};

/// The follower's goto-global task to (x, 0), its goal given a priori.
MsTask FollowerGoto(Pair& pair, double x, double tolerance = 0.35) {
  MsTask task;
  task.task_id = "t_r2";
  task.ms_class = "goto-global";
  task.goal = {x, 0.0};
  task.tolerance = tolerance;
  pair.f.SetAPrioriValue(ParseInstance("F_G(goal)"), {x, 0.0, 0.0});
  return task;
}

struct Geometry {
  const char* name;
  Pose2 localiser;  ///< the follower starts at the origin facing +x
};

class AnyGeometry : public ::testing::TestWithParam<Geometry> {};

// The follower's coalition rests on whatever the geometry allows (its own sighting of the
// localiser ahead; the localiser's sighting of it from behind or from the side), the executor
// evaluates the goal through that solution's tree, and the follower drives to its goal.
TEST_P(AnyGeometry, FollowerReachesItsGoalThroughTheCoalition) {
  Pair pair(Pose2{0, 0, 0}, GetParam().localiser);
  const MsTask task = FollowerGoto(pair, 1.2, 0.3);
  ExecutionParams params;
  params.follow_min_range = 0.0;  // the localiser stands still: nothing to hold back for
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
  ex.Start(pair.t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) s = pair.Step(ex);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs) << GetParam().name;
  ASSERT_TRUE(pair.f.coalition());
  EXPECT_EQ(pair.f.coalition()->members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_NEAR(s.goal_distance, 1.2, 1e-6);  // evaluated through the tree: the true distance
  EXPECT_GT(s.command.v, 0.0);
  for (int i = 0; i < 200 && !ex.done(); ++i) s = pair.Step(ex);
  EXPECT_TRUE(ex.done()) << GetParam().name << ": stopped at " << pair.f_pose.x << ", " << pair.f_pose.y;
  EXPECT_LT(std::hypot(pair.f_pose.x - 1.2, pair.f_pose.y), 0.3);
}

INSTANTIATE_TEST_SUITE_P(
    LocaliserPlaces, AnyGeometry,
    ::testing::Values(Geometry{"in_front", Pose2{2.6, 0.0, 0.0}},         // the follower sees its back
                      Geometry{"behind", Pose2{-1.5, 0.0, 0.0}},          // it sees the follower's back
                      Geometry{"beside_90", Pose2{0.8, -1.5, M_PI / 2}},  // it sees the follower's side
                      Geometry{"behind_left", Pose2{-1.2, 1.0, -0.6}}),
    [](const ::testing::TestParamInfo<Geometry>& i) { return std::string(i.param.name); });

// Alg. 3 maintains the sensor constraints of the robot's own coalition too, not only those it
// provides: the follower's goal lies 80 degrees to its left, its coalition rests on its own
// sighting of the localiser straight ahead (60 degree view). goto-global alone turns it on the
// spot until the localiser leaves its view (then Alg. 7 relaxes and nothing else is seen); the
// command it executes keeps the localiser in view instead, and nothing is relaxed.
TEST(Algorithm7, TheMsCommandDoesNotLoseTheSightingTheCoalitionRestsOn) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
  const MsTask task = FollowerGoto(pair, 0.0, 0.3);
  pair.f.SetAPrioriValue(ParseInstance("F_G(goal)"), {0.2, 1.2, 0.0});
  MsTask beside = task;
  beside.goal = {0.2, 1.2};
  ExecutionParams params = Pair::Params();
  params.keep_own_views = true;
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, beside, params);
  ex.Start(pair.t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) s = pair.Step(ex);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  int unseen = 0, kept = 0;
  double turned = 0.0;
  for (int i = 0; i < 120; ++i) {
    s = pair.Step(ex);
    if (pair.Sees(pair.f_pose, "r1", pair.l_pose).empty()) ++unseen;
    if (s.kept_views) ++kept;
    turned = std::max(turned, pair.f_pose.theta);
    if (std::getenv("IQ_TEST_TRACE") && i % 10 == 0) std::printf("f=(%.2f %.2f %.2f) %s d=%.2f u=%.2f,%.2f kept=%d\n", pair.f_pose.x, pair.f_pose.y, pair.f_pose.theta, Alg7ActionName(s.action), s.goal_distance, s.command.v, s.command.omega, s.kept_views);
  }
  EXPECT_EQ(unseen, 0) << "follower heading " << pair.f_pose.theta;
  EXPECT_GT(kept, 0) << "the MS's own command never needed changing: the test does not test";
  EXPECT_GT(turned, 0.1) << "it turns towards its goal as far as the view allows";
  EXPECT_EQ(ex.relaxations(), 0);
}

// Alg. 7's look back: with the view guard off (keep_view_quality 0), goto-global turns the
// follower away from the localiser it sees, and the sighting its coalition rests on is gone. It
// turns back towards where it last saw it, sees it again and keeps its coalition with it (at the
// edge of its view: the MS and the look back take turns); without looking back (look_back_s 0)
// it stands where it lost it and never sees the localiser again.
TEST(Algorithm7, ALostSightingIsLookedForWhereItWasLastSeen) {
  for (const double look_back : {6.0, 0.0}) {
    Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
    MsTask task = FollowerGoto(pair, 0.0, 0.3);
    pair.f.SetAPrioriValue(ParseInstance("F_G(goal)"), {0.2, 1.2, 0.0});
    task.goal = {0.2, 1.2};
    ExecutionParams params = Pair::Params();
    params.keep_view_quality = 0.0;
    params.look_back_s = look_back;
    IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
    ex.Start(pair.t);
    bool formed = false, lost = false;
    int seen_again = 0;  // steps it sees the localiser after it first lost it
    for (int i = 0; i < 240; ++i) {
      const ExecutionStep s = pair.Step(ex);
      const bool executing = s.action == Alg7Action::kExecuteMs || s.action == Alg7Action::kImproveIq;
      const bool seen = !pair.Sees(pair.f_pose, "r1", pair.l_pose).empty();
      if (executing && !lost) formed = true;
      if (formed && !seen) lost = true;
      if (lost && seen) ++seen_again;
      if (std::getenv("IQ_TEST_TRACE") && i % 5 == 0)
        std::printf("lb=%.0f t=%.2f f=(%.2f %.2f %.2f) %s seen=%d u=%.2f,%.2f\n", look_back, i * 0.05, pair.f_pose.x,
                    pair.f_pose.y, pair.f_pose.theta, Alg7ActionName(s.action), seen, s.command.v, s.command.omega);
    }
    ASSERT_TRUE(formed);
    ASSERT_TRUE(lost) << "goto-global did not turn the follower away: the test does not test";
    if (look_back > 0) {
      EXPECT_GT(seen_again, 60) << "it did not turn back to the localiser";
      ASSERT_TRUE(pair.f.coalition());
      EXPECT_TRUE(pair.f.coalition()->members.count("r1"));
    } else {
      EXPECT_EQ(seen_again, 0);
    }
  }
}

// ... but a sighting lost inside the view (the camera failed, Fig. 7.12) is not looked for: turning
// cannot bring it back, and the robot holds still while Alg. 7 relaxes.
TEST(Algorithm7, ASightingLostToAFailedCameraIsNotLookedFor) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 1.0, 0.0});  // seen 21 degrees left, inside the 30 degree half view
  const MsTask task = FollowerGoto(pair, 1.0, 0.3);
  ExecutionParams params = Pair::Params();
  params.look_back_s = 6.0;
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
  ex.Start(pair.t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) s = pair.Step(ex);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  pair.follower_blind = true;
  const double heading = pair.f_pose.theta;
  double turned = 0.0;
  for (int i = 0; i < 60; ++i) {
    s = pair.Step(ex);
    turned = std::max(turned, std::abs(pair.f_pose.theta - heading));
  }
  EXPECT_LT(turned, 0.05);
}

// MS^Delta in any geometry: the localiser helps without a task of its own, the follower's goal is
// 3 m ahead, beyond where a localiser standing still would keep it in its 60 degree, 4 m view.
// It holds its place in the follower's frame and keeps the follower in view, so the follower
// arrives.
class HelperGeometry : public ::testing::TestWithParam<Geometry> {};

TEST_P(HelperGeometry, HelperWithoutATaskFollowsAndKeepsTheFollowerInView) {
  Pair pair(Pose2{0, 0, 0}, GetParam().localiser);
  pair.localiser_moves = true;
  const MsTask task = FollowerGoto(pair, 3.0, 0.3);
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, Pair::Params());
  ex.Start(pair.t);
  ExecutionStep s;
  int lost = 0;
  for (int i = 0; i < 1200 && !ex.done(); ++i) {
    s = pair.Step(ex);
    if (pair.f.coalition() && pair.Sees(pair.l_pose, "r2", pair.f_pose).empty()) ++lost;
    if (std::getenv("IQ_TEST_TRACE") && i % 10 == 0)
      std::printf("t=%.1f f=(%.2f %.2f %.2f) l=(%.2f %.2f %.2f) seen=%d %s\n", i * 0.05, pair.f_pose.x, pair.f_pose.y,
                  pair.f_pose.theta, pair.l_pose.x, pair.l_pose.y, pair.l_pose.theta,
                  !pair.Sees(pair.l_pose, "r2", pair.f_pose).empty(), Alg7ActionName(s.action));
  }
  EXPECT_TRUE(ex.done()) << GetParam().name << ": follower at " << pair.f_pose.x << ", " << pair.f_pose.y
                         << ", localiser at " << pair.l_pose.x << ", " << pair.l_pose.y;
  EXPECT_GT(pair.l_path, 1.0) << "MS^Delta did not move the localiser";
  EXPECT_LT(lost, 20) << "steps with the follower out of the localiser's view";
  EXPECT_EQ(ex.relaxations(), 0);
}

// (In front, the follower sees the localiser: the localiser has no view to keep.)
INSTANTIATE_TEST_SUITE_P(
    LocaliserSeesTheFollower, HelperGeometry,
    ::testing::Values(Geometry{"behind", Pose2{-1.5, 0.0, 0.0}}, Geometry{"beside_90", Pose2{0.8, -1.5, M_PI / 2}},
                      Geometry{"behind_left", Pose2{-1.2, 1.0, -0.6}}),
    [](const ::testing::TestParamInfo<Geometry>& i) { return std::string(i.param.name); });

// The fiducial EPS as information: the best tag per entity, the body pose from the tag's mount,
// this robot's own tags and unknown tags ignored, the goal marker named "goal", sightings held
// across missed frames and none once the sensor is stale.
TEST(FiducialSightings, OneSightingPerEntityHeldAcrossMissedFrames) {
  MarkerCatalog markers;
  markers.Add(0, TagMount{"r1", 0.0, 0.22});     // r1's front
  markers.Add(1, TagMount{"r1", M_PI, 0.22});    // r1's back
  markers.Add(4, TagMount{"r2", 0.0, 0.22});     // this robot's own
  markers.Add(20, TagMount{"goal_r", 0.0, 0.0});
  FiducialSightings eps(markers, "r2", ExecutionParams{}, 0.4, 3);
  const std::vector<TagDetection> frame{
      {1, {1.5, 0.0}, M_PI, 80.0},    // r1's back, facing us: r1's centre 0.22 m further, heading 0
      {0, {1.4, 0.3}, 0.5, 20.0},     // a worse view of r1 (lower margin): not used
      {4, {0.5, 0.0}, M_PI, 90.0},    // own tag (a mirror): ignored
      {99, {2.0, 0.0}, M_PI, 90.0},   // not in the catalogue: ignored
      {20, {3.0, 1.0}, M_PI, 60.0}};  // the task's goal marker
  eps.AddFrame(10.0, frame, {}, "goal_r");
  auto now = eps.Current(10.0);
  ASSERT_EQ(now.size(), 2u);
  std::map<std::string, agent::SensedValue> by;
  for (const auto& v : now) by[v.info.ToString()] = v;
  ASSERT_TRUE(by.count("F_R(r1, local)"));
  ASSERT_TRUE(by.count("F_R(goal, local)"));
  const auto& r1 = by["F_R(r1, local)"];
  EXPECT_EQ(r1.sensor, "fiducial");
  EXPECT_NEAR(r1.payload[0], 1.72, 1e-9);
  EXPECT_NEAR(r1.payload[1], 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(r1.payload[2], 2 * M_PI), 0.0, 1e-9);
  EXPECT_GT(r1.quality, 0.0);
  EXPECT_LE(r1.quality, 1.0);
  // A frame without r1: it is held 0.4 s, then gone; without any frame for 0.5 s, nothing.
  eps.AddFrame(10.3, {{20, {3.0, 1.0}, M_PI, 60.0}}, {}, "goal_r");
  EXPECT_EQ(eps.Current(10.35).size(), 2u);
  eps.AddFrame(10.45, {{20, {3.0, 1.0}, M_PI, 60.0}}, {}, "goal_r");
  EXPECT_EQ(eps.Current(10.45).size(), 1u);
  EXPECT_EQ(eps.Current(10.96).size(), 0u);
  // Without a task, the marker keeps its own name.
  eps.AddFrame(11.0, {{20, {3.0, 1.0}, M_PI, 60.0}}, {}, "");
  ASSERT_EQ(eps.Current(11.0).size(), 1u);
  EXPECT_EQ(eps.Current(11.0)[0].info.ToString(), "F_R(goal_r, local)");
}

// What a teammate sees of this robot is kept for MS^Delta (F_R(self, X) sent by X), with the
// information teammates sent; this robot's own messages are not among them.
TEST(TeammateRelay, KeepsWhatTeammatesSeeOfThisRobot) {
  OfflineRobot robot("leader", "r1");
  TeammateRelay relay(*robot.agent, "r1");
  agent::InfoMessage m;
  m.source = "r2";
  m.info = ParseInstance("F_R(r1, r2)");
  m.payload = {1.0, 0.5, 0.2};
  m.quality = 0.7;
  relay.OnInfo(m, 5.0);
  agent::InfoMessage own = m;
  own.source = "r1";
  own.info = ParseInstance("F_G(r1)");
  relay.OnInfo(own, 5.0);
  const auto seen = relay.SeenBy("r2", 5.5, 1.0);
  ASSERT_TRUE(seen);
  EXPECT_DOUBLE_EQ(seen->x, 1.0);
  EXPECT_DOUBLE_EQ(seen->theta, 0.2);
  EXPECT_FALSE(relay.SeenBy("r2", 6.5, 1.0));  // too old
  EXPECT_FALSE(relay.SeenBy("r3", 5.5, 1.0));
  const auto got = relay.Received(5.5, 1.0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].source, "r2");
  agent::HeartbeatMessage hb;
  hb.robot = "r2";
  hb.state = "executing";
  relay.OnHeartbeat(hb, 5.0);
  ASSERT_TRUE(relay.Heartbeat("r2"));
  EXPECT_EQ(relay.Heartbeat("r2")->state, "executing");
  EXPECT_EQ(relay.Heartbeat("r3"), nullptr);
}

// No livelock: a coalition that keeps breaking (the localiser's sighting comes and goes) while the
// follower makes no progress (its wheels are stuck) is re-formed max_same_coalition times, then
// the task fails with a reason, since no other robot is there to search among.
TEST(Algorithm7, RelaxingToTheSameCoalitionWithoutProgressEndsInFailure) {
  Pair pair(Pose2{0, 0, 0}, Pose2{-1.5, 0.0, 0.0});
  pair.stuck = true;
  const MsTask task = FollowerGoto(pair, 3.0);
  ExecutionParams params;
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
  ex.Start(pair.t);
  int formations = 0;
  double formed_at = -1;
  ExecutionStep s;
  for (int i = 0; i < 1600 && !ex.failed(); ++i) {  // 80 s
    pair.localiser_sees = std::fmod(i * 0.05, 8.0) < 5.0;  // 5 s seen, 3 s not
    s = pair.Step(ex);
    if (pair.f.coalition() && pair.f.coalition()->formed_at_s != formed_at) {
      formed_at = pair.f.coalition()->formed_at_s;
      ++formations;
    }
  }
  ASSERT_TRUE(ex.failed()) << formations << " formations, " << ex.relaxations() << " relaxations";
  EXPECT_EQ(s.action, Alg7Action::kFailed);
  EXPECT_NE(ex.failure().find("same coalition {r1, r2}"), std::string::npos) << ex.failure();
  EXPECT_EQ(ex.livelocks(), 1);
  // Formed once, re-formed max_same_coalition times; the last is given up as it forms.
  EXPECT_EQ(formations, params.max_same_coalition);
  EXPECT_GE(ex.relaxations(), params.max_same_coalition);
}

// The same coalition re-formed after relaxations that each brought progress is no livelock.
TEST(Algorithm7, RelaxingToTheSameCoalitionWithProgressGoesOn) {
  Pair pair(Pose2{0, 0, 0}, Pose2{-1.0, 0.0, 0.0});
  const MsTask task = FollowerGoto(pair, 2.5, 0.3);
  ExecutionParams params;
  params.schemas.v_max = 0.1;  // slow enough to see several breaks on the way
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
  ex.Start(pair.t);
  ExecutionStep s;
  for (int i = 0; i < 1600 && !ex.done() && !ex.failed(); ++i) {
    pair.localiser_sees = std::fmod(i * 0.05, 8.0) < 5.0;
    s = pair.Step(ex);
  }
  EXPECT_FALSE(ex.failed()) << ex.failure();
  EXPECT_TRUE(ex.done()) << "at " << pair.f_pose.x;
  EXPECT_GE(ex.relaxations(), 2);
  EXPECT_EQ(ex.livelocks(), 0);
}

// --- Whose goal: a helper with a task of its own never lends its own goal ---------------------

// The localiser has a goto task of its own, to a different goal. Before goals had their owner's
// name on the network, it answered the follower's request for F_R(goal, r1) with its own goal
// (the column of 10 stopped with every follower sure it was 1.2 m short). Now the follower's goal
// is evaluated through F_G(r1): the true distance, and the follower arrives.
TEST(GoalNaming, ALocaliserWithAGoalOfItsOwnDoesNotLendIt) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
  pair.l.SetAPrioriValue(ParseInstance("F_G(goal)"), {2.6, 0.0, 0.0});  // it stands at its own goal
  const MsTask task = FollowerGoto(pair, 1.2, 0.3);
  ExecutionParams params;
  params.follow_min_range = 0.0;
  IqExecutor ex(pair.f, pair.f_caps, EntityCatalog{}, task, params);
  ex.Start(pair.t);
  ExecutionStep s;
  for (int i = 0; i < 60 && s.action != Alg7Action::kExecuteMs; ++i) s = pair.Step(ex);
  ASSERT_EQ(s.action, Alg7Action::kExecuteMs);
  EXPECT_NEAR(s.goal_distance, 1.2, 1e-6);
  for (const auto& tree : pair.f.coalition()->solutions)
    EXPECT_EQ(tree.ToString().find("F_R(goal, r1)"), std::string::npos) << tree.ToString();
  for (int i = 0; i < 200 && !ex.done(); ++i) s = pair.Step(ex);
  EXPECT_TRUE(ex.done()) << "stopped at " << pair.f_pose.x;
  EXPECT_LT(std::hypot(pair.f_pose.x - 1.2, pair.f_pose.y), 0.3);
}

// The network name of a robot's goal is its own: "goal-<id>", or the marker entity that stands
// for it; "local" is the robot's id.
TEST(GoalNaming, NetworkNames) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
  EXPECT_EQ(pair.f.ToNetwork(ParseInstance("F_R(goal, local)")).ToString(), "F_R(goal-r2, r2)");
  pair.f.SetGoalName("goal_r");
  EXPECT_EQ(pair.f.ToNetwork(ParseInstance("F_R(goal, local)")).ToString(), "F_R(goal_r, r2)");
  EXPECT_EQ(pair.f.ToNetwork(ParseInstance("F_G(r1)")).ToString(), "F_G(r1)");
}

// --- TaskSession: one task from assignment to its end, with its reports ------------------------

TEST(TaskSession, ReportsTheSearchTheCoalitionAndDoneOnce) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
  std::vector<StatusReport> reports;
  ExecutionParams params;
  params.follow_min_range = 0.0;
  TaskSession session(pair.f, pair.f_net, pair.f_caps, EntityCatalog{}, params,
                      [&](const StatusReport& r) { reports.push_back(r); }, nullptr);
  MsTask task;
  task.task_id = "t_r2";
  task.ms_class = "goto-global";
  task.goal = {1.2, 0.0};
  task.tolerance = 0.3;
  session.Assign(task);  // gives the agent F_G(goal) a priori
  EXPECT_TRUE(session.assigned());
  EXPECT_FALSE(session.started());
  session.Start(pair.t);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports[0].detail["event"], "search");
  EXPECT_EQ(reports[0].task_id, "t_r2");
  for (int i = 0; i < 300 && !session.finished(); ++i) {
    pair.t += 0.05;
    pair.bus.Deliver(pair.t);
    agent::SensedValue gps = Sensed("F_G(local)", "gps", {pair.l_pose.x, pair.l_pose.y, pair.l_pose.theta});
    pair.l.UpdateSensed({gps, Sensed("F_A(local)", "laser", {})}, pair.t);
    pair.l.Step(pair.t);
    const Perception p = pair.FollowerSensing();
    pair.f.UpdateSensed(p.sensed, pair.t);
    pair.f.Step(pair.t);
    const ExecutionStep s = session.Step(pair.t, p);
    pair.f_pose = PredictDiffDrive(pair.f_pose, s.command, 0.05);
  }
  ASSERT_TRUE(session.finished());
  int coalitions = 0, dones = 0, progress = 0;
  for (const auto& r : reports) {
    const std::string e = r.detail.value("event", "");
    if (e == "coalition") {
      ++coalitions;
      EXPECT_EQ(r.detail["members"], nlohmann::json(std::vector<std::string>{"r1", "r2"}));
    }
    if (e == "done") {
      ++dones;
      EXPECT_EQ(r.status, TaskReport::kDone);
    }
    if (e == "progress") ++progress;
  }
  EXPECT_EQ(coalitions, 1);
  EXPECT_EQ(dones, 1);
  EXPECT_GE(progress, 1);
  // Stepping on after the end reports no second DONE.
  for (int i = 0; i < 40; ++i) session.Step(pair.t += 0.05, pair.FollowerSensing());
  dones = 0;
  for (const auto& r : reports) dones += r.detail.value("event", "") == "done";
  EXPECT_EQ(dones, 1);
}

TEST(TaskSession, AnMsClassTheRobotLacksCannotBeAssigned) {
  Pair pair(Pose2{0, 0, 0}, Pose2{2.6, 0.0, 0.0});
  TaskSession session(pair.f, pair.f_net, pair.f_caps, EntityCatalog{}, ExecutionParams{}, nullptr, nullptr);
  MsTask task;
  task.task_id = "t";
  task.ms_class = "push-box-in-line";  // not a class of the follower kind
  task.goal = {1.0, 0.0};
  EXPECT_THROW(session.Assign(task), std::exception);
  EXPECT_FALSE(session.assigned());
}


// goto inside its tolerance but held still (the executed command zero: Alg. 7's view guard or an
// obstacle stops it) is done after kStallS, even though a noisy estimate keeps reaching new
// minima; driving, or outside the tolerance, it is not.
TEST(GotoController, HeldStillInsideTheToleranceIsDone) {
  MsTask t;
  t.ms_class = "goto-relative";
  t.tolerance = 0.4;
  const auto c = MsRegistry::Default().Make(t, MotorSchemaParams{}, ConversionRegistry::Default());
  EvaluatedInputs values;
  const std::vector<Eigen::Vector2d> none;
  MsInputs in;
  in.values = &values;
  in.laser_points = &none;
  const auto goal = ParseInstance("F_R(goal, local)");
  bool done = false;
  // 0.3 m from the goal (outside half the tolerance), the estimate jittering down 3 cm every
  // 0.5 s: with the robot driving it never counts as stalled.
  int k = 0;
  for (double now = 0.0; now < 4.0; now += 0.1, ++k) {
    in.now_s = now;
    in.last_command = Command{0.1, 0.0};
    values[goal] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{0.36 - 0.03 * (k / 5), 0.0, 0.0}), 0.8};
    if (0.36 - 0.03 * (k / 5) < 0.21) break;
    done = done || c->Step(in).done;
  }
  EXPECT_FALSE(done) << "driving and getting closer";
  // Held still 0.3-0.4 m from the goal: done after 2 s.
  const auto held = MsRegistry::Default().Make(t, MotorSchemaParams{}, ConversionRegistry::Default());
  double done_at = -1.0;
  for (double now = 0.0; now < 5.0 && done_at < 0; now += 0.1) {
    in.now_s = now;
    in.last_command = Command{};
    // A new minimum 2.5 cm lower every 1.5 s: the "no longer getting closer" rule alone waits.
    values[goal] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{0.39 - 0.025 * std::floor(now / 1.5 + 1e-9), 0.0, 0.0}), 0.8};
    if (held->Step(in).done) done_at = now;
  }
  EXPECT_GE(done_at, 1.9);
  EXPECT_LE(done_at, 2.3);
  // Held still outside the tolerance: not done.
  const auto far = MsRegistry::Default().Make(t, MotorSchemaParams{}, ConversionRegistry::Default());
  values[goal] = agent::EvaluatedInfo{InfoValue::Pose(Pose2{0.6, 0.0, 0.0}), 0.8};
  bool far_done = false;
  for (double now = 0.0; now < 5.0; now += 0.1) {
    in.now_s = now;
    in.last_command = Command{};
    far_done = far_done || far->Step(in).done;
  }
  EXPECT_FALSE(far_done);
}

// find-entity, the IMS of Sec. 6.1.2: a plug-in of the MS registry whose output is information.
agent::SensedValue Sighting(const std::string& who, double quality) {
  return agent::SensedValue{ParseInstance("F_R(" + who + ", local)"), "fiducial", {1.0, 0.0, 0.0}, quality};
}

MsOutput StepFind(MsController& c, double now, const std::vector<agent::SensedValue>& sensed) {
  static const EvaluatedInputs kNone;
  static const std::vector<Eigen::Vector2d> kNoPoints;
  MsInputs in;
  in.now_s = now;
  in.values = &kNone;
  in.laser_points = &kNoPoints;
  in.sensed = &sensed;
  return c.Step(in);
}

std::unique_ptr<MsController> MakeFind(std::vector<std::string> entities, double search_time = 10.0) {
  MsTask t;
  t.task_id = "nav_f3/ims1";
  t.ms_class = "find-entity";
  t.find_entities = std::move(entities);
  t.search_time_s = search_time;
  t.search_omega = 0.5;
  return MsRegistry::Default().Make(t, MotorSchemaParams{}, ConversionRegistry::Default());
}

TEST(FindEntity, IsRegisteredAndTurnsUntilTheEntityIsConfirmedInView) {
  ASSERT_NE(MsRegistry::Default().Find("find-entity"), nullptr);
  EXPECT_NO_THROW(CheckMsClass("find-entity"));
  auto c = MakeFind({"l3"});
  // Nothing in view: it turns on the spot (no motion goal, no forward speed).
  MsOutput o = StepFind(*c, 0.0, {});
  EXPECT_FALSE(o.done);
  EXPECT_FALSE(o.failed);
  EXPECT_DOUBLE_EQ(o.command.v, 0.0);
  EXPECT_DOUBLE_EQ(o.command.omega, 0.5);
  EXPECT_LT(o.goal_distance, 0.0) << "no motion goal";
  // Another robot, or l3 with too low a measure, does not count.
  o = StepFind(*c, 0.1, {Sighting("l1", 0.9), Sighting("l3", 0.1)});
  EXPECT_FALSE(o.done);
  EXPECT_DOUBLE_EQ(o.command.omega, 0.5);
  // l3 in view: it stops while the sighting is confirmed, then is done with the information.
  o = StepFind(*c, 1.0, {Sighting("l3", 0.8)});
  EXPECT_FALSE(o.done);
  EXPECT_DOUBLE_EQ(o.command.omega, 0.0);
  o = StepFind(*c, 1.3, {Sighting("l3", 0.8)});
  EXPECT_FALSE(o.done) << "confirmed only after confirm_s";
  o = StepFind(*c, 1.6, {Sighting("l3", 0.8)});
  EXPECT_TRUE(o.done);
  EXPECT_EQ(o.result, "F_R(l3, local)");
  EXPECT_DOUBLE_EQ(o.command.omega, 0.0);
}

TEST(FindEntity, ASightingLostBeforeItIsConfirmedResumesTheSearch) {
  auto c = MakeFind({"l3", "l2"});
  StepFind(*c, 0.0, {});
  EXPECT_FALSE(StepFind(*c, 0.2, {Sighting("l3", 0.8)}).done);
  MsOutput o = StepFind(*c, 0.4, {});
  EXPECT_DOUBLE_EQ(o.command.omega, 0.5) << "turning again";
  EXPECT_FALSE(StepFind(*c, 0.5, {Sighting("l2", 0.8)}).done);
  o = StepFind(*c, 1.1, {Sighting("l2", 0.8)});
  EXPECT_TRUE(o.done) << "any one of its entities";
  EXPECT_EQ(o.result, "F_R(l2, local)");
}

TEST(FindEntity, FailsWithTheReasonWhenTheSearchTimeIsOver) {
  auto c = MakeFind({"l3"}, 5.0);
  EXPECT_FALSE(StepFind(*c, 0.0, {}).failed);
  EXPECT_FALSE(StepFind(*c, 4.9, {}).failed);
  const MsOutput o = StepFind(*c, 5.0, {});
  EXPECT_TRUE(o.failed);
  EXPECT_NE(o.failure.find("l3"), std::string::npos) << o.failure;
  EXPECT_FALSE(o.done);
  auto none = MakeFind({});
  EXPECT_TRUE(StepFind(*none, 0.0, {}).failed) << "nothing to find";
}

TEST(FindEntity, TheRobotConfigsHaveItAndItNeedsOnlyTheLaser) {
  for (const char* kind : {"follower", "leader"}) {
    const RobotCapabilities r = LoadKind(kind);
    const Iis need = RequiredInformation(r, "find-entity");
    EXPECT_EQ(need, (Iis{ParseInstance("F_A(local)")})) << kind << ": " << ToString(need);
  }
}

}  // namespace
}  // namespace iq::exec
