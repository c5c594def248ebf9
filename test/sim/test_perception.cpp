// Both EPSs on rendered frames and cast scans of worlds whose ground truth is known.
#include <gtest/gtest.h>

#include "iq/core/iq_measure.hpp"

#include <cmath>
#include <optional>

#include "iq/perception/fiducial_eps.h"
#include "iq/perception/fiducial_rig.h"
#include "iq/perception/laser_eps.h"
#include "iq/sim/simulator.h"
#include "sim_fixtures.h"

namespace iq::sim {
namespace {

using perception::FiducialConfig;
using perception::FiducialEps;
using testing::Box;
using testing::EmptyWorld;
using testing::StaticBox;
using testing::TestRobot;

/// Runs the fiducial EPS of robot 0 on one rendered frame.
std::vector<perception::FiducialDetection> Detect(Simulator& sim, double max_range = 4.0,
                                                  double fov = M_PI / 3) {
  const CameraSpec& cam = *sim.world().robots[0].camera;
  FiducialConfig cfg;
  cfg.max_range = max_range;
  cfg.fov = fov;
  cfg.camera_in_base = Simulator::MountTransform(cam.mount);
  FiducialEps eps(sim.world().tag_map, cfg);
  const CameraFrame f = sim.RenderCamera(0);
  const auto gray = f.image.ToGray();
  return eps.Detect({f.image.width, f.image.height, f.image.width, gray.data()},
                    {f.model.width, f.model.height, f.model.fx, f.model.fy, f.model.cx, f.model.cy});
}

/// Ground-truth range and bearing of a tag's centre in robot 0's base_link.
Eigen::Vector2d TrueRangeBearing(const Simulator& sim, int tag) {
  const Eigen::Vector3d p =
      sim.physics().RobotPose(0).inverse() * sim.TagPose(tag).value().translation();
  return {std::hypot(p.x(), p.y()), std::atan2(p.y(), p.x())};
}

TEST(FiducialEpsTest, RobotAheadIsDetectedWithItsRangeAndBearing) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 2.5, 0.6, M_PI));  // front tag 4 faces r1, 20 degrees off
  w.robots[0].camera->noise_stddev = 2.0;
  Simulator sim(w);
  auto dets = Detect(sim);
  // Its front tag, and maybe its left-side tag at a grazing angle; all of them are r2's.
  ASSERT_GE(dets.size(), 1u);
  for (const auto& d : dets) EXPECT_EQ(d.entity, "r2");
  std::sort(dets.begin(), dets.end(), [](auto& a, auto& b) { return a.tag_id < b.tag_id; });
  EXPECT_EQ(dets[0].tag_id, 4);
  const Eigen::Vector2d truth = TrueRangeBearing(sim, 4);
  EXPECT_NEAR(dets[0].range, truth.x(), 0.02 * truth.x() + 0.01);
  EXPECT_NEAR(dets[0].bearing, truth.y(), M_PI / 180);
  // The tag faces back at us: its normal points along -x of base_link.
  EXPECT_LT(dets[0].tag_in_base.linear()(0, 0), -0.95);
  EXPECT_GT(dets[0].decision_margin, 50);
  const auto info = FiducialEps::ToInformation(dets);
  ASSERT_EQ(info.size(), dets.size());
  EXPECT_EQ(info[0].type_label, "F_R");
  EXPECT_EQ(info[0].referents[0], "r2");
  EXPECT_EQ(info[0].referents[1], "local");
}

TEST(FiducialEpsTest, SeveralEntitiesAndFacingAngles) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 3.0, -0.8, M_PI + 0.6));  // front tag turned ~34 degrees
  w.boxes.push_back(Box(1, 2.0, 0.5, 3, 0.4));                // box1 back face (101) faces us
  Simulator sim(w);
  const auto dets = Detect(sim);
  std::map<int, perception::FiducialDetection> by_id;
  for (const auto& d : dets) by_id[d.tag_id] = d;
  ASSERT_TRUE(by_id.count(4)) << dets.size();
  ASSERT_TRUE(by_id.count(101)) << dets.size();
  EXPECT_EQ(by_id[101].entity, "box1");
  for (int id : {4, 101}) {
    const Eigen::Vector2d truth = TrueRangeBearing(sim, id);
    EXPECT_NEAR(by_id[id].range, truth.x(), 0.02 * truth.x() + 0.01) << id;
    EXPECT_NEAR(by_id[id].bearing, truth.y(), M_PI / 180) << id;
  }
}

