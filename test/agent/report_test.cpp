// trajectories.png of the run report (robot_agent/node/src/run_report.cpp): from a synthetic
// LCM log (two robots standing still, one coalition) and a scenario whose world has one wall,
// the picture has the wall grey, each robot's camera view coloured in front of it and not
// behind it nor beyond its range; a scenario or world that does not parse is refused naming
// its file, before anything is written.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/task_status_t.hpp"
#include "report_scene.hpp"
#include "run_report.hpp"

namespace iq::node {
namespace {

namespace fs = std::filesystem;
const std::string kConfig = IQ_CONFIG_DIR;

class ReportPicture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("iq_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {  // IQ_KEEP_TEST_OUTPUT=1 keeps the pictures to look at
    if (std::getenv("IQ_KEEP_TEST_OUTPUT")) return;
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }

  /// One wall along y = 2 from x = -3 to 3, 0.3 m thick; r1 (blue) at (0.5, -1) facing +y,
  /// r2 (red) at (-2, -1) facing +x.
  std::string WriteWorld() {
    return Write("world.yaml", "name: one_wall\n"
                               "tag_map: " + kConfig + "/tags/default.yaml\n"
                               "floor: {size: [10, 8]}\n"
                               "walls:\n"
                               "  - {name: wall_n, from: [-3, 2], to: [3, 2], thickness: 0.3}\n"
                               "robots:\n"
                               "  - {id: r1, pose: {x: 0.5, y: -1, yaw_deg: 90}, size: [0.44, 0.38, 0.35], mass: 12,\n"
                               "     color: [0.2, 0.3, 0.8], tags: {front: 0, back: 1, left: 2, right: 3}}\n"
                               "  - {id: r2, pose: {x: -2, y: -1, yaw_deg: 0}, size: [0.44, 0.38, 0.35], mass: 12,\n"
                               "     color: [0.8, 0.2, 0.2], tags: {front: 4, back: 5, left: 6, right: 7}}\n");
  }

  std::string WriteScenario(const std::string& r2_config) {
    WriteWorld();
    return Write("scenario.yaml", "name: one_wall\n"
                                  "world: world.yaml\n"
                                  "lcm_port: 7999\n"
                                  "robots:\n"
                                  "  - {id: r1, config: " + kConfig + "/robots/leader.yaml}\n"
                                  "  - id: r2\n"
                                  "    config: " + kConfig + "/robots/" + r2_config + "\n"
                                  "    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 1.0]}\n");
  }

  /// Both robots standing still for 3 s; r2's task forms the coalition {r2, r1} at t = 2 s.
  std::string WriteLog() {
    const std::string path = (dir_ / "run.lcm").string();
    lcm::LogFile log(path, "w");
    auto put = [&](const std::string& channel, auto& msg, int64_t utime) {
      std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
      msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
      lcm::LogEvent ev;
      ev.eventnum = 0;
      ev.timestamp = utime;
      ev.channel = channel;
      ev.datalen = static_cast<int32_t>(buf.size());
      ev.data = buf.data();
      log.writeEvent(&ev);
    };
    for (int k = 0; k <= 12; ++k) {
      iq_lcm::ground_truth_t g{};
      g.utime = k * 250000;
      g.world = "one_wall";
      g.num_bodies = 3;
      g.name = {"r1", "r2", "wall_n"};
      g.kind = {"robot", "robot", "wall"};
      g.x = {0.5, -2.0, 0.0};
      g.y = {-1.0, -1.0, 2.0};
      g.yaw = {M_PI / 2, 0.0, 0.0};
      for (auto* v : {&g.z, &g.qx, &g.qy, &g.qz, &g.vx, &g.vy, &g.wz}) v->assign(3, 0.0);
      g.qw.assign(3, 1.0);
      g.alive.assign(3, true);
      put("SIM_GROUND_TRUTH", g, g.utime);
      if (k == 8) {
        iq_lcm::task_status_t s{};
        s.utime = g.utime;
        s.task_id = "t_r2";
        s.robot = "r2";
        s.status = iq_lcm::task_status_t::STARTED;
        s.progress = 4.0;
        s.detail = R"({"event": "coalition", "members": ["r2", "r1"], "cost": 7.5, "quality": 0.8,)"
                   R"( "formed_at": 2.0, "search_started": 1.5, "leaves": [], "feasible": 1, "executable": 1})";
        put("IQ_TASK_STATUS", s, s.utime);
      }
    }
    return path;
  }

  /// Loads trajectories.png; At(x, y) is the pixel at map point (x, y).
  void LoadPicture(const nlohmann::json& report) {
    ASSERT_TRUE(report.contains("trajectories_png"));
    scale_ = report["trajectories_png"]["px_per_m"].get<double>();
    u0_ = report["trajectories_png"]["origin_px"][0].get<double>();
    v0_ = report["trajectories_png"]["origin_px"][1].get<double>();
    img_ = cv::imread((dir_ / "out" / "trajectories.png").string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img_.empty());
  }
  cv::Vec3b At(double x, double y) const {
    const int u = static_cast<int>(std::lround(u0_ + x * scale_)), v = static_cast<int>(std::lround(v0_ - y * scale_));
    EXPECT_TRUE(u >= 0 && v >= 0 && u < img_.cols && v < img_.rows) << x << ", " << y;
    return img_.at<cv::Vec3b>(std::clamp(v, 0, img_.rows - 1), std::clamp(u, 0, img_.cols - 1));
  }
  static bool White(const cv::Vec3b& p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }
  static bool Grey(const cv::Vec3b& p) {
    return std::abs(p[0] - p[1]) < 4 && std::abs(p[1] - p[2]) < 4 && p[0] > 100 && p[0] < 200;
  }
  /// Tinted towards red (r2's colour in BGR is (51, 51, 204)) / blue (r1's: (204, 77, 51)).
  static bool Reddish(const cv::Vec3b& p) { return p[2] > p[0] + 25 && p[2] > p[1] + 25 && p[0] < 240; }
  static bool Bluish(const cv::Vec3b& p) { return p[0] > p[2] + 10 && p[0] > p[1] + 5 && p[2] < 245; }

