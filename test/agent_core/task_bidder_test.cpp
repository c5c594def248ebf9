// Alg. 11 and 12 together, deterministic: the Auctioneer of the `auctioneer` tool (in-process,
// same tasks file and options as the process tests) allocates the three tasks of Fig. 7.34 to
// robots that bid the executable coalitions their IQ-ASyMTRe search finds. Everybody is on the
// in-memory bus in simulated time; messages are the LCM bytes. task_bidder_process_test.cpp runs
// the same scenarios with the real process over real LCM.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>

#include "iq/agent/memory_bus.hpp"
#include "iq/agent/task_bidder.hpp"
#include "iq/auction/auctioneer.hpp"
#include "iq/auction/task_file.hpp"
#include "iq/core/rule_parser.hpp"
#include "iq/exec/auction_session.hpp"
#include "sim_driver.hpp"

namespace iq::agent {
namespace {

using test::SimDriver;

TypeRegistry Types() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

template <typename T>
std::vector<uint8_t> Encode(const T& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

/// The `auctioneer` tool's loop, in-process: Alg. 11 on the bus, stepped by the simulated clock.
struct BusAuctioneer : auction::AuctionOutput {
  BusAuctioneer(MemoryBus& bus, SimDriver& sim, const std::string& tasks_file, auction::AuctioneerOptions options)
      : bus_(bus), auctioneer(auction::LoadTasks(tasks_file), options, *this, sim.now()) {
    endpoint_ = bus.Attach("auctioneer", [this](const std::string& ch, const std::vector<uint8_t>& bytes, double now) {
      if (ch == auction::kBidChannel) auctioneer.HandleBid(bytes.data(), bytes.size(), now);
      else if (ch == auction::kStatusChannel) auctioneer.HandleStatus(bytes.data(), bytes.size(), now);
    });
    sim.Add([this](double now) { auctioneer.Step(now); });
  }
  void Announce(const iq_lcm::task_announce_t& m) override { bus_.Publish(endpoint_, auction::kAnnounceChannel, Encode(m)); }
  void Assign(const iq_lcm::task_assign_t& m) override { bus_.Publish(endpoint_, auction::kAssignChannel, Encode(m)); }
  void Plan(const iq_lcm::ims_plan_t& m) override { bus_.Publish(endpoint_, auction::kImsPlanChannel, Encode(m)); }

  MemoryBus& bus_;
  int endpoint_{-1};
  auction::Auctioneer auctioneer;
};

/// The auctioneer's options for the command line `--bid-time B --retry R --ims-after I`.
auction::AuctioneerOptions Options(double bid_time, double retry, double ims_after) {
  auction::AuctioneerOptions o;
  o.bid_time_s = bid_time;
  o.retry_s = retry;
  o.ims_after_s = ims_after;
  return o;
}

struct Robot {
  Robot(MemoryBus& bus, SimDriver& sim, const std::string& id, bool gps, std::vector<SensedValue> what_it_senses)
      : transport(bus, id, Types()),
        agent(Capabilities(id, gps), SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config(id), transport),
        client("", ClientOptions(bus, sim, id)),
        bidder(agent, client, BidderConfig(sim)),
        sensed(std::move(what_it_senses)) {
    transport.SetSink(&agent);
    client_endpoint = bus.Attach(id + "/auction", [this](const std::string& ch, const std::vector<uint8_t>& bytes, double) {
      client.Deliver(ch, bytes.data(), bytes.size());
    });
    sim.Add([this](double now) { Step(now); });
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
  /// The client publishes on the bus from its own endpoint (attached right after it is made).
  auction::AuctionClient::Options ClientOptions(MemoryBus& bus, SimDriver& sim, const std::string& id) {
    auction::AuctionClient::Options o;
    o.robot_id = id;
    o.success = auction::SuccessModel::Standard();
    o.publish = [this, &bus](const std::string& ch, const std::vector<uint8_t>& bytes) {
      bus.Publish(client_endpoint, ch, bytes);
    };
    o.clock_us = [&sim] { return static_cast<std::int64_t>(std::llround(sim.now() * 1e6)); };
    return o;
  }
  static TaskBidder::Config BidderConfig(SimDriver& sim) {
    TaskBidder::Config c;
    c.requirements["goto-global"] = {ParseInstance("F_G(local)"), ParseInstance("F_G(goal)")};
    c.decide_after_s = 0.5;
    c.auctioneer_clock = [&sim] { return sim.now(); };  // the auctioneer runs on the same clock
    return c;
  }
  void Step(double now) {
    agent.UpdateSensed(sensed, now);
    agent.Step(now);
    if (step) step(now);
    else bidder.Step(now);
  }
  /// Replaces the bidder's step (e.g. with the node's AuctionSession around a TaskSession).
  std::function<void(double)> step;
  BusTransport transport;
  CoalitionAgent agent;
  int client_endpoint{-1};
  auction::AuctionClient client;
  TaskBidder bidder;
  std::vector<SensedValue> sensed;
};

SensedValue Sees(const std::string& other, double x, double y) {
  return SensedValue{ParseInstance("F_R(" + other + ", local)"), "fiducial", {x, y, 0.0}, 0.9};
}
SensedValue Gps(double x, double y) { return SensedValue{ParseInstance("F_G(local)"), "gps", {x, y, 0.0}, 1.0}; }

constexpr const char* kFig734 = IQ_SOURCE_DIR "/config/tasks/fig7_34_three_followers.yaml";

TEST(TaskAllocationWithExecutableCoalitions, Figure734) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  BusAuctioneer auctioneer(bus, sim, kFig734, Options(1.0, 2.0, 2.0));  // --bid-time 1.0 --ims-after 2
  // f1 sees l1, f2 sees l2, f3 sees no leader (Fig. 7.34).
  std::vector<std::unique_ptr<Robot>> robots;
  robots.push_back(std::make_unique<Robot>(bus, sim, "f1", false, std::vector<SensedValue>{Sees("l1", 1, 0)}));
  robots.push_back(std::make_unique<Robot>(bus, sim, "f2", false, std::vector<SensedValue>{Sees("l2", 1, 0)}));
  robots.push_back(std::make_unique<Robot>(bus, sim, "f3", false, std::vector<SensedValue>{}));
  robots.push_back(std::make_unique<Robot>(bus, sim, "l1", true, std::vector<SensedValue>{Gps(1, 4)}));
  robots.push_back(std::make_unique<Robot>(bus, sim, "l2", true, std::vector<SensedValue>{Gps(1, 0)}));
  auto& f1 = *robots[0];
  auto& f2 = *robots[1];
  auto& f3 = *robots[2];
  bool done_reported = false;
  double executing_since = -1;
  sim.RunUntil(20.0, [&] {
    const double now = sim.now();
    const bool both = f1.bidder.leading() && f2.bidder.leading() &&
                      f1.agent.state() == CoalitionAgent::State::kExecuting &&
                      f2.agent.state() == CoalitionAgent::State::kExecuting;
    if (both && executing_since < 0) {
      executing_since = now;
      EXPECT_EQ(f1.agent.coalition()->members, (std::set<std::string>{"f1", "l1"}));
      EXPECT_EQ(f2.agent.coalition()->members, (std::set<std::string>{"f2", "l2"}));
      const auto g = f1.agent.Value(ParseInstance("F_G(local)"), now);
      EXPECT_TRUE(g.has_value());
      if (g) {
        EXPECT_NEAR((*g)[0], 0.0, 1e-9);  // l1 at (1, 4), seen 1 m ahead
        EXPECT_NEAR((*g)[1], 4.0, 1e-9);
      }
    }
    if (executing_since > 0 && !done_reported && now - executing_since > 0.5) {
      f1.bidder.ReportDone(now, "at goal");
      f2.bidder.ReportDone(now, "at goal");
      done_reported = true;
    }
    return done_reported && f3.bidder.information_requests_sent() > 0 && now - executing_since > 3.5;
  });
  EXPECT_TRUE(done_reported);
  EXPECT_EQ(f3.bidder.bids_sent(), 0);
  EXPECT_GT(f3.bidder.information_requests_sent(), 0);
  // Leaders have no task of their own to lead.
  EXPECT_EQ(robots[3]->bidder.bids_sent(), 0);
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  ASSERT_TRUE(j.is_object());
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  ASSERT_TRUE(tasks.count("nav_f1") && tasks.count("nav_f2") && tasks.count("nav_f3")) << j.dump(2);
  EXPECT_EQ(tasks["nav_f1"]["winner"], "f1") << tasks["nav_f1"].dump(2);
  EXPECT_EQ(tasks["nav_f2"]["winner"], "f2") << tasks["nav_f2"].dump(2);
  EXPECT_EQ(tasks["nav_f1"]["outcome"], "done") << tasks["nav_f1"].dump(2);
  EXPECT_NE(tasks["nav_f3"]["outcome"], "done");
  EXPECT_FALSE(j["ims_plans"].empty()) << "f3's missing information should start the IMS auction";
  // f3's information task request names only what it lacks: its own global position (F_G(local),
  // F_G(f3) on the network), not its a-priori F_G(goal) (it used to list the whole requirement).
  ASSERT_TRUE(tasks.count("nav_f3/ims1")) << j.dump(2);
  EXPECT_EQ(tasks["nav_f3/ims1"]["provides"], nlohmann::json(std::vector<std::string>{"find-entity:F_G(f3)"}))
      << tasks["nav_f3/ims1"].dump(2);
}

TEST(TaskAllocationWithExecutableCoalitions, AReleasedTaskIsAnnouncedAgainAndWonAgain) {
  // A leader gives its task back (its coalition broke, nothing else found): the auctioneer frees
  // the robots, announces the task again, and the robot, once it has a coalition, wins it again.
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  BusAuctioneer auctioneer(bus, sim, kFig734, Options(1.0, 0.5, 0.0));  // --retry 0.5 --ims-after 0
  int wins = 0;
  Robot f1(bus, sim, "f1", false, {Sees("l1", 1, 0)});
  Robot l1(bus, sim, "l1", true, {Gps(1, 4)});
  bool released = false, done = false;
  bool was_leading = false;
  double second_win = -1;
  sim.RunUntil(20.0, [&] {
    const double now = sim.now();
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
    return done;
  });
  EXPECT_TRUE(released);
  EXPECT_TRUE(done) << "the released task was not won again";
  EXPECT_EQ(f1.bidder.releases(), 1);
  sim.Run(0.1);  // let the DONE reach the auctioneer
  EXPECT_EQ(wins, 2);
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  ASSERT_TRUE(j.is_object());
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

namespace iq::agent {
namespace {

// The node's auction session (exec::AuctionSession around exec::TaskSession): a robot that wins
// a task it cannot execute (here: it bids goto-global but has no implementation of the class, so
// no executor can be built) reports FAILED with the reason. Before, it reported DONE, which
// would satisfy the preconditions of tasks waiting on it.
TEST(AuctionSession, ATaskTheRobotCannotExecuteEndsFailedWithTheReasonNeverDone) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  BusAuctioneer auctioneer(bus, sim, kFig734, Options(1.0, 50.0, 0.0));  // no re-announcement in the test
  Robot f1(bus, sim, "f1", false, {Sees("l1", 1, 0)});
  Robot l1(bus, sim, "l1", true, {Gps(1, 4)});
  std::vector<exec::StatusReport> reports;
  exec::TaskSession session(f1.agent, f1.transport, Robot::Capabilities("f1", false), EntityCatalog{}, exec::ExecutionParams{},
                            [&](const exec::StatusReport& r) { reports.push_back(r); }, nullptr);
  exec::AuctionSession::Options o;
  o.start_delay_s = 0.0;
  exec::AuctionSession auction(f1.bidder, session, o, nullptr);
  const double t0 = sim.now();
  f1.step = [&](double now) {
    auction.BeforeStep(now, t0);
    if (session.started()) auction.AfterStep(now, session.Step(now, exec::Perception{}));
  };
  sim.RunUntil(10.0, [&] { return f1.bidder.failures_reported() > 0; });
  EXPECT_EQ(f1.bidder.failures_reported(), 1);
  EXPECT_FALSE(session.assigned());
  EXPECT_TRUE(reports.empty()) << "nothing was executed, so the session reported nothing";
  sim.Run(0.5);  // the status reaches the auctioneer
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  ASSERT_TRUE(tasks.count("nav_f1")) << j.dump(2);
  EXPECT_NE(tasks["nav_f1"]["outcome"], "done") << tasks["nav_f1"].dump(2);
  EXPECT_GE(tasks["nav_f1"]["failures"].get<int>(), 1) << tasks["nav_f1"].dump(2);
  bool failed_with_reason = false;
  for (const auto& e : tasks["nav_f1"]["history"])
    if (e.value("event", "") == "failed" && e.dump().find("cannot execute") != std::string::npos) failed_with_reason = true;
  EXPECT_TRUE(failed_with_reason) << tasks["nav_f1"].dump(2);
}

}  // namespace
}  // namespace iq::agent