TEST(FiducialEpsTest, BeyondConfiguredRangeNothingIsReported) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 3.2, 0.0, M_PI));
  Simulator sim(w);
  EXPECT_EQ(Detect(sim, 4.0).size(), 1u);  // seen at 2.8 m
  EXPECT_EQ(Detect(sim, 2.5).size(), 0u);  // same frame, sensor range 2.5 m
}

TEST(FiducialEpsTest, OutsideConfiguredFieldOfViewNothingIsReported) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 2.5, 0.8, M_PI));  // ~19 degrees to the left
  Simulator sim(w);
  EXPECT_GE(Detect(sim, 4.0, M_PI / 3).size(), 1u);
  EXPECT_EQ(Detect(sim, 4.0, 20 * M_PI / 180).size(), 0u);  // +-10 degrees only
}

TEST(FiducialEpsTest, OccludedTagIsNotDetected) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 3.0, 0.0, M_PI));
  w.statics.push_back(StaticBox("blocker", 1.5, 0.0, 0.0, 0.2, 0.8, 0.8));
  Simulator sim(w);
  EXPECT_TRUE(Detect(sim).empty());
}

TEST(FiducialEpsTest, TagNotInTheMapIsDropped) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 2.0, 0.0, M_PI));
  w.robots[1].tags[0].id = 500;  // rendered, but the agent's map does not know it
  Simulator sim(w);
  EXPECT_TRUE(Detect(sim).empty());
}

TEST(FiducialEpsTest, NoiseImageGivesNoDetections) {
  std::vector<std::uint8_t> noise(640 * 480);
  std::mt19937 rng(5);
  for (auto& p : noise) p = rng() & 0xff;
  FiducialEps eps(EmptyWorld().tag_map, FiducialConfig{});
  EXPECT_TRUE(eps.Detect({640, 480, 640, noise.data()}, {640, 480, 554, 554, 319.5, 239.5}).empty());
}

/// A fiducial rig for robot 0's cameras (each with its mount and its own field of view).
perception::FiducialRig RigOf(const Simulator& sim) {
  std::vector<perception::RigCamera> cams;
  for (const auto& c : sim.Cameras(0)) cams.push_back({Simulator::MountTransform(c.mount), c.fiducial_fov});
  FiducialConfig base;
  base.max_range = 4.0;
  return perception::FiducialRig(sim.world().tag_map, base, cams);
}

/// Renders camera `c` of robot 0 and runs the rig's EPS of that camera on it.
std::vector<perception::FiducialDetection> DetectWith(perception::FiducialRig& rig, Simulator& sim,
                                                      int c) {
  const CameraFrame f = sim.RenderCamera(0, c);
  EXPECT_EQ(f.camera, c);
  const auto gray = f.image.ToGray();
  return rig.Detect(c, {f.image.width, f.image.height, f.image.width, gray.data()},
                    {f.model.width, f.model.height, f.model.fx, f.model.fy, f.model.cx, f.model.cy});
}

/// One frame of robot 0's rig: every camera rendered now, detected, merged.
perception::RigFrame RigFrameNow(perception::FiducialRig& rig, Simulator& sim) {
  std::optional<perception::RigFrame> frame;
  for (int c = 0; c < rig.size(); ++c) {
    EXPECT_FALSE(frame) << "the frame completed before camera " << c;
    frame = rig.Add(c, sim.time(), DetectWith(rig, sim, c));
  }
  EXPECT_TRUE(frame);
  return frame.value_or(perception::RigFrame{});
}

/// A robot r2 whose front tag (id 4) faces robot 0 at the origin from `range` at `bearing`.
RobotSpec TagAt(double range, double bearing) {
  constexpr double kHalfLength = 0.22;  // the tag is on r2's front face
  const double d = range + kHalfLength;
  return TestRobot(2, d * std::cos(bearing), d * std::sin(bearing), bearing + M_PI);
}

constexpr double kDeg = M_PI / 180;

