/// Unit tests of the auction protocol pieces: F and the expected cost (Sec. 6.1.1), information
/// task request entries, plan validation, the bids-to-ST-MR-IA adapter, the tasks file, and the
/// client's validation of received messages. Deterministic: the client is given the bytes LCM
/// would deliver (AuctionClient::Deliver) and sends through Options::publish; no sockets. The
/// client over real LCM is covered by auctioneer_process_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "iq/auction/auction_client.hpp"
#include "iq/auction/bid_allocation.hpp"
#include "iq/auction/protocol.hpp"
#include "iq/auction/task_file.hpp"

namespace iq::auction::test {
namespace {

TEST(SuccessModel, FAndExpectedCostPerTaskType) {
  SuccessModel m;
  EXPECT_DOUBLE_EQ(m.F(0.5, "anything"), 0.5);
  EXPECT_DOUBLE_EQ(m.ExpectedCost(10.0, 0.5, "anything"), 20.0);
  m.Set("track", {0.0, 2.0});
  m.Set("goto", {0.8, 1.0});
  EXPECT_DOUBLE_EQ(m.F(0.5, "track"), 0.25);
  EXPECT_DOUBLE_EQ(m.ExpectedCost(10.0, 0.5, "track"), 40.0);
  EXPECT_DOUBLE_EQ(m.F(0.5, "goto"), 0.9);
  EXPECT_DOUBLE_EQ(m.F(1.0, "goto"), 1.0);
  EXPECT_DOUBLE_EQ(m.F(0.0, "goto"), 0.8);
  // Navigation barely cares about quality, tracking a lot (Sec. 6.1.1).
  EXPECT_LT(m.ExpectedCost(10.0, 0.3, "goto"), m.ExpectedCost(10.0, 0.3, "track"));
  EXPECT_EQ(m.ExpectedCost(10.0, 0.0, "track"), std::numeric_limits<double>::infinity());
  EXPECT_THROW(m.F(1.2, "goto"), std::invalid_argument);
  EXPECT_THROW(m.F(std::nan(""), "goto"), std::invalid_argument);
  EXPECT_THROW(m.ExpectedCost(-1.0, 0.5, "goto"), std::invalid_argument);
  EXPECT_THROW(m.Set("x", {1.5, 1.0}), std::invalid_argument);
  EXPECT_THROW(m.Set("x", {0.5, 0.0}), std::invalid_argument);
  const SuccessModel s = SuccessModel::Standard();
  EXPECT_DOUBLE_EQ(s.F(0.75, "goto-relative"), 0.95);
  EXPECT_DOUBLE_EQ(s.F(0.75, "unknown-type"), 0.75);
}

TEST(Protocol, MissingInfoEntries) {
  const auto e = ParseMissingInfo("find-entity:F_R(r1,r2)");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->ims_class, "find-entity");
  EXPECT_EQ(e->information, "F_R(r1,r2)");
  EXPECT_EQ(e->Encode(), "find-entity:F_R(r1,r2)");
  EXPECT_TRUE(ParseMissingInfo("a:b:c"));  // split at the first ':'
  for (const char* bad : {"", ":x", "x:", "nocolon", "a b:c", "a:\tb"}) {
    EXPECT_FALSE(ParseMissingInfo(bad)) << bad;
  }
}

iq_lcm::ims_plan_t Plan(const std::vector<std::pair<std::string, std::vector<std::string>>>& steps) {
  iq_lcm::ims_plan_t p{};
  p.utime = 0;
  p.task_id = "t";
  for (const auto& [id, after] : steps) {
    iq_lcm::ims_step_t s{};
    s.step_id = id;
    s.task_id = id;
    s.robot = "";
    s.after = after;
    p.steps.push_back(s);
  }
  FixCounts(p);
  return p;
}

TEST(Protocol, PlanValidation) {
  EXPECT_EQ(ValidatePlan(Plan({{"i1", {}}, {"i2", {}}, {"t", {"i1", "i2"}}})), "");
  EXPECT_EQ(ValidatePlan(Plan({{"i1", {"t"}}, {"t", {"i1"}}})), "steps");  // cycle
  EXPECT_EQ(ValidatePlan(Plan({{"t", {"t"}}})), "steps");                  // self
  EXPECT_EQ(ValidatePlan(Plan({{"t", {"zz"}}})), "steps");                 // unknown step
  EXPECT_EQ(ValidatePlan(Plan({{"t", {}}, {"t", {}}})), "steps");          // duplicate
  EXPECT_EQ(ValidatePlan(Plan({})), "count");
  auto p = Plan({{"t", {}}});
  p.num_steps = 3;
  EXPECT_EQ(ValidatePlan(p), "count");
}

// Found by fuzz_auctioneer_bid: a bid whose robot id held bytes above 0x7f (not UTF-8) was
// accepted, and the auctioneer's JSON summary then threw nlohmann::json's type_error 316 at exit
// (std::terminate, no summary). Ids are printable ASCII now; target and parent too.
TEST(Protocol, IdsWithNonAsciiOrControlBytesAreRefused) {
  iq_lcm::bid_t b{};
  b.auction_id = 1; b.task_id = "t0"; b.robot = "r1"; b.members = {"r1"}; b.num_members = 1;
  b.cost = 1; b.quality = 1; b.expected_cost = 1; b.reward = 10; b.num_missing = 0;
  EXPECT_EQ(ValidateBid(b), "");
  auto x = b; x.robot = "r\xff"; x.members = {"r\xff"};
  EXPECT_EQ(ValidateBid(x), "empty id");
  x = b; x.members = {"r1", "r\x7f"}; x.num_members = 2;
  EXPECT_EQ(ValidateBid(x), "members");
  iq_lcm::task_announce_t a{};
  a.task_id = "t0"; a.task_type = "goto"; a.ms_class = "goto-global"; a.reward = 10; a.target = "goal";
  EXPECT_EQ(ValidateAnnounce(a), "");
  a.target = "go\x01al";
  EXPECT_EQ(ValidateAnnounce(a), "range");
  a.target = ""; a.parent_task_id = "t\xc3";
  EXPECT_EQ(ValidateAnnounce(a), "range");
  iq_lcm::task_status_t st{};
  st.task_id = "t0"; st.robot = "r\xe9"; st.status = 1;
  EXPECT_EQ(ValidateStatus(st), "empty id");
  // A detail that is not UTF-8 would make the summary's JSON throw (found by fuzz.auctioneer_status).
  st.robot = "r1"; st.detail = "{\"event\":\"done \xb4\"}";
  EXPECT_EQ(ValidateStatus(st), "utf8");
  st.detail = "{\"event\":\"done \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"}";
  EXPECT_EQ(ValidateStatus(st), "");
  for (const char* bad : {"\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    st.detail = bad;
    EXPECT_EQ(ValidateStatus(st), "utf8") << "accepted a malformed sequence";
  }
}

CandidateBid B(const std::string& task, std::vector<std::string> members, double expected) {
  return CandidateBid{task, members.front(), members, 100.0, expected};
}

/// The example of the process tests: MU takes {a, b} -> t0, the others split the robots.
TEST(BidAllocation, MethodsOnTheTwoTaskExample) {
  const std::vector<CandidateBid> bids = {B("t0", {"a", "b"}, 70), B("t0", {"a"}, 76), B("t1", {"b"}, 76)};
  BidAllocationOptions o;
  o.method = alloc::Method::kMaxUtility;
  BidAllocationResult r = AllocateBids(bids, {"t0", "t1"}, o);
  EXPECT_EQ(r.winners, (std::vector<int>{0}));
  EXPECT_DOUBLE_EQ(r.total_utility, 30.0);
  EXPECT_EQ(r.assignments, 3);  // exactly the bids: no other (coalition, task) pair is beneficial
  for (const auto m : {alloc::Method::kResourceCentric, alloc::Method::kResourceCentricApprox,
                       alloc::Method::kAverageUtility}) {
    o.method = m;
    r = AllocateBids(bids, {"t0", "t1"}, o);
    std::vector<int> w = r.winners;
    std::sort(w.begin(), w.end());
    EXPECT_EQ(w, (std::vector<int>{1, 2})) << alloc::MethodName(m);
    EXPECT_DOUBLE_EQ(r.total_utility, 48.0);
  }
  o.optimum = true;
  r = AllocateBids(bids, {"t0", "t1"}, o);
  EXPECT_DOUBLE_EQ(r.total_utility, 48.0);
  EXPECT_TRUE(r.proven_optimal);
  EXPECT_EQ(r.method, "opt");
}

TEST(BidAllocation, FiltersAndDeduplicates) {
  // Not beneficial (expected cost >= reward), another task, and a duplicate coalition: the
  // cheaper of the two {b, c} bids for t0 is kept whoever leads it.
  std::vector<CandidateBid> bids = {B("t0", {"a"}, 100.0), B("t9", {"a"}, 1.0), B("t0", {"b", "c"}, 50.0),
                                    B("t0", {"c", "b"}, 40.0)};
  BidAllocationOptions o;
  BidAllocationResult r = AllocateBids(bids, {"t0"}, o);
  EXPECT_EQ(r.beneficial_bids, 1);
  EXPECT_EQ(r.winners, (std::vector<int>{3}));
  EXPECT_EQ(bids[r.winners[0]].leader, "c");
  EXPECT_TRUE(AllocateBids({B("t0", {"a"}, 120.0)}, {"t0"}, o).winners.empty());
  bids[0].members = {"a", "a"};
  bids[0].expected_cost = 1.0;
  EXPECT_THROW(AllocateBids(bids, {"t0"}, o), std::invalid_argument);
}

TEST(BidAllocation, SeedOnlyBreaksTies) {
  // Two equal bids for one task: the tie goes by robot order, which the seed permutes; a strictly
  // better bid wins whatever the seed.
  const std::vector<CandidateBid> tie = {B("t0", {"a"}, 50.0), B("t0", {"b"}, 50.0)};
  BidAllocationOptions o;
  o.method = alloc::Method::kMaxUtility;
  EXPECT_EQ(AllocateBids(tie, {"t0"}, o).winners, (std::vector<int>{0}));
  std::set<int> winners;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    o.seed = seed;
    const auto r = AllocateBids(tie, {"t0"}, o);
    ASSERT_EQ(r.winners.size(), 1u);
    EXPECT_EQ(AllocateBids(tie, {"t0"}, o).winners, r.winners);  // deterministic per seed
    winners.insert(r.winners[0]);
    EXPECT_EQ(AllocateBids({B("t0", {"a"}, 50.0), B("t0", {"b"}, 49.0)}, {"t0"}, o).winners,
              (std::vector<int>{1}));
  }
  EXPECT_EQ(winners.size(), 2u);
}

