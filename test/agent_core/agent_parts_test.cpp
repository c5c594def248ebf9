// The parts of CoalitionAgent alone (robot_agent/src/agent, private headers): the information
// store's naming and TTL, the membership monitor's timeouts and heartbeats, the set-up
// negotiation's request-and-wait, the Alg. 2 search's re-sends, and the counters.
// Deterministic: no bus, no clock, a transport that records what is sent.
#include <gtest/gtest.h>

#include <tuple>

#include <vector>

#include "agent_counters.hpp"
#include "agent_test_support.hpp"
#include "coalition_search.hpp"
#include "info_store.hpp"
#include "membership_monitor.hpp"
#include "setup_negotiation.hpp"

namespace iq::agent {
namespace {

/// Records every message sent.
struct RecordingTransport : Transport {
  void Send(const InfoMessage& m) override { infos.push_back(m); }
  void Send(const RequestMessage& m) override { requests.push_back(m); }
  void Send(const SetupMessage& m) override { setups.push_back(m); }
  void Send(const HeartbeatMessage& m) override { heartbeats.push_back(m); }
  std::vector<InfoMessage> infos;
  std::vector<RequestMessage> requests;
  std::vector<SetupMessage> setups;
  std::vector<HeartbeatMessage> heartbeats;
};

InformationInstance I(const std::string& s) { return ParseInstance(s); }

InfoMessage Info(const std::string& source, const std::string& info, double quality = 1.0,
                 std::vector<double> payload = {1.0, 2.0, 0.0}) {
  InfoMessage m;
  m.source = source;
  m.info = I(info);
  m.quality = quality;
  m.payload = std::move(payload);
  return m;
}

size_t Count(const std::vector<Observation>& obs, Observation::Source source) {
  size_t n = 0;
  for (const auto& o : obs) n += o.source == source;
  return n;
}

// --- InfoStore ---------------------------------------------------------------------------

TEST(InfoStore, NamesThisRobotAndItsOwnGoalLocally) {
  InfoStore s("r1", {}, 2.0, 1.0);
  EXPECT_EQ(s.goal_name(), "goal-r1");
  EXPECT_EQ(s.ToNetwork(I("F_R(local, goal)")), I("F_R(r1, goal-r1)"));
  EXPECT_EQ(s.ToLocal(I("F_R(r1, goal-r1)")), I("F_R(local, goal)"));
  // A teammate's goal is not this robot's.
  EXPECT_EQ(s.ToLocal(I("F_G(goal-r2)")), I("F_G(goal-r2)"));
  EXPECT_EQ(s.ToLocal(I("F_R(r2, r1)")), I("F_R(r2, local)"));
}

TEST(InfoStore, GoalNameCanBeAMarkerEntity) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.SetGoalName("tag7");
  EXPECT_EQ(s.ToNetwork(I("F_G(goal)")), I("F_G(tag7)"));
  EXPECT_EQ(s.ToLocal(I("F_G(tag7)")), I("F_G(goal)"));
  EXPECT_EQ(s.ToLocal(I("F_G(goal-r1)")), I("F_G(goal-r1)"));  // the default name no longer applies
}

TEST(InfoStore, SensedValuesLastTheirTtl) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.UpdateSensed({SensedValue{I("F_R(r2, local)"), "fiducial", {1.0, 0.0, 0.0}, 0.9}}, 10.0);
  const auto obs = s.Observations(12.0, {});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].source, Observation::Source::kSensor);
  EXPECT_EQ(obs[0].sensor, "fiducial");
  EXPECT_DOUBLE_EQ(obs[0].quality, 0.9);
  ASSERT_NE(s.PayloadOf(obs[0], 12.0), nullptr);
  const auto leaf = s.LeafNow(obs[0], 11.0);
  ASSERT_TRUE(leaf);
  EXPECT_DOUBLE_EQ(leaf->quality, 0.9);
  EXPECT_TRUE(s.Observations(12.01, {}).empty());
  EXPECT_EQ(s.PayloadOf(obs[0], 12.01), nullptr);
  EXPECT_FALSE(s.LeafNow(obs[0], 12.01));
}

TEST(InfoStore, ReceivedInformationLastsItsTtlAndCanBeRestricted) {
  InfoStore s("r1", {}, 2.0, 1.0);
  EXPECT_TRUE(s.Receive(Info("r2", "F_R(r2, r1)"), 0.0));
  EXPECT_FALSE(s.Receive(Info("r2", "F_R(r2, r1)"), 1.0));  // the same instance and source: replaced
  EXPECT_TRUE(s.Receive(Info("r3", "F_R(r2, r1)"), 1.0));   // another source
  auto obs = s.Observations(3.0, {});
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[0].info, I("F_R(r2, local)"));  // local naming
  EXPECT_EQ(Count(obs, Observation::Source::kCommunicated), 2u);
  // Alg. 6: only information from the allowed robots counts.
  obs = s.Observations(3.0, {"r1", "r3"});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].robot, "r3");
  EXPECT_NE(s.PayloadOf(obs[0], 3.0), nullptr);
  EXPECT_EQ(s.PayloadOf(obs[0], 3.01), nullptr);
  EXPECT_TRUE(s.Observations(3.01, {}).empty());
}