TEST(FiducialRigTest, SideCameraSeesATag75DegreesOffWithItsBearingInBaseLink) {
  World w = EmptyWorld();
  w.robots.push_back(testing::RigRobot(1, 0, 0, 0, 60 * kDeg, {-60 * kDeg, 0, 60 * kDeg}));
  w.robots.push_back(TagAt(2.0, 75 * kDeg));
  w.robots[0].cameras[2].noise_stddev = 2.0;
  Simulator sim(w);
  const Eigen::Vector2d truth = TrueRangeBearing(sim, 4);
  ASSERT_NEAR(truth.y(), 75 * kDeg, 0.5 * kDeg);
  ASSERT_NEAR(truth.x(), 2.0, 0.01);

  auto rig = RigOf(sim);
  ASSERT_EQ(rig.size(), 3);
  const perception::RigFrame frame = RigFrameNow(rig, sim);
  EXPECT_EQ(frame.cameras_reported, 3);
  EXPECT_DOUBLE_EQ(frame.stamp, sim.time());
  ASSERT_EQ(frame.detections.size(), 1u);
  const auto& d = frame.detections[0];
  EXPECT_EQ(d.tag_id, 4);
  EXPECT_EQ(d.entity, "r2");
  EXPECT_EQ(d.camera, 2);  // the left camera, yaw +60
  EXPECT_NEAR(d.bearing, truth.y(), 2 * kDeg);
  EXPECT_NEAR(d.range, truth.x(), 0.03 * truth.x());
  // The tag faces back at the robot: its normal points along -75 + 180 degrees in base_link.
  const Eigen::Vector3d n = d.tag_in_base.linear().col(0);
  EXPECT_NEAR(std::remainder(std::atan2(n.y(), n.x()) - (75 * kDeg + M_PI), 2 * M_PI), 0, 5 * kDeg);
  // The other two cameras do not see it.
  EXPECT_TRUE(DetectWith(rig, sim, 0).empty());
  EXPECT_TRUE(DetectWith(rig, sim, 1).empty());

  // A robot with one forward 60 degree camera, in the same place, does not see it.
  World single = EmptyWorld();
  single.robots.push_back(TestRobot(1, 0, 0, 0));
  single.robots.push_back(TagAt(2.0, 75 * kDeg));
  Simulator one(single);
  EXPECT_TRUE(Detect(one, 4.0, 60 * kDeg).empty());
}

TEST(FiducialRigTest, TagWhereTwoCamerasOverlapGivesOneDetectionFromTheNearerCentre) {
  // Two 60 degree cameras at yaw -20 and +20: they overlap from -10 to +10 degrees. The tag is
  // 5 degrees to the left: 15 degrees off the left camera's axis, 25 off the right one's.
  World w = EmptyWorld();
  w.robots.push_back(testing::RigRobot(1, 0, 0, 0, 60 * kDeg, {-20 * kDeg, 20 * kDeg}));
  w.robots.push_back(TagAt(2.0, 5 * kDeg));
  Simulator sim(w);
  auto rig = RigOf(sim);
  const auto right = DetectWith(rig, sim, 0);
  const auto left = DetectWith(rig, sim, 1);
  ASSERT_EQ(right.size(), 1u);  // both cameras see the tag
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(right[0].tag_id, 4);
  EXPECT_EQ(left[0].tag_id, 4);
  EXPECT_GT(right[0].off_axis, left[0].off_axis);

  const perception::RigFrame frame = RigFrameNow(rig, sim);
  ASSERT_EQ(frame.detections.size(), 1u);  // one merged sighting
  const auto& d = frame.detections[0];
  EXPECT_EQ(d.tag_id, 4);
  EXPECT_EQ(d.camera, 1);
  EXPECT_NEAR(d.off_axis, left[0].off_axis, 1e-9);
  const Eigen::Vector2d truth = TrueRangeBearing(sim, 4);
  EXPECT_NEAR(d.bearing, truth.y(), 1 * kDeg);
  EXPECT_NEAR(d.range, truth.x(), 0.03 * truth.x());
}

TEST(FiducialRigTest, FramesAreAssembledFromOneImagePerCamera) {
  World w = EmptyWorld();
  w.robots.push_back(testing::RigRobot(1, 0, 0, 0, 60 * kDeg, {-60 * kDeg, 0, 60 * kDeg}));
  w.robots.push_back(TagAt(2.0, 0));
  Simulator sim(w);
  auto rig = RigOf(sim);
  const auto ahead = DetectWith(rig, sim, 1);
  ASSERT_EQ(ahead.size(), 1u);
  // Frame at t = 1: camera 2's image is lost; the frame comes out when t = 2 begins.
  EXPECT_FALSE(rig.Add(0, 1.0, {}));
  EXPECT_FALSE(rig.Add(1, 1.0, ahead));
  EXPECT_FALSE(rig.Add(1, 1.0, {}));  // the same camera again: ignored
  const auto lost = rig.Add(0, 2.0, {});
  ASSERT_TRUE(lost);
  EXPECT_DOUBLE_EQ(lost->stamp, 1.0);
  EXPECT_EQ(lost->cameras_reported, 2);
  ASSERT_EQ(lost->detections.size(), 1u);
  EXPECT_EQ(lost->detections[0].tag_id, 4);
  EXPECT_FALSE(rig.Add(2, 1.0, ahead));  // late image of t = 1: dropped
  EXPECT_FALSE(rig.Add(1, 2.0, {}));
  const auto complete = rig.Add(2, 2.0, {});
  ASSERT_TRUE(complete);
  EXPECT_DOUBLE_EQ(complete->stamp, 2.0);
  EXPECT_EQ(complete->cameras_reported, 3);
  EXPECT_TRUE(complete->detections.empty());
  EXPECT_FALSE(rig.Add(0, 2.0, ahead));  // t = 2 has been given out
  EXPECT_THROW(rig.Add(3, 3.0, {}), std::out_of_range);
}

