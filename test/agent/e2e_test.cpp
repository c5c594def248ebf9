// End-to-end: iq_run starts a real roscore, sim_ode, two robot_agents and lcm-logger on a
// test-only LCM port; the follower must form the coalition {r1, r2} from what its camera sees and
// what r1 sends and reach its goal within tolerance; the report is rebuilt from the log; nothing
// is left running.
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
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

/// Runs `scenario` (in test/agent/data) through iq_run into a fresh directory; returns iq_run's
/// exit status and the report.
struct ScenarioRun {
  int rc{-1};
  std::string out;
  nlohmann::json report;
};
/// A multicast port of its own for this test process, so that the same test run from another
/// build tree at the same time does not hear this one (the scenario files' ports are defaults).
int TestLcmPort(int k) { return 20000 + static_cast<int>(getpid() % 2500) * 16 + k; }  // k < 16
std::string PortText(int port) { return "239.255.76.67:" + std::to_string(port); }

ScenarioRun RunScenario(const std::string& scenario, int port, const std::string& tag = "",
                        const std::string& extra = "") {
  ScenarioRun r;
  r.out = ::testing::TempDir() + "/iq_e2e_" + scenario + "_" + std::to_string(getpid()) + tag;
  std::filesystem::remove_all(r.out);
  const std::string cmd = std::string(IQ_BIN_DIR) + "/iq_run " + IQ_TEST_DATA + "/" + scenario + ".yaml --out " +
                          r.out + " --lcm-port " + std::to_string(port) + " " + extra + " > " + r.out + ".log 2>&1";
  r.rc = std::system(cmd.c_str());
  std::ifstream f(r.out + "/report.json");
  if (f) r.report = nlohmann::json::parse(f, nullptr, false);
  return r;
}

double Distance(const nlohmann::json& xy, double x, double y) {
  const auto v = xy.get<std::vector<double>>();
  return v.size() == 2 ? std::hypot(v[0] - x, v[1] - y) : 1e9;
}

TEST(EndToEnd, FollowerReachesItsGoalWithTheLeaderItSees) {
  const std::string out = ::testing::TempDir() + "/iq_e2e_pair_" + std::to_string(getpid());
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(IQ_BIN_DIR) + "/iq_run " + IQ_TEST_DATA + "/pair_e2e.yaml --out " + out +
                          " --lcm-port " + std::to_string(TestLcmPort(0)) + " > " + out + ".log 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << "iq_run failed: see " << out << ".log";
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
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(0))), 0) << "a process on the test's LCM port is left";
}

}  // namespace

namespace {

// r2 forms a coalition with one of the two leaders it sees; iq_run kills that helper's agent
// (SIGKILL) at t = 8 s. r2 must relax and form a coalition with the other leader.
TEST(EndToEnd, HelperKilledMidTaskIsReplaced) {
  const ScenarioRun run = RunScenario("kill_helper_e2e", TestLcmPort(1));
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  ASSERT_EQ(run.report["events"].size(), 1u) << "the kill did not happen (no coalition by t = 8 s?)";
  const std::string killed = run.report["events"][0]["robot"];
  const double killed_at = run.report["events"][0]["at_s"];
  EXPECT_TRUE(killed == "r1" || killed == "r3") << killed;
  const std::string other = killed == "r1" ? "r3" : "r1";
  const auto& task = run.report["tasks"][0];
  ASSERT_GE(task["coalitions"].size(), 2u) << "no coalition after the helper was killed";
  const auto first = task["coalitions"][0]["members"].get<std::set<std::string>>();
  EXPECT_EQ(first, (std::set<std::string>{"r2", killed}));
  // The first coalition formed after the kill: with the other leader, within 15 s.
  bool replaced = false;
  for (const auto& c : task["coalitions"]) {
    if (c["formed_at_s"].get<double>() < killed_at) continue;
    EXPECT_EQ(c["members"].get<std::set<std::string>>(), (std::set<std::string>{"r2", other}));
    EXPECT_LT(c["formed_at_s"].get<double>() - killed_at, 15.0);
    replaced = true;
    break;
  }
  EXPECT_TRUE(replaced);
  EXPECT_GE(task["relaxations"].get<int>(), 1);
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(1))), 0) << "a process on the test's LCM port is left";
}

