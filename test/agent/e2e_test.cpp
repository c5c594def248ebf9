// End-to-end: iq_run starts a real roscore, sim_ode, two robot_agents and lcm-logger on a
// test-only LCM port; the follower must form the coalition {r1, r2} from what its camera sees and
// what r1 sends and reach its goal within tolerance; the report is rebuilt from the log; nothing
// is left running.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

/// Processes whose command line mentions `needle` (other than this test).
int ProcessesMentioning(const std::string& needle) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = e.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream f(e.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(f)), {});
    for (auto& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(needle) != std::string::npos && std::to_string(getpid()) != pid) ++n;
  }
  return n;
}

TEST(EndToEnd, FollowerReachesItsGoalWithTheLeaderItSees) {
  const std::string out = ::testing::TempDir() + "/iq_e2e_pair";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(IQ_BIN_DIR) + "/iq_run " + IQ_TEST_DATA + "/pair_e2e.yaml --out " + out +
                          " > " + ::testing::TempDir() + "/iq_e2e_pair.log 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << "iq_run failed: see " << ::testing::TempDir() << "/iq_e2e_pair.log";
  ASSERT_TRUE(std::filesystem::exists(out + "/run.lcm"));
  ASSERT_TRUE(std::filesystem::exists(out + "/trajectories.png"));
  ASSERT_TRUE(std::filesystem::exists(out + "/timeline.png"));
  std::ifstream f(out + "/report.json");
  const auto report = nlohmann::json::parse(f);
  ASSERT_EQ(report["tasks"].size(), 1u);
  const auto& task = report["tasks"][0];
  EXPECT_EQ(task["task_id"], "t_r2");
  ASSERT_GE(task["coalitions"].size(), 1u);
  const auto members = task["coalitions"][0]["members"].get<std::set<std::string>>();
  EXPECT_EQ(members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_GE(task["executable_coalitions"].get<int>(), 1);
  // Goal reached within tolerance: the agent's own estimate (its done report) and the simulator's
  // ground truth of where r2 stopped (tolerance 0.4 m plus 0.25 m for the error of r2's estimate,
  // which goes through r1's GPS and r2's fiducial sighting).
  EXPECT_EQ(task["outcome"], "done");
  EXPECT_LE(task["goal_distance_m"].get<double>(), 0.4);
  const auto end = report["robots"]["r2"]["end"].get<std::vector<double>>();
  ASSERT_EQ(end.size(), 2u);
  EXPECT_LT(std::hypot(end[0] - 2.5, end[1] - 1.0), 0.65) << "r2 stopped at " << end[0] << ", " << end[1];
  EXPECT_GT(report["robots"]["r2"]["path_length_m"].get<double>(), 3.0);  // it drove there
  EXPECT_GT(report["robots"]["r1"]["messages_sent"].get<int>(), 0);
  EXPECT_EQ(ProcessesMentioning(out), 0) << "iq_run left a process behind";
  EXPECT_EQ(ProcessesMentioning("239.255.76.67:7741"), 0) << "a process on the test's LCM port is left";
}

}  // namespace