TEST(InfoStore, CommunicatedQualityIsScaled) {
  InfoStore s("r1", {}, 2.0, 0.5);
  s.Receive(Info("r2", "F_G(r1)", 0.8), 0.0);
  const auto obs = s.Observations(0.0, {});
  ASSERT_EQ(obs.size(), 1u);
  const auto leaf = s.LeafNow(obs[0], 0.5);
  ASSERT_TRUE(leaf);
  EXPECT_DOUBLE_EQ(leaf->quality, 0.4);
  EXPECT_DOUBLE_EQ(leaf->value.pose.pose.x, 1.0);
  // A payload that does not decode as its type's kind is no value.
  s.Receive(Info("r2", "F_G(r1)", 0.8, {1.0}), 0.6);
  EXPECT_FALSE(s.LeafNow(obs[0], 0.7));
}

// Def. 4.1.1: a value of IQ 0 carries no information. A received one is not an observation
// (no solution is built on it); the same value with any quality above 0 is.
TEST(InfoStore, AReceivedValueOfQualityZeroIsNoObservation) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.Receive(Info("r2", "F_R(r2, r1)", 0.0), 0.0);
  EXPECT_TRUE(s.Observations(0.5, {}).empty());
  s.Receive(Info("r2", "F_R(r2, r1)", 1e-6), 0.6);
  const auto obs = s.Observations(0.7, {});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].robot, "r2");
  // This robot's own sensed values are observations whatever their quality (Alg. 7 improves
  // or relaxes them).
  s.UpdateSensed({SensedValue{I("F_R(r3, local)"), "fiducial", {1.0, 0.0, 0.0}, 0.0}}, 0.7);
  EXPECT_EQ(s.Observations(0.7, {}).size(), 2u);
}

// A teammate's F_G, sent every 0.1 s while it drives at 0.3 m/s along x, stamped when sent.
InfoMessage Moving(double t, double v = 0.3, std::vector<std::string> members = {"r2"}) {
  InfoMessage m = Info("r2", "F_G(r2)", 1.0, {v * t, 0.5, 0.1});
  m.utime_us = static_cast<int64_t>(std::llround(t * 1e6));
  m.members = std::move(members);
  return m;
}

TEST(InfoStore, AReceivedPoseIsPredictedToTheTimeItIsUsed) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.SetPrediction(0.5, 0.5);
  for (int k = 0; k <= 5; ++k) s.Receive(Moving(0.1 * k), 0.1 * k + 0.02);
  const auto obs = s.Observations(0.6, {});
  ASSERT_EQ(obs.size(), 1u);
  // Sent at 0.5 s (x 0.15); used at 0.7 s: where the teammate is then, x 0.21.
  auto leaf = s.LeafNow(obs[0], 0.7);
  ASSERT_TRUE(leaf);
  EXPECT_NEAR(leaf->value.pose.pose.x, 0.21, 1e-9);
  EXPECT_NEAR(leaf->value.pose.pose.y, 0.5, 1e-9);
  EXPECT_NEAR(leaf->value.pose.pose.theta, 0.1, 1e-9);
  // Never further ahead than the horizon (0.5 s after it was sent).
  leaf = s.LeafNow(obs[0], 1.4);
  ASSERT_TRUE(leaf);
  EXPECT_NEAR(leaf->value.pose.pose.x, 0.15 + 0.3 * 0.5, 1e-9);
  // Off: the value as it came.
  s.SetPrediction(0.0, 0.5);
  EXPECT_NEAR(s.LeafNow(obs[0], 0.7)->value.pose.pose.x, 0.15, 1e-9);
}

TEST(InfoStore, NoPredictionWithoutARateToPredictWith) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.SetPrediction(0.5, 0.5);
  // One value, then a second 0.1 s later: a span shorter than half the window tells noise.
  s.Receive(Moving(0.0), 0.0);
  const auto obs = s.Observations(0.0, {});
  EXPECT_NEAR(s.LeafNow(obs[0], 0.3)->value.pose.pose.x, 0.0, 1e-9);
  s.Receive(Moving(0.1), 0.1);
  EXPECT_NEAR(s.LeafNow(obs[0], 0.3)->value.pose.pose.x, 0.03, 1e-9);
  // A standing teammate stays where it is.
  InfoStore still("r1", {}, 2.0, 1.0);
  still.SetPrediction(0.5, 0.5);
  for (int k = 0; k <= 5; ++k) still.Receive(Moving(0.1 * k, 0.0), 0.1 * k);
  EXPECT_NEAR(still.LeafNow(still.Observations(0.5, {})[0], 0.9)->value.pose.pose.x, 0.0, 1e-9);
}

