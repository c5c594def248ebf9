// End-to-end test of authenticated messages (issue 15, item 3) with the real components: iq_run
// starts roscore, sim_ode, the auctioneer, two robot_agents and lcm-logger on a test-only LCM
// port, every robot and auction message sealed with the scenario's team key
// (data/pair_auction_auth_e2e.yaml). At t = 1 s iq_run starts iq_lcm_attack on the same port: it
// captures 6 s of the run's own traffic into an LCM log and replays it (inside the time window:
// counters already seen), forges coalition set-ups, task assignments, status (DONE, FAILED,
// RELEASED), bids, announcements and heartbeats with a wrong key and bare for 15 s, then replays
// the capture again (outside the 10 s window by then). Every datagram it sent must be rejected
// by every robot and the auctioneer (their counts on exit, exact) and in the run's verified log,
// and
// the outcome must be the attack-free one: r2 wins t_r2 with {r1, r2}, is DONE, and no forged
// task or assignment appears.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <string>

namespace {

int TestLcmPort() { return 20000 + static_cast<int>(getpid() % 2500) * 16 + 15; }

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream f(path);
  return f ? nlohmann::json::parse(f, nullptr, false) : nlohmann::json();
}

int64_t Count(const nlohmann::json& by_reason, const char* reason) {
  return by_reason.is_object() && by_reason.contains(reason) ? by_reason[reason].get<int64_t>() : 0;
}

