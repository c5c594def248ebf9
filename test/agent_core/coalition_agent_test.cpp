// The coalition agent (Alg. 2, 6, 7) on the in-memory bus in simulated time: deterministic, no
// ports, no sleeps. The messages go through the same WireCodec bytes as over LCM; the real
// LcmTransport has its own test (lcm_transport_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/memory_bus.hpp"
#include "agent_test_support.hpp"
#include "iq/core/config.hpp"
#include "iq/core/iq_measure.hpp"
#include "sim_driver.hpp"

namespace iq::agent {
namespace {

using test::NavTypes;
using test::Robot;

using test::SimDriver;

/// The robots' network and their common simulated clock (5 ms ticks).
struct Net {
  Net() = default;
  explicit Net(MemoryBus::Options o) : bus(o) {}
  MemoryBus bus;
  SimDriver sim{bus};
  double Now() const { return sim.now(); }
  /// Ticks every live robot until `done` or `seconds` (simulated) pass. Returns whether `done` held.
  bool RunUntil(double seconds, const std::function<bool()>& done) { return sim.RunUntil(seconds, done); }
};

/// One robot: a transport on the bus and an agent, stepped by the net's clock while alive.
struct Node {
  Node(Net& net, const std::string& id, bool gps, double helper_timeout_s = 1.0, int64_t incarnation = 0,
       EntityCatalog entities = {}, double temporary_period_s = -1.0)
      : transport(net.bus, id, NavTypes()),
        agent(Robot(id, gps), SchemaCosts{}, std::move(entities), ReasoningOptions{},
              Config(id, helper_timeout_s, incarnation, temporary_period_s), transport) {
    transport.SetSink(&agent);
    net.sim.Add([this](double now) {
      transport.Poll(now);  // injected faults' delayed datagrams (none without faults)
      if (alive) agent.Step(now);
    });
  }
  static AgentConfig Config(const std::string& id, double helper_timeout_s = 1.0, int64_t incarnation = 0,
                            double temporary_period_s = -1.0) {
    AgentConfig c;
    c.robot_id = id;
    if (temporary_period_s >= 0) c.temporary_provide_period_s = temporary_period_s;
    c.incarnation = incarnation;
    c.search_time_s = 0.2;
    c.helper_timeout_s = helper_timeout_s;
    return c;
  }
  /// The robot stops: no more steps (no heartbeats, no information), and it hears nothing.
  void Die() {
    alive = false;
    transport.SetConnected(false);
  }
  BusTransport transport;
  CoalitionAgent agent;
  bool alive{true};
};

SensedValue Sees(const std::string& other, double x, double y, double th) {
  return SensedValue{ParseInstance("F_R(" + other + ", local)"), "fiducial", {x, y, th}, 0.8};
}
SensedValue Gps(double x, double y, double th) {
  return SensedValue{ParseInstance("F_G(local)"), "gps", {x, y, th}, 1.0};
}

// Fig. 3.5: r1 (no GPS) sees r2 (GPS); r3 (GPS) is out of view. r1's coalition is {r1, r2} and
// its computed global position is r2's position composed with what r1 sees.
TEST(CoalitionAgent, FollowerFormsExecutableCoalitionWithTheLeaderInView) {
  Net net;
  Node r1(net, "r1", false), r2(net, "r2", true), r3(net, "r3", true);
  const double t0 = net.Now();
  r1.agent.UpdateSensed({Sees("r2", 2, 0, M_PI)}, t0);      // r1 at (3, 0, 0), r2 at (5, 0, pi)
  r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, t0);
  r3.agent.UpdateSensed({Gps(-4, 7, 0)}, t0);
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  auto keep_sensing = [&] {
    r1.agent.UpdateSensed({Sees("r2", 2, 0, M_PI)}, net.Now());
    r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, net.Now());
    r3.agent.UpdateSensed({Gps(-4, 7, 0)}, net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  };
  ASSERT_TRUE(net.RunUntil(5.0, keep_sensing));
  const auto& c = *r1.agent.coalition();
  EXPECT_EQ(c.members, (std::set<std::string>{"r1", "r2"}));
  // Table 7.2, solution 2 (8) plus r2's own solution for F_G(r2): CS 2 + EPS 1 (Def. 3.2.9).
  EXPECT_DOUBLE_EQ(c.cost, 8.0 + 3.0);
  ASSERT_EQ(c.constraints.size(), 1u);
  EXPECT_EQ(c.constraints[0].info.ToString(), "F_R(r2, local)");
  const auto g = r1.agent.Value(ParseInstance("F_G(local)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 3.0, 1e-9);
  EXPECT_NEAR((*g)[1], 0.0, 1e-9);
  EXPECT_GT(r1.agent.stats().executable_coalitions, 0);
  // r3 could give F_G by capability (feasible) but is not in view (not executable).
  EXPECT_GT(r1.agent.stats().feasible_coalitions, r1.agent.stats().executable_coalitions);
  // Table 7.4's count: two-robot coalitions possible by capability ({r1, r2}, {r1, r3}) against
  // executable ones ({r1, r2}).
  EXPECT_EQ(r1.agent.stats().feasible_two_robot, 2);
  EXPECT_EQ(r1.agent.stats().executable_two_robot, 1);
  net.RunUntil(0.3, [] { return false; });
  EXPECT_TRUE(r2.agent.Helping(net.Now()).count("r1"));
}

// Fig. 3.5 again: r2 and r3 both answer r1's request for a global position (F_G(r2), F_G(r3));
// r1 sets up r2. r2's answer then streams every provide period (0.1 s); r3's, which nobody set
// up (a temporary activation), only every temporary_provide_period_s (0.5 s), until it expires.
// With the temporary period 0 both stream at 10 Hz (the behaviour before issue 18's change).
TEST(CoalitionAgent, AnswersNobodySetUpAreResentEveryTemporaryPeriodSetUpOnesEveryProvidePeriod) {
  for (const double temporary : {0.5, 0.0}) {
    SCOPED_TRACE("temporary_provide_period_s " + std::to_string(temporary));
    Net net;
    std::map<std::string, int> sent;  // information messages by sender and instance, while counting
    bool counting = false;
    net.bus.Attach("tap", [&](const std::string& channel, const std::vector<uint8_t>& bytes, double) {
      if (!counting || channel != kInfoChannel) return;
      iq_lcm::info_instance_t m{};
      if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) <= 0) return;
      std::string k = m.source_robot + ": " + m.type_label;
      for (const auto& r : m.referents) k += " " + r.name;
      ++sent[k];
    });
    Node r1(net, "r1", false, 1.0, 0, {}, temporary), r2(net, "r2", true, 1.0, 0, {}, temporary),
        r3(net, "r3", true, 1.0, 0, {}, temporary);
    auto sense = [&] {
      r1.agent.UpdateSensed({Sees("r2", 2, 0, M_PI)}, net.Now());
      r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, net.Now());
      r3.agent.UpdateSensed({Gps(-4, 7, 0)}, net.Now());
    };
    sense();
    r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    ASSERT_TRUE(net.RunUntil(5.0, [&] {
      sense();
      return r1.agent.state() == CoalitionAgent::State::kExecuting;
    }));
    EXPECT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"r1", "r2"}));
    net.RunUntil(0.3, [&] { sense(); return false; });
    counting = true;
    net.RunUntil(2.0, [&] { sense(); return false; });
    EXPECT_NEAR(sent["r2: F_G r2"], 20, 2);  // set up by r1: every 0.1 s
    if (temporary > 0) {
      EXPECT_GE(sent["r3: F_G r3"], 3);  // still answering, nobody set it up: every 0.5 s
      EXPECT_LE(sent["r3: F_G r3"], 5);
    } else {
      EXPECT_NEAR(sent["r3: F_G r3"], 20, 2);
    }
  }
}