TEST(TaskFile, ExampleFilesLoad) {
  const auto fig = LoadTasks(IQ_TASKS_DIR "/fig7_34_three_followers.yaml");
  ASSERT_EQ(fig.size(), 3u);
  EXPECT_EQ(fig[2].id, "nav_f3");
  EXPECT_DOUBLE_EQ(fig[2].ims_reward, 40.0);
  EXPECT_DOUBLE_EQ(fig[0].ims_reward, 50.0);  // default: reward / 2
  EXPECT_DOUBLE_EQ(fig[2].goal_y, -4.0);
  const auto nav = LoadTasks(IQ_TASKS_DIR "/navigation.yaml");
  ASSERT_EQ(nav.size(), 4u);
  EXPECT_EQ(nav[3].dependencies, (std::vector<std::string>{"follower_a", "follower_b"}));
  EXPECT_EQ(nav[3].line, 25);  // "  - id: track_box"
}

/// What the client sends, as (channel, bytes).
struct Outbox {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sent;
  AuctionClient::Options Options(const std::string& id) {
    AuctionClient::Options o;
    o.robot_id = id;
    o.publish = [this](const std::string& ch, const std::vector<std::uint8_t>& b) { sent.emplace_back(ch, b); };
    o.clock_us = [] { return std::int64_t{42}; };
    return o;
  }
};