// r2's camera stops at t = 8 s (sim_ode fault). Without F_R(helper, local) there is no way to its
// goal: Alg. 7 must relax, r2 must stop instead of driving on, and the task is not reported done.
TEST(EndToEnd, CameraFaultRelaxesAndStops) {
  const ScenarioRun run = RunScenario("camera_fault_e2e", TestLcmPort(2));
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_NE(run.rc, 0);  // the task is not finished
  ASSERT_EQ(run.report["events"].size(), 1u);
  const auto& task = run.report["tasks"][0];
  EXPECT_NE(task["outcome"], "done");
  ASSERT_GE(task["coalitions"].size(), 1u);
  EXPECT_GE(task["relaxations"].get<int>(), 1);
  // Before the fault r2 drives at most ~0.3 m/s for ~6 s; had it driven on for the remaining
  // 17 s it would be near the goal (1.0, 0.6), 4.6 m from its start (-3.5, 0).
  const auto& r2 = run.report["robots"]["r2"];
  EXPECT_LT(Distance(r2["end"], -3.5, 0.0), 2.2);
  EXPECT_GT(Distance(r2["end"], 1.0, 0.6), 2.5);
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(2))), 0) << "a process on the test's LCM port is left";
}

// The default scenario (like Fig. 7.1): every follower forms a coalition with a leader it sees and
// reaches its goal; leaders that help nobody do not move.
TEST(EndToEnd, Fig71EveryFollowerReachesItsGoal) {
  const ScenarioRun run = RunScenario("fig7_1_e2e", TestLcmPort(3));
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0);
  const std::map<std::string, std::pair<double, double>> goals{
      {"r1", {-2.0, -3.0}}, {"r2", {0.5, 0.0}}, {"r3", {3.5, -3.0}}};
  ASSERT_EQ(run.report["tasks"].size(), 3u);
  for (const auto& t : run.report["tasks"]) {
    const std::string robot = t["robot"];
    EXPECT_EQ(t["outcome"], "done") << robot;
    ASSERT_GE(t["coalitions"].size(), 1u) << robot;
    const auto members = t["coalitions"][0]["members"].get<std::set<std::string>>();
    EXPECT_EQ(members.size(), 2u) << robot;
    EXPECT_TRUE(members.count(robot)) << robot;
    EXPECT_GE(t["feasible_coalitions"].get<int>(), t["executable_coalitions"].get<int>()) << robot;
    const auto& g = goals.at(robot);
    EXPECT_LT(Distance(run.report["robots"][robot]["end"], g.first, g.second), 0.65) << robot;
  }
  for (const char* idle : {"r5", "r7", "r9"}) {
    EXPECT_LT(run.report["robots"][idle]["path_length_m"].get<double>(), 0.2) << idle;
  }
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(3))), 0) << "a process on the test's LCM port is left";
}

// Fig. 7.12, second stage: r2's fiducial camera stops (t = 9 s) while its coalition is {r2}. It
// must relax to a two-robot coalition whose helper sees both r1 and r2 (the helper X sends
// F_R(r1, X) and F_R(r2, X), r2's RPS combines them into F_R(r1, r2)) within a few seconds, and
// keep its place in the diamond behind r1 to the end. In the dissertation (140 degree cameras)
// only r4, behind, sees both. With the 190 degree rig this test uses, r3 (beside r2, 1.3 m away
// at 90 degrees) sees both too: r2 rates {r2, r3} executable at the same cost (16.5) and a
// quality in the same range (0.07-0.15 against 0.07-0.17 for r4 over 47 logged runs), and takes
// whichever answers first. So either is right here; fig7_12.yaml (140 degrees) is where only r4
// is, and docs/results/execution.md counts which it was.
// Returns what went wrong in one run, empty if nothing did.
std::string Fig712RelaxationProblem(const ScenarioRun& run) {
  const nlohmann::json* r2 = nullptr;
  for (const auto& t : run.report["tasks"])
    if (t["robot"] == "r2") r2 = &t;
  if (!r2) return "no task of r2 in the report";
  const double fault_at = run.report["events"][0]["at_s"];
  // The first coalition after the fault. The fault is applied when the simulator gets it (1-2 s
  // after the scripted time); the dissertation relaxed within 3 s.
  const nlohmann::json* relaxed = nullptr;
  for (const auto& c : (*r2)["coalitions"])
    if (!relaxed && c["formed_at_s"].get<double>() > fault_at) relaxed = &c;
  if (!relaxed) return "no coalition after the fault; see " + run.out + "/logs/r2.log and r4.log";
  const auto members = (*relaxed)["members"].get<std::set<std::string>>();
  if (members != std::set<std::string>{"r2", "r4"} && members != std::set<std::string>{"r2", "r3"})
    return "the coalition after the fault is " + (*relaxed)["members"].dump() + ", not {r2, r4} or {r2, r3}";
  // The helper provides both sightings: the leaves are its CSs F_R(r1, X) and F_R(local, X).
  const std::string helper = *members.begin() == "r2" ? *members.rbegin() : *members.begin();
  const auto leaves = (*relaxed)["leaves"].dump();
  if (leaves.find("CS: F_R(r1, " + helper + ")") == std::string::npos ||
      leaves.find("CS: F_R(local, " + helper + ")") == std::string::npos)
    return "the relaxed coalition does not rest on " + helper + "'s sightings of r1 and r2: " + leaves;
  if ((*relaxed)["formed_at_s"].get<double>() - fault_at >= 7.0) return "relaxed 7 s or more after the fault";
  if ((*r2)["relaxations"].get<int>() < 1) return "no relaxation counted";
  // Still in its place at the end: 1.1 m behind r1 and 0.65 m to its left (r1 drives along +x).
  const auto r1_end = run.report["robots"]["r1"]["end"].get<std::vector<double>>();
  const double off = Distance(run.report["robots"]["r2"]["end"], r1_end[0] - 1.1, r1_end[1] + 0.65);
  if (off >= 0.6) return "r2 ended " + std::to_string(off) + " m from its place";
  return "";
}