// Fig. 7.2 with r6 localising: the monitoring robot r1 is the only one that sees the target, and
// it sees r6, which localises (GPS) but sees neither r1 nor the target. Under the LR constraint
// r1 reasons F_G(target1) <- F_G(X)@X + F_R(target1, X)@X only; the one X that can give both is
// r6, whose F_R(target1, r6) is r1's two sightings composed (F_R(target1, r1) + F_R(r6, r1)).
// r1 is then in its own coalition's sub-coalition, providing what it senses. That is no loop in
// the sense of Lemma 3.2.3 (r1 is never asked for what it requested), so the coalition forms.
TEST(CoalitionAgent, AHelperMayBuildOnWhatTheRequesterItselfSenses) {
  Net net;
  EntityCatalog objects;
  objects.objects.insert("target1");
  Node r1(net, "r1", false, 1.0, 0, objects), r6(net, "r6", true, 1.0, 0, objects);
  // r1 at (0, 0, 0); r6 at (2, 0, pi/2); target1 at (1, 1).
  auto sense = [&](double now) {
    r1.agent.UpdateSensed({Sees("r6", 2, 0, M_PI / 2), Sees("target1", 1, 1, 0)}, now);
    r6.agent.UpdateSensed({Gps(2, 0, M_PI / 2)}, now);
  };
  sense(net.Now());
  r1.agent.StartMs("monitor", {ParseInstance("F_G(target1)")}, net.Now());
  // The chain takes more than one search time (0.2 s) to come back; like Alg. 7's executor the
  // test searches again when a search ends without a coalition.
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    if (r1.agent.state() == CoalitionAgent::State::kIdle)
      r1.agent.StartMs("monitor", {ParseInstance("F_G(target1)")}, net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  EXPECT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"r1", "r6"}));
  net.RunUntil(0.5, [&] {
    sense(net.Now());
    return false;
  });
  const auto g = r1.agent.Value(ParseInstance("F_G(target1)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 1.0, 1e-6);
  EXPECT_NEAR((*g)[1], 1.0, 1e-6);
}

// Fig. 3.6 / 7.3: a column; only the front robot localizes and each sees the one in front. The
// last robot's coalition includes every robot (coalitions composed recursively, Def. 3.2.8).
TEST(CoalitionAgent, ColumnComposesCoalitionsRecursively) {
  Net net;
  Node a(net, "c1", false), b(net, "c2", false), f(net, "c3", true);
  const double t0 = net.Now();
  auto sense = [&](double now) {
    a.agent.UpdateSensed({Sees("c2", 1, 0, 0)}, now);  // c1 at x=0, c2 at 1, c3 at 2
    b.agent.UpdateSensed({Sees("c3", 1, 0, 0)}, now);
    f.agent.UpdateSensed({Gps(2, 0, 0)}, now);
  };
  sense(t0);
  a.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  ASSERT_TRUE(net.RunUntil(8.0, [&] {
    sense(net.Now());
    return a.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  EXPECT_EQ(a.agent.coalition()->members, (std::set<std::string>{"c1", "c2", "c3"}));
  const auto g = a.agent.Value(ParseInstance("F_G(local)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 0.0, 1e-9);
  // Coalition cost: c1's local coalition plus c2's for F_G(c2) (Def. 3.2.9).
  EXPECT_GT(a.agent.coalition()->cost, 8.0);
  // The set-up is nested: c2, committed to c1, commits c3's provision to itself in turn, so
  // that c3 keeps providing after the temporary activation of its schemas expires (5 s).
  const double formed = net.Now();
  // (past every temporary activation: requests are re-sent up to 3.5 s, each activates 5 s)
  net.RunUntil(9.5, [&] {
    sense(net.Now());
    return false;
  });
  EXPECT_TRUE(f.agent.Helping(net.Now()).count("c2"))
      << "c3 stopped providing to c2 " << net.Now() - formed << " s after the set-up";
  // The sightings the helpers' provisions are built on, which their own motion must keep: c2's
  // sighting of c3 (for c1), c3's GPS (for c2); c1 helps nobody.
  auto provided = [&](const CoalitionAgent& ag) {
    std::set<std::string> out;
    for (const auto& c : ag.ProvidedSightings(net.Now())) out.insert(c.sensor + ": " + c.info.ToString());
    return out;
  };
  EXPECT_EQ(provided(b.agent), (std::set<std::string>{"fiducial: F_R(c3, local)"}));
  EXPECT_EQ(provided(f.agent), (std::set<std::string>{"gps: F_G(local)"}));
  EXPECT_TRUE(provided(a.agent).empty());
  EXPECT_EQ(a.agent.state(), CoalitionAgent::State::kExecuting);
  EXPECT_TRUE(a.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value());
}

// The column of the test above, but c2 begins to see c3 only after two request expiry periods
// (12 s; the target of Fig. 7.2 enters at about 15 s): the coalition must still form when it
// appears, although every request made at the start has expired twice by then (only the MS's
// own requests are renewed at expiry). A guard for the renewal rules of issue 18; it passed
// before this session's changes too.
TEST(CoalitionAgent, AChainFormsWhenItsLastSightingAppearsAfterTheRequestsExpired) {
  Net net;
  Node a(net, "c1", false), b(net, "c2", false), f(net, "c3", true);
  const double t0 = net.Now();
  auto sense = [&](double now) {
    a.agent.UpdateSensed({Sees("c2", 1, 0, 0)}, now);
    if (now - t0 >= 12.0) b.agent.UpdateSensed({Sees("c3", 1, 0, 0)}, now);
    f.agent.UpdateSensed({Gps(2, 0, 0)}, now);
  };
  sense(t0);
  a.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  EXPECT_FALSE(net.RunUntil(12.0, [&] {
    sense(net.Now());
    return a.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  ASSERT_TRUE(net.RunUntil(2.0, [&] {
    sense(net.Now());
    return a.agent.state() == CoalitionAgent::State::kExecuting;
  })) << "no coalition " << net.Now() - t0 - 12.0 << " s after c2 began to see c3";
  EXPECT_EQ(a.agent.coalition()->members, (std::set<std::string>{"c1", "c2", "c3"}));
}

// A column where the middle robot has a task of its own (Fig. 7.3 advancing): c2 localises
// through c3, and c1 through c2 and c3 (nested set-up). A robot that finishes releases its own
// coalition, but not a provider its provisions still use for a teammate: when c2 is done, c3
// keeps providing to c2 for c1, and c1 keeps its localisation. When c1 is done instead, the
// release of its nested set-up does not end c2's own coalition with c3.
TEST(CoalitionAgent, AFinishedRobotDoesNotReleaseWhatItsTeammatesStillUseThroughIt) {
  for (const bool middle_finishes : {true, false}) {
    Net net;
    Node a(net, "c1", false), b(net, "c2", false), f(net, "c3", true);
    auto sense = [&](double now) {
      a.agent.UpdateSensed({Sees("c2", 1, 0, 0)}, now);  // c1 at x=0, c2 at 1, c3 at 2
      b.agent.UpdateSensed({Sees("c3", 1, 0, 0)}, now);
      f.agent.UpdateSensed({Gps(2, 0, 0)}, now);
    };
    sense(net.Now());
    b.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    ASSERT_TRUE(net.RunUntil(8.0, [&] {
      sense(net.Now());
      return b.agent.state() == CoalitionAgent::State::kExecuting;
    }));
    a.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    ASSERT_TRUE(net.RunUntil(8.0, [&] {
      sense(net.Now());
      return a.agent.state() == CoalitionAgent::State::kExecuting;
    }));
    ASSERT_EQ(a.agent.coalition()->members, (std::set<std::string>{"c1", "c2", "c3"}));
    CoalitionAgent& done = middle_finishes ? b.agent : a.agent;
    CoalitionAgent& going = middle_finishes ? a.agent : b.agent;
    done.Stop(net.Now());
    net.RunUntil(3.0, [&] {
      sense(net.Now());
      return false;
    });
    EXPECT_EQ(going.state(), CoalitionAgent::State::kExecuting) << "middle finishes " << middle_finishes;
    EXPECT_TRUE(going.Value(ParseInstance("F_G(local)"), net.Now()).has_value())
        << "middle finishes " << middle_finishes << ": localisation lost 3 s after the other robot was done";
    EXPECT_TRUE(f.agent.Helping(net.Now()).count("c2")) << "middle finishes " << middle_finishes;
  }
}

// Fig. 3.6 / 7.3's column over a faulty radio: every robot's receive path loses 20 % of the
// datagrams, delays the rest by 30 +- 15 ms, duplicates 5 % and reorders 5 % (seeded). The
// coalitions still form (requests and answers are re-sent at their periods; duplicates and
// stale answers are harmless), with the same members and the right value, and the faults
// really happened.
struct FaultCase {
  const char* name;
  net::NetFaults faults;
};
class FaultyColumn : public ::testing::TestWithParam<FaultCase> {};

net::NetFaults Faults(double loss, double delay, double sd, double duplicate, double reorder) {
  net::NetFaults f;
  f.loss = loss;
  f.delay_mean_ms = delay;
  f.delay_sd_ms = sd;
  f.duplicate = duplicate;
  f.reorder = reorder;
  return f;
}

TEST_P(FaultyColumn, CoalitionsFormWithTheSameMembersAndValue) {
  for (const uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    Net net;
    // The robots' configured helper timeout (config/robots: 2 s, four heartbeats): with 1 s,
    // two heartbeats lost in a row (4 % at 20 % loss) make a helper look gone.
    Node a(net, "c1", false, 2.0), b(net, "c2", false, 2.0), f(net, "c3", true, 2.0);
    uint64_t k = 0;
    for (Node* n : {&a, &b, &f}) {
      net::NetFaults faults = GetParam().faults;
      faults.seed = seed * 10 + k++;
      n->transport.SetFaults(faults);
    }
    auto sense = [&](double now) {
      a.agent.UpdateSensed({Sees("c2", 1, 0, 0)}, now);
      b.agent.UpdateSensed({Sees("c3", 1, 0, 0)}, now);
      f.agent.UpdateSensed({Gps(2, 0, 0)}, now);
    };
    sense(net.Now());
    a.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    ASSERT_TRUE(net.RunUntil(15.0, [&] {
      sense(net.Now());
      return a.agent.state() == CoalitionAgent::State::kExecuting;
    })) << "seed " << seed << ", state " << static_cast<int>(a.agent.state());
    EXPECT_EQ(a.agent.coalition()->members, (std::set<std::string>{"c1", "c2", "c3"}));
    int with = 0, steps = 0;
    net.RunUntil(5.0, [&] {
      sense(net.Now());
      ++steps;
      if (a.agent.Value(ParseInstance("F_G(local)"), net.Now())) ++with;
      if (std::getenv("IQ_TEST_TRACE") && steps % 20 == 0)
        std::printf("t=%.2f state=%d value=%d c2 value=%d c3 helps c2=%d c2 helps c1=%d\n", net.Now(),
                    static_cast<int>(a.agent.state()), a.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value(),
                    b.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value(),
                    static_cast<int>(f.agent.Helping(net.Now()).count("c2")),
                    static_cast<int>(b.agent.Helping(net.Now()).count("c1")));
      return false;
    });
    // Localised through the coalition nearly all the time for the next 5 s.
    EXPECT_GE(with, 0.95 * steps) << "seed " << seed << ": F_G(local) in " << with << " of " << steps << " steps";
    const auto g = a.agent.Value(ParseInstance("F_G(local)"), net.Now());
    ASSERT_TRUE(g.has_value()) << "seed " << seed;
    EXPECT_NEAR((*g)[0], 0.0, 1e-9);
    const net::NetFaultCounts c = a.transport.fault_counts();
    const net::NetFaults& asked = GetParam().faults;
    EXPECT_EQ(c.lost > 0, asked.loss > 0);
    EXPECT_EQ(c.duplicated > 0, asked.duplicate > 0);
    EXPECT_EQ(c.reordered > 0, asked.reorder > 0);
    EXPECT_EQ(a.transport.dropped(), 0) << "a duplicate or a late datagram is not a bad one";
    // What was lost was asked for again (report.json's messages_resent, from the heartbeats).
    const int64_t resent = a.agent.stats().messages_resent + b.agent.stats().messages_resent;
    if (asked.loss > 0) {
      EXPECT_GT(resent, 0) << "seed " << seed;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Radio, FaultyColumn,
    ::testing::Values(FaultCase{"loss20", Faults(0.2, 0, 0, 0, 0)}, FaultCase{"delay30", Faults(0, 30, 15, 0, 0)},
                      FaultCase{"duplicate5", Faults(0, 0, 0, 0.05, 0)}, FaultCase{"reorder5", Faults(0, 0, 0, 0, 0.05)},
                      FaultCase{"all", Faults(0.2, 30, 15, 0.05, 0.05)}),
    [](const ::testing::TestParamInfo<FaultCase>& i) { return std::string(i.param.name); });

// Fig. 7.30 / 7.31 (Sec. 7.5.1): a line of N followers behind one leader, a fixed 2 m between
// neighbours, each sighting dead ahead with the sensor quality model of Sec. 4.1.2 (Eq. 4.1,
// a = 0.5, l_max = 4 m, theta_max = 90 degrees: the 180 degree, 4 m fiducial of Sec. 7.5), the
// leader's GPS quality 1, nothing scaled down when communicated: the last follower's grand
// coalition has quality 0.75^N (the dissertation: 0.75 for one follower, "the same value" per
// relative position). agent_bench measures the same for N = 1..9 over LCM.
TEST(CoalitionAgent, LineOfFollowersHasQualityThreeQuartersToTheN) {
  SensorModel model;
  model.form = SensorModel::QualityForm::kWeightedSum;
  model.a = 0.5;
  model.max_range = 4.0;
  model.max_angle = M_PI / 2;
  const double sighting = SensorQuality(model, Polar{2.0, 0.0});
  ASSERT_NEAR(sighting, 0.75, 1e-12);
  for (int followers = 1; followers <= 4; ++followers) {
    Net net;
    std::vector<std::unique_ptr<Node>> line;  // line[0] the last follower, line.back() the leader
    for (int i = 0; i <= followers; ++i)
      line.push_back(std::make_unique<Node>(net, "c" + std::to_string(i), i == followers));
    auto sense = [&](double now) {
      for (int i = 0; i < followers; ++i) {
        SensedValue v = Sees("c" + std::to_string(i + 1), 2.0, 0, 0);
        v.quality = sighting;
        line[i]->agent.UpdateSensed({v}, now);
      }
      line.back()->agent.UpdateSensed({Gps(2.0 * followers, 0, 0)}, now);
    };
    sense(net.Now());
    line[0]->agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    ASSERT_TRUE(net.RunUntil(10.0, [&] {
      sense(net.Now());
      return line[0]->agent.state() == CoalitionAgent::State::kExecuting;
    })) << followers << " followers";
    EXPECT_EQ(line[0]->agent.coalition()->members.size(), static_cast<size_t>(followers + 1));
    EXPECT_NEAR(line[0]->agent.coalition()->quality, std::pow(0.75, followers), 1e-9) << followers << " followers";
  }
}

// Def. 4.1.1 and Fig. 7.2: the only teammate that could localise r1 sees it with IQ 0 (beyond
// its sensor model's range, say). That is no information: r1 forms no coalition on it (before,
// it formed one of quality 0, Alg. 7 relaxed it at once and the search began again). When the
// sighting has any quality, r1's coalition forms with it.
TEST(CoalitionAgent, NoCoalitionIsFormedOnATeammatesSightingOfQualityZero) {
  Net net;
  Node r1(net, "r1", false), r2(net, "r2", true);
  double seen_quality = 0.0;
  auto sense = [&](double now) {
    SensedValue v = Sees("r1", 2, 0, M_PI);  // r2 at (5, 0, pi) sees r1 at (3, 0)
    v.quality = seen_quality;
    r2.agent.UpdateSensed({v, Gps(5, 0, M_PI)}, now);
  };
  sense(net.Now());
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
  const auto executing = [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  };
  EXPECT_FALSE(net.RunUntil(3.0, executing)) << "a coalition of quality "
                                              << (r1.agent.coalition() ? r1.agent.coalition()->quality : -1.0);
  seen_quality = 0.8;
  ASSERT_TRUE(net.RunUntil(3.0, executing));
  EXPECT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_GT(r1.agent.coalition()->quality, 0.0);
  const auto g = r1.agent.Value(ParseInstance("F_G(local)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 3.0, 1e-6);
}

/// Listens on the bus: when each (source, instance) was first sent.
struct InfoSpy : MessageSink {
  std::map<std::string, double> first_sent_s;
  void OnInfo(const InfoMessage& m, double now_s) override {
    first_sent_s.emplace(m.source + ": " + m.info.ToString(), now_s);
  }
  void OnRequest(const RequestMessage&, double) override {}
  void OnSetup(const SetupMessage&, double) override {}
  void OnHeartbeat(const HeartbeatMessage&, double) override {}
};

// A helper that begins to see the requester answers at its next step: a sighting that appears
// is new information, as a teammate's new value is. (Unsolved provisions are otherwise only
// evaluated every 5 provide periods, and a target that a helper sees for a second or two in
// Fig. 7.2 was often lost before its provision was found.)
TEST(CoalitionAgent, AHelperAnswersAtOnceWhenItBeginsToSeeTheRequester) {
  Net net;
  Node r1(net, "r1", false), r2(net, "r2", true);
  InfoSpy spy;
  BusTransport ear(net.bus, "spy", test::NavTypes());
  ear.SetSink(&spy);
  bool sees = false;
  auto sense = [&](double now) {
    std::vector<SensedValue> v{Gps(5, 0, M_PI)};
    if (sees) v.push_back(Sees("r1", 2, 0, M_PI));
    r2.agent.UpdateSensed(v, now);
  };
  sense(net.Now());
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
  net.RunUntil(1.23, [&] {
    sense(net.Now());
    return false;
  });
  ASSERT_FALSE(spy.first_sent_s.count("r2: F_R(r1, r2)"));
  sees = true;
  const double seen_s = net.Now();
  ASSERT_TRUE(net.RunUntil(1.0, [&] {
    sense(net.Now());
    return spy.first_sent_s.count("r2: F_R(r1, r2)") > 0;
  }));
  EXPECT_LE(spy.first_sent_s["r2: F_R(r1, r2)"] - seen_s, 0.02);
}

// A request with a variable asks for every instantiation: r2, asked F_R(X, U) (by r1's PoS
// F_G(X)@X + F_R(local, U)@U + F_R(X, U)@U; at r2, F_R(X, local)), answers with each of its
// sightings of an object, not only the best instantiation. The requester may need any of them
// (Fig. 7.2 with r6 localising: r6 needed r1's sighting of target1, and r1 answered with its
// sighting of r6).
TEST(CoalitionAgent, AHelperAnswersARequestWithAVariableWithEverySightingOfAnObject) {
  Net net;
  EntityCatalog objects;
  objects.objects = {"target1", "target2"};
  Node r1(net, "r1", false, 1.0, 0, objects), r2(net, "r2", false, 1.0, 0, objects);
  InfoSpy spy;
  BusTransport ear(net.bus, "spy", test::NavTypes());
  ear.SetSink(&spy);
  auto sense = [&](double now) {
    r2.agent.UpdateSensed({Sees("r1", 1, 0, M_PI), Sees("target1", 2, 1, 0), Sees("target2", 2, -1, 0)}, now);
  };
  sense(net.Now());
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
  net.RunUntil(1.0, [&] {
    sense(net.Now());
    return false;
  });
  for (const char* k : {"r2: F_R(target1, r2)", "r2: F_R(target2, r2)"}) EXPECT_TRUE(spy.first_sent_s.count(k)) << k;
}

// Fig. 7.12: position 4's sighting of the faulted robot missed a few frames just when that robot's
// set-up request came, and position 4 rejected it ("cannot provide F_R(r2, r4)"); the faulted
// robot then did not build on it for refusal_s and ended far behind. A provision whose solution
// lapsed less than provision_hold_s ago still accepts the set-up.
TEST(CoalitionAgent, AHelperWhoseSightingMissedAFrameStillAcceptsTheSetup) {
  Net net;
  Node r1(net, "s1", false), r2(net, "s2", true);
  bool gps = true;
  auto sense = [&](double now) {
    r1.agent.UpdateSensed({Sees("s2", 2, 0, M_PI)}, now);
    r2.agent.UpdateSensed(gps ? std::vector<SensedValue>{Gps(5, 0, M_PI)} : std::vector<SensedValue>{}, now);
  };
  sense(net.Now());
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
  // Until s1 has sent its set-up request. s2 has not handled it yet: it is delivered at the next
  // tick at the earliest.
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kSettingUp;
  }));
  ASSERT_GT(net.bus.pending(), 0u) << "the set-up request is on its way";
  // s2's GPS misses frames: its provision is evaluated without it and lapses.
  gps = false;
  net.sim.Stall(0.15);
  sense(net.Now());
  r2.agent.Step(net.Now());
  EXPECT_TRUE(r2.agent.ProvidedSightings(net.Now()).size() == 1u) << "the lapsed provision is held";
  // The set-up is handled while the GPS is still out; it comes back 0.3 s later.
  const double back_at = net.Now() + 0.3;
  ASSERT_TRUE(net.RunUntil(3.0, [&] {
    gps = net.Now() >= back_at;
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  })) << "the set-up was rejected";
  EXPECT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"s1", "s2"}));
  net.RunUntil(0.3, [&] {
    sense(net.Now());
    return false;
  });
  EXPECT_TRUE(r2.agent.Helping(net.Now()).count("s1"));
  EXPECT_TRUE(r1.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value());
}

// A helper that stops (no heartbeats, no information) is noticed and the coalition is dropped
// for a relaxed search.
TEST(CoalitionAgent, LostHelperIsNoticed) {
  Net net;
  Node r1(net, "h1", false), r2(net, "h2", true);
  const double t0 = net.Now();
  auto sense = [&](double now) {
    r1.agent.UpdateSensed({Sees("h2", 2, 0, M_PI)}, now);
    if (r2.alive) r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, now);
  };
  sense(t0);
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  r2.Die();  // the helper dies
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    return r1.agent.state() != CoalitionAgent::State::kExecuting;
  }));
  EXPECT_FALSE(r1.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value());
  EXPECT_EQ(r1.agent.stats().helper_lost_relaxations, 1);  // counted as a relaxation (Alg. 6)
}

// Issue 15, item 5: a robot restarted after kill -9 rejoins through its heartbeats. The restart
// here is quicker than the helper timeout (0.5 s down, timeout 2 s), so only the incarnation in
// the heartbeats can tell the new run from the dead one.
struct RestartRun {
  Net net;
  std::unique_ptr<Node> follower, leader;
  std::vector<std::unique_ptr<Node>> dead;  // the killed runs (never stepped again)
  bool follower_started{false};
  void Sense(double now) {
    if (follower && follower->alive) follower->agent.UpdateSensed({Sees("k2", 2, 0, M_PI)}, now);
    if (leader && leader->alive) leader->agent.UpdateSensed({Gps(5, 0, M_PI)}, now);
  }
  bool FollowerExecutesWith(const std::set<std::string>& members) const {
    return follower->agent.state() == CoalitionAgent::State::kExecuting && follower->agent.coalition() &&
           follower->agent.coalition()->members == members;
  }
  /// kill -9: the process and its state are gone; `down_s` later a new process with a larger
  /// incarnation (the node's start time) takes the same id.
  void Restart(std::unique_ptr<Node>& n, const std::string& id, bool gps, int64_t incarnation, double down_s) {
    n->Die();
    dead.push_back(std::move(n));
    Idle(down_s);
    n = std::make_unique<Node>(net, id, gps, 2.0, incarnation);
  }
  /// `seconds` of simulated time with the robots sensing.
  void Idle(double seconds) {
    net.RunUntil(seconds, [&] {
      Sense(net.Now());
      return false;
    });
  }
  /// k1 (no GPS, sees k2) forms {k1, k2} with the GPS leader k2 for its goto, then `settle_s`
  /// pass. Returns whether the coalition formed within 5 s.
  bool FormPair(double settle_s) {
    follower = std::make_unique<Node>(net, "k1", false, 2.0, 100);
    leader = std::make_unique<Node>(net, "k2", true, 2.0, 200);
    Sense(net.Now());
    follower->agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now(), "t1");
    if (!net.RunUntil(5.0, [&] {
          Sense(net.Now());
          return FollowerExecutesWith({"k1", "k2"});
        }))
      return false;
    Idle(settle_s);
    return true;
  }
};

TEST(CoalitionAgent, AHelperRestartedBeforeItsTimeoutIsSetUpAgainThroughItsNewRun) {
  RestartRun run;
  ASSERT_TRUE(run.FormPair(1.0));
  const double formed = run.follower->agent.coalition()->formed_at_s;
  run.Restart(run.leader, "k2", true, 300, 0.5);
  const double restarted = run.net.Now();
  // The follower sees the new run at its first heartbeat, releases the coalition that rested on
  // the dead one and sets it up again with the new run.
  ASSERT_TRUE(run.net.RunUntil(5.0, [&] {
    run.Sense(run.net.Now());
    return run.FollowerExecutesWith({"k1", "k2"}) && run.follower->agent.coalition()->formed_at_s > restarted;
  }));
  EXPECT_GT(run.follower->agent.coalition()->formed_at_s, formed);
  const auto& st = run.follower->agent.stats();
  EXPECT_EQ(st.teammate_restarts, 1);
  EXPECT_EQ(st.coalitions_released_for_restart, 1);
  EXPECT_EQ(st.helper_lost_relaxations, 0);  // not a timeout: the restart was told at once
  const auto restarts = run.follower->agent.TakeRestarts();
  ASSERT_EQ(restarts.size(), 1u);
  EXPECT_EQ(restarts[0].robot, "k2");
  EXPECT_EQ(restarts[0].old_incarnation, 200);
  EXPECT_EQ(restarts[0].new_incarnation, 300);
  EXPECT_TRUE(restarts[0].coalition_released);
  EXPECT_LE(restarts[0].at_s - restarted, 0.1);  // the new run's first heartbeat
  EXPECT_TRUE(run.follower->agent.TakeRestarts().empty());
  run.Idle(0.5);
  EXPECT_TRUE(run.leader->agent.Helping(run.net.Now()).count("k1"));
  const auto g = run.follower->agent.Value(ParseInstance("F_G(local)"), run.net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 3.0, 1e-9);
}

TEST(CoalitionAgent, ARestartedRequesterIsReleasedByItsHelperAndFormsItsCoalitionAgain) {
  RestartRun run;
  ASSERT_TRUE(run.FormPair(0.5));
  ASSERT_TRUE(run.leader->agent.Helping(run.net.Now()).count("k1"));
  run.Restart(run.follower, "k1", false, 150, 0.5);
  // The new run heartbeats from its first step; its task starts 1 s later (the node's start
  // delay). Before that, the helper has ended what it kept for the dead run: it is committed to
  // nobody (without the incarnation it would keep providing to k1 until released).
  ASSERT_TRUE(run.net.RunUntil(1.0, [&] {
    run.Sense(run.net.Now());
    return run.leader->agent.stats().teammate_restarts == 1;
  }));
  EXPECT_GE(run.leader->agent.stats().provisions_released_for_restart, 1);
  EXPECT_EQ(run.leader->agent.stats().coalitions_released_for_restart, 0);  // it led none
  EXPECT_TRUE(run.leader->agent.Helping(run.net.Now()).empty());
  run.Idle(1.0);
  EXPECT_TRUE(run.leader->agent.Helping(run.net.Now()).empty());
  run.follower->agent.StartMs("goto", {ParseInstance("F_G(local)")}, run.net.Now(), "t1");
  ASSERT_TRUE(run.net.RunUntil(5.0, [&] {
    run.Sense(run.net.Now());
    return run.FollowerExecutesWith({"k1", "k2"});
  }));
  run.Idle(0.5);
  EXPECT_TRUE(run.leader->agent.Helping(run.net.Now()).count("k1"));
  EXPECT_TRUE(run.follower->agent.Value(ParseInstance("F_G(local)"), run.net.Now()).has_value());
}

// Values follow the observation a solution was built on, not its position in a list that changes
// as sightings and messages come and go; a sensor that stops makes the value unavailable.
TEST(CoalitionAgent, ValueFollowsItsOwnObservationsAsOthersComeAndGo) {
  Net net;
  Node r1(net, "v1", false), r2(net, "v2", true);
  const double t0 = net.Now();
  std::vector<SensedValue> r1_sees{Sees("v2", 2, 0, M_PI)};
  auto sense = [&](double now) {
    r1.agent.UpdateSensed(r1_sees, now);
    r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, now);
  };
  sense(t0);
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  // More sightings arrive in front of the one the solution uses.
  r1_sees = {Sees("x9", 1, 1, 0), Sees("x8", 3, -1, 0), Sees("v2", 2, 0, M_PI)};
  net.RunUntil(0.3, [&] { sense(net.Now()); return false; });
  auto g = r1.agent.Value(ParseInstance("F_G(local)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 3.0, 1e-9);
  EXPECT_NEAR((*g)[1], 0.0, 1e-9);
  // The sighting the solution needs disappears: no value (and no wrong one).
  r1_sees = {Sees("x9", 1, 1, 0)};
  net.RunUntil(0.2, [&] { sense(net.Now()); return false; });
  EXPECT_FALSE(r1.agent.Value(ParseInstance("F_G(local)"), net.Now()).has_value());
  EXPECT_DOUBLE_EQ(r1.agent.Quality(ParseInstance("F_G(local)"), net.Now()), 0.0);
}

// Constraint relaxation of a coalition of one (Fig. 7.12: r2's fiducial fails while its coalition
// is {r2}): among this robot alone nothing is waited for; the search widens at once, and the
// teammate that can supply the information is in the new coalition well before the relaxed
// search's timeout (5 s) would have widened it.
TEST(CoalitionAgent, RelaxingACoalitionOfOneWidensAtOnce) {
  Net net;
  Node r1(net, "s1", true), r2(net, "s2", true);
  ASSERT_EQ(r1.agent.config().relax_timeout_s, 5.0);
  bool gps = true;
  auto sense = [&](double now) {
    std::vector<SensedValue> own{Sees("s2", 2, 0, M_PI)};  // s1 at (3, 0, 0), s2 at (5, 0, pi)
    if (gps) own.push_back(Gps(3, 0, 0));
    r1.agent.UpdateSensed(own, now);
    r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, now);
  };
  const double t0 = net.Now();
  sense(t0);
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, t0);
  ASSERT_TRUE(net.RunUntil(5.0, [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  }));
  ASSERT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"s1"}));  // its own GPS
  gps = false;  // the sensor fails; Algorithm 7 relaxes
  sense(net.Now());
  const double relaxed = net.Now();
  r1.agent.Relax(relaxed);
  ASSERT_TRUE(net.RunUntil(2.5, [&] {
    sense(net.Now());
    return r1.agent.state() == CoalitionAgent::State::kExecuting;
  })) << "no coalition " << net.Now() - relaxed << " s after the relaxation";
  EXPECT_EQ(r1.agent.coalition()->members, (std::set<std::string>{"s1", "s2"}));
  const auto g = r1.agent.Value(ParseInstance("F_G(local)"), net.Now());
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR((*g)[0], 3.0, 1e-9);
}

