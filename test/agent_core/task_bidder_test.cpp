// Alg. 11 and 12 together, deterministic: the Auctioneer of the `auctioneer` tool (in-process,
// same tasks file and options as the process tests) allocates the three tasks of Fig. 7.34 to
// robots that bid the executable coalitions their IQ-ASyMTRe search finds. Everybody is on the
// in-memory bus in simulated time; messages are the LCM bytes. task_bidder_process_test.cpp runs
// the same scenarios with the real process over real LCM.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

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
  /// `ims`: the robot also has a laser (F_A(local)), the classes goto-global and find-entity
  /// (Sec. 6.1.2), and bids for find-entity IMS tasks.
  /// `faults`: injected on the robot's auction client's receive path (announcements, assignments).
  Robot(MemoryBus& bus, SimDriver& sim, const std::string& id, bool gps, std::vector<SensedValue> what_it_senses,
        bool ims = false, net::NetFaults faults = {})
      : transport(bus, id, Types()),
        agent(Capabilities(id, gps, ims), SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config(id), transport),
        client("", ClientOptions(bus, sim, id, faults)),
        bidder(agent, client, BidderConfig(sim, ims)),
        sensed(std::move(what_it_senses)) {
    transport.SetSink(&agent);
    client_endpoint = bus.Attach(id + "/auction", [this](const std::string& ch, const std::vector<uint8_t>& bytes, double) {
      client.Deliver(ch, bytes.data(), bytes.size());
    });
    sim.Add([this](double now) { Step(now); });
  }
  static RobotCapabilities Capabilities(const std::string& id, bool gps, bool ims = false) {
    RobotCapabilities r;
    r.id = id;
    r.sensors.push_back(SensorSpec{"fiducial", {ParseInstance("F_R(X, local)")}, std::nullopt});
    if (gps) r.sensors.push_back(SensorSpec{"gps", {ParseInstance("F_G(local)")}, std::nullopt});
    r.rules = LoadRulesFile(std::string(IQ_SOURCE_DIR) + "/config/rules/table3_1.rules", Types());
    r.a_priori = {ParseInstance("F_G(goal)")};
    if (ims) {
      r.sensors.push_back(SensorSpec{"laser", {ParseInstance("F_A(local)")}, std::nullopt});
      r.ms_classes.push_back(MsClass{"goto-global", {MotorSchema{"goto-global-any", {ParseInstance("F_G(local)"),
                                                                                     ParseInstance("F_G(goal)")}}}});
      r.ms_classes.push_back(MsClass{"find-entity", {MotorSchema{"find-entity-turn", {ParseInstance("F_A(local)")}}}});
    }
    return r;
  }
  static AgentConfig Config(const std::string& id) {
    AgentConfig c;
    c.robot_id = id;
    c.search_time_s = 0.2;
    return c;
  }
  /// The client publishes on the bus from its own endpoint (attached right after it is made).
  auction::AuctionClient::Options ClientOptions(MemoryBus& bus, SimDriver& sim, const std::string& id,
                                                net::NetFaults faults = {}) {
    auction::AuctionClient::Options o;
    o.robot_id = id;
    o.faults = faults;
    o.success = auction::SuccessModel::Standard();
    o.publish = [this, &bus](const std::string& ch, const std::vector<uint8_t>& bytes) {
      bus.Publish(client_endpoint, ch, bytes);
    };
    o.clock_us = [&sim] { return static_cast<std::int64_t>(std::llround(sim.now() * 1e6)); };
    return o;
  }
  static TaskBidder::Config BidderConfig(SimDriver& sim, bool ims = false) {
    TaskBidder::Config c;
    c.requirements["goto-global"] = {ParseInstance("F_G(local)"), ParseInstance("F_G(goal)")};
    if (ims) c.requirements["find-entity"] = {ParseInstance("F_A(local)")};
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
  // Fig. 6.1's alternatives: f3 knows F_G(l1) and F_G(l2) from the leaders' answers, so it is
  // missing one relative position with either: seen by f3 (f3 runs find-entity) or seen by the
  // leader (the leader runs it and sends it). Never its own F_G (no IMS makes that available).
  const auto provides = tasks["nav_f3/ims1"]["provides"].get<std::vector<std::string>>();
  const std::set<std::string> got(provides.begin(), provides.end());
  for (const char* e : {"find-entity:F_R(l1,f3)", "find-entity:F_R(f3,l1)", "find-entity:F_R(l2,f3)", "find-entity:F_R(f3,l2)"})
    EXPECT_TRUE(got.count(e)) << e << " missing from " << tasks["nav_f3/ims1"].dump(2);
  for (const auto& e : provides) EXPECT_EQ(e.find("F_G"), std::string::npos) << e;
}