TEST(InfoStore, APredictionRestartsWhenTheCoalitionBehindTheValueChangesOrItJumps) {
  InfoStore s("r1", {}, 2.0, 1.0);
  s.SetPrediction(0.5, 0.5);
  for (int k = 0; k <= 5; ++k) s.Receive(Moving(0.1 * k), 0.1 * k);
  const auto obs = s.Observations(0.5, {});
  EXPECT_GT(s.LeafNow(obs[0], 0.7)->value.pose.pose.x, 0.2);
  // The same instance through another coalition: its history says nothing about the new one.
  s.Receive(Moving(0.6, 0.3, {"r2", "r3"}), 0.6);
  EXPECT_NEAR(s.LeafNow(obs[0], 0.8)->value.pose.pose.x, 0.18, 1e-9);
  // A value 1 m from the last one 0.1 s later is a new estimate, not motion.
  for (int k = 7; k <= 11; ++k) s.Receive(Moving(0.1 * k, 0.3, {"r2", "r3"}), 0.1 * k);
  InfoMessage jump = Moving(1.2, 0.3, {"r2", "r3"});
  jump.payload[0] += 1.0;
  s.Receive(jump, 1.2);
  EXPECT_NEAR(s.LeafNow(obs[0], 1.4)->value.pose.pose.x, 1.36, 1e-9);
  // A reordered (older) value is used as it came but leaves the rate alone.
  InfoMessage late = Moving(1.15, 0.3, {"r2", "r3"});
  s.Receive(late, 1.25);
  EXPECT_NEAR(s.LeafNow(obs[0], 1.25)->value.pose.pose.x, 0.345, 1e-9);
}

TEST(InfoStore, APrioriInformationNeverExpires) {
  InfoStore s("r1", {I("F_G(goal)")}, 2.0, 1.0);
  auto obs = s.Observations(1e6, {});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].source, Observation::Source::kAPriori);
  ASSERT_NE(s.PayloadOf(obs[0], 1e6), nullptr);
  EXPECT_TRUE(s.PayloadOf(obs[0], 1e6)->empty());  // no value given yet
  s.SetAPrioriValue(I("F_G(goal)"), {4.0, 5.0, 0.0});
  EXPECT_EQ(*s.PayloadOf(obs[0], 1e6), (std::vector<double>{4.0, 5.0, 0.0}));
}