// The point of the bus: the same scenario gives the same run, message for message, including on
// a lossy network (seeded loss).
TEST(CoalitionAgent, RunsAreReproducible) {
  struct Trace {
    double formed_s;
    int64_t published, delivered, lost;
    double cost;
    bool operator==(const Trace& o) const {
      return formed_s == o.formed_s && published == o.published && delivered == o.delivered && lost == o.lost &&
             cost == o.cost;
    }
  };
  auto run = [](double loss) {
    MemoryBus::Options o;
    o.latency_s = 0.003;
    o.loss = loss;
    o.seed = 17;
    Net net(o);
    Node r1(net, "r1", false), r2(net, "r2", true), r3(net, "r3", true);
    auto sense = [&](double now) {
      r1.agent.UpdateSensed({Sees("r2", 2, 0, M_PI)}, now);
      r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, now);
      r3.agent.UpdateSensed({Gps(-4, 7, 0)}, now);
    };
    sense(net.Now());
    r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
    const bool formed = net.RunUntil(10.0, [&] {
      sense(net.Now());
      return r1.agent.state() == CoalitionAgent::State::kExecuting;
    });
    EXPECT_TRUE(formed) << "loss " << loss;
    const double formed_s = net.Now();
    net.sim.Run(1.0);
    return Trace{formed_s, net.bus.published(), net.bus.delivered(), net.bus.lost(),
                 formed ? r1.agent.coalition()->cost : -1.0};
  };
  EXPECT_TRUE(run(0.0) == run(0.0));
  const Trace lossy = run(0.2);
  EXPECT_TRUE(lossy == run(0.2));
  EXPECT_GT(lossy.lost, 0);
  EXPECT_DOUBLE_EQ(lossy.cost, 8.0 + 3.0);  // the same coalition, found through the re-sends
}

}  // namespace
}  // namespace iq::agent