// Under message loss an assignment may not reach its winner: the auctioneer sends it again every
// assign_resend_s until the winner reports STARTED (at most max_assign_resends times).
struct RecordingOutput : auction::AuctionOutput {
  std::vector<iq_lcm::task_announce_t> announced;
  std::vector<iq_lcm::task_assign_t> assigned;
  void Announce(const iq_lcm::task_announce_t& m) override { announced.push_back(m); }
  void Assign(const iq_lcm::task_assign_t& m) override { assigned.push_back(m); }
  void Plan(const iq_lcm::ims_plan_t&) override {}
};

TEST(TaskAllocationUnderLoss, AnAssignmentIsSentAgainUntilTheWinnerStarts) {
  RecordingOutput out;
  auction::AuctioneerOptions o = Options(1.0, 2.0, 0.0);
  o.assign_resend_s = 1.0;
  o.max_assign_resends = 3;
  auction::Auctioneer a(auction::LoadTasks(kFig734), o, out, 0.0);
  a.Step(0.0);
  ASSERT_FALSE(out.announced.empty());
  const iq_lcm::task_announce_t ann = out.announced.front();
  iq_lcm::bid_t b{};
  b.utime = 0;
  b.auction_id = ann.auction_id;
  b.task_id = ann.task_id;
  b.robot = ann.target.empty() ? "f1" : ann.target;
  b.members = {b.robot, "r4"};
  b.num_members = 2;
  b.cost = 10;
  b.quality = 0.9;
  b.expected_cost = auction::SuccessModel::Standard().ExpectedCost(b.cost, b.quality, ann.task_type);
  b.reward = ann.reward;
  b.num_missing = 0;
  a.OnBid(b, 0.5);
  auto to_winner = [&] {
    return std::count_if(out.assigned.begin(), out.assigned.end(),
                         [&](const iq_lcm::task_assign_t& m) { return m.task_id == ann.task_id && m.winner == b.robot; });
  };
  a.Step(1.1);
  ASSERT_EQ(to_winner(), 1) << "the round did not assign the task to its only bidder";
  a.Step(1.5);
  EXPECT_EQ(to_winner(), 1) << "sent again before assign_resend_s";
  a.Step(2.2);
  EXPECT_EQ(to_winner(), 2) << "no STARTED yet: sent again";
  iq_lcm::task_status_t st{};
  st.utime = 0;
  st.task_id = ann.task_id;
  st.robot = b.robot;
  st.status = iq_lcm::task_status_t::STARTED;
  st.progress = 0;
  st.detail = "";
  a.OnStatus(st, 2.5);
  for (double t = 3.0; t < 10.0; t += 0.5) a.Step(t);
  EXPECT_EQ(to_winner(), 2) << "sent again after the winner started";
  // Without a STARTED it stops after max_assign_resends.
  RecordingOutput out2;
  auction::Auctioneer a2(auction::LoadTasks(kFig734), o, out2, 0.0);
  a2.Step(0.0);
  a2.OnBid(b, 0.5);
  for (double t = 1.1; t < 20.0; t += 0.5) a2.Step(t);
  EXPECT_EQ(std::count_if(out2.assigned.begin(), out2.assigned.end(),
                          [&](const iq_lcm::task_assign_t& m) { return m.task_id == ann.task_id && m.winner == b.robot; }),
            1 + o.max_assign_resends);
}