TEST(InfoStore, CoalitionOfAddsTheProvidersCoalitionsAndFindsLoops) {
  InfoStore s("r1", {}, 2.0, 1.0);
  InfoMessage m = Info("r2", "F_G(r1)");
  m.cost = 2.5;
  m.members = {"r2", "r3"};
  s.Receive(m, 0.0);
  LocalCoalitionSolution lcs;
  lcs.cost = 1.0;
  lcs.members = {"r1", "r2"};
  lcs.used = s.Observations(0.0, {});
  lcs.used.push_back(lcs.used.front());  // the same message twice is counted once
  double cost = 0;
  std::set<std::string> members;
  EXPECT_TRUE(s.CoalitionOf(lcs, cost, members));
  EXPECT_DOUBLE_EQ(cost, 3.5);
  EXPECT_EQ(members, (std::set<std::string>{"r1", "r2", "r3"}));
  // The provider's coalition already holds this robot: a loop (Lemma 3.2.3), an echo of what
  // this robot derived...
  m.members = {"r2", "r1"};
  s.Receive(m, 0.1);
  EXPECT_FALSE(s.CoalitionOf(lcs, cost, members));
  // ... unless the leaf may pass through this robot (information about an object, which a
  // helper composed from what this robot senses itself): then it stands, flagged.
  bool through_self = false;
  EXPECT_TRUE(s.CoalitionOf(lcs, cost, members, &through_self, [](const InformationInstance&) { return true; }));
  EXPECT_TRUE(through_self);
  EXPECT_EQ(members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_FALSE(s.CoalitionOf(lcs, cost, members, &through_self, [](const InformationInstance&) { return false; }));
}

// What a helper (r1 here) may build on when it answers requester r2: r2's own sightings, and
// other robots' information that does not rest on r2; never what r2 derived with others' help,
// nor another robot's information built on r2 (both would send r2 back what it derived).
TEST(InfoStore, AHelperBuildsOnlyOnWhatTheRequesterSensedItself) {
  InfoStore s("r1", {}, 2.0, 1.0);
  auto solution_with = [&](const std::string& from, const std::string& info, std::vector<std::string> members) {
    InfoMessage m = Info(from, info);
    m.members = std::move(members);
    s.Receive(m, 0.0);
    LocalCoalitionSolution lcs;
    for (const auto& o : s.Observations(0.0, {}))
      if (o.robot == from && s.ToNetwork(o.info) == I(info)) lcs.used.push_back(o);
    EXPECT_EQ(lcs.used.size(), 1u) << info << " from " << from;
    return lcs;
  };
  EXPECT_FALSE(s.BuildsOnDerived(solution_with("r2", "F_R(target1, r2)", {"r2"}), "r2"));
  EXPECT_FALSE(s.BuildsOnDerived(solution_with("r3", "F_G(r3)", {"r3", "r4"}), "r2"));
  EXPECT_TRUE(s.BuildsOnDerived(solution_with("r2", "F_G(r2)", {"r2", "r3"}), "r2"));
  EXPECT_TRUE(s.BuildsOnDerived(solution_with("r3", "F_R(r5, r3)", {"r3", "r2"}), "r2"));
}

// --- MembershipMonitor -------------------------------------------------------------------

HeartbeatMessage Beat(const std::string& robot) {
  HeartbeatMessage h;
  h.robot = robot;
  h.state = "executing";
  return h;
}

TEST(MembershipMonitor, TimedOutOnlyAfterBeingHeard) {
  MembershipMonitor mon("r1", 0.5, 2.0);
  EXPECT_FALSE(mon.TimedOut("r2", 100.0));  // never heard: no timeout
  mon.OnHeartbeat(Beat("r2"), 10.0);
  EXPECT_EQ(mon.LastHeard("r2").value_or(-1), 10.0);
  EXPECT_FALSE(mon.TimedOut("r2", 12.0));
  EXPECT_TRUE(mon.TimedOut("r2", 12.01));
  ASSERT_TRUE(mon.LastHeartbeat("r2"));
  EXPECT_EQ(mon.LastHeartbeat("r2")->state, "executing");
  EXPECT_FALSE(mon.LastHeartbeat("r3"));
}

TEST(MembershipMonitor, LostMemberCountsFromTheCoalitionsFormation) {
  MembershipMonitor mon("r1", 0.5, 2.0);
  mon.OnHeartbeat(Beat("r2"), 5.0);   // heard before the coalition formed at 10
  mon.OnHeartbeat(Beat("r3"), 11.0);
  const std::set<std::string> members{"r1", "r2", "r3"};
  EXPECT_FALSE(mon.LostMember(members, 10.0, 12.0));
  EXPECT_EQ(mon.LostMember(members, 10.0, 12.01).value_or(""), "r2");
  EXPECT_EQ(mon.LostMember({"r1", "r3"}, 10.0, 13.01).value_or(""), "r3");
  // A member never heard counts from the formation too; this robot is never lost.
  EXPECT_FALSE(mon.LostMember({"r1", "r4"}, 10.0, 12.0));
  EXPECT_EQ(mon.LostMember({"r1", "r4"}, 10.0, 12.01).value_or(""), "r4");
  EXPECT_FALSE(mon.LostMember({"r1"}, 10.0, 1e6));
}

// Issue 15, item 5: a heartbeat's incarnation tells a restarted robot (larger) from its dead run
// (a late heartbeat of which, smaller, changes nothing); 0 is "not announced".
TEST(MembershipMonitor, ALargerIncarnationIsARestartAndASmallerOneAStaleBeat) {
  MembershipMonitor mon("r1", 0.5, 2.0, 11);
  auto beat = [](int64_t inc, const std::string& state) {
    HeartbeatMessage h = Beat("r2");
    h.incarnation = inc;
    h.state = state;
    return h;
  };
  int64_t old = -1;
  EXPECT_EQ(mon.OnHeartbeat(beat(500, "executing"), 10.0, &old), MembershipMonitor::Run::kSame);  // first
  EXPECT_EQ(old, -1);
  EXPECT_EQ(mon.OnHeartbeat(beat(500, "executing"), 10.5, &old), MembershipMonitor::Run::kSame);
  EXPECT_EQ(mon.OnHeartbeat(beat(900, "idle"), 11.0, &old), MembershipMonitor::Run::kRestarted);
  EXPECT_EQ(old, 500);
  EXPECT_EQ(mon.LastHeartbeat("r2")->state, "idle");
  // A delayed heartbeat of the dead run: ignored, the new run's state and time stand.
  EXPECT_EQ(mon.OnHeartbeat(beat(500, "executing"), 12.0), MembershipMonitor::Run::kStale);
  EXPECT_EQ(mon.LastHeartbeat("r2")->state, "idle");
  EXPECT_EQ(mon.LastHeard("r2").value_or(-1), 11.0);
  // None announced: nothing can be told, the heartbeat counts as the same run.
  EXPECT_EQ(mon.OnHeartbeat(beat(0, "searching"), 12.5), MembershipMonitor::Run::kSame);
  EXPECT_EQ(mon.OnHeartbeat(beat(900, "idle"), 13.0), MembershipMonitor::Run::kSame);
  // This robot's own heartbeats carry its incarnation.
  AgentStats stats;
  const auto h = mon.Heartbeat(13.0, "idle", "", nullptr, stats);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->incarnation, 11);
}