// The relaxation depends on position 4 still seeing r2 when r2's camera has stopped, and position
// 4 turns (Alg. 4 on its measure of r1, which sits near rho1 = 0.3, and its formation MS). With a
// single 140 degree camera single runs failed in 3 of 7 before the helper kept its provided
// sightings in view and held a lapsed provision for a set-up, and sometimes after (docs/results/
// execution.md, Fig. 7.12); with the 190 degree rig the scenario now uses, 3 of 3 first attempts
// and 5 of 5 runs of the whole figure relaxed correctly. The scenario still runs up to three times
// and must relax correctly in one of them (a 2-core machine shared with the rest of the suite);
// every run must start from the single-robot coalition {r2} and leave nothing behind.
TEST(EndToEnd, Fig712CameraFaultRelaxesToTheRobotBehindInOneOfThreeRuns) {
  std::vector<std::string> problems;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const ScenarioRun run = RunScenario("fig7_12_relax_e2e", TestLcmPort(5), "_" + std::to_string(attempt));
    ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
    ASSERT_EQ(run.report["events"].size(), 1u);
    const auto r1_end = run.report["robots"]["r1"]["end"].get<std::vector<double>>();
    ASSERT_EQ(r1_end.size(), 2u);
    EXPECT_GT(r1_end[0] - run.report["robots"]["r1"]["start"][0].get<double>(), 2.0) << "r1 did not drive";
    for (const auto& t : run.report["tasks"]) {
      if (t["robot"] != "r2") continue;
      ASSERT_GE(t["coalitions"].size(), 1u) << "r2 formed no coalition; see " << run.out << "/logs/r2.log";
      EXPECT_EQ(t["coalitions"][0]["members"].get<std::set<std::string>>(), (std::set<std::string>{"r2"}));
    }
    EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
    EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(5))), 0) << "a process on the test's LCM port is left";
    const std::string problem = Fig712RelaxationProblem(run);
    if (problem.empty()) {
      std::cout << "relaxed to a helper that sees r1 and r2 in run " << attempt << "\n";
      return;
    }
    std::cout << "run " << attempt << ": " << problem << "\n";
    problems.push_back(problem);
  }
  ADD_FAILURE() << "no relaxation to {r2, r4} or {r2, r3} in three runs; last: " << problems.back();
}

TEST(EndToEnd, AuctionAssignsEachFollowerItsTaskWithTheCoalitionItBid) {
  // Fig. 7.1 through the auctioneer (Alg. 11) and the robots' bidders (Alg. 12): no robot is
  // given a task; each follower must win its task with a coalition of itself and a leader, the
  // coalition it executes must be the one it bid, a robot serves one task at a time, every task
  // is reported DONE to the auctioneer, and every follower reaches its goal.
  const ScenarioRun run = RunScenario("fig7_1_auction_e2e", TestLcmPort(4));
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0) << "see " << run.out << ".log";
  ASSERT_TRUE(run.report.contains("auction")) << "no auctioneer summary";
  const auto& auction = run.report["auction"];
  ASSERT_TRUE(auction.contains("tasks")) << auction.dump();
  EXPECT_TRUE(auction.value("all_done", false));
  const std::map<std::string, std::pair<double, double>> goals{
      {"r1", {-2.0, -3.0}}, {"r2", {0.5, 0.0}}, {"r3", {3.5, -3.0}}};
  std::map<std::string, std::set<std::string>> won;  // task -> members the auctioneer assigned
  std::set<std::string> all_members;
  for (const auto& t : auction["tasks"]) {
    ASSERT_TRUE(t.contains("winner")) << t.dump();
    const std::string task = t["id"];
    EXPECT_EQ(t["winner"], "r" + task.substr(3)) << "the task's target leads it";
    const auto members = t["members"].get<std::set<std::string>>();
    EXPECT_EQ(members.size(), 2u) << task;
    for (const auto& m : members) EXPECT_TRUE(all_members.insert(m).second) << m << " serves two tasks";
    won[task] = members;
  }
  EXPECT_EQ(won.size(), 3u);
  ASSERT_EQ(run.report["tasks"].size(), 3u);
  for (const auto& t : run.report["tasks"]) {
    const std::string robot = t["robot"];
    EXPECT_EQ(t["outcome"], "done") << robot;
    ASSERT_GE(t["coalitions"].size(), 1u) << robot;
    EXPECT_EQ(t["coalitions"][0]["members"].get<std::set<std::string>>(), won[t["task_id"]])
        << robot << " executes the coalition it bid";
    const auto& g = goals.at(robot);
    EXPECT_LT(Distance(run.report["robots"][robot]["end"], g.first, g.second), 0.65) << robot;
  }
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

}  // namespace