// Alg. 11 and 12 through a lossy radio: 40 % of what reaches the follower's auction client
// (announcements, assignments, "nobody won") is lost. A lost assignment is sent again until the
// winner starts, and a robot whose round's outcome was lost takes part in the next round of the
// task; before, either loss left the follower waiting for ever.
TEST(TaskAllocationUnderLoss, TheFollowerWinsItsTaskThroughALossyRadio) {
  for (const uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    MemoryBus bus;
    SimDriver sim(bus, 0.01);
    BusAuctioneer auctioneer(bus, sim, kFig734, Options(1.0, 1.0, 0.0));
    net::NetFaults lossy;
    lossy.loss = 0.4;
    lossy.seed = seed;
    Robot f1(bus, sim, "f1", false, {Sees("l1", 1, 0)}, false, lossy);
    Robot l1(bus, sim, "l1", true, {Gps(1, 4)});
    const bool won = sim.RunUntil(40.0, [&] {
      return f1.bidder.leading() && f1.agent.state() == CoalitionAgent::State::kExecuting;
    });
    EXPECT_TRUE(won) << "seed " << seed << ": f1 never led nav_f1; its client lost "
                     << f1.client.fault_counts().lost << " of " << f1.client.fault_counts().arrived;
    EXPECT_GT(f1.client.fault_counts().lost, 0) << "seed " << seed;
  }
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

// ---------------------------------------------------------------------------------------------
// Sec. 6.1.2, Fig. 6.1, Fig. 7.34: tasks with no executable coalition.
namespace iq::agent {
namespace {

/// Fig. 6.1: follower R1 (f3) sees no leader; leader R2 (l3) localises. f3 knows F_G(l3) from
/// l3's answer to its request, so each potential solution that lacks only one relative position
/// between them is an alternative: F_R(l3, f3), which f3 would sense itself (find-entity on f3),
/// and F_R(f3, l3), which l3 would sense and send (find-entity on l3; a CS more, so dearer).
TEST(ImsReasoning, Figure61AlternativesAreTheRelativePositionEitherWay) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  Robot f3(bus, sim, "f3", false, {});
  Robot l3(bus, sim, "l3", true, {Gps(2, -4)});
  f3.step = [](double) {};
  l3.step = [](double) {};
  f3.agent.SetAPrioriValue(ParseInstance("F_G(goal)"), {8.0, -4.0, 0.0});
  f3.agent.Evaluate("goto-global", {ParseInstance("F_G(local)"), ParseInstance("F_G(goal)")}, sim.now(), "nav_f3");
  sim.Run(1.0);
  ASSERT_FALSE(f3.agent.Candidate().has_value()) << "f3 sees nobody: no executable coalition";
  const auto parts = f3.agent.MissingAlternatives(sim.now(), {"F_R"});
  ASSERT_EQ(parts.size(), 1u) << "one unsolved part: F_G(local)";
  std::map<std::string, MissingAlternative> by;
  for (const auto& a : parts[0]) by[a.missing.ToString()] = a;
  ASSERT_TRUE(by.count("F_R(l3, f3)")) << "f3 finding l3";
  ASSERT_TRUE(by.count("F_R(f3, l3)")) << "l3 finding f3";
  EXPECT_EQ(by.size(), 2u) << "nothing else is missing between them";
  EXPECT_EQ(by["F_R(l3, f3)"].local.ToString(), "F_R(l3, local)");
  EXPECT_EQ(by["F_R(l3, f3)"].members, (std::set<std::string>{"f3", "l3"}));
  EXPECT_LT(by["F_R(l3, f3)"].cost, by["F_R(f3, l3)"].cost) << "its own sighting needs no CS (Table 7.2)";
  EXPECT_EQ(parts[0].front().missing.ToString(), "F_R(l3, f3)") << "in cost order";
  // No IMS for F_G: asking for F_G alternatives finds none that one instance would complete.
  const auto only_fg = f3.agent.MissingAlternatives(sim.now(), {"F_G"});
  ASSERT_EQ(only_fg.size(), 1u);
  for (const auto& a : only_fg[0]) EXPECT_NE(a.missing.ToString(), "F_G(f3)") << "F_G(local) is the root itself";
}

/// With nobody to build on (no leader answers), there is no alternative at all.
TEST(ImsReasoning, NoAlternativeWithoutATeammatesInformation) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  Robot f3(bus, sim, "f3", false, {});
  f3.step = [](double) {};
  f3.agent.Evaluate("goto-global", {ParseInstance("F_G(local)"), ParseInstance("F_G(goal)")}, sim.now(), "nav_f3");
  sim.Run(1.0);
  const auto parts = f3.agent.MissingAlternatives(sim.now(), {"F_R"});
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_TRUE(parts[0].empty());
}

/// A tiny kinematic world for f3: it turns with its commands; l3 stands 1.5 m behind it, in view
/// of its 60 degree camera (4 m) only when f3 faces it.
struct TurningFollower {
  double heading{0.0};
  SensedValue laser{ParseInstance("F_A(local)"), "laser", {}, 1.0};
  std::vector<SensedValue> Sensed() const {
    std::vector<SensedValue> out{laser};
    const double bx = -1.5, by = 0.0;  // l3 in f3's start frame
    const double x = std::cos(-heading) * bx - std::sin(-heading) * by;
    const double y = std::sin(-heading) * bx + std::cos(-heading) * by;
    if (std::abs(std::atan2(y, x)) < 30.0 * M_PI / 180.0) out.push_back(Sees("l3", x, y));
    return out;
  }
};

/// Fig. 7.34 (b)-(d) on the bus, with the node's AuctionSession and TaskSession on f3:
/// nav_f3 has no executable coalition (Easy Auction: no bid); in the IMS Auction f3 sends its
/// alternatives; the auctioneer announces one IMS task with them; both f3 and the leader l3 bid;
/// f3 (cheaper: no CS) wins, turns until l3 is in view and reports DONE with the information it
/// found; the auctioneer re-announces nav_f3 and f3, now seeing l3, wins it with {f3, l3}.
TEST(ImsTasks, Figure734FollowerFindsItsLeaderThenWinsItsTask) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  auto options = Options(1.0, 0.5, 2.0);
  BusAuctioneer auctioneer(bus, sim, kFig734, options);
  TurningFollower world;
  Robot f3(bus, sim, "f3", false, world.Sensed(), true);
  Robot l3(bus, sim, "l3", true, {Gps(-1.5, -4.0)}, true);
  std::vector<exec::StatusReport> reports;
  exec::ExecutionParams params;
  exec::TaskSession session(f3.agent, f3.transport, Robot::Capabilities("f3", false, true), EntityCatalog{}, params,
                            [&](const exec::StatusReport& r) { reports.push_back(r); }, nullptr);
  exec::AuctionSession::Options o;
  o.start_delay_s = 0.0;
  o.search_time_s = 30.0;
  o.search_omega = 0.5;
  exec::AuctionSession auction(f3.bidder, session, o, nullptr);
  const double t0 = sim.now();
  std::string nav_session_class;
  f3.step = [&](double now) {
    auction.BeforeStep(now, t0);
    if (session.started()) {
      exec::Perception p;
      p.sensed = world.Sensed();
      const auto s = session.Step(now, p);
      auction.AfterStep(now, s);
      if (session.assigned() && session.task()->ms_class == "find-entity") world.heading += s.command.omega * sim.dt();
      if (session.assigned() && session.task()->task_id == "nav_f3") nav_session_class = session.task()->ms_class;
    }
    f3.sensed = world.Sensed();
  };
  const bool won = sim.RunUntil(40.0, [&] { return !nav_session_class.empty(); });
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  ASSERT_TRUE(won) << "f3 never executed nav_f3: " << j.dump(2);
  EXPECT_EQ(nav_session_class, "goto-global");
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  ASSERT_TRUE(tasks.count("nav_f3/ims1")) << j.dump(2);
  const auto& ims = tasks["nav_f3/ims1"];
  // One IMS task whose alternatives are both directions of Fig. 6.1.
  const auto provides = ims["provides"].get<std::vector<std::string>>();
  EXPECT_EQ(std::set<std::string>(provides.begin(), provides.end()),
            (std::set<std::string>{"find-entity:F_R(l3,f3)", "find-entity:F_R(f3,l3)"}))
      << ims.dump(2);
  EXPECT_EQ(ims["outcome"], "done") << ims.dump(2);
  EXPECT_EQ(ims["winner"], "f3") << ims.dump(2);
  // Both the follower and the leader bid for it (Fig. 7.34 (c)); the follower's is cheaper.
  EXPECT_GE(f3.bidder.ims_bids_sent(), 1);
  EXPECT_GE(l3.bidder.ims_bids_sent(), 1);
  std::vector<std::string> bidders;
  for (const auto& e : ims["history"])
    if (e["event"] == "assigned") bidders = e["bidders"].get<std::vector<std::string>>();
  EXPECT_EQ(std::set<std::string>(bidders.begin(), bidders.end()), (std::set<std::string>{"f3", "l3"})) << ims.dump(2);
  EXPECT_NEAR(ims["expected_cost"].get<double>(), 5.0, 1e-9) << "MS + EPS, F(1, find-entity) = 1";
  bool found_detail = false;
  for (const auto& e : ims["history"])
    if (e.value("event", "") == "done" && e.value("detail", "") == "found: F_R(l3, local)") found_detail = true;
  EXPECT_TRUE(found_detail) << "the IMS's output is information: " << ims.dump(2);
  // f3 read the plan: its task waited on the IMS step.
  const auto* plan = f3.bidder.PlanFor("nav_f3");
  ASSERT_NE(plan, nullptr);
  ASSERT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(plan->steps[0].task_id, "nav_f3/ims1");
  EXPECT_EQ(plan->steps[0].robot, "f3");
  EXPECT_EQ(plan->steps[1].after, (std::vector<std::string>{"nav_f3/ims1"}));
  // The partial-order plan, in order: Easy Auction, IMS Auction, plan, IMS done, re-announced,
  // assigned to f3 with l3.
  const auto& nav = tasks["nav_f3"];
  EXPECT_EQ(nav["winner"], "f3") << nav.dump(2);
  EXPECT_EQ(nav["members"].get<std::set<std::string>>(), (std::set<std::string>{"f3", "l3"}));
  EXPECT_EQ(nav["preconditions"], nlohmann::json::array({"nav_f3/ims1"}));
  std::vector<std::string> order;
  for (const auto& e : nav["history"]) {
    const std::string ev = e["event"];
    if (order.empty() || order.back() != ev) order.push_back(ev);
  }
  const auto at = [&](const std::string& ev) {
    return std::find(order.begin(), order.end(), ev) - order.begin();
  };
  ASSERT_LT(at("announce"), static_cast<long>(order.size())) << nav.dump(2);
  ASSERT_LT(at("ims-auction"), static_cast<long>(order.size())) << nav.dump(2);
  ASSERT_LT(at("ims-plan"), static_cast<long>(order.size())) << nav.dump(2);
  ASSERT_LT(at("preconditions-done"), static_cast<long>(order.size())) << nav.dump(2);
  EXPECT_LT(at("announce"), at("ims-auction"));
  EXPECT_LT(at("ims-auction"), at("ims-plan"));
  EXPECT_LT(at("ims-plan"), at("preconditions-done"));
  EXPECT_EQ(order.back(), "assigned") << nav.dump(2);
  EXPECT_GE(ims["done_s"].get<double>(), ims["assigned_s"].get<double>() + 2.0) << "it had to turn first";
  // The summary's phases, in time order (the labels of Fig. 7.34).
  const auto when = [&](const std::string& phase, const std::string& task) {
    for (const auto& p : j["phases"])
      if (p["phase"] == phase && p["task"] == task) return p["t"].get<double>();
    ADD_FAILURE() << "no phase " << phase << " of " << task << " in " << j["phases"].dump(2);
    return -1.0;
  };
  const double easy = when("easy-auction", "nav_f3"), ims_auction = when("ims-auction", "nav_f3"),
               ims_assigned = when("assigned", "nav_f3/ims1"), found = when("ims-done", "nav_f3/ims1"),
               again = when("re-announced", "nav_f3"), nav_assigned = when("assigned", "nav_f3");
  EXPECT_LT(easy, ims_auction);
  EXPECT_LT(ims_auction, ims_assigned);
  EXPECT_LT(ims_assigned, found);
  EXPECT_LE(found, again);
  EXPECT_LT(again, nav_assigned);
}