TEST(Authentication, AttackerReplaysAndForgesEverythingIsRejectedAndTheOutcomeIsUnchanged) {
  const std::string out = ::testing::TempDir() + "/iq_e2e_auth_" + std::to_string(getpid());
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(TestLcmPort()) + "?ttl=0";
  const std::string attack = std::string(IQ_BIN_DIR) + "/iq_lcm_attack --lcm-url '" + url +
                             "' --capture-s 6 --capture-log " + out + "/capture.lcm --duration 15 --period-ms 100" +
                             " --robots r1,r2 --tasks t_r2 --replay-capture-again --summary " + out + "/attack.json";
  const std::string cmd = std::string(IQ_BIN_DIR) + "/iq_run " + IQ_TEST_DATA + "/pair_auction_auth_e2e.yaml --out " +
                          out + "/run --lcm-port " + std::to_string(TestLcmPort()) + " --at \"1=" + attack + "\" > " +
                          out + "/iq_run.log 2>&1";
  const int rc = std::system(cmd.c_str());
  const auto report = ReadJson(out + "/run/report.json");
  const auto attacked = ReadJson(out + "/attack.json");
  ASSERT_TRUE(report.is_object()) << "no report; see " << out << "/iq_run.log";
  ASSERT_TRUE(attacked.is_object()) << "the attacker wrote no summary; see " << out << "/run/logs/at_0.log";

  // The attacker did attack: a capture replayed twice, forgeries of every kind, both ways.
  EXPECT_EQ(attacked["stopped_by"], "done") << "the run ended before the attack did";
  EXPECT_GT(attacked["captured"].get<int64_t>(), 50);
  EXPECT_EQ(attacked["replayed"].get<int64_t>(), 2 * attacked["captured"].get<int64_t>());
  for (const char* ch : {"IQ_SETUP", "IQ_TASK_ASSIGN", "IQ_TASK_STATUS", "IQ_BID", "IQ_TASK_ANNOUNCE", "IQ_HEARTBEAT"}) {
    EXPECT_GT(attacked["forged_wrong_key_by_channel"].value(ch, 0), 0) << ch;
    EXPECT_GT(attacked["forged_bare_by_channel"].value(ch, 0), 0) << ch;
  }
  const int64_t total = attacked["total"].get<int64_t>();

  auto sent_on = [&](std::initializer_list<const char*> channels) {
    int64_t n = 0;
    for (const char* ch : channels) {
      n += attacked["forged_wrong_key_by_channel"].value(ch, 0) + attacked["forged_bare_by_channel"].value(ch, 0) +
           attacked["replayed_by_channel"].value(ch, 0);
    }
    return n;
  };

  // 100 % rejected by every robot: each counts, on exit, what its transport (IQ_INFO, IQ_REQUEST,
  // IQ_SETUP, IQ_HEARTBEAT) and its auction client (IQ_TASK_ANNOUNCE, IQ_TASK_ASSIGN,
  // IQ_TASK_STATUS, IQ_IMS_PLAN) rejected: exactly the attacker's datagrams on those channels.
  for (const std::string robot : {"r1", "r2"}) {
    std::ifstream f(out + "/run/logs/" + robot + ".log");
    std::string line, counts;
    while (std::getline(f, line))
      if (line.rfind("robot_agent: auth transport ", 0) == 0) counts = line;
    ASSERT_FALSE(counts.empty()) << robot << " printed no auth counts on exit";
    const auto a = counts.find(" auction ");
    ASSERT_NE(a, std::string::npos) << counts;
    const auto transport = nlohmann::json::parse(counts.substr(28, a - 28), nullptr, false);
    const auto client = nlohmann::json::parse(counts.substr(a + 9), nullptr, false);
    ASSERT_TRUE(transport.is_object() && client.is_object()) << counts;
    EXPECT_EQ(transport["rejected"].get<int64_t>(), sent_on({"IQ_INFO", "IQ_REQUEST", "IQ_SETUP", "IQ_HEARTBEAT"}))
        << robot << ": " << counts;
    EXPECT_EQ(client["rejected"].get<int64_t>(),
              sent_on({"IQ_TASK_ANNOUNCE", "IQ_TASK_ASSIGN", "IQ_TASK_STATUS", "IQ_IMS_PLAN"}))
        << robot << ": " << counts;
    EXPECT_GT(transport["accepted"].get<int64_t>(), 50) << robot;
    EXPECT_GT(client["accepted"].get<int64_t>(), 0) << robot;
  }

  // The run's log (lcm-logger records the traffic; the report verifies it as a receiver would):
  // every rejection is one of the attacker's, for its reason, and every replay is rejected. The
  // logger does not keep every datagram of the attacker's bursts (7-8 % were missing in the first
  // runs), so the forgeries are counted at least 80 % here; the robots and the auctioneer above
  // and below count them exactly.
  const auto& auth = report["auth"];
  ASSERT_TRUE(auth.is_object()) << report.dump();
  EXPECT_TRUE(auth["keyed"].get<bool>());
  EXPECT_GT(auth["accepted"].get<int64_t>(), 100);
  EXPECT_EQ(auth["unverified"].get<int64_t>(), 0);
  const auto& why = auth["rejected_by_reason"];
  const int64_t wrong_key = attacked["forged_wrong_key"].get<int64_t>(), bare = attacked["forged_bare"].get<int64_t>();
  EXPECT_LE(Count(why, "auth: bad tag"), wrong_key) << why.dump();
  EXPECT_GE(Count(why, "auth: bad tag"), wrong_key * 8 / 10) << why.dump();
  EXPECT_LE(Count(why, "auth: unauthenticated"), bare) << why.dump();
  EXPECT_GE(Count(why, "auth: unauthenticated"), bare * 8 / 10) << why.dump();
  EXPECT_EQ(Count(why, "auth: replay") + Count(why, "auth: out of window"), attacked["replayed"].get<int64_t>())
      << why.dump();
  EXPECT_GT(Count(why, "auth: replay"), 0) << "the in-window replay";
  EXPECT_GT(Count(why, "auth: out of window"), 0) << "the replay after the window";
  EXPECT_EQ(Count(why, "auth: malformed"), 0);

  // The auctioneer (IQ_BID, IQ_TASK_STATUS, IQ_HEARTBEAT) rejected every attacker datagram on its
  // channels: a forged heartbeat with a larger incarnation would take the task from its winner.
  ASSERT_TRUE(report.contains("auction")) << report.dump();
  const auto& auction = report["auction"];
  ASSERT_TRUE(auction.contains("auth")) << auction.dump();
  EXPECT_EQ(auction["auth"]["rejected"].get<int64_t>(), sent_on({"IQ_BID", "IQ_TASK_STATUS", "IQ_HEARTBEAT"}))
      << auction["auth"].dump();
  EXPECT_EQ(auction["robot_restarts"]["winners"], 0) << auction.dump();
  EXPECT_GT(auction["auth"]["accepted"].get<int64_t>(), 0);

  // The outcome of the attack-free run: r2 wins t_r2 with {r1, r2} and is done; no forged task.
  EXPECT_EQ(rc, 0) << "see " << out << "/iq_run.log";
  EXPECT_TRUE(auction.value("all_done", false)) << auction.dump();
  ASSERT_EQ(auction["tasks"].size(), 1u) << "a forged announcement became a task";
  EXPECT_EQ(auction["tasks"][0]["id"], "t_r2");
  EXPECT_EQ(auction["tasks"][0]["winner"], "r2");
  EXPECT_EQ(auction["tasks"][0]["members"].get<std::set<std::string>>(), (std::set<std::string>{"r1", "r2"}));
  ASSERT_EQ(report["tasks"].size(), 1u);
  const auto& task = report["tasks"][0];
  EXPECT_EQ(task["outcome"], "done");
  ASSERT_GE(task["coalitions"].size(), 1u);
  EXPECT_EQ(task["coalitions"][0]["members"].get<std::set<std::string>>(), (std::set<std::string>{"r1", "r2"}));
  EXPECT_LE(task["goal_distance_m"].get<double>(), 0.4);

  // The log verifies offline too: iq_replay --key says how many are good and rejected.
  const std::string replay = std::string(IQ_BIN_DIR) + "/iq_replay " + out + "/run/run.lcm --no-scenario --out " + out +
                             "/replay --key " + IQ_TEST_DATA + "/auth_e2e.key --auth-window 10 > " + out +
                             "/replay.json 2> " + out + "/replay.log";
  std::filesystem::create_directories(out + "/replay");
  ASSERT_EQ(std::system(replay.c_str()), 0) << "see " << out << "/replay.log";
  std::ifstream log(out + "/replay.log");
  const std::string said((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(said.find(std::to_string(auth["rejected"].get<int64_t>()) + " rejected"), std::string::npos) << said;
  EXPECT_GT(total, 0);
}

}  // namespace
