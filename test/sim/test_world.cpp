// World loading: the shipped worlds load, and each class of bad world is rejected with the
// file, the line and the problem.
#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <string>

#include "iq/perception/tag_map.h"
#include "iq/sim/world.h"

namespace iq::sim {
namespace {

const std::string kData = IQ_SIM_TEST_DATA;
const std::string kWorlds = IQ_WORLDS_DIR;

/// Loads a bad world and returns the error message (fails the test if it loads).
std::string ErrorOf(const std::string& file) {
  try {
    LoadWorld(kData + "/" + file);
  } catch (const WorldError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded but should not";
  return "";
}

TEST(WorldTest, ShippedWorldsLoad) {
  for (const char* name : {"rostest_small", "navigation_clusters", "box_pushing", "corridor",
                           "formation_faults", "ten_robots", "navigation_clusters_rig180", "rostest_rig"}) {
    SCOPED_TRACE(name);
    const World w = LoadWorld(kWorlds + "/" + name + ".yaml");
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.robots.empty());
  }
}

TEST(WorldTest, ValuesAreParsedInSiUnits) {
  const World w = LoadWorld(kWorlds + "/rostest_small.yaml");
  ASSERT_EQ(w.robots.size(), 3u);
  const RobotSpec& r1 = w.robots[0];
  EXPECT_EQ(r1.id, "r1");
  EXPECT_DOUBLE_EQ(r1.pose.x, -2.0);
  ASSERT_TRUE(r1.camera);
  EXPECT_EQ(r1.camera->width, 320);
  EXPECT_NEAR(r1.camera->hfov, M_PI / 3, 1e-12);  // 60 degrees in the file
  ASSERT_TRUE(r1.laser);
  EXPECT_EQ(r1.laser->beams, 180);
  EXPECT_NEAR(r1.laser->fov, M_PI, 1e-12);
  EXPECT_TRUE(r1.gps);
  EXPECT_FALSE(w.robots[1].gps);  // only robots that have one
  EXPECT_NEAR(w.robots[2].pose.yaw, M_PI / 2, 1e-12);
  ASSERT_EQ(w.faults.size(), 1u);
  EXPECT_EQ(w.faults[0].kind, FaultSpec::Kind::kSensorStops);
  EXPECT_EQ(w.faults[0].sensor, "laser");
  // Walls become boxes along their segment.
  ASSERT_GE(w.statics.size(), 4u);
  EXPECT_EQ(w.statics[0].kind, "wall");
  EXPECT_NEAR(w.statics[0].size[0], 8.1, 1e-12);
}

TEST(WorldTest, UnknownKeyNamesFileLineAndKey) {
  const std::string e = ErrorOf("bad_unknown_key.yaml");
  EXPECT_NE(e.find("bad_unknown_key.yaml:7:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'wheels'"), std::string::npos) << e;
}

TEST(WorldTest, OverlapAtStartIsRejected) {
  const std::string e = ErrorOf("bad_overlap.yaml");
  EXPECT_NE(e.find("bad_overlap.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("'r1' overlaps 'box1'"), std::string::npos) << e;
}

TEST(WorldTest, TagUsedTwiceIsRejected) {
  const std::string e = ErrorOf("bad_duplicate_tag.yaml");
  EXPECT_NE(e.find("bad_duplicate_tag.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("tag id 0 used twice"), std::string::npos) << e;
}

TEST(WorldTest, TagOnTheWrongEntityIsRejected) {
  const std::string e = ErrorOf("bad_tag_owner.yaml");
  EXPECT_NE(e.find("bad_tag_owner.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("gives it to 'r1'"), std::string::npos) << e;
}

TEST(WorldTest, SensorWithoutItsParametersIsRejected) {
  std::string e = ErrorOf("bad_camera_params.yaml");
  EXPECT_NE(e.find("bad_camera_params.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("sensors.camera.rate': missing"), std::string::npos) << e;
  e = ErrorOf("bad_laser_params.yaml");
  EXPECT_NE(e.find("bad_laser_params.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("sensors.laser.beams': missing"), std::string::npos) << e;
}

TEST(WorldTest, CameraRigIsParsedWithEachMountAndName) {
  const World w = LoadWorld(kWorlds + "/navigation_clusters_rig180.yaml");
  ASSERT_EQ(w.robots.size(), 9u);
  for (const auto& r : w.robots) {
    SCOPED_TRACE(r.id);
    EXPECT_FALSE(r.camera);
    const auto cams = r.Cameras();
    ASSERT_EQ(cams.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(cams[i].mount.yaw, (i - 1) * M_PI / 3, 1e-12);
      EXPECT_NEAR(cams[i].mount.x, 0.2, 1e-12);
      EXPECT_NEAR(cams[i].hfov, M_PI / 3, 1e-12);
      EXPECT_EQ(cams[i].width, 320);
      EXPECT_EQ(r.CameraName(i), "camera_" + std::to_string(i));
    }
  }
  // A robot with one camera keeps the topic name "camera".
  const World single = LoadWorld(kWorlds + "/navigation_clusters.yaml");
  ASSERT_EQ(single.robots[0].Cameras().size(), 1u);
  EXPECT_EQ(single.robots[0].CameraName(0), "camera");
}

TEST(WorldTest, BadCameraRigIsRejected) {
  std::string e = ErrorOf("bad_rig_both.yaml");
  EXPECT_NE(e.find("bad_rig_both.yaml:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("'camera' (one camera) and 'cameras' (a rig) exclude each other"), std::string::npos) << e;
  e = ErrorOf("bad_rig_empty.yaml");
  EXPECT_NE(e.find("bad_rig_empty.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("sensors.cameras must be a list of 1..8 cameras"), std::string::npos) << e;
  e = ErrorOf("bad_rig_rate.yaml");
  EXPECT_NE(e.find("bad_rig_rate.yaml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("cameras[2].rate differs"), std::string::npos) << e;
  e = ErrorOf("bad_rig_entry_key.yaml");
  EXPECT_NE(e.find("bad_rig_entry_key.yaml:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'yaw_deg' in robot 'r1'.sensors.cameras[1]"), std::string::npos) << e;
}

TEST(WorldTest, OutOfRangeValuesNameFileLineAndKey) {
  std::string e = ErrorOf("bad_out_of_range.yaml");
  EXPECT_NE(e.find("bad_out_of_range.yaml:8: key 'robot 'r1'.color[1]': must be in [0, 1] (got '1.5')"),
            std::string::npos) << e;
  e = ErrorOf("bad_physics_step.yaml");
  EXPECT_NE(e.find("bad_physics_step.yaml:4: key 'physics.step': must be in (0, 0.05] (got '0.1')"),
            std::string::npos) << e;
}

TEST(WorldTest, SyntaxErrorNamesFileAndLine) {
  const std::string e = ErrorOf("bad_syntax.yaml");
  EXPECT_NE(e.find("bad_syntax.yaml:"), std::string::npos) << e;
  EXPECT_EQ(e.find("bad_syntax.yaml:0:"), std::string::npos) << e;
}

TEST(WorldTest, FaultOnMissingSensorIsRejected) {
  const std::string e = ErrorOf("bad_fault.yaml");
  EXPECT_NE(e.find("bad_fault.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("has no sensor 'camera'"), std::string::npos) << e;
}

TEST(WorldTest, MissingFileIsReported) {
  const std::string e = ErrorOf("no_such_world.yaml");
  EXPECT_NE(e.find("no_such_world.yaml: cannot open the file"), std::string::npos) << e;
}

TEST(WorldTest, RuntimeFaultParsesAndChecks) {
  const World w = LoadWorld(kWorlds + "/rostest_small.yaml");
  const FaultSpec f = ParseFault("{robot: r1, sensor: camera, mode: garbage}", w);
  EXPECT_EQ(f.kind, FaultSpec::Kind::kSensorGarbage);
  EXPECT_EQ(f.robot, "r1");
  const FaultSpec o = ParseFault(
      "{time: 2, obstacle: {name: blocker, size: [0.3, 0.3, 0.5], pose: {x: 1, y: 1}}}", w);
  EXPECT_EQ(o.kind, FaultSpec::Kind::kObstacleAppears);
  ASSERT_TRUE(o.obstacle);
  EXPECT_EQ(o.obstacle->name, "blocker");
  EXPECT_THROW(ParseFault("{robot: r9, mode: die}", w), WorldError);
  EXPECT_THROW(ParseFault("{robot: r2, sensor: camera, mode: stop}", w), WorldError);
  EXPECT_THROW(ParseFault("{robot: r1, sensor: camera, mode: explode}", w), WorldError);
}

TEST(WorldTest, FaultOnOneCameraOfARig) {
  const World rig = LoadWorld(kWorlds + "/navigation_clusters_rig180.yaml");
  EXPECT_EQ(ParseFault("{robot: r2, sensor: camera, mode: stop}", rig).sensor, "camera");
  EXPECT_EQ(ParseFault("{robot: r2, sensor: camera_2, mode: stop}", rig).sensor, "camera_2");
  try {
    ParseFault("{robot: r2, sensor: camera_3, mode: stop}", rig, "inject");
    ADD_FAILURE() << "camera_3 of a rig of 3 accepted";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("inject:1: robot 'r2' has no sensor 'camera_3'"), std::string::npos) << e.what();
  }
  // A robot with one camera has "camera", not "camera_0".
  const World single = LoadWorld(kWorlds + "/navigation_clusters.yaml");
  EXPECT_THROW(ParseFault("{robot: r2, sensor: camera_0, mode: stop}", single), WorldError);
}

TEST(TagMapTest, DefaultMapNamesEntities) {
  const perception::TagMap m = perception::LoadTagMap(kWorlds + "/../tags/default.yaml");
  EXPECT_EQ(m.family(), "tag36h11");
  EXPECT_DOUBLE_EQ(m.tag_size(), 0.2);
  EXPECT_EQ(m.EntityOf(0).value(), "r1");
  EXPECT_EQ(m.EntityOf(7).value(), "r2");
  EXPECT_EQ(m.EntityOf(100).value(), "box1");
  EXPECT_EQ(m.EntityOf(200).value(), "goal");
  EXPECT_FALSE(m.EntityOf(586).has_value());
}

TEST(TagMapTest, BadValuesAndUnknownKeysNameFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "/bad_tag_map.yaml";
  const auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      perception::LoadTagMap(path);
    } catch (const perception::TagMapError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error_of("family: tag36h11\nsize: 0.1\ntags:\n  - {id: 0, entity: r1, face: front}\n");
  EXPECT_NE(e.find(path + ":4: unknown key 'face' in tag entry (allowed: id, entity)"), std::string::npos) << e;
  e = error_of("family: tag36h11\nsize: -0.1\ntags: []\n");
  EXPECT_NE(e.find(path + ":2: key 'size': must be > 0 (got '-0.1')"), std::string::npos) << e;
  e = error_of("family: tag36h11\nsize: 0.1\ntags:\n  - {id: 587, entity: r1}\n");
  EXPECT_NE(e.find(path + ":4: key 'tags[0].id': must be in [0, 586] (got '587')"), std::string::npos) << e;
}

TEST(TagMapTest, DuplicateIdInMapIsRejected) {
  try {
    perception::LoadTagMap(kData + "/bad_tags_duplicate.yaml");
    FAIL() << "loaded";
  } catch (const perception::TagMapError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_tags_duplicate.yaml:5: tag id 3 used twice"),
              std::string::npos)
        << e.what();
  }
}


// --- moving targets ---------------------------------------------------------------------

TEST(TargetPathTest, PoseFollowsTheLegsAtTheirSpeedsAndWaits) {
  TargetPath p;
  p.start_s = 1.0;
  p.waypoints = {{2.0, 0.0, 0.5, 1.0, 0}, {2.0, 1.0, 0.25, 0.0, 0}};
  const Pose2 start{0.0, 0.0, 0.3};
  // Before start_s: the start pose, heading included.
  Pose2 q = TargetPoseAt(start, p, 0.5);
  EXPECT_DOUBLE_EQ(q.x, 0.0);
  EXPECT_DOUBLE_EQ(q.yaw, 0.3);
  // Half way along the first leg (4 s long at 0.5 m/s), facing +x, moving at 0.5 m/s.
  std::array<double, 2> v{};
  q = TargetPoseAt(start, p, 3.0, &v);
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
  EXPECT_NEAR(q.yaw, 0.0, 1e-12);
  EXPECT_NEAR(v[0], 0.5, 1e-12);
  // Waiting 1 s at the first waypoint: still, there.
  q = TargetPoseAt(start, p, 5.5, &v);
  EXPECT_NEAR(q.x, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  // Second leg: 1 m at 0.25 m/s from t = 6, facing +y.
  q = TargetPoseAt(start, p, 8.0, &v);
  EXPECT_NEAR(q.x, 2.0, 1e-12);
  EXPECT_NEAR(q.y, 0.5, 1e-12);
  EXPECT_NEAR(q.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(v[1], 0.25, 1e-12);
  // Ends at the last waypoint and stays there.
  EXPECT_NEAR(TargetPathDuration(start, p), 10.0, 1e-12);
  q = TargetPoseAt(start, p, 100.0, &v);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(v[1], 0.0);
}

TEST(TargetPathTest, LoopGoesBackToTheStartAndRoundAgain) {
  TargetPath p;
  p.loop = true;
  p.waypoints = {{1.0, 0.0, 0.5, 0.0, 0}};
  const Pose2 start{0.0, 0.0, 0.0};
  EXPECT_NEAR(TargetPathDuration(start, p), 4.0, 1e-12);  // out 2 s, back 2 s
  EXPECT_NEAR(TargetPoseAt(start, p, 1.0).x, 0.5, 1e-12);
  EXPECT_NEAR(TargetPoseAt(start, p, 3.0).x, 0.5, 1e-12);   // on the way back
  EXPECT_NEAR(TargetPoseAt(start, p, 3.0).yaw, M_PI, 1e-12);
  EXPECT_NEAR(TargetPoseAt(start, p, 5.0).x, 0.5, 1e-12);   // second round
}

TEST(TargetPathTest, ShippedTrackingWorldsHaveMovingTaggedTargets) {
  for (int k = 1; k <= 5; ++k) {
    const std::string name = "table7_7_config" + std::to_string(k);
    SCOPED_TRACE(name);
    const World w = LoadWorld(kWorlds + "/../scenarios/worlds/" + name + ".yaml");
    int moving = 0;
    for (const auto& s : w.statics) {
      if (s.kind != "target" || !s.path) continue;
      ++moving;
      EXPECT_FALSE(s.tags.empty());
      EXPECT_GT(TargetPathDuration(s.pose, *s.path), 20.0);
    }
    EXPECT_EQ(moving, 1);
  }
}

TEST(TargetPathTest, PathLeavingTheFloorNamesFileLineAndWaypoint) {
  const std::string e = ErrorOf("bad_target_off_floor.yaml");
  EXPECT_NE(e.find("bad_target_off_floor.yaml:13:"), std::string::npos) << e;
  EXPECT_NE(e.find("path waypoint 1 (3.9, 1) leaves the floor"), std::string::npos) << e;
}

TEST(TargetPathTest, TargetWithoutTagIsRejected) {
  const std::string e = ErrorOf("bad_target_no_tag.yaml");
  EXPECT_NE(e.find("bad_target_no_tag.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("target 'target1' has no tag"), std::string::npos) << e;
}

TEST(TargetPathTest, OnlyATargetMoves) {
  const std::string e = ErrorOf("bad_goal_path.yaml");
  EXPECT_NE(e.find("bad_goal_path.yaml:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("only a target moves"), std::string::npos) << e;
}

}  // namespace
}  // namespace iq::sim