/// An unservable task: its robot has no alternative (nobody to build on), so the IMS auctions
/// get no request; after a bounded number of them the task ends unallocatable with the reason,
/// and is never announced again.
TEST(ImsTasks, AnUnservableTaskEndsUnallocatableWithTheReason) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  auto options = Options(1.0, 0.5, 1.0);
  options.max_empty_ims_auctions = 2;
  BusAuctioneer auctioneer(bus, sim, kFig734, options);
  Robot f3(bus, sim, "f3", false, {}, true);
  sim.RunUntil(60.0, [&] { return auctioneer.auctioneer.Finished(); });
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  ASSERT_TRUE(auctioneer.auctioneer.Finished()) << j.dump(2);
  EXPECT_FALSE(auctioneer.auctioneer.AllDone());
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  const auto& nav = tasks["nav_f3"];
  EXPECT_EQ(nav["outcome"], "unallocatable") << nav.dump(2);
  EXPECT_NE(nav.value("reason", "").find("no information task request"), std::string::npos) << nav.dump(2);
  EXPECT_EQ(nav["ims_auctions"], 2) << nav.dump(2);
  EXPECT_EQ(f3.bidder.information_requests_sent(), 0);
  const int announcements = nav["announcements"];
  sim.Run(10.0);
  const auto later = auctioneer.auctioneer.Summary(sim.now());
  for (const auto& t : later["tasks"])
    if (t["id"] == "nav_f3") {
      EXPECT_EQ(t["announcements"], announcements) << "announced again after it ended";
    }
}