TEST(MembershipMonitor, HeartbeatsEveryPeriodWithStatusAndPose) {
  MembershipMonitor mon("r1", 0.5, 2.0);
  AgentStats stats;
  stats.messages_sent = 7;
  stats.messages_received = 3;
  mon.SetPose(1.0, 2.0, 0.5, true);
  const std::set<std::string> members{"r1", "r2"};
  auto h = mon.Heartbeat(0.0, "executing", "t1", &members, stats);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->robot, "r1");
  EXPECT_EQ(h->state, "executing");
  EXPECT_EQ(h->task_id, "t1");
  EXPECT_EQ(h->members, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_DOUBLE_EQ(h->y, 2.0);
  EXPECT_TRUE(h->localized);
  EXPECT_EQ(h->messages_sent, 8);  // this heartbeat included
  EXPECT_EQ(h->messages_received, 3);
  EXPECT_FALSE(mon.Heartbeat(0.49, "executing", "t1", &members, stats));
  mon.SetStatus("done");
  h = mon.Heartbeat(0.5, "executing", "t1", nullptr, stats);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->state, "done");
  EXPECT_TRUE(h->members.empty());
  mon.SetStatus("");
  EXPECT_EQ(mon.Heartbeat(1.0, "idle", "", nullptr, stats)->state, "idle");
}

// --- SetupNegotiation ----------------------------------------------------------------------

AgentConfig Cfg() {
  AgentConfig c;
  c.robot_id = "r1";
  c.resend_initial_s = 0.5;  // re-sends every 0.25 s, deadline 1.5 s
  c.refusal_s = 3.0;
  return c;
}

SetupMessage Answer(const SetupNegotiation& n, const std::string& from, SetupMessage::Kind kind) {
  return MakeSetup(from, kind, "r1", n.pending(), "t", "goto", 0.0);
}

TEST(SetupNegotiation, NobodyToAskIsDoneAtOnce) {
  const AgentConfig c = Cfg();
  RecordingTransport out;
  SetupNegotiation n(c, out);
  n.Begin({}, {}, "t", "goto", 0.0);
  EXPECT_TRUE(n.Done());
  EXPECT_EQ(n.Step(0.0), SetupNegotiation::Progress::kAccepted);
  EXPECT_TRUE(out.setups.empty());
}

TEST(SetupNegotiation, WaitsForEveryProviderAndResendsToTheSilentOnes) {
  const AgentConfig c = Cfg();
  RecordingTransport out;
  SetupNegotiation n(c, out);
  n.Begin({{"r2", {I("F_G(r1)")}}, {"r3", {I("F_R(r1, r3)")}}}, {}, "t", "goto", 0.0);
  ASSERT_EQ(out.setups.size(), 2u);
  EXPECT_EQ(out.setups[0].kind, SetupMessage::Kind::kRequest);
  EXPECT_EQ(out.setups[0].receiver, "r2");
  EXPECT_EQ(out.setups[0].items, (std::vector<InformationInstance>{I("F_G(r1)")}));
  EXPECT_EQ(out.setups[0].setup_id, n.pending());
  EXPECT_EQ(n.OnAnswer(Answer(n, "r2", SetupMessage::Kind::kAccept), 0.1), SetupNegotiation::Progress::kWaiting);
  EXPECT_EQ(n.Step(0.2), SetupNegotiation::Progress::kWaiting);
  EXPECT_EQ(out.setups.size(), 2u);  // not yet due
  EXPECT_EQ(n.Step(0.25), SetupNegotiation::Progress::kWaiting);
  ASSERT_EQ(out.setups.size(), 3u);
  EXPECT_EQ(out.setups[2].receiver, "r3");  // only to whoever has not answered
  // An answer to another set-up changes nothing.
  SetupMessage old = Answer(n, "r3", SetupMessage::Kind::kAccept);
  old.setup_id = n.pending() + 1;
  n.OnAnswer(old, 0.3);
  EXPECT_FALSE(n.Done());
  n.OnAnswer(Answer(n, "r3", SetupMessage::Kind::kAccept), 0.3);
  EXPECT_EQ(n.Step(0.3), SetupNegotiation::Progress::kAccepted);
}