/// Stands in for an LCM publisher on the client's network: the bytes go straight to the client.
struct Raw {
  AuctionClient& client;
  void publish(const char* channel, const void* data, std::size_t size) { client.Deliver(channel, data, size); }
};

template <typename T>
void PublishRaw(Raw& raw, const char* channel, const T& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  raw.publish(channel, bytes.data(), bytes.size());
}

// Message faults on the client's receive path (the robot's radio in Alg. 12), in simulated time:
// a delayed announcement is handled only once its delay has passed, a lost one never, and the
// same seed loses the same messages.
TEST(AuctionClient, InjectedFaultsDelayAndLoseWhatArrives) {
  std::int64_t now_us = 0;
  auto run = [&now_us](double loss, double delay_ms, std::uint64_t seed) {
    Outbox out;
    AuctionClient::Options o = out.Options("r1");
    o.clock_us = [&now_us] { return now_us; };
    o.faults.loss = loss;
    o.faults.delay_mean_ms = delay_ms;
    o.faults.seed = seed;
    AuctionClient client("", o);
    Raw raw{client};
    iq_lcm::task_announce_t a{};
    a.utime = 0; a.task_type = "goto"; a.ms_class = "goto-global"; a.reward = 10; a.goal_x = 1;
    a.goal_y = 2; a.target = "goal"; a.bid_deadline_s = 1; a.ims = false; a.parent_task_id = "";
    a.num_missing = 0;
    now_us = 0;
    std::vector<std::int64_t> got;
    for (int i = 0; i < 200; ++i) {
      a.auction_id = i;
      a.task_id = "t" + std::to_string(i);
      PublishRaw(raw, kAnnounceChannel, a);
    }
    const auto before = client.TakeAnnouncements().size();
    now_us = static_cast<std::int64_t>(delay_ms * 1000.0) + 1000;  // past every delay (sd 0)
    client.Handle(0);
    for (const auto& e : client.TakeAnnouncements()) got.push_back(e.auction_id);
    EXPECT_EQ(client.fault_counts().arrived, 200);
    EXPECT_EQ(client.fault_counts().lost + client.fault_counts().delivered, 200);
    return std::make_pair(before, got);
  };
  const auto [before, delivered] = run(0.0, 50.0, 1);
  EXPECT_EQ(before, 0u) << "a delayed message was handled before its delay";
  EXPECT_EQ(delivered.size(), 200u);
  const auto [b1, lossy1] = run(0.3, 10.0, 7);
  const auto [b2, lossy2] = run(0.3, 10.0, 7);
  EXPECT_EQ(lossy1, lossy2) << "the same seed must lose the same messages";
  EXPECT_GT(lossy1.size(), 110u);
  EXPECT_LT(lossy1.size(), 170u);
  const auto [b3, lossy3] = run(0.3, 10.0, 8);
  EXPECT_NE(lossy1, lossy3);
}