namespace {

// Issue 15, item 4: iq_run kills the auctioneer with SIGKILL at three seeded simulated times and
// restarts it 2 s (wall) later each time; it resumes from its journal. The robots go on while it
// is down. Every task is done, none is won in two auctions, every restart replayed cleanly.
TEST(EndToEnd, AuctioneerKilledThreeTimesResumesFromItsJournal) {
  const ScenarioRun run = RunScenario("fig7_1_auction_e2e", TestLcmPort(5), "_kills",
                                      "--auctioneer-kills 3 --auctioneer-kill-seed 7 --auctioneer-kill-window 4 24");
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0) << "see " << run.out << ".log";
  const auto& r = run.report["auctioneer_restarts"];
  ASSERT_EQ(r["kills"].size(), 3u) << r.dump();
  for (const auto& k : r["kills"]) EXPECT_TRUE(k.contains("restarted_at_s")) << k.dump();
  EXPECT_TRUE(r["assigned_twice"].empty()) << r.dump();
  const auto& auction = run.report["auction"];
  ASSERT_TRUE(auction.contains("tasks")) << auction.dump();
  EXPECT_TRUE(auction.value("all_done", false));
  EXPECT_GE(auction["restarts"].get<int>(), 1) << "no restart resumed from the journal";
  EXPECT_EQ(auction["journal"]["mismatches"], 0);
  EXPECT_EQ(auction["journal"]["problem"], "");
  for (const auto& t : auction["tasks"]) EXPECT_EQ(t["outcome"], "done") << t["id"];
  ASSERT_EQ(run.report["tasks"].size(), 3u);
  for (const auto& t : run.report["tasks"]) EXPECT_EQ(t["outcome"], "done") << t["robot"];
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// Issue 15, item 5: iq_run kills the follower's robot_agent with SIGKILL mid-task (t = 7 s, its
// coalition with r1 formed) and starts it again 0.5 s (wall) later: a new process, a new
// incarnation. Its teammate must hear it again, end what it provided to the dead run, and the
// new run must form its coalition with r1 again and reach the goal.
std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

TEST(EndToEnd, RobotKilledAndRestartedRejoinsAndItsOldCoalitionIsReleased) {
  const ScenarioRun run = RunScenario("pair_e2e", TestLcmPort(11), "_restart", "--robot-kill-at r2=7 --robot-down-s 0.5");
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0) << "see " << run.out << ".log";
  ASSERT_TRUE(run.report.contains("robot_restarts")) << run.report.dump();
  const auto& kills = run.report["robot_restarts"]["kills"];
  ASSERT_EQ(kills.size(), 1u) << kills.dump();
  const auto& k = kills[0];
  EXPECT_EQ(k["robot"], "r2");
  ASSERT_TRUE(k.contains("restarted_at_s")) << k.dump();
  ASSERT_TRUE(k.value("seen_again", false)) << "no heartbeat of a new incarnation: " << k.dump();
  EXPECT_GT(k["new_incarnation"].get<int64_t>(), k["old_incarnation"].get<int64_t>());
  EXPECT_GT(k["old_incarnation"].get<int64_t>(), 0) << "r2 was not heard before the kill";
  // The new run formed the coalition {r1, r2} again.
  ASSERT_TRUE(k.contains("coalition_again")) << k.dump();
  EXPECT_EQ(k["coalition_again"]["members"].get<std::set<std::string>>(), (std::set<std::string>{"r1", "r2"}));
  // The teammate heard the new run and ended what it provided to the dead one (the provisions
  // of the first coalition), at the new run's first heartbeat or, if the restart took longer
  // than its helper timeout, at that timeout.
  const std::string r1_log = ReadAll(run.out + "/logs/r1.log");
  const auto at = r1_log.find("teammate r2 restarted");
  ASSERT_NE(at, std::string::npos) << "r1 did not see r2's new incarnation; " << run.out << "/logs/r1.log";
  const std::string line = r1_log.substr(at, r1_log.find('\n', at) - at);
  const bool released_at_restart = line.find(" 0 provision(s)") == std::string::npos;
  const bool released_by_timeout = line.find("(0 committed") == std::string::npos;
  EXPECT_TRUE(released_at_restart || released_by_timeout) << line;
  // The task: done by the new run, at its goal by ground truth.
  ASSERT_EQ(run.report["tasks"].size(), 1u);
  const auto& task = run.report["tasks"][0];
  EXPECT_EQ(task["outcome"], "done");
  const auto end = run.report["robots"]["r2"]["end"].get<std::vector<double>>();
  ASSERT_EQ(end.size(), 2u);
  EXPECT_LT(std::hypot(end[0] - 2.5, end[1] - 1.0), 0.65) << "r2 stopped at " << end[0] << ", " << end[1];
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// The auction's winner r2 is killed (SIGKILL) while it executes t_r2 and started again 0.5 s
// later. Its new run knows nothing of the task; the auctioneer hears its new incarnation on
// IQ_HEARTBEAT, takes the task back (the old auction's assignment with no winner) and announces
// it again; r2 wins it again and is done. The task is never held by two runs at once.
TEST(EndToEnd, AuctionWinnerKilledAndRestartedGetsItsTaskBackAndDoesIt) {
  const ScenarioRun run = RunScenario("pair_auction_e2e", TestLcmPort(12), "", "--robot-kill-at r2=9 --robot-down-s 0.5");
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0) << "see " << run.out << ".log";
  ASSERT_TRUE(run.report.contains("robot_restarts")) << run.report.dump();
  const auto& rr = run.report["robot_restarts"];
  ASSERT_EQ(rr["kills"].size(), 1u) << rr.dump();
  EXPECT_TRUE(rr["kills"][0].value("seen_again", false)) << rr.dump();
  EXPECT_TRUE(rr["assigned_twice"].empty()) << rr.dump();
  ASSERT_TRUE(run.report.contains("auction")) << run.report.dump();
  const auto& auction = run.report["auction"];
  EXPECT_TRUE(auction.value("all_done", false)) << auction.dump();
  EXPECT_EQ(auction["robot_restarts"]["winners"], 1) << auction.dump();
  ASSERT_EQ(auction["tasks"].size(), 1u);
  const auto& t = auction["tasks"][0];
  std::vector<std::string> events;
  for (const auto& e : t["history"]) events.push_back(e["event"].get<std::string>());
  const auto taken = std::find(events.begin(), events.end(), "winner-restarted");
  ASSERT_NE(taken, events.end()) << t.dump();
  EXPECT_NE(std::find(taken, events.end(), "assigned"), events.end()) << "not assigned again: " << t.dump();
  EXPECT_EQ(events.back(), "done") << t.dump();
  EXPECT_EQ(t["winner"], "r2");
  ASSERT_EQ(run.report["tasks"].size(), 1u);
  EXPECT_EQ(run.report["tasks"][0]["outcome"], "done");
  const auto end = run.report["robots"]["r2"]["end"].get<std::vector<double>>();
  ASSERT_EQ(end.size(), 2u);
  EXPECT_LT(std::hypot(end[0] - 0.5, end[1] - 0.5), 0.65) << "r2 stopped at " << end[0] << ", " << end[1];
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// Execution is not tied to the tuned coalition shapes: the localiser beside the follower at 90
// degrees on its left (a mirror of the shipped localiser_beside scenario) sees it, the follower
// sees nobody. Its goal is evaluated through r1's F_G and r1's sighting of it, and r1 moves with it.
TEST(EndToEnd, FollowerLocalisedByARobotBesideItReachesItsGoal) {
  const ScenarioRun run = RunScenario("localiser_left_e2e", TestLcmPort(6));
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_EQ(run.report["tasks"].size(), 1u);
  const auto& task = run.report["tasks"][0];
  EXPECT_EQ(task["outcome"], "done");
  ASSERT_GE(task["coalitions"].size(), 1u);
  const auto& c = task["coalitions"][0];
  EXPECT_EQ(c["members"].get<std::set<std::string>>(), (std::set<std::string>{"r1", "r2"}));
  // The coalition rests on r1's sighting of r2, not on one of r2's own (it sees nobody).
  const auto leaves = c["leaves"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(leaves.begin(), leaves.end(), "CS: F_R(local, r1)"), leaves.end()) << c.dump();
  EXPECT_LT(task["end_distance_m"].get<double>(), 0.4) << "ground truth";
  EXPECT_GT(run.report["robots"]["r2"]["path_length_m"].get<double>(), 2.5);
  EXPECT_GT(run.report["robots"]["r1"]["path_length_m"].get<double>(), 1.0) << "MS^Delta did not move r1";
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// The first failing case with the roles swapped and the pair off the centre line (a
// variant not tuned on): the localiser behind sees the follower's back.
TEST(EndToEnd, FollowerSeenFromBehindByTheLocaliserReachesItsGoal) {
  const ScenarioRun run = RunScenario("behind_swapped_e2e", TestLcmPort(8));
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_EQ(run.report["tasks"].size(), 2u);
  for (const auto& task : run.report["tasks"]) {
    EXPECT_EQ(task["outcome"], "done") << task["robot"];
    EXPECT_LT(task["end_distance_m"].get<double>(), 0.4) << task["robot"] << ", ground truth";
    if (task["robot"] != "r1") continue;
    ASSERT_GE(task["coalitions"].size(), 1u);
    const auto& c = task["coalitions"][0];
    EXPECT_EQ(c["members"].get<std::set<std::string>>(), (std::set<std::string>{"r1", "r2"}));
    const auto leaves = c["leaves"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(leaves.begin(), leaves.end(), "CS: F_R(local, r2)"), leaves.end()) << c.dump();
  }
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(8))), 0) << "a process on the test's LCM port is left";
}

}  // namespace