/// An IMS task nobody can execute (no robot is the observer of its alternatives) is bounded too,
/// and its parent ends with it, naming it.
TEST(ImsTasks, AnImsTaskNobodyBidsForEndsItsParentUnallocatable) {
  MemoryBus bus;
  SimDriver sim(bus, 0.01);
  auto options = Options(1.0, 0.5, 1.0);
  options.max_unserved_rounds = 3;
  options.max_ims_depth = 1;
  BusAuctioneer auctioneer(bus, sim, kFig734, options);
  // f3 has no find-entity (plain robot); l3 neither: the requests name them, nobody bids.
  Robot f3(bus, sim, "f3", false, {});
  Robot l3(bus, sim, "l3", true, {Gps(-1.5, -4.0)});
  sim.RunUntil(60.0, [&] { return auctioneer.auctioneer.Finished(); });
  const auto j = auctioneer.auctioneer.Summary(sim.now());
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j["tasks"]) tasks[t["id"].get<std::string>()] = t;
  ASSERT_TRUE(tasks.count("nav_f3/ims1")) << j.dump(2);
  EXPECT_EQ(tasks["nav_f3/ims1"]["outcome"], "unallocatable") << tasks["nav_f3/ims1"].dump(2);
  EXPECT_NE(tasks["nav_f3/ims1"].value("reason", "").find("no winner in 3 rounds"), std::string::npos);
  EXPECT_EQ(tasks["nav_f3"]["outcome"], "unallocatable");
  EXPECT_NE(tasks["nav_f3"].value("reason", "").find("nav_f3/ims1"), std::string::npos) << tasks["nav_f3"].dump(2);
}