TEST(AuctionClient, BadInjectedFaultsAreRefused) {
  Outbox out;
  AuctionClient::Options o = out.Options("r1");
  o.faults.loss = 1.5;
  EXPECT_THROW(AuctionClient("", o), std::invalid_argument);
}

TEST(AuctionClient, DropsAndCountsMalformedMessages) {
  Outbox out;
  AuctionClient client("", out.Options("r1"));
  ASSERT_TRUE(client.good());
  EXPECT_EQ(client.fileno(), -1);
  EXPECT_EQ(client.Handle(10), 0);  // nothing comes through LCM
  Raw raw{client};

  iq_lcm::task_announce_t a{};
  a.utime = 0; a.auction_id = 3; a.task_id = "t0"; a.task_type = "goto"; a.ms_class = "goto-global";
  a.reward = 10; a.goal_x = 1; a.goal_y = 2; a.target = "goal"; a.bid_deadline_s = 1; a.ims = false;
  a.parent_task_id = ""; a.num_missing = 0;
  auto x = a; x.reward = std::nan("");        PublishRaw(raw, kAnnounceChannel, x);  // nan
  x = a; x.task_id = "";                      PublishRaw(raw, kAnnounceChannel, x);  // empty id
  x = a; x.reward = -1;                       PublishRaw(raw, kAnnounceChannel, x);  // range
  x = a; x.missing = {"bad"}; x.num_missing = 1; PublishRaw(raw, kAnnounceChannel, x);  // missing
  const char garbage[] = "garbage";
  raw.publish(kAnnounceChannel, garbage, sizeof garbage);  // decode
  raw.publish(kAssignChannel, garbage, sizeof garbage);    // decode
  raw.publish(kImsPlanChannel, garbage, sizeof garbage);   // decode
  iq_lcm::task_assign_t w{};
  w.utime = 0; w.auction_id = 3; w.task_id = "t0"; w.winner = "r2"; w.members = {"r3"}; w.num_members = 1;
  w.utility = 1;
  PublishRaw(raw, kAssignChannel, w);  // members: winner not a member
  w.members = {"r2", "r2"}; w.num_members = 2;
  PublishRaw(raw, kAssignChannel, w);  // members: duplicate
  PublishRaw(raw, kImsPlanChannel, Plan({{"i1", {"t"}}, {"t", {"i1"}}}));  // steps: cycle
  iq_lcm::task_status_t st{};
  st.utime = 0; st.task_id = "t0"; st.robot = "r2"; st.status = 7; st.progress = 0; st.detail = "";
  PublishRaw(raw, kStatusChannel, st);  // range
  // And good ones, which arrive.
  PublishRaw(raw, kAnnounceChannel, a);
  w.members = {"r1", "r2"}; w.num_members = 2;
  PublishRaw(raw, kAssignChannel, w);
  PublishRaw(raw, kImsPlanChannel, Plan({{"i1", {}}, {"t", {"i1"}}}));

  std::vector<Announcement> ann;
  std::vector<Assignment> asg;
  std::vector<ImsPlan> plans;
  raw.publish("SOMEBODY_ELSES_CHANNEL", garbage, sizeof garbage);  // not subscribed: ignored
  for (auto& e : client.TakeAnnouncements()) ann.push_back(e);
  for (auto& e : client.TakeAssignments()) asg.push_back(e);
  for (auto& e : client.TakePlans()) plans.push_back(e);
  EXPECT_EQ(ann.size() + asg.size() + plans.size(), 3u);
  EXPECT_EQ(client.dropped().total(), 11);
  EXPECT_EQ(client.dropped().count("decode"), 3);
  EXPECT_EQ(client.dropped().count("nan"), 1);
  EXPECT_EQ(client.dropped().count("empty id"), 1);
  EXPECT_EQ(client.dropped().count("range"), 2);
  EXPECT_EQ(client.dropped().count("missing"), 1);
  EXPECT_EQ(client.dropped().count("members"), 2);
  EXPECT_EQ(client.dropped().count("steps"), 1);
  // The same drops by channel, then reason.
  const auto& by_channel = client.dropped().by_channel();
  EXPECT_EQ(by_channel.at(kAnnounceChannel).at("decode"), 1);
  EXPECT_EQ(by_channel.at(kAnnounceChannel).at("range"), 1);
  EXPECT_EQ(by_channel.at(kAssignChannel).at("decode"), 1);
  EXPECT_EQ(by_channel.at(kAssignChannel).at("members"), 2);
  EXPECT_EQ(by_channel.at(kImsPlanChannel).at("decode"), 1);
  EXPECT_EQ(by_channel.at(kImsPlanChannel).at("steps"), 1);
  EXPECT_EQ(by_channel.at(kStatusChannel).at("range"), 1);
  std::int64_t sum = 0;
  for (const auto& [channel, reasons] : by_channel)
    for (const auto& [why, n] : reasons) sum += n;
  EXPECT_EQ(sum, client.dropped().total());
  EXPECT_EQ(client.received(), 14);
  ASSERT_EQ(ann.size(), 1u);
  EXPECT_EQ(ann[0].task_id, "t0");
  EXPECT_EQ(ann[0].phase, Phase::kEasy);
  ASSERT_EQ(asg.size(), 1u);
  EXPECT_TRUE(asg[0].i_am_member);
  EXPECT_FALSE(asg[0].i_lead);
  EXPECT_TRUE(client.busy());  // helping r2
  st.status = iq_lcm::task_status_t::DONE;
  PublishRaw(raw, kStatusChannel, st);  // r2's DONE frees r1
  EXPECT_FALSE(client.busy());
  EXPECT_TRUE(out.sent.empty());
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].steps[1].after, (std::vector<std::string>{"i1"}));
}