namespace iq::agent {
namespace {

net::AuthKey TestKey(uint8_t fill) {
  net::AuthKey k;
  k.bytes.fill(fill);
  return k;
}

/// Fig. 3.5's pair (r1 sees r2, r2 has GPS) forms {r1, r2}; then an intruder on the bus forges
/// r1's release of r2 (bare, and sealed with a wrong key) and replays every datagram it heard.
/// Returns whether r2 still helps r1 afterwards; `keyed`: the robots use a team key.
struct IntruderRun {
  bool still_helping{false};
  bool executing{false};
  net::AuthCounts r2_counts;
};
IntruderRun RunIntruder(bool keyed) {
  Net net;
  Node r1(net, "r1", false), r2(net, "r2", true);
  if (keyed) {
    r1.transport.SetAuth({TestKey(7), "r1", 30.0});
    r2.transport.SetAuth({TestKey(7), "r2", 30.0});
  }
  std::vector<std::pair<std::string, std::vector<uint8_t>>> heard;
  net.bus.Attach("tap", [&](const std::string& ch, const std::vector<uint8_t>& b, double) { heard.emplace_back(ch, b); });
  BusTransport forger(net.bus, "r1", NavTypes());  // claims to be r1, with the wrong key
  forger.SetAuth({TestKey(8), "r1", 30.0});
  auto sense = [&] {
    r1.agent.UpdateSensed({Sees("r2", 2, 0, M_PI)}, net.Now());
    r2.agent.UpdateSensed({Gps(5, 0, M_PI)}, net.Now());
  };
  sense();
  r1.agent.StartMs("goto", {ParseInstance("F_G(local)")}, net.Now());
  EXPECT_TRUE(net.RunUntil(5.0, [&] {
    sense();
    return r1.agent.state() == CoalitionAgent::State::kExecuting && r2.agent.Helping(net.Now()).count("r1");
  }));
  SetupMessage release;
  release.utime_us = static_cast<int64_t>(net.Now() * 1e6);
  release.sender = "r1";
  release.receiver = "r2";
  release.kind = SetupMessage::Kind::kRelease;
  release.task_id = "goto";
  release.ms_name = "goto";
  const auto replay = heard;
  for (const auto& [ch, b] : replay) net.bus.Publish(-1, ch, b);         // replayed
  net.bus.Publish(-1, kSetupChannel, WireCodec::Encode(release).bytes);  // bare
  forger.Send(release);                                                  // wrong key
  net.RunUntil(0.05, [&] {
    sense();
    return false;
  });
  IntruderRun r;
  r.still_helping = r2.agent.Helping(net.Now()).count("r1") > 0;
  r.executing = r1.agent.state() == CoalitionAgent::State::kExecuting;
  r.r2_counts = r2.transport.auth_counts();
  return r;
}

TEST(AuthenticatedBus, AForgedReleaseEndsTheHelpWithoutAKey) {
  // The control: the attack works on an unauthenticated bus, so the test below can fail.
  const IntruderRun r = RunIntruder(false);
  EXPECT_FALSE(r.still_helping);
  EXPECT_EQ(r.r2_counts.rejected, 0);
}

TEST(AuthenticatedBus, WithATeamKeyForgedAndReplayedMessagesAreRejectedAndTheCoalitionStands) {
  const IntruderRun r = RunIntruder(true);
  EXPECT_TRUE(r.still_helping);
  EXPECT_TRUE(r.executing);
  EXPECT_EQ(r.r2_counts.by_reason.at(net::kRejectUnauthenticated), 1);
  EXPECT_EQ(r.r2_counts.by_reason.at(net::kRejectForged), 1);
  EXPECT_GT(r.r2_counts.by_reason.at(net::kRejectReplay), 10);
  EXPECT_GT(r.r2_counts.accepted, 10);
}

}  // namespace
}  // namespace iq::agent
