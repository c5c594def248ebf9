// Alg. 11 and 12 together: the real auctioneer process allocates the three tasks of Fig. 7.34 to
// robots that bid the executable coalitions their IQ-ASyMTRe search finds, over real LCM.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>

#include "iq/agent/lcm_transport.hpp"
#include "iq/agent/task_bidder.hpp"
#include "iq/core/rule_parser.hpp"

namespace iq::agent {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7721?ttl=0";

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

TypeRegistry Types() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

struct Robot {
  Robot(const std::string& id, bool gps, std::vector<SensedValue> what_it_senses, const std::string& url = kUrl)
      : transport(url, id, Types()),
        agent(Capabilities(id, gps), SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config(id), transport),
        client(url, Options(id)),
        bidder(agent, client, BidderConfig()),
        sensed(std::move(what_it_senses)) {
    transport.SetSink(&agent);
  }
  static RobotCapabilities Capabilities(const std::string& id, bool gps) {
    RobotCapabilities r;
    r.id = id;
    r.sensors.push_back(SensorSpec{"fiducial", {ParseInstance("F_R(X, local)")}, std::nullopt});
    if (gps) r.sensors.push_back(SensorSpec{"gps", {ParseInstance("F_G(local)")}, std::nullopt});
    r.rules = LoadRulesFile(std::string(IQ_SOURCE_DIR) + "/config/rules/table3_1.rules", Types());
    r.a_priori = {ParseInstance("F_G(goal)")};
    return r;
  }
  static AgentConfig Config(const std::string& id) {
    AgentConfig c;
    c.robot_id = id;
    c.search_time_s = 0.2;
    return c;
  }
  static auction::AuctionClient::Options Options(const std::string& id) {
    auction::AuctionClient::Options o;
    o.robot_id = id;
    o.success = auction::SuccessModel::Standard();
    return o;
  }
  static TaskBidder::Config BidderConfig() {
    TaskBidder::Config c;
    c.requirements["goto-global"] = {ParseInstance("F_G(local)"), ParseInstance("F_G(goal)")};
    c.decide_after_s = 0.5;
    return c;
  }
  void Step(double now) {
    agent.UpdateSensed(sensed, now);
    transport.Handle(0, now);
    client.Handle(0);
    agent.Step(now);
    bidder.Step(now);
  }
  LcmTransport transport;
  CoalitionAgent agent;
  auction::AuctionClient client;
  TaskBidder bidder;
  std::vector<SensedValue> sensed;
};

SensedValue Sees(const std::string& other, double x, double y) {
  return SensedValue{ParseInstance("F_R(" + other + ", local)"), "fiducial", {x, y, 0.0}, 0.9};
}
SensedValue Gps(double x, double y) { return SensedValue{ParseInstance("F_G(local)"), "gps", {x, y, 0.0}, 1.0}; }

/// Stops the auctioneer started by the test (SIGINT: it writes its summary) and reads the summary.
nlohmann::json StopAuctioneerAndReadSummary(pid_t pid, const std::string& summary) {
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream f(summary);
  if (!f.good()) return nlohmann::json();
  return nlohmann::json::parse(f, nullptr, false);
}

TEST(TaskAllocationWithExecutableCoalitions, Figure734) {
  const std::string summary = ::testing::TempDir() + "/auction_fig7_34.json";
  std::remove(summary.c_str());
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);  // the summary goes to --log-json
    execl(IQ_AUCTIONEER, IQ_AUCTIONEER, "--tasks", IQ_SOURCE_DIR "/config/tasks/fig7_34_three_followers.yaml",
          "--lcm", kUrl, "--bid-time", "1.0", "--ims-after", "2", "--log-json", summary.c_str(),
          "--timeout", "30", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  {
    // f1 sees l1, f2 sees l2, f3 sees no leader (Fig. 7.34).
    std::vector<std::unique_ptr<Robot>> robots;
    robots.push_back(std::make_unique<Robot>("f1", false, std::vector<SensedValue>{Sees("l1", 1, 0)}));
    robots.push_back(std::make_unique<Robot>("f2", false, std::vector<SensedValue>{Sees("l2", 1, 0)}));
    robots.push_back(std::make_unique<Robot>("f3", false, std::vector<SensedValue>{}));
    robots.push_back(std::make_unique<Robot>("l1", true, std::vector<SensedValue>{Gps(1, 4)}));
    robots.push_back(std::make_unique<Robot>("l2", true, std::vector<SensedValue>{Gps(1, 0)}));
    auto& f1 = *robots[0];
    auto& f2 = *robots[1];
    auto& f3 = *robots[2];
    const double end = Now() + 20;
    bool done_reported = false;
    double executing_since = -1;
    while (Now() < end) {
      const double now = Now();
      for (auto& r : robots) r->Step(now);
      const bool both = f1.bidder.leading() && f2.bidder.leading() &&
                        f1.agent.state() == CoalitionAgent::State::kExecuting &&
                        f2.agent.state() == CoalitionAgent::State::kExecuting;
      if (both && executing_since < 0) {
        executing_since = now;
        EXPECT_EQ(f1.agent.coalition()->members, (std::set<std::string>{"f1", "l1"}));
        EXPECT_EQ(f2.agent.coalition()->members, (std::set<std::string>{"f2", "l2"}));
        const auto g = f1.agent.Value(ParseInstance("F_G(local)"), now);
        ASSERT_TRUE(g.has_value());
        EXPECT_NEAR((*g)[0], 0.0, 1e-9);  // l1 at (1, 4), seen 1 m ahead
        EXPECT_NEAR((*g)[1], 4.0, 1e-9);
      }
      if (executing_since > 0 && !done_reported && now - executing_since > 0.5) {
        f1.bidder.ReportDone(now, "at goal");
        f2.bidder.ReportDone(now, "at goal");
        done_reported = true;
      }
      if (done_reported && f3.bidder.information_requests_sent() > 0 && now - executing_since > 3.5) break;
      usleep(2000);
    }
    EXPECT_TRUE(done_reported);
    EXPECT_EQ(f3.bidder.bids_sent(), 0);
    EXPECT_GT(f3.bidder.information_requests_sent(), 0);
    // Leaders have no task of their own to lead.
    EXPECT_EQ(robots[3]->bidder.bids_sent(), 0);
  }
  const auto j = StopAuctioneerAndReadSummary(pid, summary);
  ASSERT_TRUE(j.is_object()) << "the auctioneer wrote no summary";
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  ASSERT_TRUE(tasks.count("nav_f1") && tasks.count("nav_f2") && tasks.count("nav_f3")) << j.dump(2);
  EXPECT_EQ(tasks["nav_f1"]["winner"], "f1") << tasks["nav_f1"].dump(2);
  EXPECT_EQ(tasks["nav_f2"]["winner"], "f2") << tasks["nav_f2"].dump(2);
  EXPECT_EQ(tasks["nav_f1"]["outcome"], "done") << tasks["nav_f1"].dump(2);
  EXPECT_NE(tasks["nav_f3"]["outcome"], "done");
  EXPECT_FALSE(j["ims_plans"].empty()) << "f3's missing information should start the IMS auction";
}

TEST(TaskAllocationWithExecutableCoalitions, AReleasedTaskIsAnnouncedAgainAndWonAgain) {
  // A leader gives its task back (its coalition broke, nothing else found): the auctioneer frees
  // the robots, announces the task again, and the robot, once it has a coalition, wins it again.
  constexpr const char* kUrl2 = "udpm://239.255.76.67:7722?ttl=0";
  const std::string summary = ::testing::TempDir() + "/auction_release.json";
  std::remove(summary.c_str());
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execl(IQ_AUCTIONEER, IQ_AUCTIONEER, "--tasks", IQ_SOURCE_DIR "/config/tasks/fig7_34_three_followers.yaml",
          "--lcm", kUrl2, "--bid-time", "1.0", "--retry", "0.5", "--ims-after", "0", "--log-json",
          summary.c_str(), "--timeout", "30", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  int wins = 0;
  {
    Robot f1("f1", false, {Sees("l1", 1, 0)}, kUrl2);
    Robot l1("l1", true, {Gps(1, 4)}, kUrl2);
    const double end = Now() + 20;
    bool released = false, done = false;
    bool was_leading = false;
    double second_win = -1;
    while (Now() < end && !done) {
      const double now = Now();
      f1.Step(now);
      l1.Step(now);
      const bool leading = f1.bidder.leading().has_value();
      if (leading && !was_leading) ++wins;
      was_leading = leading;
      if (leading && f1.agent.state() == CoalitionAgent::State::kExecuting) {
        if (!released) {
          f1.bidder.Release(now, "test: coalition lost");
          released = true;
          was_leading = false;
        } else if (second_win < 0) {
          second_win = now;
        } else if (now - second_win > 0.3) {
          f1.bidder.ReportDone(now, "at goal");
          done = true;
        }
      }
      usleep(2000);
    }
    EXPECT_TRUE(released);
    EXPECT_TRUE(done) << "the released task was not won again";
    EXPECT_EQ(f1.bidder.releases(), 1);
    for (int i = 0; i < 50; ++i) {  // let the DONE reach the auctioneer
      f1.Step(Now());
      l1.Step(Now());
      usleep(2000);
    }
  }
  EXPECT_EQ(wins, 2);
  const auto j = StopAuctioneerAndReadSummary(pid, summary);
  ASSERT_TRUE(j.is_object()) << "the auctioneer wrote no summary";
  bool found = false;
  for (const auto& t : j["tasks"]) {
    if (t["id"] != "nav_f1") continue;
    found = true;
    EXPECT_EQ(t["winner"], "f1") << t.dump(2);
    EXPECT_EQ(t["failures"], 1) << t.dump(2);
    EXPECT_EQ(t["outcome"], "done") << t.dump(2);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace iq::agent