TEST(SetupNegotiation, SilenceUntilTheDeadlineRefusesTheSilentForAWhile) {
  const AgentConfig c = Cfg();
  RecordingTransport out;
  SetupNegotiation n(c, out);
  n.Begin({{"r2", {I("F_G(r1)")}}, {"r3", {I("F_G(r1)")}}}, {}, "t", "goto", 0.0);
  n.OnAnswer(Answer(n, "r3", SetupMessage::Kind::kAccept), 0.1);
  EXPECT_EQ(n.Step(1.5), SetupNegotiation::Progress::kWaiting);
  EXPECT_EQ(n.Step(1.51), SetupNegotiation::Progress::kFailed);
  EXPECT_TRUE(n.RefusedAny({"r1", "r2"}, 1.51));
  EXPECT_FALSE(n.RefusedAny({"r1", "r3"}, 1.51));  // r3 answered
  EXPECT_TRUE(n.RefusedAny({"r2"}, 4.5));
  EXPECT_FALSE(n.RefusedAny({"r2"}, 4.51));  // the refusal expired
}

TEST(SetupNegotiation, ARejectFailsAndRefusesItsSender) {
  const AgentConfig c = Cfg();
  RecordingTransport out;
  SetupNegotiation n(c, out);
  n.Begin({{"r2", {I("F_G(r1)")}}, {"r3", {I("F_G(r1)")}}}, {}, "t", "goto", 0.0);
  EXPECT_EQ(n.OnAnswer(Answer(n, "r2", SetupMessage::Kind::kReject), 0.1), SetupNegotiation::Progress::kFailed);
  EXPECT_TRUE(n.RefusedAny({"r2"}, 0.1));
  EXPECT_FALSE(n.RefusedAny({"r3"}, 0.1));
  n.ClearRefusals();
  EXPECT_FALSE(n.RefusedAny({"r2"}, 0.1));
  // A new set-up has a new id.
  const int32_t first = n.pending();
  n.Begin({{"r3", {I("F_G(r1)")}}}, {}, "t", "goto", 1.0);
  EXPECT_NE(n.pending(), first);
}

// --- CoalitionSearch ---------------------------------------------------------------------

// A helper r1 without GPS, a fiducial and Table 3.1's rules, searching a teammate's request
// for F_G(local) (a CS root): the setting of the Advance tests below.
struct HelperSearch {
  AgentConfig c = [] {
    AgentConfig x;
    x.robot_id = "r1";
    return x;
  }();
  RobotCapabilities robot = test::Robot("r1", false);
  SolutionSpaceBuilder builder{robot, SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}};
  InfoStore store{"r1", {}, c.info_ttl_s, c.communication_scale};
  RecordingTransport out;
  AgentCounters counters;
  CoalitionSearch search{c, builder, store, out, counters, [](const std::set<std::string>&, double) { return false; }};
  Problem p = search.MakeProblem({I("F_G(local)")}, true);
  /// The store, the search and the problem, as references (`auto [store, search, p] = h.Parts()`).
  std::tuple<InfoStore&, CoalitionSearch&, Problem&> Parts() { return {store, search, p}; }
};

// Issue 18: what Advance leaves out before instantiating, and what wakes a helper's provision.
// A teammate's value built on this robot (an echo) or, for a helper's answer to r2, on r2 can
// never be in a solution: the solution found is the same as from every value.
TEST(CoalitionSearch, ValuesBuiltOnThisRobotOrTheExcludedRequesterAreNoSolution) {
  HelperSearch h;
  auto [store, search, p] = h.Parts();
  // r3's F_G is cheap but built on r1 itself; r2's is the requester's; r4's is the only one left.
  auto heard = [&](const std::string& from, std::vector<std::string> members, double cost) {
    InfoMessage m = Info(from, "F_G(" + from + ")");
    m.members = std::move(members);
    m.cost = cost;
    store.Receive(m, 0.0);
  };
  heard("r3", {"r3", "r1"}, 1.0);
  heard("r2", {"r2"}, 2.0);
  heard("r4", {"r4"}, 9.0);
  store.UpdateSensed({{I("F_R(r2, local)"), "fiducial", {1, 0, 0}, 1.0},
                      {I("F_R(r3, local)"), "fiducial", {1, 1, 0}, 1.0},
                      {I("F_R(r4, local)"), "fiducial", {1, 2, 0}, 1.0}},
                     0.0);
  search.Advance(p, 0.0, 1, false, nullptr);
  ASSERT_TRUE(p.best);
  EXPECT_EQ(p.best->binding.at("X"), "r2");  // not r3's echo
  const std::string requester = "r2";
  search.Advance(p, 0.0, 1, false, &requester);
  ASSERT_TRUE(p.best);
  EXPECT_EQ(p.best->binding.at("X"), "r4");
  // A provision of F_G(local) may use a teammate's F_G, a relative position of two teammates
  // (Table 3.1 composes them), but not a relative position of this robot to itself, nor
  // information of a type none of its leaves has.
  EXPECT_TRUE(search.MayUse(p, I("F_G(r5)")));
  EXPECT_TRUE(search.MayUse(p, I("F_R(r5, r6)")));
  EXPECT_FALSE(search.MayUse(p, I("F_B(box1, r5)")));
  EXPECT_FALSE(search.MayUse(p, I("F_G(local)")));
}

