// Unit tests of the monitoring measures (robot_agent/node/src/monitoring_metrics.hpp, Fig. 7.2)
// on constructed ground truth: the sensing edges (range, field of view, line of sight), the
// connectivity of the graph taken undirected, the connected fraction of a run in which one robot
// leaves, the first provision and mean error of provided target positions, and the picture.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "monitoring_metrics.hpp"

namespace iq::node {
namespace {

SceneCamera Cam60(double yaw = 0.0, double range = 3.5) {
  SceneCamera c;
  c.mount_x = 0.2;
  c.yaw = yaw;
  c.fov = M_PI / 3;
  c.range = range;
  return c;
}

std::vector<SceneCamera> Rig360(double range = 5.0) {
  std::vector<SceneCamera> r;
  for (int i = 0; i < 5; ++i) {
    SceneCamera c;
    c.mount_x = 0.0;
    c.yaw = (-144 + 72 * i) * M_PI / 180;
    c.fov = 72 * M_PI / 180;
    c.range = range;
    r.push_back(c);
  }
  return r;
}

TEST(MonitoringGraphTest, AnEdgeIsARobotInRangeAndViewOfAnotherWithNothingBetween) {
  std::map<std::string, TimedPose> at{{"a", {0, 0, 0, 0}}, {"b", {0, 2, 0, 0}}, {"c", {0, 0, 3, 0}}};
  std::map<std::string, std::vector<SceneCamera>> cams{{"a", {Cam60()}}, {"b", {Cam60()}}, {"c", {Cam60()}}};
  auto e = SensingEdges(at, cams, {});
  // a looks along +x: sees b (2 m ahead), not c (90 degrees to its left); b looks away from a;
  // c looks along +x at y = 3: nobody.
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], (SensingEdge{"a", "b"}));
  // b out of range: no edge.
  at["b"].x = 3.8;
  EXPECT_TRUE(SensingEdges(at, cams, {}).empty());
  // Back at 2 m with a pillar between: no edge.
  at["b"].x = 2.0;
  SceneBody pillar;
  pillar.kind = "obstacle";
  pillar.cylinder = true;
  pillar.x = 1.1;
  pillar.length = pillar.width = 0.5;
  EXPECT_TRUE(SensingEdges(at, cams, {pillar}).empty());
  // A 360 degree rig sees both others, whatever its heading.
  cams["a"] = Rig360();
  at["a"].yaw = 2.0;
  e = SensingEdges(at, cams, {});
  EXPECT_EQ(e.size(), 2u);
}

TEST(MonitoringGraphTest, ConnectedTakesTheEdgesUndirected) {
  const std::vector<std::string> n{"a", "b", "c"};
  EXPECT_TRUE(Connected(n, {{"a", "b"}, {"c", "b"}}));
  EXPECT_FALSE(Connected(n, {{"a", "b"}}));
  EXPECT_FALSE(Connected({"a", "b", "c", "d"}, {{"a", "b"}, {"c", "b"}}));
  EXPECT_TRUE(Connected({"a"}, {}));
  EXPECT_FALSE(Connected({}, {}));
  // An edge to a robot outside the graph does not connect it.
  EXPECT_FALSE(Connected({"a", "b"}, {{"a", "x"}, {"x", "b"}}));
}

