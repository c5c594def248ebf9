// The ray-cast laser against known geometry, and the OSMesa renderer's projection.
#include <gtest/gtest.h>

#include <cmath>

#include "iq/sim/simulator.h"
#include "sim_fixtures.h"

namespace iq::sim {
namespace {

using testing::EmptyWorld;
using testing::StaticBox;
using testing::TestRobot;

TEST(LaserTest, WallAheadAtKnownDistance) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots[0].camera.reset();
  // Wall face at x = 2.95; the laser sits at x = 0.15.
  w.statics.push_back(StaticBox("wall", 3.0, 0.0, 0.0, 0.1, 40.0, 0.5));
  Simulator sim(w);
  const Scan s = sim.CastLaser(0);
  ASSERT_EQ(s.ranges.size(), 181u);
  EXPECT_NEAR(s.angle_min, -M_PI / 2, 1e-12);
  EXPECT_NEAR(s.angle_increment, M_PI / 180, 1e-12);
  for (int i = 0; i < 181; ++i) {
    const double a = s.angle_min + i * s.angle_increment;
    const double expected = 2.8 / std::cos(a);
    if (std::abs(a) < 1.2) {
      EXPECT_NEAR(s.ranges[i], expected, 1e-6) << "beam " << i;
    } else if (expected > 8.0) {
      EXPECT_TRUE(std::isinf(s.ranges[i])) << "beam " << i;  // REP 117: no return is +inf
    }
  }
}

TEST(LaserTest, RotatedRobotAndCylinder) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 1.0, 1.0, M_PI / 2));  // facing +y
  w.robots[0].camera.reset();
  StaticSpec c;
  c.name = "pillar";
  c.kind = "obstacle";
  c.shape = Shape::kCylinder;
  c.pose = {1.0, 4.0, 0};
  c.size = {0.4, 0.4, 0.6};
  w.statics.push_back(c);
  Simulator sim(w);
  const Scan s = sim.CastLaser(0);
  // Laser at (1, 1.15); cylinder surface at y = 3.8 straight ahead (beam 90).
  EXPECT_NEAR(s.ranges[90], 3.8 - 1.15, 1e-6);
  // Beams well to the side miss it.
  EXPECT_TRUE(std::isinf(s.ranges[60]));
  EXPECT_TRUE(std::isinf(s.ranges[120]));
}

TEST(LaserTest, OwnBodyIsIgnoredOtherRobotIsSeen) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 2.0, 0, M_PI));
  w.robots[0].camera.reset();
  w.robots[1].camera.reset();
  Simulator sim(w);
  const Scan s = sim.CastLaser(0);
  // r2's front face (it faces us) is at x = 2 - 0.22.
  EXPECT_NEAR(s.ranges[90], 2.0 - 0.22 - 0.15, 1e-6);
  const auto pts = ScanToPoints(s);
  EXPECT_GT(pts.size(), 5u);
  for (const auto& p : pts) EXPECT_NEAR(p.x(), 1.63, 0.12);
}

TEST(LaserTest, NoiseIsSeededAndBounded) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots[0].camera.reset();
  w.robots[0].laser->noise_stddev = 0.01;
  w.statics.push_back(StaticBox("wall", 3.0, 0.0, 0.0, 0.1, 40.0, 0.5));
  Simulator a(w), b(w);
  const Scan sa = a.CastLaser(0), sb = b.CastLaser(0);
  EXPECT_EQ(sa.ranges, sb.ranges);  // same seed, same draws
  double sum2 = 0;
  for (int i = 60; i <= 120; ++i) {
    const double e = sa.ranges[i] - 2.8 / std::cos(sa.angle_min + i * sa.angle_increment);
    sum2 += e * e;
  }
  const double rms = std::sqrt(sum2 / 61);
  EXPECT_GT(rms, 0.005);
  EXPECT_LT(rms, 0.02);
}

TEST(RendererTest, BoxProjectsWhereThePinholeModelSays) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  // A red box 3 m ahead of the camera, offset 0.5 m to the left.
  StaticSpec s = StaticBox("red", 3.2, 0.5, 0.0, 0.2, 0.2, 0.6);
  s.color = {1.0, 0.0, 0.0};
  w.statics.push_back(s);
  Simulator sim(w);
  const CameraFrame f = sim.RenderCamera(0);
  ASSERT_EQ(f.image.width, 640);
  ASSERT_EQ(f.image.height, 480);
  // Box front face centre: x = 3.1, y = 0.5, z = 0.3 (camera height), 2.9 m ahead.
  const double u = f.model.cx - f.model.fx * 0.5 / 2.9;
  const double half = f.model.fx * 0.1 / 2.9;
  auto red = [&](int x, int y) {
    const auto* p = &f.image.rgb[3 * (static_cast<size_t>(y) * 640 + x)];
    return p[0] > 100 && p[1] < 40 && p[2] < 40;
  };
  const int v = static_cast<int>(f.model.cy);
  EXPECT_TRUE(red(static_cast<int>(u), v));
  EXPECT_TRUE(red(static_cast<int>(u - half + 2), v));
  EXPECT_TRUE(red(static_cast<int>(u + half - 2), v));
  EXPECT_FALSE(red(static_cast<int>(u - half - 3), v));
  // To the right of the front face the box's side face shows (depth 2.9 to 3.1 m), then nothing.
  EXPECT_TRUE(red(static_cast<int>(f.model.cx - f.model.fx * 0.4 / 3.0), v));
  EXPECT_FALSE(red(static_cast<int>(f.model.cx - f.model.fx * 0.4 / 3.1 + 3), v));
  EXPECT_FALSE(red(320, v));  // straight ahead there is nothing red
}

TEST(RendererTest, TagIsTexturedWithWhiteQuietZone) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 1.5, 0, M_PI));  // its front tag (id 4) faces r1
  w.robots[1].size = {0.44, 0.38, 0.6};             // tag centred at camera height 0.3
  Simulator sim(w);
  const CameraFrame f = sim.RenderCamera(0);
  const auto g = f.image.ToGray();
  // Tag plane 1.5 - 0.22 - 0.2 = 1.08 m from the camera: black square 0.2 m -> ~ 103 px.
  const double px = f.model.fx * 0.2 / 1.08;
  const int cx = 320, cy = 240;
  auto at = [&](double dx, double dy) {
    return g[static_cast<size_t>(cy + dy) * 640 + static_cast<size_t>(cx + dx)];
  };
  // Black border cell (the outer ring of the 8x8 black square), and white border/quiet zone.
  const double cell = px / 8;
  EXPECT_LT(at(-3.5 * cell, -3.5 * cell), 60);
  EXPECT_GT(at(-4.5 * cell, 0), 120);
  EXPECT_GT(at(-5.5 * cell, 0), 120);
  EXPECT_GT(at(4.5 * cell, 0), 120);
}

TEST(RendererTest, NoiseIsDeterministic) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots[0].camera->noise_stddev = 4.0;
  Simulator a(w), b(w);
  const CameraFrame fa = a.RenderCamera(0), fb = b.RenderCamera(0);
  EXPECT_EQ(fa.image.rgb, fb.image.rgb);
  w.robots[0].camera->noise_stddev = 0.0;
  Simulator c(w);
  const CameraFrame fc = c.RenderCamera(0);
  double sum2 = 0;
  for (size_t i = 0; i < fa.image.rgb.size(); ++i) {
    const double d = double(fa.image.rgb[i]) - fc.image.rgb[i];
    sum2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(sum2 / fa.image.rgb.size()), 4.0, 0.5);
}

}  // namespace
}  // namespace iq::sim