// An unsolved provision woken by a few new values instantiates only the PoSs one of them may
// complete: the value that completes a solution finds it; one no leaf fits finds nothing (the
// PoSs are not instantiated), and a full evaluation afterwards finds the same as without it.
TEST(CoalitionSearch, AnUnsolvedProblemWokenByNewValuesFindsWhatTheyComplete) {
  HelperSearch h;
  auto [store, search, p] = h.Parts();
  store.UpdateSensed({{I("F_R(r2, local)"), "fiducial", {1, 0, 0}, 1.0}}, 0.0);
  search.Advance(p, 0.0, 1, false);
  EXPECT_FALSE(p.best);  // nobody gives r2's position yet
  store.Receive(Info("r2", "F_G(r2)"), 0.1);
  const std::vector<InformationInstance> unrelated{I("F_B(box1, r5)")};
  search.Advance(p, 0.1, 1, false, nullptr, false, &unrelated);
  EXPECT_FALSE(p.best);  // (the caller's promise broken on purpose: F_G(r2) was not announced)
  const std::vector<InformationInstance> arrived{I("F_G(r2)")};
  search.Advance(p, 0.1, 1, false, nullptr, false, &arrived);
  ASSERT_TRUE(p.best);
  EXPECT_EQ(p.best->binding.at("X"), "r2");
  Problem q = search.MakeProblem({I("F_G(local)")}, true);
  search.Advance(q, 0.1, 1, false);
  ASSERT_TRUE(q.best);
  EXPECT_EQ(q.best->binding, p.best->binding);
  EXPECT_EQ(q.best_pos, p.best_pos);
}

// Within a batch the observations are gathered once; after EndBatch new information counts.
TEST(CoalitionSearch, ABatchGathersTheObservationsOnceAndEndsWithIt) {
  HelperSearch h;
  auto [store, search, p] = h.Parts();
  store.UpdateSensed({{I("F_R(r2, local)"), "fiducial", {1, 0, 0}, 1.0}}, 0.0);
  search.BeginBatch();
  search.Advance(p, 0.0, 1, false);
  EXPECT_FALSE(p.best);
  store.Receive(Info("r2", "F_G(r2)"), 0.0);  // (not done inside a batch by the agent)
  search.Advance(p, 0.0, 1, false);
  EXPECT_FALSE(p.best);  // the batch's observations
  search.EndBatch();
  search.Advance(p, 0.0, 1, false);
  EXPECT_TRUE(p.best);
}

// A value whose cost changed is new information (it decides between solutions).
TEST(InfoStore, AValueWhoseCostChangedIsNew) {
  InfoStore s("r1", {}, 2.0, 1.0);
  InfoMessage m = Info("r2", "F_G(r2)");
  m.cost = 4.0;
  EXPECT_TRUE(s.Receive(m, 0.0));
  EXPECT_FALSE(s.Receive(m, 0.1));
  m.cost = 6.0;
  EXPECT_TRUE(s.Receive(m, 0.2));
  ASSERT_EQ(s.Observations(0.2, {}).size(), 1u);
  EXPECT_DOUBLE_EQ(s.Observations(0.2, {}).front().cost, 6.0);
}

TEST(CoalitionSearch, RequestsAreResentWithBackoffUntilAnsweredOrExpired) {
  AgentConfig c;
  c.robot_id = "r1";
  c.resend_initial_s = 0.5;
  c.resend_max_s = 1.0;
  c.request_expiry_s = 5.0;
  const RobotCapabilities robot = test::Robot("r1", false);  // no GPS: F_G(local) must be asked for
  SolutionSpaceBuilder builder(robot, SchemaCosts{}, EntityCatalog{}, ReasoningOptions{});
  InfoStore store("r1", {}, c.info_ttl_s, c.communication_scale);
  RecordingTransport out;
  AgentCounters counters;
  CoalitionSearch search(c, builder, store, out, counters, [](const std::set<std::string>&, double) { return false; });
  search.ms_name = "goto";
  search.required = {I("F_G(local)")};
  search.Restart(0.0, {});
  ASSERT_FALSE(search.problems.empty());
  for (auto& p : search.problems) search.Advance(p, 0.0, 0, true);
  const size_t n = out.requests.size();
  ASSERT_GT(n, 0u);
  EXPECT_EQ(search.outstanding_requests(), n);
  EXPECT_GT(counters.stats().potential_solutions_checked, 0);
  EXPECT_FALSE(search.AllFeasible());
  for (const auto& r : out.requests) {
    EXPECT_EQ(r.requester, "r1");
    EXPECT_FALSE(r.info.MentionsLocal());  // network naming
  }
  search.Resend(0.49);
  EXPECT_EQ(out.requests.size(), n);
  search.Resend(0.5);
  EXPECT_EQ(out.requests.size(), 2 * n);
  search.Resend(1.49);  // back-off doubled to 1 s (resend_max_s)
  EXPECT_EQ(out.requests.size(), 2 * n);
  search.Resend(1.5);
  EXPECT_EQ(out.requests.size(), 3 * n);
  // Answering the first request stops its re-sending.
  search.Answered(out.requests.front().info);
  EXPECT_LT(search.outstanding_requests(), n);
  search.Resend(5.01);  // expired
  EXPECT_EQ(search.outstanding_requests(), 0u);
}

