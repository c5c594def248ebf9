/// Tests of the `auctioneer` process (Alg. 11) over real LCM multicast: the real binary runs as
/// a child process; test bidders answer through AuctionClient (Alg. 12).

#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include "auction_test_helpers.hpp"
#include "iq/auction/auction_client.hpp"

namespace iq::auction::test {
namespace {

using iq_lcm::task_status_t;

/// The two-task example where the methods disagree. Robots a, b; rewards 100; quality 1, so the
/// expected cost is the cost. Bids: t0 by {a, b} (U = 30), t0 by {a} (U = 24), t1 by {b} (U = 24).
/// MaxUtility takes {a, b} -> t0 (30) and t1 is left; ResourceCentric(Approx) and the optimum
/// take a -> t0 and b -> t1 (48), since {a, b} -> t0 blocks both other bids.
constexpr const char* kTwoTasks = R"(tasks:
  - id: t0
    type: plain
    ms_class: goto-relative
    reward: 100
  - id: t1
    type: plain
    ms_class: goto-relative
    reward: 100
)";

/// One auctioneer process, its summary file, and an observer client that records everything.
class AuctioneerRun {
 public:
  explicit AuctioneerRun(std::string url) : url_(std::move(url)) {
    AuctionClient::Options o;
    o.robot_id = "observer";
    observer_ = std::make_unique<AuctionClient>(url_, o);
  }