/// Robots read ims_plan_t: a task whose plan has an IMS step nobody is assigned to yet is on hold,
/// so its robot does not answer the task's IMS Auction again (the auctioneer has its requests);
/// without the plan the same announcement gets the robot's requests.
TEST(ImsPlans, ARobotDoesNotAskAgainForATaskWaitingOnItsPlan) {
  for (const bool with_plan : {false, true}) {
    MemoryBus bus;
    SimDriver sim(bus, 0.01);
    Robot f3(bus, sim, "f3", false, {});
    Robot l3(bus, sim, "l3", true, {Gps(-1.5, -4.0)});
    const int scripted = bus.Attach("auctioneer", [](const std::string&, const std::vector<uint8_t>&, double) {});
    sim.Run(0.5);
    if (with_plan) {
      iq_lcm::ims_plan_t plan{};
      plan.task_id = "nav_f3";
      iq_lcm::ims_step_t s1{};
      s1.step_id = s1.task_id = "nav_f3/ims1";
      iq_lcm::ims_step_t s2{};
      s2.step_id = s2.task_id = "nav_f3";
      s2.after = {"nav_f3/ims1"};
      plan.steps = {s1, s2};
      auction::FixCounts(plan);
      bus.Publish(scripted, auction::kImsPlanChannel, Encode(plan));
    }
    iq_lcm::task_announce_t a{};
    a.auction_id = 3;
    a.task_id = "nav_f3";
    a.task_type = "goto";
    a.ms_class = "goto-global";
    a.reward = 100.0;
    a.goal_x = 8.0;
    a.goal_y = -4.0;
    a.target = "f3";
    a.bid_deadline_s = 1.0;
    a.ims = true;
    auction::FixCounts(a);
    bus.Publish(scripted, auction::kAnnounceChannel, Encode(a));
    sim.Run(1.5);
    if (with_plan) {
      ASSERT_NE(f3.bidder.PlanFor("nav_f3"), nullptr);
      EXPECT_EQ(f3.bidder.PlanFor("nav_f3")->steps.size(), 2u);
      EXPECT_EQ(f3.bidder.information_requests_sent(), 0) << "on hold for its IMS step";
    } else {
      EXPECT_EQ(f3.bidder.PlanFor("nav_f3"), nullptr);
      EXPECT_EQ(f3.bidder.information_requests_sent(), 2) << "F_R(l3,f3) and F_R(f3,l3)";
      EXPECT_EQ(std::set<std::string>(f3.bidder.last_requests().begin(), f3.bidder.last_requests().end()),
                (std::set<std::string>{"find-entity:F_R(l3,f3)", "find-entity:F_R(f3,l3)"}));
    }
  }
}

}  // namespace
}  // namespace iq::agent