  fs::path dir_;
  cv::Mat img_;
  double scale_{0}, u0_{0}, v0_{0};
};

std::string Show(const cv::Vec3b& p) {
  return "BGR(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

TEST_F(ReportPicture, WallGreyAndCameraViewInFrontOfTheRobotOnly) {
  const std::string scenario = WriteScenario("follower.yaml");  // r2: one 60 degree camera, 4 m
  const auto report = BuildReport(WriteLog(), (dir_ / "out").string(), nullptr, scenario);
  LoadPicture(report);
  ASSERT_GT(scale_, 50);  // the scene is about 7.5 m wide: well over 50 px a metre
  EXPECT_EQ(report["tasks"][0]["coalitions"].size(), 1u);
  EXPECT_EQ(report["tasks"][0]["goal"], nlohmann::json({2.5, 1.0}));  // the scenario's task
  EXPECT_NE(report["scenario"].get<std::string>().find("scenario.yaml"), std::string::npos);
  std::ifstream written(dir_ / "out" / "report.json");  // what iq_replay finds beside the log
  EXPECT_EQ(nlohmann::json::parse(written), report);
  // The wall, also where r1's view (x = 0.5, facing +y) passes under it.
  for (const double x : {-2.5, 0.5, 2.5}) EXPECT_TRUE(Grey(At(x, 2.0))) << x << ": " << Show(At(x, 2.0));
  EXPECT_TRUE(White(At(-2.5, 2.4))) << Show(At(-2.5, 2.4));  // just beyond the wall
  // r2's view: camera at (-1.8, -1) facing +x, 60 degrees, 4 m.
  EXPECT_TRUE(Reddish(At(-0.6, -0.6))) << Show(At(-0.6, -0.6));
  EXPECT_TRUE(Reddish(At(1.5, -0.5))) << Show(At(1.5, -0.5));   // 3.3 m out
  EXPECT_TRUE(White(At(2.5, -0.5))) << Show(At(2.5, -0.5));     // 4.3 m: beyond its range
  EXPECT_TRUE(White(At(-3.3, -0.7))) << Show(At(-3.3, -0.7));   // behind r2
  EXPECT_TRUE(White(At(-1.8, 0.3))) << Show(At(-1.8, 0.3));     // beside r2, outside 60 degrees
  // r1's view at the start (fainter: r1 has no coalition of its own): camera at (0.5, -0.8) facing +y.
  EXPECT_TRUE(Bluish(At(0.5, 1.0))) << Show(At(0.5, 1.0));
  EXPECT_FALSE(Bluish(At(0.5, -1.5))) << Show(At(0.5, -1.5));  // behind r1 (in r2's view)
}

TEST_F(ReportPicture, RigOfThreeCamerasCoversTheSideNotTheBack) {
  const std::string scenario = WriteScenario("follower_rig190.yaml");  // r2: 3 x 70 degrees = 190
  const auto report = BuildReport(WriteLog(), (dir_ / "out").string(), nullptr, scenario);
  LoadPicture(report);
  EXPECT_TRUE(Reddish(At(-1.8, 0.3))) << Show(At(-1.8, 0.3));   // 90 degrees left: in the rig's view
  EXPECT_TRUE(Reddish(At(-0.6, -0.6))) << Show(At(-0.6, -0.6));
  EXPECT_TRUE(Reddish(At(-0.5, -0.25))) << Show(At(-0.5, -0.25));  // 30 degrees: where two cameras overlap
  EXPECT_TRUE(White(At(-3.3, -0.7))) << Show(At(-3.3, -0.7));   // behind: outside 190 degrees
}

TEST_F(ReportPicture, WithoutScenarioNoWallButStillAPicture) {
  const auto report = BuildReport(WriteLog(), (dir_ / "out").string());
  LoadPicture(report);
  EXPECT_FALSE(report.contains("scenario"));
  EXPECT_TRUE(White(At(-0.6, -0.6))) << Show(At(-0.6, -0.6));  // no cameras known: no views
}

TEST_F(ReportPicture, BadWorldIsRefusedNamingTheFileBeforeWriting) {
  const std::string scenario = WriteScenario("follower.yaml");
  Write("world.yaml", "name: broken\nwalls: [\n");  // YAML syntax error
  const std::string log = WriteLog();
  try {
    BuildReport(log, (dir_ / "out").string(), nullptr, scenario);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "world.yaml").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json"));
}

TEST_F(ReportPicture, BadScenarioIsRefusedNamingTheFile) {
  const std::string log = WriteLog();
  WriteWorld();
  const std::string missing_config = Write("s1.yaml", "name: x\nworld: world.yaml\nrobots:\n  - {id: r1, config: nope.yaml}\n");
  const std::string no_world = Write("s2.yaml", "name: x\nworld: nowhere.yaml\n");
  const std::string syntax = Write("s3.yaml", "name: x\nworld: [world.yaml\n");
  const std::string neither = Write("s4.yaml", "name: x\n");
  for (const auto& s : {missing_config, no_world, syntax, neither, (dir_ / "absent.yaml").string()}) {
    try {
      BuildReport(log, (dir_ / "out").string(), nullptr, s);
      ADD_FAILURE() << s << ": no error";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace iq::node