TEST(FiducialRigTest, SingleCameraIsARigOfOneAndMatchesTheEps) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TagAt(2.5, 10 * kDeg));
  Simulator sim(w);
  const auto plain = Detect(sim);
  auto rig = RigOf(sim);
  ASSERT_EQ(rig.size(), 1);
  const auto frame = rig.Add(0, 0.5, DetectWith(rig, sim, 0));  // complete at once
  ASSERT_TRUE(frame);
  ASSERT_EQ(plain.size(), frame->detections.size());
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(frame->detections[0].tag_id, plain[0].tag_id);
  EXPECT_NEAR(frame->detections[0].bearing, plain[0].bearing, 1e-9);
}

TEST(LaserEpsTest, ClustersMatchKnownObjects) {
  World w = EmptyWorld();
  w.robots.push_back(TestRobot(1, 0, 0, 0));
  w.robots.push_back(TestRobot(2, 2.5, 1.0, 0.3));
  w.robots[0].camera.reset();
  w.robots[1].camera.reset();
  w.statics.push_back(StaticBox("big", 3.0, -1.5, 0.0, 1.2, 1.2, 0.5));
  Simulator sim(w);
  const auto pts = ScanToPoints(sim.CastLaser(0));
  perception::LaserEps eps({});
  const auto out = eps.Process(pts);
  ASSERT_EQ(out.clusters.size(), 2u);
  const Eigen::Isometry3d laser = Simulator::MountTransform(w.robots[0].laser->mount);
  int robots = 0, bigs = 0;
  for (const auto& c : out.clusters) {
    const Eigen::Vector3d in_base = laser * Eigen::Vector3d(c.centroid.x(), c.centroid.y(), 0);
    if (c.robot_candidate) {
      ++robots;
      // The visible sides of r2 lie within its footprint around (2.5, 1.0).
      EXPECT_NEAR(in_base.x(), 2.5, 0.3);
      EXPECT_NEAR(in_base.y(), 1.0, 0.3);
    } else {
      ++bigs;
      EXPECT_NEAR(in_base.x(), 3.0, 0.7);
      EXPECT_NEAR(in_base.y(), -1.5, 0.7);
      EXPECT_GT(c.extent.x(), 0.9);
    }
  }
  EXPECT_EQ(robots, 1);
  EXPECT_EQ(bigs, 1);
  // Environment samples: about one per 0.3 m of seen surface, each on a seen surface.
  EXPECT_GE(out.samples.size(), 4u);
  int weight = 0;
  for (const auto& s : out.samples) {
    weight += s.weight;
    double nearest = 1e9;
    for (const auto& p : pts) nearest = std::min(nearest, (p.head<2>() - s.position).norm());
    EXPECT_LT(nearest, 0.2);
  }
  EXPECT_EQ(weight, static_cast<int>(pts.size()));
}

TEST(LaserEpsTest, KMeansSeparatesBlobsAndIsDeterministic) {
  std::vector<Eigen::Vector2d> pts;
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0, 0.05);
  for (int i = 0; i < 50; ++i) pts.emplace_back(1 + n(rng), 1 + n(rng));
  for (int i = 0; i < 50; ++i) pts.emplace_back(-2 + n(rng), 0.5 + n(rng));
  for (int i = 0; i < 50; ++i) pts.emplace_back(0 + n(rng), -3 + n(rng));
  std::vector<int> label;
  std::mt19937_64 seed_a(4), seed_b(4), seed_c(4);
  auto c = iq::KMeans(pts, 3, 50, seed_a, &label);
  ASSERT_EQ(c.size(), 3u);
  std::sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.x() < b.x(); });
  EXPECT_NEAR((c[0] - Eigen::Vector2d(-2, 0.5)).norm(), 0, 0.05);
  EXPECT_NEAR((c[1] - Eigen::Vector2d(0, -3)).norm(), 0, 0.05);
  EXPECT_NEAR((c[2] - Eigen::Vector2d(1, 1)).norm(), 0, 0.05);
  EXPECT_EQ(iq::KMeans(pts, 3, 50, seed_b), iq::KMeans(pts, 3, 50, seed_c));
}

}  // namespace
}  // namespace iq::sim