namespace {

// Box pushing (Fig. 7.9 (a)): real ODE contacts, rendered camera images, AprilTag detection of the
// box and the goal marker, the box EPS and the bumper. The box must end within 0.3 m of its goal
// by ground truth, moved by the pusher (not left where it was), and the run leaves nothing behind.
TEST(EndToEnd, Fig79aPusherBringsTheBoxWithin03mOfItsGoal) {
  const ScenarioRun run = RunScenario("fig7_9_a_e2e", TestLcmPort(7));
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_EQ(run.report["tasks"].size(), 1u);
  EXPECT_EQ(run.report["tasks"][0]["outcome"], "done");
  ASSERT_TRUE(run.report.contains("boxes")) << run.report.dump();
  ASSERT_EQ(run.report["boxes"].size(), 1u);
  const auto& box = run.report["boxes"][0];
  EXPECT_EQ(box["id"], "box1");
  EXPECT_EQ(box["task_id"], "t_push");
  EXPECT_NEAR(Distance(box["goal"], -1.0, 0.0), 0.0, 1e-3) << box.dump();
  EXPECT_LT(box["final_distance_m"].get<double>(), 0.3) << box.dump();
  EXPECT_GT(box["path_length_m"].get<double>(), 0.7) << box.dump();
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// Box pushing with blocked views (Fig. 7.9 (c)): the pusher and robot L cannot see the goal
// marker; the intermediate robot I (GPS) sees it, and the pusher's F_R(goal, local) comes through
// a coalition with I. The box must end within 0.3 m of its goal by ground truth, the coalition
// must hold I, and the run leaves nothing behind. Ports of the blocked-views range (LCM 8030,
// ROS 12030).
TEST(EndToEnd, Fig79cThePusherGetsTheGoalThroughTheIntermediateRobot) {
  const ScenarioRun run = RunScenario("fig7_9_c_e2e", 8030, "", "--ros-port 12030");
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_EQ(run.report["tasks"].size(), 1u);
  const auto& task = run.report["tasks"][0];
  EXPECT_EQ(task["outcome"], "done") << task.dump();
  bool with_i = false;
  for (const auto& c : task["coalitions"]) with_i |= c.dump().find("r3") != std::string::npos;
  EXPECT_TRUE(with_i) << task.dump();
  ASSERT_TRUE(run.report.contains("boxes")) << run.report.dump();
  ASSERT_EQ(run.report["boxes"].size(), 1u);
  const auto& box = run.report["boxes"][0];
  EXPECT_NEAR(Distance(box["goal"], -1.0, 0.0), 0.0, 1e-3) << box.dump();
  EXPECT_LT(box["final_distance_m"].get<double>(), 0.3) << box.dump();
  EXPECT_GT(box["path_length_m"].get<double>(), 0.7) << box.dump();
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// push-box-in-line (Fig. 7.15, one bumper) turned a quarter turn and moved: two robots, each
// assigned the MS, form coalitions with each other (each needs the other's contact and the net
// torque), r2's contact approximated from its laser-tracked F_R(box1, local) and the geometries
// (Table 7.6); they push the box 4 m along +y. Real ODE contacts, rendering, AprilTag, LCM.
TEST(EndToEnd, Fig715TwoRobotsPushTheBoxInLineFourMetres) {
  const ScenarioRun run = RunScenario("fig7_15_turned_e2e", 8045, "", "--ros-port 12045");
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_EQ(run.report["tasks"].size(), 2u);
  for (const auto& task : run.report["tasks"]) {
    EXPECT_EQ(task["outcome"], "done") << task.dump();
    bool with_mate = false;
    for (const auto& c : task["coalitions"]) with_mate |= c.dump().find(task["robot"] == "r1" ? "r2" : "r1") != std::string::npos;
    EXPECT_TRUE(with_mate) << task.dump();
  }
  ASSERT_TRUE(run.report.contains("boxes")) << run.report.dump();
  ASSERT_EQ(run.report["boxes"].size(), 1u);
  const auto& box = run.report["boxes"][0];
  EXPECT_NEAR(Distance(box["goal"], 0.3, 2.3), 0.0, 1e-3) << box.dump();
  EXPECT_LT(box["final_distance_m"].get<double>(), 0.3) << box.dump();
  EXPECT_GT(box["path_length_m"].get<double>(), 3.5) << box.dump();
  EXPECT_LT(box["max_lateral_error_m"].get<double>(), 0.3) << box.dump();
  EXPECT_TRUE(run.report.contains("box_errors_png")) << run.report.dump();
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// Tracking (Table 7.7, config 1): the IQ tracker (the track MS executing Algorithm 4's command)
// keeps the moving target in its camera's view, by ground truth, for at least half of the track
// time; real rendering, AprilTag detection and ray-cast laser, and nothing left behind.
TEST(EndToEnd, Table77IqTrackerKeepsTheTargetInViewHalfTheTime) {
  const ScenarioRun run = RunScenario("table7_7_config1_e2e", TestLcmPort(10));
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_TRUE(run.report.contains("tracking")) << run.report.dump();
  const auto& t = run.report["tracking"];
  EXPECT_EQ(t["tracker"], "iq");
  EXPECT_EQ(t["target"], "target1");
  // The target moves for 31 s from t = 4 s: a track time of more than 20 s means it was followed.
  EXPECT_GT(t["track_time_s"].get<double>(), 20.0) << t.dump();
  EXPECT_GE(t["time_in_track_fraction"].get<double>(), 0.5) << t.dump();
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

// The dynamic monitoring task (Fig. 7.2): 8 robots explore (their own sensing only), two targets
// enter at 6 s and 9 s, and r1's and r2's monitor tasks each get their target's global position
// through a coalition (Alg. 1/5) that chains fiducial sightings to r4, the only robot that
// localises. Real rendering (two 360 degree rigs of five cameras), AprilTag detection, LCM.
// Both targets are provided, each with a mean error against ground truth below kMaxMeanErrorM
// (docs/results/monitoring.md for that bound), the error series and its picture are written;
// nothing is left behind. (Before stop 26 one target was missed in 6 of 40 runs, and the test
// asked for one; with helpers that may compose the monitoring robot's own sightings of its target
// both were provided in 6 of 6 runs, docs/results/monitoring.md, "Who localises". The targets are
// seen through the wall gaps before they move, so a provision may come before moving_since_s.)
TEST(EndToEnd, Fig72TargetsGetAGlobalPositionThroughCoalitions) {
  constexpr double kMaxMeanErrorM = 2.0;
  const ScenarioRun run = RunScenario("fig7_2_monitoring_e2e", TestLcmPort(13));
  EXPECT_EQ(run.rc, 0) << "iq_run failed: see " << run.out << ".log";
  ASSERT_TRUE(run.report.is_object()) << run.out;
  ASSERT_TRUE(run.report.contains("monitoring")) << run.report.dump();
  const auto& m = run.report["monitoring"];
  EXPECT_TRUE(std::filesystem::exists(run.out + "/monitoring.png"));
  EXPECT_TRUE(std::filesystem::exists(run.out + "/monitoring_error.png"));
  EXPECT_GT(m["graph_samples"].get<int>(), 0) << m.dump();
  int provided = 0;
  for (const char* target : {"target1", "target2"}) {
    ASSERT_TRUE(m["targets"].contains(target)) << m.dump(2);
    nlohmann::json t = m["targets"][target];
    const size_t series = t.contains("errors") ? t["errors"].size() : 0;
    t.erase("errors");  // the summary, for the messages
    std::cout << target << ": " << t.dump() << " (" << series << " samples in the series)\n";
    EXPECT_EQ(series, static_cast<size_t>(t["samples"].get<int>())) << t.dump();
    if (t["samples"].get<int>() == 0) continue;
    ++provided;
    EXPECT_GE(t["first_provided_s"].get<double>(), 0.0) << t.dump();
    EXPECT_GE(t["mean_error_m"].get<double>(), 0.0) << t.dump();
    EXPECT_LT(t["mean_error_m"].get<double>(), kMaxMeanErrorM) << t.dump();
  }
  EXPECT_EQ(provided, 2) << "a target was not provided";
  // Every provision went through a coalition with the robot that localises.
  for (const auto& task : run.report["tasks"]) {
    if (task.value("ms_class", "") != "monitor") continue;
    ASSERT_TRUE(task.contains("coalitions")) << task.dump();
    bool with_r4 = false;
    for (const auto& c : task["coalitions"])
      for (const auto& member : c["members"]) with_r4 |= member == "r4";
    EXPECT_TRUE(with_r4) << task.dump(2);
  }
  EXPECT_EQ(ProcessesMentioning(PortText(TestLcmPort(13))), 0) << "a process on the test's LCM port is left";
}

}  // namespace

namespace {

// Fig. 7.34 (Sec. 7.5.3) through the auctioneer with real processes, real LCM, rendering and the
// AprilTag detector: r1 and r3 win their tasks in the Easy Auction; r2 sees no leader, so its task
// goes to the IMS Auction; r2's information task requests (Fig. 6.1's alternatives) become an IMS
// task, r2 executes find-entity until it sees a leader, its task is announced again, r2 wins it
// and navigates. Every task of the file ends done, and the phases come in this order: Easy
// Auction -> IMS Auction -> find-entity done -> initiating task re-announced -> navigation done.
TEST(EndToEnd, Fig734TheFollowerWithoutALeaderFindsOneAndEveryTaskIsDone) {
  const ScenarioRun run = RunScenario("fig7_34_e2e", TestLcmPort(9));
  ASSERT_TRUE(run.report.is_object()) << "no report; see " << run.out << ".log";
  EXPECT_EQ(run.rc, 0) << "see " << run.out << ".log";
  EXPECT_TRUE(std::filesystem::exists(run.out + "/trajectories.png"));
  ASSERT_TRUE(run.report.contains("auction")) << "no auctioneer summary";
  const auto& auction = run.report["auction"];
  ASSERT_TRUE(auction.contains("tasks")) << auction.dump();
  EXPECT_TRUE(auction.value("all_done", false)) << auction.dump(2);
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : auction["tasks"]) tasks[t["id"].get<std::string>()] = t;
  for (const char* id : {"nav_r1", "nav_r2", "nav_r3"}) {
    ASSERT_TRUE(tasks.count(id)) << id;
    EXPECT_EQ(tasks[id]["outcome"], "done") << tasks[id].dump(2);
    EXPECT_EQ(tasks[id]["winner"], std::string("r") + (id + 5)) << "the task's target leads it";
  }
  ASSERT_TRUE(tasks.count("nav_r2/ims1")) << "no IMS task: " << auction.dump(2);
  EXPECT_EQ(tasks["nav_r2/ims1"]["ms_class"], "find-entity");
  EXPECT_EQ(tasks["nav_r2"]["preconditions"], nlohmann::json::array({"nav_r2/ims1"}));
  EXPECT_EQ(tasks.count("nav_r1/ims1") + tasks.count("nav_r3/ims1"), 0u) << "r1 and r3 had coalitions";
  // Both the follower and its potential leader bid for the IMS task (Fig. 7.34 (c)); r2 won it.
  std::vector<std::string> bidders;
  for (const auto& e : tasks["nav_r2/ims1"]["history"])
    if (e["event"] == "assigned") bidders = e["bidders"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(bidders.begin(), bidders.end(), "r2"), bidders.end()) << tasks["nav_r2/ims1"].dump(2);
  EXPECT_NE(std::find(bidders.begin(), bidders.end(), "r5"), bidders.end()) << tasks["nav_r2/ims1"].dump(2);
  EXPECT_EQ(tasks["nav_r2/ims1"]["winner"], "r2");
  EXPECT_EQ(tasks["nav_r2"]["members"].get<std::set<std::string>>(), (std::set<std::string>{"r2", "r5"}));
  // The phases in order.
  const auto when = [&](const std::string& phase, const std::string& task) {
    for (const auto& p : auction["phases"])
      if (p["phase"] == phase && p["task"] == task) return p["t"].get<double>();
    ADD_FAILURE() << "no phase " << phase << " of " << task;
    return -1.0;
  };
  const double easy = when("easy-auction", "nav_r2"), ims = when("ims-auction", "nav_r2"),
               found = when("ims-done", "nav_r2/ims1"), again = when("re-announced", "nav_r2"),
               nav_done = when("done", "nav_r2");
  EXPECT_LT(easy, ims);
  EXPECT_LT(ims, found);
  EXPECT_LE(found, again);
  EXPECT_LT(again, nav_done);
  EXPECT_LT(when("done", "nav_r1"), nav_done) << "r1 and r3 were served first";
  // r2 reached its goal (ground truth).
  EXPECT_LT(Distance(run.report["robots"]["r2"]["end"], -4.0, -3.0), 0.65);
  EXPECT_EQ(ProcessesMentioning(run.out), 0) << "iq_run left a process behind";
}

}  // namespace