TEST(CoalitionSearch, RequestsStillAskedForAreRenewedAtTheirExpiry) {
  // (`wanted` keeps re-sending; `renew` renews at the expiry; the agent renews the MS's own.)
  // Issue 18: every PoS is activated once; a request dropped at its expiry while the problem is
  // still unsolved would never be asked again, and the chain of a long column stalled for good.
  AgentConfig c;
  c.robot_id = "r1";
  c.resend_initial_s = 0.5;
  c.resend_max_s = 1.0;
  c.request_expiry_s = 2.0;
  const RobotCapabilities robot = test::Robot("r1", false);
  SolutionSpaceBuilder builder(robot, SchemaCosts{}, EntityCatalog{}, ReasoningOptions{});
  InfoStore store("r1", {}, c.info_ttl_s, c.communication_scale);
  RecordingTransport out;
  AgentCounters counters;
  CoalitionSearch search(c, builder, store, out, counters, [](const std::set<std::string>&, double) { return false; });
  search.ms_name = "goto";
  search.required = {I("F_G(local)")};
  search.Restart(0.0, {});
  for (auto& p : search.problems) search.Advance(p, 0.0, 0, true);
  const size_t n = search.outstanding_requests();
  ASSERT_GT(n, 0u);
  const std::string renewed = out.requests.front().info.ToString();
  auto only_first = [&renewed](const std::string& key) { return key == renewed; };
  search.Resend(0.5, only_first, only_first);
  search.Resend(1.5, only_first, only_first);
  const size_t before = out.requests.size();
  search.Resend(2.01, only_first, only_first);  // past the expiry: the wanted one renewed, the others dropped
  EXPECT_EQ(search.outstanding_requests(), 1u);
  EXPECT_EQ(out.requests.size(), before + 1);
  EXPECT_EQ(out.requests.back().info.ToString(), renewed);
  EXPECT_EQ(counters.stats().requests_renewed, 1);
  search.Resend(4.02, only_first, only_first);  // renewed again, and again
  EXPECT_EQ(search.outstanding_requests(), 1u);
  EXPECT_EQ(counters.stats().requests_renewed, 2);
  const auto no = [](const std::string&) { return false; };
  search.Resend(6.1, no, no);  // no longer asked for: dropped
  EXPECT_EQ(search.outstanding_requests(), 0u);
}

// --- AgentCounters -----------------------------------------------------------------------

TEST(AgentCounters, CountsDistinctMemberSets) {
  AgentCounters c;
  c.CountFeasible({"r1", "r2"});
  c.CountFeasible({"r1", "r2"});
  c.CountFeasible({"r1", "r2", "r3", "r4"});
  c.CountExecutable({"r1", "r2"});
  c.CountExecutable({"r1", "r2", "r3"});
  c.Publish();
  const AgentStats& s = c.stats();
  EXPECT_EQ(s.feasible_coalitions, 2);
  EXPECT_EQ(s.feasible_two_robot, 1);
  EXPECT_EQ(s.feasible_upto3, 1);
  EXPECT_EQ(s.executable_coalitions, 2);
  EXPECT_EQ(s.executable_two_robot, 1);
  EXPECT_EQ(s.executable_upto3, 2);
  EXPECT_EQ(s.executable_sets, (std::vector<std::string>{"r1,r2,", "r1,r2,r3,"}));
}

TEST(AgentCounters, CountingTransportCountsEverySend) {
  RecordingTransport inner;
  AgentStats stats;
  CountingTransport out(inner, stats);
  out.Send(InfoMessage{});
  out.Send(RequestMessage{});
  out.Send(SetupMessage{});
  out.Send(HeartbeatMessage{});
  EXPECT_EQ(stats.messages_sent, 4);
  EXPECT_EQ(inner.infos.size() + inner.requests.size() + inner.setups.size() + inner.heartbeats.size(), 4u);
}

}  // namespace
}  // namespace iq::agent