  void Start(const std::string& tasks_file, std::vector<std::string> extra) {
    summary_ = dir_.File("summary.json");
    std::vector<std::string> argv = {IQ_AUCTIONEER, "--tasks", tasks_file, "--lcm", url_,
                                     "--log-json", summary_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<Process>(argv, dir_.File("stdout.txt"), dir_.File("stderr.txt"));
    ASSERT_TRUE(process_->started());
  }

  /// Ends the process (if still running) and reads its JSON summary.
  nlohmann::json Finish() {
    process_->Stop();
    const std::string text = ReadFile(summary_);
    if (text.empty()) {
      ADD_FAILURE() << "no summary; stderr:\n" << ReadFile(dir_.File("stderr.txt"));
      return {};
    }
    return nlohmann::json::parse(text);
  }

  /// Records the observer's events; call after every pump.
  void Collect() {
    for (auto& a : observer_->TakeAnnouncements()) announcements.push_back(std::move(a));
    for (auto& a : observer_->TakeAssignments()) assignments.push_back(std::move(a));
    for (auto& p : observer_->TakePlans()) plans.push_back(std::move(p));
  }

  const Assignment* LastAssignment(const std::string& task) const {
    for (auto it = assignments.rbegin(); it != assignments.rend(); ++it) {
      if (it->task_id == task) return &*it;
    }
    return nullptr;
  }
  int CountAnnouncements(const std::string& task) const {
    return static_cast<int>(std::count_if(announcements.begin(), announcements.end(),
                                          [&](const Announcement& a) { return a.task_id == task; }));
  }

  AuctionClient& observer() { return *observer_; }
  Process& process() { return *process_; }
  const TempDir& dir() const { return dir_; }
  const std::string& url() const { return url_; }

  std::vector<Announcement> announcements;
  std::vector<Assignment> assignments;
  std::vector<ImsPlan> plans;

 private:
  std::string url_;
  TempDir dir_;
  std::string summary_;
  std::unique_ptr<AuctionClient> observer_;
  std::unique_ptr<Process> process_;
};

/// A bidding robot: on every Easy announcement of a task in its table it bids the listed
/// coalitions, busy or not (so that the auctioneer's rule is what is tested).
struct Bidder {
  struct Offer {
    std::vector<std::string> members;
    double cost;
  };
  Bidder(const std::string& url, const std::string& id) {
    AuctionClient::Options o;
    o.robot_id = id;
    client = std::make_unique<AuctionClient>(url, o);
    client->OnAnnounce([this](const Announcement& a) {
      if (a.phase != Phase::kEasy) return;
      for (const auto& offer : table[a.task_id]) {
        EXPECT_TRUE(client->Bid(a, offer.members, offer.cost, 1.0));
      }
    });
  }
  std::unique_ptr<AuctionClient> client;
  std::map<std::string, std::vector<Offer>> table;
};

std::vector<AuctionClient*> Clients(AuctioneerRun& run, std::vector<Bidder*> bidders) {
  std::vector<AuctionClient*> c = {&run.observer()};
  for (auto* b : bidders) c.push_back(b->client.get());
  return c;
}

/// Runs the two-task example with `method` up to the first assignment of t0.
void StartTwoTasks(AuctioneerRun& run, Bidder& a, Bidder& b, const std::string& method) {
  a.table["t0"] = {{{"a", "b"}, 70.0}, {{"a"}, 76.0}};
  b.table["t1"] = {{{"b"}, 76.0}};
  run.Start(run.dir().File("tasks.yaml", kTwoTasks),
            {"--method", method, "--bid-time", "0.4", "--retry", "0.4", "--ims-after", "0", "--exit-when-done"});
  ASSERT_TRUE(PumpUntil(Clients(run, {&a, &b}), [&] {
    run.Collect();
    return run.LastAssignment("t0") && run.LastAssignment("t1");
  }));
}

class MethodTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MethodTest, ResourceCentricMethodsAndOptimumSplitTheRobots) {
  AuctioneerRun run(UniqueUrl());
  Bidder a(run.url(), "a"), b(run.url(), "b");
  StartTwoTasks(run, a, b, GetParam());
  const Assignment* t0 = run.LastAssignment("t0");
  const Assignment* t1 = run.LastAssignment("t1");
  ASSERT_TRUE(t0 && t1);
  EXPECT_EQ(t0->winner, "a");
  EXPECT_EQ(t0->members, (std::vector<std::string>{"a"}));
  EXPECT_DOUBLE_EQ(t0->utility, 24.0);
  EXPECT_EQ(t1->winner, "b");
  EXPECT_EQ(t1->members, (std::vector<std::string>{"b"}));
  EXPECT_EQ(t0->auction_id, t1->auction_id);  // one round allocated both
  a.client->ReportStatus("t0", task_status_t::DONE, 0.0);
  b.client->ReportStatus("t1", task_status_t::DONE, 0.0);
  ASSERT_TRUE(run.process().WaitExit(10.0));  // --exit-when-done
  EXPECT_EQ(run.process().exit_code(), 0);
  const nlohmann::json s = run.Finish();
  EXPECT_EQ(s["stopped_by"], "done");
  EXPECT_DOUBLE_EQ(s["rounds"][0]["allocation"]["total_utility"].get<double>(), 48.0);
  EXPECT_EQ(s["tasks"][0]["outcome"], "done");
  EXPECT_EQ(s["tasks"][1]["outcome"], "done");
  if (GetParam() == "opt") {
    EXPECT_TRUE(s["rounds"][0]["allocation"]["proven_optimal"].get<bool>());
  }
}

INSTANTIATE_TEST_SUITE_P(Auctioneer, MethodTest, ::testing::Values("rca", "rc", "opt"));

TEST(Auctioneer, MaxUtilityTakesTheBigCoalitionAndABusyRobotWinsNothingUntilDone) {
  AuctioneerRun run(UniqueUrl());
  Bidder a(run.url(), "a"), b(run.url(), "b");
  StartTwoTasks(run, a, b, "mu");
  const Assignment* t0 = run.LastAssignment("t0");
  ASSERT_TRUE(t0);
  EXPECT_EQ(t0->winner, "a");
  EXPECT_EQ(t0->members, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(t0->utility, 30.0);
  EXPECT_EQ(run.LastAssignment("t1")->winner, "");
  // b keeps bidding for t1 while it helps a: t1 is announced again and again, never won.
  const auto clients = Clients(run, {&a, &b});
  ASSERT_TRUE(PumpUntil(clients, [&] {
    run.Collect();
    return run.CountAnnouncements("t1") >= 3;
  }));
  ASSERT_TRUE(PumpUntil(clients, [&] {  // the third round closes
    run.Collect();
    return std::count_if(run.assignments.begin(), run.assignments.end(),
                         [](const Assignment& x) { return x.task_id == "t1"; }) >= 3;
  }));
  for (const auto& x : run.assignments) {
    if (x.task_id == "t1") {
      EXPECT_EQ(x.winner, "") << "auction " << x.auction_id;
    }
  }
  EXPECT_TRUE(b.client->busy());
  // DONE frees a and b; t1 goes to b in the next round.
  a.client->ReportStatus("t0", task_status_t::DONE, 0.0, "at goal");
  ASSERT_TRUE(PumpUntil(clients, [&] {
    run.Collect();
    return run.LastAssignment("t1")->winner == "b";
  }));
  EXPECT_EQ(run.LastAssignment("t1")->members, (std::vector<std::string>{"b"}));
  b.client->ReportStatus("t1", task_status_t::DONE, 0.0);
  ASSERT_TRUE(run.process().WaitExit(10.0));
  const nlohmann::json s = run.Finish();
  EXPECT_EQ(s["stopped_by"], "done");
  EXPECT_GE(s["messages"]["bids_with_busy_robots"].get<int>(), 2);
  EXPECT_EQ(s["tasks"][1]["winner"], "b");
  EXPECT_EQ(s["messages"]["dropped"].get<int>(), 0);
}

TEST(Auctioneer, TasksWithNoBidsOrNoneWorthTheirRewardAreAnnouncedAgain) {
  AuctioneerRun run(UniqueUrl());
  AuctionClient::Options o;
  o.robot_id = "r1";
  AuctionClient r1(run.url(), o);
  int seen = 0;
  r1.OnAnnounce([&](const Announcement& a) {
    ++seen;
    if (seen == 2) {
      EXPECT_TRUE(r1.Bid(a, {"r1"}, 60.0, 1.0));  // expected cost > reward 50
    } else if (seen == 3) {
      EXPECT_TRUE(r1.Bid(a, {"r1"}, 20.0, 1.0));
    }
  });
  run.Start(run.dir().File("tasks.yaml", "tasks:\n  - {id: t0, type: plain, ms_class: goto-global, reward: 50}\n"),
            {"--bid-time", "0.3", "--retry", "0.3", "--ims-after", "0"});
  ASSERT_TRUE(PumpUntil({&run.observer(), &r1}, [&] {
    run.Collect();
    const Assignment* x = run.LastAssignment("t0");
    return x && x->winner == "r1";
  }));
  ASSERT_EQ(run.announcements.size(), 3u);
  EXPECT_LT(run.announcements[0].auction_id, run.announcements[1].auction_id);
  EXPECT_LT(run.announcements[1].auction_id, run.announcements[2].auction_id);
  ASSERT_EQ(run.assignments.size(), 3u);
  EXPECT_EQ(run.assignments[0].winner, "");  // no bid
  EXPECT_EQ(run.assignments[1].winner, "");  // a bid not worth the reward
  EXPECT_DOUBLE_EQ(run.assignments[2].utility, 30.0);
  EXPECT_TRUE(r1.busy());
  const nlohmann::json s = run.Finish();
  EXPECT_EQ(s["stopped_by"], "signal");
  EXPECT_EQ(s["tasks"][0]["outcome"], "assigned");
  EXPECT_EQ(s["tasks"][0]["announcements"], 3);
}

/// Encodes a message and returns its bytes.
template <typename T>
std::vector<std::uint8_t> Encode(const T& m) {
  std::vector<std::uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

TEST(Auctioneer, MalformedBidsAndStatusAreDroppedAndCounted) {
  AuctioneerRun run(UniqueUrl());
  lcm::LCM raw(run.url());
  ASSERT_TRUE(raw.good());
  AuctionClient::Options o;
  o.robot_id = "r1";
  AuctionClient r1(run.url(), o);
  run.Start(run.dir().File("tasks.yaml", "tasks:\n  - {id: t0, type: plain, ms_class: goto-global, reward: 50}\n"),
            {"--bid-time", "1.0", "--retry", "0.3", "--ims-after", "0", "--exit-when-done"});
  ASSERT_TRUE(PumpUntil({&run.observer(), &r1}, [&] {
    run.Collect();
    return !run.announcements.empty();
  }));
  const Announcement a = run.announcements[0];
  auto good = [&] {
    iq_lcm::bid_t b{};
    b.utime = 0;
    b.auction_id = a.auction_id;
    b.task_id = "t0";
    b.robot = "r9";
    b.members = {"r9"};
    b.num_members = 1;
    b.cost = b.expected_cost = 10.0;
    b.quality = 1.0;
    b.reward = 50.0;
    b.num_missing = 0;
    return b;
  };
  const char garbage[] = "not an lcm message";
  raw.publish(kBidChannel, garbage, sizeof garbage);                       // decode
  auto bytes = Encode(good());
  raw.publish(kBidChannel, bytes.data(), static_cast<unsigned>(bytes.size() - 5));  // decode
  auto m = good(); m.cost = std::nan("");  raw.publish(kBidChannel, &m);  // nan
  m = good(); m.task_id = "";              raw.publish(kBidChannel, &m);  // empty id
  m = good(); m.members = {"r8"};          raw.publish(kBidChannel, &m);  // members (leader absent)
  m = good(); m.quality = 1.5;             raw.publish(kBidChannel, &m);  // range
  m = good(); m.expected_cost = 5.0;       raw.publish(kBidChannel, &m);  // range (F > 1)
  m = good(); m.task_id = "nope";          raw.publish(kBidChannel, &m);  // unknown task
  m = good(); m.auction_id += 7;           raw.publish(kBidChannel, &m);  // stale
  m = good(); m.reward = 99.0;             raw.publish(kBidChannel, &m);  // reward
  m = good(); m.members = {}; m.num_members = 0;
  m.missing = {"no-colon"}; m.num_missing = 1;  raw.publish(kBidChannel, &m);  // missing
  // A negative member count: the generated decoder would throw; it must be caught.
  m = good(); m.members = {}; m.num_members = 0; m.missing = {"find-entity:F_G(r9)"}; m.num_missing = 1;
  bytes = Encode(m);
  const std::size_t count_at = 8 + 8 + 4 + (4 + 3) + (4 + 3);  // hash, utime, id, task_id, robot
  ASSERT_EQ(bytes[count_at], 0);
  ASSERT_EQ(bytes[count_at + 1], 0);
  bytes[count_at] = bytes[count_at + 1] = 0xFF;  // -1
  raw.publish(kBidChannel, bytes.data(), static_cast<unsigned>(bytes.size()));  // decode
  iq_lcm::task_status_t st{};
  st.utime = 0; st.task_id = "t0"; st.robot = "r9"; st.status = 9; st.progress = 0; st.detail = "";
  raw.publish(kStatusChannel, &st);  // range
  st.status = task_status_t::DONE;
  raw.publish(kStatusChannel, &st);  // not assigned
  raw.publish(kStatusChannel, garbage, sizeof garbage);  // decode
  // The one good bid still wins.
  m = good();
  raw.publish(kBidChannel, &m);
  ASSERT_TRUE(PumpUntil({&run.observer(), &r1}, [&] {
    run.Collect();
    const Assignment* x = run.LastAssignment("t0");
    return x && x->winner == "r9";
  }));
  st.robot = "r1";
  raw.publish(kStatusChannel, &st);  // not winner
  st.robot = "r9";
  raw.publish(kStatusChannel, &st);  // DONE: the process exits
  ASSERT_TRUE(run.process().WaitExit(10.0));
  EXPECT_EQ(run.process().exit_code(), 0);
  const nlohmann::json s = run.Finish();
  const auto& d = s["messages"]["dropped_by_reason"];
  EXPECT_EQ(d["decode"], 4);
  EXPECT_EQ(d["nan"], 1);
  EXPECT_EQ(d["empty id"], 1);
  EXPECT_EQ(d["members"], 1);
  EXPECT_EQ(d["range"], 3);
  EXPECT_EQ(d["unknown task"], 1);
  EXPECT_EQ(d["stale"], 1);
  EXPECT_EQ(d["reward"], 1);
  EXPECT_EQ(d["missing"], 1);
  EXPECT_EQ(d["not assigned"], 1);
  EXPECT_EQ(d["not winner"], 1);
  EXPECT_EQ(s["messages"]["dropped"], 16);
  // By channel: the status drops apart from the bid drops.
  const auto& c = s["messages"]["dropped_by_channel"];
  EXPECT_EQ(c[kStatusChannel]["decode"], 1);
  EXPECT_EQ(c[kStatusChannel]["range"], 1);
  EXPECT_EQ(c[kStatusChannel]["not assigned"], 1);
  EXPECT_EQ(c[kStatusChannel]["not winner"], 1);
  EXPECT_EQ(c[kBidChannel]["decode"], 3);
  EXPECT_EQ(c[kBidChannel]["range"], 2);
  EXPECT_EQ(c[kBidChannel]["stale"], 1);
  EXPECT_EQ(s["tasks"][0]["winner"], "r9");
  EXPECT_EQ(s["stopped_by"], "done");
}

/// Fig. 7.34 (Sec. 7.5.3): f1 and f2 find coalitions with leaders; f3 has no leader in sight,
/// bids nothing, answers the IMS Auction with a find-entity request, runs the IMS task, and its
/// task is announced again and won once the IMS task is DONE.
TEST(Auctioneer, TaskWithoutExecutableCoalitionBecomesAnImsPlan) {
  AuctioneerRun run(UniqueUrl());
  std::map<std::string, std::unique_ptr<AuctionClient>> robots;
  for (const char* id : {"f1", "f2", "f3", "l1", "l2", "l3"}) {
    AuctionClient::Options o;
    o.robot_id = id;
    o.success = SuccessModel::Standard();
    robots[id] = std::make_unique<AuctionClient>(run.url(), o);
  }
  bool f3_found_leader = false;
  robots["f1"]->OnAnnounce([&](const Announcement& a) {
    if (a.task_id == "nav_f1" && a.phase == Phase::kEasy) robots["f1"]->Bid(a, {"f1", "l1"}, 12.0, 0.75);
  });
  robots["f2"]->OnAnnounce([&](const Announcement& a) {
    if (a.task_id == "nav_f2" && a.phase == Phase::kEasy) robots["f2"]->Bid(a, {"f2", "l2"}, 12.0, 0.75);
  });
  robots["f3"]->OnAnnounce([&](const Announcement& a) {
    if (a.task_id == "nav_f3" && a.phase == Phase::kIms) {
      EXPECT_TRUE(robots["f3"]->RequestInformation(a, {{"find-entity", "F_R(f3,l3)"}}));
    } else if (a.task_id == "nav_f3" && f3_found_leader) {
      robots["f3"]->Bid(a, {"f3", "l3"}, 12.0, 0.75);
    } else if (a.parent_task_id == "nav_f3" && !robots["f3"]->busy()) {
      robots["f3"]->Bid(a, {"f3"}, 5.0, 1.0);
    }
  });
  robots["l3"]->OnAnnounce([&](const Announcement& a) {
    if (a.parent_task_id == "nav_f3") robots["l3"]->Bid(a, {"l3"}, 8.0, 1.0);
  });
  std::vector<AuctionClient*> clients = {&run.observer()};
  for (auto& [id, c] : robots) clients.push_back(c.get());
  run.Start(IQ_TASKS_DIR "/fig7_34_three_followers.yaml",
            {"--bid-time", "0.3", "--retry", "0.3", "--ims-after", "0.5", "--exit-when-done"});

  ASSERT_TRUE(PumpUntil(clients, [&] {
    run.Collect();
    return !run.plans.empty();
  }));
  const ImsPlan plan = run.plans[0];
  EXPECT_EQ(plan.task_id, "nav_f3");
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].task_id, "nav_f3/ims1");
  EXPECT_TRUE(plan.steps[0].after.empty());
  EXPECT_EQ(plan.steps[1].task_id, "nav_f3");
  EXPECT_EQ(plan.steps[1].after, (std::vector<std::string>{"nav_f3/ims1"}));
  EXPECT_EQ(run.LastAssignment("nav_f1")->members, (std::vector<std::string>{"f1", "l1"}));
  EXPECT_EQ(run.LastAssignment("nav_f2")->members, (std::vector<std::string>{"f2", "l2"}));
  const bool ims_phase_seen = std::any_of(run.announcements.begin(), run.announcements.end(), [](const Announcement& a) {
    return a.task_id == "nav_f3" && a.phase == Phase::kIms;
  });
  EXPECT_TRUE(ims_phase_seen);

  // The IMS task: announced with its parent and what it provides; f3 (cheaper) wins it.
  ASSERT_TRUE(PumpUntil(clients, [&] {
    run.Collect();
    const Assignment* x = run.LastAssignment("nav_f3/ims1");
    return x && !x->winner.empty();
  }));
  const auto ims = std::find_if(run.announcements.begin(), run.announcements.end(),
                                [](const Announcement& a) { return a.task_id == "nav_f3/ims1"; });
  ASSERT_NE(ims, run.announcements.end());
  EXPECT_EQ(ims->ms_class, "find-entity");
  EXPECT_EQ(ims->target, "") << "the IMS task is open to any robot that can provide the information";
  EXPECT_DOUBLE_EQ(ims->reward, 40.0);  // ims_reward of the file
  ASSERT_EQ(ims->missing.size(), 1u);
  EXPECT_EQ(ims->missing[0].Encode(), "find-entity:F_R(f3,l3)");
  EXPECT_EQ(run.LastAssignment("nav_f3/ims1")->winner, "f3");
  ASSERT_TRUE(PumpUntil(clients, [&] {  // the plan is published again with the step's robot
    run.Collect();
    return run.plans.back().steps[0].robot == "f3";
  }));
  // nav_f3 is not announced while its precondition runs.
  const int before = run.CountAnnouncements("nav_f3");
  robots["f1"]->ReportStatus("nav_f1", task_status_t::DONE, 0.0);
  robots["f2"]->ReportStatus("nav_f2", task_status_t::DONE, 0.0);
  for (int i = 0; i < 50; ++i) {
    for (auto* c : clients) c->Handle(2);
  }
  run.Collect();
  EXPECT_EQ(run.CountAnnouncements("nav_f3"), before);
  f3_found_leader = true;
  robots["f3"]->ReportStatus("nav_f3/ims1", task_status_t::DONE, 0.0, "found l3");
  ASSERT_TRUE(PumpUntil(clients, [&] {
    run.Collect();
    const Assignment* x = run.LastAssignment("nav_f3");
    return x && x->winner == "f3";
  }));
  EXPECT_EQ(run.LastAssignment("nav_f3")->members, (std::vector<std::string>{"f3", "l3"}));
  // Expected cost with the Standard goto F (floor 0.8): 12 / (0.8 + 0.2 * 0.75) = 12.63...
  EXPECT_NEAR(run.LastAssignment("nav_f3")->utility, 100.0 - 12.0 / 0.95, 1e-9);
  robots["f3"]->ReportStatus("nav_f3", task_status_t::DONE, 0.0);
  ASSERT_TRUE(run.process().WaitExit(10.0));
  const nlohmann::json s = run.Finish();
  EXPECT_EQ(s["stopped_by"], "done");
  ASSERT_EQ(s["tasks"].size(), 4u);
  EXPECT_EQ(s["tasks"][3]["id"], "nav_f3/ims1");
  EXPECT_EQ(s["tasks"][3]["parent"], "nav_f3");
  EXPECT_EQ(s["tasks"][2]["preconditions"], nlohmann::json::array({"nav_f3/ims1"}));
  EXPECT_GE(s["tasks"][2]["ims_auctions"].get<int>(), 1);
}

struct BadFile {
  const char* name;
  const char* content;
  const char* where;    ///< expected ":LINE:" after the file name
  const char* problem;  ///< expected part of the message
};

class BadTaskFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadTaskFileTest, IsRejectedWithFileAndLine) {
  const BadFile& bad = GetParam();
  TempDir dir;
  const std::string path = dir.File(std::string(bad.name) + ".yaml", bad.content);
  Process p({IQ_AUCTIONEER, "--tasks", path, "--lcm", UniqueUrl()}, dir.File("out.txt"), dir.File("err.txt"));
  ASSERT_TRUE(p.WaitExit(10.0));
  EXPECT_EQ(p.exit_code(), 2);
  const std::string err = ReadFile(dir.File("err.txt"));
  EXPECT_NE(err.find(path + bad.where), std::string::npos) << err;
  EXPECT_NE(err.find(bad.problem), std::string::npos) << err;
}