TEST(AuctionClient, RefusesBidsItCannotSendHonestly) {
  Outbox out;
  AuctionClient::Options o = out.Options("r1");
  o.success.Set("track", {0.0, 1.0});
  AuctionClient client("", o);
  Announcement a;
  a.task_id = "t0";
  a.task_type = "track";
  a.ms_class = "track";
  a.reward = 10;
  EXPECT_FALSE(client.Bid(a, {"r2"}, 5.0, 0.0));    // F = 0: infinite expected cost
  EXPECT_FALSE(client.Bid(a, {"r2"}, -1.0, 0.5));   // negative cost
  EXPECT_FALSE(client.Bid(a, {"r2"}, 1.0, 1.5));    // quality outside [0, 1]
  EXPECT_FALSE(client.Bid(a, {"r2", "r2"}, 1.0, 0.5));
  EXPECT_FALSE(client.RequestInformation(a, {}));
  EXPECT_FALSE(client.RequestInformation(a, {{"", "F_G(r1)"}}));
  EXPECT_EQ(client.sent(), 0);
  EXPECT_TRUE(client.Bid(a, {"r2"}, 5.0, 0.5));     // r1 is added to the members
  EXPECT_TRUE(client.RequestInformation(a, {{"find-entity", "F_G(r1)"}}));
  EXPECT_EQ(client.sent(), 2);
  EXPECT_DOUBLE_EQ(client.ExpectedCost(5.0, 0.5, "track"), 10.0);
  // What went out: the LCM bytes of the bid (r1 added) and of the information task request.
  ASSERT_EQ(out.sent.size(), 2u);
  EXPECT_EQ(out.sent[0].first, kBidChannel);
  iq_lcm::bid_t b{};
  ASSERT_GE(b.decode(out.sent[0].second.data(), 0, static_cast<int>(out.sent[0].second.size())), 0);
  EXPECT_EQ(b.utime, 42);
  EXPECT_EQ(b.robot, "r1");
  EXPECT_EQ(b.members, (std::vector<std::string>{"r2", "r1"}));
  EXPECT_DOUBLE_EQ(b.expected_cost, 10.0);
  ASSERT_GE(b.decode(out.sent[1].second.data(), 0, static_cast<int>(out.sent[1].second.size())), 0);
  EXPECT_EQ(b.missing, (std::vector<std::string>{"find-entity:F_G(r1)"}));
  EXPECT_TRUE(b.members.empty());
}

}  // namespace
}  // namespace iq::auction::test
