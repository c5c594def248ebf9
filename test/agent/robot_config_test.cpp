// The robot_agent config (robot_agent/node/src/robot_config.cpp): the fiducial camera, one or a
// rig of several (hardware.camera.rig), and bad rigs rejected with file, line and problem; an
// agent timing key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "robot_config.hpp"

namespace iq::node {
namespace {

const std::string kConfig = IQ_CONFIG_DIR;
constexpr double kDeg = M_PI / 180;

/// A robot config like config/robots/follower.yaml (absolute paths) whose `hardware` block is
/// `hardware`; it starts on line 14 of the file.
std::string WriteConfig(const std::string& name, const std::string& hardware) {
  // This process's own folder, removed when the tests end.
  static const struct TempDir {
    std::filesystem::path path{std::filesystem::temp_directory_path() /
                               ("iq_robot_config_test_" + std::to_string(::getpid()))};
    TempDir() { std::filesystem::create_directories(path); }
    ~TempDir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } dir;
  const std::string path = (dir.path / name).string();
  std::ofstream out(path);
  out << "types: " << kConfig << "/types/navigation.yaml\n"                       // 1
      << "costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}\n"                      // 2
      << "objects: [goal]\n"                                                      // 3
      << "tag_map: " << kConfig << "/tags/default.yaml\n"                        // 4
      << "markers: " << kConfig << "/robots/markers.yaml\n"                      // 5
      << "robot:\n"                                                               // 6
      << "  id: follower\n"                                                       // 7
      << "  sensors:\n"                                                           // 8
      << "    - {name: fiducial, yields: [\"F_R(X, local)\"]}\n"                  // 9
      << "    - {name: laser, yields: [\"F_A(local)\"]}\n"                        // 10
      << "  rules_file: " << kConfig << "/rules/table3_1.rules\n"                // 11
      << "  a_priori: [\"F_G(goal)\", \"F_M\"]\n"                                 // 12
      << "hardware:\n"                                                            // 13
      << hardware;                                                                // 14..
  return path;
}

/// The error of loading a config with this hardware block (fails the test if it loads).
std::string ErrorOf(const std::string& name, const std::string& hardware) {
  const std::string path = WriteConfig(name, hardware);
  try {
    LoadRobotConfig(path, "r1");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " loaded but should not";
  return "";
}

const char* const kRig180 =
    "  camera:\n"                                                     // 14
    "    range: 4.0\n"                                                // 15
    "    rig:\n"                                                      // 16
    "      - {mount: [0.2, 0.0, 0.3], yaw_deg: -60, fov_deg: 60}\n"   // 17
    "      - {mount: [0.2, 0.0, 0.3], yaw_deg: 0, fov_deg: 60}\n"     // 18
    "      - {mount: [0.2, 0.0, 0.3], yaw_deg: 60, fov_deg: 60}\n";   // 19

TEST(RobotConfigRig, ShippedRigConfigsDescribeThreeCamerasAnd180Degrees) {
  for (const char* kind : {"follower_rig180", "leader_rig180"}) {
    SCOPED_TRACE(kind);
    const RobotConfig c = LoadRobotConfig(kConfig + "/robots/" + kind + ".yaml", "r1");
    ASSERT_EQ(c.fiducial_cameras.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const auto& cam = c.fiducial_cameras[i];
      EXPECT_EQ(cam.topic, "camera_" + std::to_string(i));
      EXPECT_NEAR(cam.yaw, (i - 1) * 60 * kDeg, 1e-12);
      EXPECT_NEAR(cam.fov, 60 * kDeg, 1e-12);
      // The extrinsics carry the yaw: the optical axis in base_link.
      const Eigen::Vector3d axis = cam.InBase().linear().col(0);
      EXPECT_NEAR(std::atan2(axis.y(), axis.x()), cam.yaw, 1e-12);
      EXPECT_NEAR(cam.InBase().translation().x(), 0.2, 1e-12);
    }
    EXPECT_NEAR(c.fiducial_fov, M_PI, 1e-12);  // the union, for the IQ measure
    EXPECT_NEAR(c.execution.fiducial.max_angle, M_PI / 2, 1e-12);
    EXPECT_NEAR(c.execution.fiducial.max_range, 4.0, 1e-12);
  }
}

TEST(RobotConfigRig, SingleCameraIsUnchanged) {
  const RobotConfig c = LoadRobotConfig(kConfig + "/robots/follower.yaml", "r1");
  ASSERT_EQ(c.fiducial_cameras.size(), 1u);
  EXPECT_EQ(c.fiducial_cameras[0].topic, "camera");
  EXPECT_NEAR(c.fiducial_cameras[0].yaw, 0, 1e-12);
  EXPECT_NEAR(c.fiducial_cameras[0].fov, 60 * kDeg, 1e-12);
  EXPECT_NEAR(c.fiducial_fov, 60 * kDeg, 1e-12);
}

TEST(RobotConfigRig, FovDegMustBeTheUnionIfGiven) {
  const RobotConfig ok = LoadRobotConfig(
      WriteConfig("rig_fov_ok.yaml", std::string(kRig180) + "    fov_deg: 180\n"), "r1");
  EXPECT_NEAR(ok.fiducial_fov, M_PI, 1e-12);
  const std::string e =
      ErrorOf("rig_fov_mismatch.yaml", std::string(kRig180) + "    fov_deg: 120\n");
  EXPECT_NE(e.find("rig_fov_mismatch.yaml:20: "), std::string::npos) << e;
  EXPECT_NE(e.find("fov_deg 120 is not the union of the rig's cameras (180 deg)"), std::string::npos) << e;
}

// The agent's timing keys (AgentConfig), e.g. the helper's full re-evaluation period (issue 18).
TEST(RobotConfigAgent, ReadsTheReevaluationPeriodAndRejectsANegativeOne) {
  const std::string hardware = "  camera:\n    range: 4.0\n";
  const RobotConfig c =
      LoadRobotConfig(WriteConfig("agent_ok.yaml", hardware + "agent:\n  reevaluate_period_s: 0.25\n"), "r1");
  EXPECT_DOUBLE_EQ(c.agent.reevaluate_period_s, 0.25);
  EXPECT_DOUBLE_EQ(LoadRobotConfig(WriteConfig("agent_default.yaml", hardware), "r1").agent.reevaluate_period_s, 0.5);
  const std::string e = ErrorOf("agent_bad.yaml", hardware + "agent:\n  reevaluate_period_s: -1\n");
  EXPECT_NE(e.find("agent_bad.yaml:17: "), std::string::npos) << e;
  EXPECT_NE(e.find("reevaluate_period_s"), std::string::npos) << e;
}

// Issue 18: a temporary answer re-sent no faster than the information lapses at its requester
// would come and go; refused, whichever of the two keys makes it so.
TEST(RobotConfigAgent, ATemporaryProvidePeriodMustBeBelowTheInformationTtl) {
  const std::string hardware = "  camera:\n    range: 4.0\n";
  EXPECT_DOUBLE_EQ(LoadRobotConfig(WriteConfig("tp_default.yaml", hardware), "r1").agent.temporary_provide_period_s, 0.5);
  const RobotConfig c =
      LoadRobotConfig(WriteConfig("tp_ok.yaml", hardware + "agent:\n  temporary_provide_period_s: 0.25\n"), "r1");
  EXPECT_DOUBLE_EQ(c.agent.temporary_provide_period_s, 0.25);
  for (const std::string block : {"agent:\n  temporary_provide_period_s: 1.5\n  info_ttl_s: 1.0\n",
                                  "agent:\n  info_ttl_s: 0.4\n"}) {
    const std::string e = ErrorOf("tp_bad.yaml", hardware + block);
    EXPECT_NE(e.find("tp_bad.yaml:17: "), std::string::npos) << e;
    EXPECT_NE(e.find("must be below info_ttl_s"), std::string::npos) << e;
  }
}

TEST(RobotConfigRig, BadRigsAreRejectedWithFileLineAndProblem) {
  struct Case {
    const char* name;
    std::string hardware;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"rig_empty.yaml", "  camera:\n    rig: []\n", "rig_empty.yaml:15: ",
       "hardware.camera.rig must be a non-empty list of cameras"},
      {"rig_not_list.yaml", "  camera:\n    rig: {yaw_deg: 0, fov_deg: 60}\n", "rig_not_list.yaml:15: ",
       "hardware.camera.rig must be a non-empty list of cameras"},
      {"rig_fov_zero.yaml", "  camera:\n    rig:\n      - {yaw_deg: 0, fov_deg: 0}\n",
       "rig_fov_zero.yaml:16: ", "key 'hardware.camera.rig[0].fov_deg': must be in (0, 171) (got '0')"},
      {"rig_fov_wide.yaml",
       "  camera:\n    rig:\n      - {yaw_deg: -90, fov_deg: 60}\n      - {yaw_deg: 0, fov_deg: 175}\n",
       "rig_fov_wide.yaml:17: ", "key 'hardware.camera.rig[1].fov_deg': must be in (0, 171) (got '175')"},
      {"rig_no_fov.yaml", "  camera:\n    rig:\n      - {yaw_deg: 0}\n", "rig_no_fov.yaml:16: ",
       "key 'hardware.camera.rig[0].fov_deg': missing"},
      {"rig_unknown_key.yaml",
       "  camera:\n    rig:\n      - {yaw_deg: 0, fov_deg: 60}\n      - {yaw: 60, fov_deg: 60}\n",
       "rig_unknown_key.yaml:17: ", "unknown key 'yaw' in hardware.camera.rig[1]"},
      {"rig_gap.yaml",
       "  camera:\n    rig:\n      - {yaw_deg: -70, fov_deg: 60}\n      - {yaw_deg: 70, fov_deg: 60}\n",
       "rig_gap.yaml:17: ", "hardware.camera.rig leaves a gap from -40 to 40 deg"},
      {"rig_off_centre.yaml",
       "  camera:\n    rig:\n      - {yaw_deg: 0, fov_deg: 60}\n      - {yaw_deg: 60, fov_deg: 60}\n",
       "rig_off_centre.yaml:16: ", "covers -30 to 90 deg, not centred on the heading"},
      {"rig_and_mount.yaml", "  camera:\n    mount: [0.2, 0, 0.3]\n    rig:\n      - {yaw_deg: 0, fov_deg: 60}\n",
       "rig_and_mount.yaml:15: ", "each camera of it has its own 'mount'"},
      {"rig_bad_mount.yaml", "  camera:\n    rig:\n      - {mount: [0.2, 0], yaw_deg: 0, fov_deg: 60}\n",
       "rig_bad_mount.yaml:16: ", "key 'hardware.camera.rig[0].mount': must be [x, y, z]"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string e = ErrorOf(c.name, c.hardware);
    EXPECT_NE(e.find(c.where), std::string::npos) << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace iq::node