INSTANTIATE_TEST_SUITE_P(
    Auctioneer, BadTaskFileTest,
    ::testing::Values(
        BadFile{"syntax", "tasks:\n  - id: t0\n    goal: [1, 2\n", ":4:", "YAML syntax"},
        BadFile{"no_reward", "tasks:\n  - id: t0\n    type: goto\n    ms_class: goto-global\n", ":2:",
                "key 'tasks[0].reward': missing"},
        BadFile{"negative", "tasks:\n  - id: t0\n    type: goto\n    ms_class: g\n    reward: -3\n", ":5:",
                "key 'tasks[0].reward': must be > 0 (got '-3')"},
        BadFile{"nan", "tasks:\n  - {id: t0, type: goto, ms_class: g, reward: .nan}\n", ":2:", "finite"},
        BadFile{"duplicate",
                "tasks:\n  - {id: t0, type: goto, ms_class: g, reward: 1}\n  - {id: t0, type: goto, ms_class: g, reward: 1}\n",
                ":3:", "duplicate task id 't0' (first at line 2)"},
        BadFile{"unknown_dep", "tasks:\n  - id: t0\n    type: goto\n    ms_class: g\n    reward: 1\n    dependencies: [t9]\n",
                ":6:", "unknown task 't9'"},
        BadFile{"cycle",
                "tasks:\n  - {id: a, type: goto, ms_class: g, reward: 1, dependencies: [b]}\n"
                "  - {id: b, type: goto, ms_class: g, reward: 1, dependencies: [a]}\n",
                ":3:", "dependency cycle"},
        BadFile{"unknown_key", "tasks:\n  - {id: t0, type: goto, ms_class: g, reward: 1, rewrd: 2}\n", ":2:",
                "unknown key 'rewrd' in task (allowed: id, type"},
        BadFile{"slash_id", "tasks:\n  - {id: a/b, type: goto, ms_class: g, reward: 1}\n", ":2:", "task id 'a/b'"},
        BadFile{"empty", "tasks: []\n", ":1:", "non-empty list"},
        BadFile{"bad_goal", "tasks:\n  - {id: t0, type: goto, ms_class: g, reward: 1, goal: [1]}\n", ":2:",
                "key 'tasks[0].goal': must be [x, y]"},
        BadFile{"top_unknown", "taks: []\ntasks:\n  - {id: t0, type: goto, ms_class: g, reward: 1}\n", ":1:",
                "unknown key 'taks' in the tasks file (allowed: tasks)"}),
    [](const ::testing::TestParamInfo<BadFile>& p) { return std::string(p.param.name); });

TEST(Auctioneer, MissingFileAndHelp) {
  TempDir dir;
  Process missing({IQ_AUCTIONEER, "--tasks", dir.path() + "/none.yaml"}, dir.File("o1"), dir.File("e1"));
  ASSERT_TRUE(missing.WaitExit(10.0));
  EXPECT_EQ(missing.exit_code(), 2);
  EXPECT_NE(ReadFile(dir.File("e1")).find("none.yaml: cannot open the file"), std::string::npos);
  Process help({IQ_AUCTIONEER, "--help"}, dir.File("o2"), dir.File("e2"));
  ASSERT_TRUE(help.WaitExit(10.0));
  EXPECT_EQ(help.exit_code(), 0);
  EXPECT_NE(ReadFile(dir.File("o2")).find("--tasks"), std::string::npos);
  Process bad_flag({IQ_AUCTIONEER, "--tasks", "x.yaml", "--method", "best"}, dir.File("o3"), dir.File("e3"));
  ASSERT_TRUE(bad_flag.WaitExit(10.0));
  EXPECT_EQ(bad_flag.exit_code(), 2);
}

}  // namespace
}  // namespace iq::auction::test