TEST(MonitoringMetricsTest, ConnectedFractionFirstProvisionAndMeanError) {
  // a (a 360 degree rig, 5 m) stands at the origin; b stands 2 m away for 10 s, then drives
  // off to 8 m by 20 s: connected while within 5 m, i.e. until t = 10 + 3 / 0.6 = 15 s.
  std::map<std::string, std::vector<TimedPose>> robots;
  for (double t = 0; t <= 20.0 + 1e-9; t += 0.2) {
    robots["a"].push_back({t, 0, 0, 0});
    const double x = t < 10 ? 2.0 : 2.0 + 0.6 * (t - 10);
    robots["b"].push_back({t, x, 0, M_PI});
  }
  const std::map<std::string, std::vector<SceneCamera>> cams{{"a", Rig360()}, {"b", {}}};
  // target1 waits at (-1, 3) until 4 s, then moves along +y at 0.1 m/s.
  std::map<std::string, std::vector<TimedPose>> targets;
  for (double t = 0; t <= 20.0 + 1e-9; t += 0.05)
    targets["target1"].push_back({t, -1.0, 3.0 + (t < 4 ? 0.0 : 0.1 * (t - 4)), 0});
  targets["target2"].push_back({0, 9, 9, 0});
  // Provided from 6 s every 0.5 s, 0.3 m off in x (0.1 m at the last sample).
  std::vector<ProvidedSample> provided;
  for (double t = 6.0; t <= 12.0 + 1e-9; t += 0.5)
    provided.push_back({t, "a", "t1", "target1", -1.0 + 0.3, 3.0 + 0.1 * (t - 4), 0.5});
  provided.back().x = -1.0 + 0.1;
  const MonitoringMetrics m = ComputeMonitoring(robots, cams, {}, targets, provided, 0.5);
  EXPECT_EQ(m.graph_samples, 41);
  // Connected at 0, 0.5, ..., 15.0 (b at exactly 5 m at 15 s: InTrack's range is inclusive).
  EXPECT_NEAR(m.connected_fraction, 31.0 / 41.0, 1e-9);
  ASSERT_EQ(m.targets.size(), 2u);
  const TargetMonitoring& t1 = m.targets[0];
  EXPECT_EQ(t1.target, "target1");
  EXPECT_NEAR(t1.moving_since_s, 4.15, 0.051);  // first sample > 1 cm from the start
  EXPECT_DOUBLE_EQ(t1.first_provided_s, 6.0);
  EXPECT_EQ(t1.samples, 13);
  EXPECT_NEAR(t1.mean_error_m, (12 * 0.3 + 0.1) / 13, 1e-6);
  EXPECT_NEAR(t1.max_error_m, 0.3, 1e-6);
  EXPECT_NEAR(t1.median_error_m, 0.3, 1e-6);
  ASSERT_EQ(t1.errors.size(), 13u);
  EXPECT_DOUBLE_EQ(t1.errors.front().t, 6.0);
  EXPECT_NEAR(t1.errors.front().x, -0.7, 1e-9);
  EXPECT_NEAR(t1.errors.back().error_m, 0.1, 1e-6);
  // Provisions cover 6..13 s of the 6..20 s after the first.
  EXPECT_NEAR(t1.provided_fraction, 7.0 / 14.0, 1e-6);
  ASSERT_EQ(t1.providers.size(), 1u);
  EXPECT_EQ(t1.providers[0], "a");
  const TargetMonitoring& t2 = m.targets[1];
  EXPECT_EQ(t2.first_provided_s, -1);
  EXPECT_EQ(t2.samples, 0);

  // The picture: written, and it names what it drew.
  const std::string png = (std::filesystem::temp_directory_path() /
                           ("iq_monitoring_test_" + std::to_string(::getpid()) + ".png")).string();
  const auto drawn = DrawMonitoring(png, 8.0, robots, cams, {}, targets, provided,
                                    {{7.5, "b", "a", "F_R(target1, b)"}, {2.0, "b", "a", "F_R(x, b)"}}, 1.0);
  EXPECT_FALSE(cv::imread(png).empty());
  ASSERT_EQ(drawn["edges"].size(), 1u);
  // The error over time: written.
  const std::string err_png = png + ".error.png";
  DrawMonitoringErrors(err_png, m.targets, 20.0);
  EXPECT_FALSE(cv::imread(err_png).empty());
  std::filesystem::remove(err_png);
  EXPECT_THROW(DrawMonitoringErrors("/nonexistent_dir/e.png", m.targets, 20.0), std::runtime_error);
  EXPECT_EQ(drawn["edges"][0][0], "a");
  ASSERT_EQ(drawn["flows"].size(), 1u);  // only the one inside [7, 8]
  EXPECT_EQ(drawn["flows"][0]["info"], "F_R(target1, b)");
  std::filesystem::remove(png);
}

}  // namespace
}  // namespace iq::node
