// The auctioneer's journal (issue 15, item 4), in simulated time, without sockets:
//  - the file format: CRC-32, framing, a torn tail cut at every byte of the last record, a bad
//    CRC, garbage, a record with a bad length; each reported with its record number and offset;
//  - replay: the state rebuilt from the first k records equals the state right after record k
//    was written, for every k of a run with announcements, bids, information task requests, an
//    IMS plan, a dependency, a failure and assign re-sends;
//  - resume: the auctioneer is "killed" after every record k of that run (before its messages
//    went out, after, or while writing record k: a torn tail), stays down while the robots go on
//    (what they send to it is lost), and restarts from the journal file. Every task is done,
//    none is executed twice or by two robots at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "auction_test_helpers.hpp"
#include "iq/auction/auctioneer.hpp"
#include "iq/auction/journal.hpp"

namespace iq::auction {
namespace {

using nlohmann::json;
using test::TempDir;

std::string Slurp(const std::string& p) { return test::ReadFile(p); }
void Write(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary | std::ios::trunc) << s; }

TEST(Journal, Crc32OfTheCheckString) {
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(Crc32("", 0), 0u);
}

TEST(Journal, FramesRoundTripAndAMissingFileIsNoError) {
  TempDir dir;
  const std::string p = dir.File("j");
  EXPECT_FALSE(ReadJournal(p).exists);
  {
    JournalWriter w(p, std::nullopt, false);
    for (int i = 0; i < 5; ++i) w.Append({{"k", "x"}, {"i", i}, {"text", "a \"quoted\"\nline"}});
    EXPECT_EQ(w.appended(), 5);
  }
  const JournalRead r = ReadJournal(p);
  EXPECT_TRUE(r.exists);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_EQ(r.records.size(), 5u);
  EXPECT_EQ(r.records[3]["i"], 3);
  EXPECT_EQ(r.records[3]["text"], "a \"quoted\"\nline");
  EXPECT_EQ(r.good_bytes, r.file_bytes);
  EXPECT_THROW(FrameRecord(json::array()), std::invalid_argument);
  Write(p, "");
  const JournalRead e = ReadJournal(p);
  EXPECT_TRUE(e.exists);
  EXPECT_TRUE(e.records.empty());
  EXPECT_TRUE(e.problem.empty());
}

TEST(Journal, ATornTailCutAtEveryByteIsReportedAndDropped) {
  std::string good;
  for (int i = 0; i < 3; ++i) good += FrameRecord({{"k", "x"}, {"i", i}});
  const std::string last = FrameRecord({{"k", "x"}, {"i", 3}, {"pad", "0123456789"}});
  TempDir dir;
  const std::string p = dir.File("j");
  for (std::size_t cut = 1; cut < last.size(); ++cut) {
    Write(p, good + last.substr(0, cut));
    const JournalRead r = ReadJournal(p);
    ASSERT_EQ(r.records.size(), 3u) << "cut " << cut;
    EXPECT_EQ(r.good_bytes, good.size());
    EXPECT_EQ(r.bad_record, 4u);
    EXPECT_NE(r.problem.find("record 4 at byte " + std::to_string(good.size())), std::string::npos) << r.problem;
    // The last byte missing is the newline: that is a torn record too (length matches, no end).
    EXPECT_TRUE(r.problem.find("torn") != std::string::npos || r.problem.find("garbage") != std::string::npos)
        << "cut " << cut << ": " << r.problem;
  }
  // A writer that truncates to the good bytes continues a clean file.
  {
    JournalWriter w(p, ReadJournal(p).good_bytes, false);
    w.Append({{"k", "x"}, {"i", 99}});
  }
  const JournalRead r = ReadJournal(p);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_EQ(r.records.size(), 4u);
  EXPECT_EQ(r.records[3]["i"], 99);
}

TEST(Journal, BadCrcGarbageAndBadLengthStopAtTheRecordBefore) {
  std::vector<std::string> lines;
  for (int i = 0; i < 4; ++i) lines.push_back(FrameRecord({{"k", "x"}, {"i", i}, {"v", "abcdef"}}));
  const auto join = [&](std::size_t upto) {
    std::string s;
    for (std::size_t i = 0; i < upto; ++i) s += lines[i];
    return s;
  };
  TempDir dir;
  const std::string p = dir.File("j");
  {  // a flipped bit in record 3's JSON
    std::string bad = lines[2];
    bad[bad.size() - 4] ^= 0x01;
    Write(p, join(2) + bad + lines[3]);
    const JournalRead r = ReadJournal(p);
    EXPECT_EQ(r.records.size(), 2u);
    EXPECT_NE(r.problem.find("record 3 at byte " + std::to_string(join(2).size()) + ": bad CRC"), std::string::npos)
        << r.problem;
    EXPECT_NE(r.problem.find(std::to_string(bad.size() + lines[3].size()) + " bytes from there dropped"),
              std::string::npos)
        << r.problem;
  }
  {  // garbage appended, and garbage first
    Write(p, join(4) + "\x01\x02 not a record\n");
    JournalRead r = ReadJournal(p);
    EXPECT_EQ(r.records.size(), 4u);
    EXPECT_NE(r.problem.find("record 5 at byte " + std::to_string(join(4).size()) + ": garbage"), std::string::npos)
        << r.problem;
    Write(p, "garbage, no journal at all\n" + join(4));
    r = ReadJournal(p);
    EXPECT_EQ(r.records.size(), 0u);
    EXPECT_EQ(r.bad_record, 1u);
    EXPECT_NE(r.problem.find("record 1 at byte 0: garbage"), std::string::npos) << r.problem;
  }
  {  // a length that does not end at a newline
    std::string bad = lines[1];
    bad[10] = bad[10] == '0' ? '1' : '0';  // the length's last hex digit
    Write(p, join(1) + bad + lines[2]);
    const JournalRead r = ReadJournal(p);
    EXPECT_EQ(r.records.size(), 1u);
    EXPECT_EQ(r.bad_record, 2u);
    EXPECT_FALSE(r.problem.empty());
  }
}

// --- a scripted team in simulated time ---------------------------------------------------------

std::vector<TaskSpec> Tasks() {
  std::vector<TaskSpec> v;
  const auto add = [&](const std::string& id, std::vector<std::string> deps = {}) {
    TaskSpec t;
    t.id = id;
    t.type = "goto";
    t.ms_class = "goto-global";
    t.reward = 100.0;
    t.ims_reward = 40.0;
    t.dependencies = std::move(deps);
    v.push_back(t);
  };
  add("a");
  add("b", {"a"});  // after a is done
  add("c");         // its first execution fails
  add("x");         // no coalition until an IMS task (r2 finds r1) is done
  return v;
}

AuctioneerOptions Options() {
  AuctioneerOptions o;
  o.bid_time_s = 1.0;
  o.retry_s = 1.0;
  o.ims_after_s = 2.0;
  o.assign_resend_s = 1.0;
  o.max_assign_resends = 3;
  return o;
}

/// Everything but the counters of messages received and dropped (dropped messages are not
/// journaled) and the clock: the auctioneer's state as its summary shows it.
json State(const Auctioneer& a) {
  json s = a.Summary(0.0);
  s.erase("messages");
  s.erase("elapsed_s");
  return s;
}

std::string Outcomes(const Auctioneer& a) {
  std::string s;
  const nlohmann::json sum = a.Summary(0.0);
  for (const auto& t : sum["tasks"]) {
    s += t["id"].get<std::string>() + ":" + t["outcome"].get<std::string>() + " ";
    for (const auto& e : t["history"]) s += e["event"].get<std::string>() + "@" + std::to_string(e["t"].get<double>()) + " ";
    s += "\n";
  }
  return s;
}

/// Thrown by the sink to "kill" the auctioneer at a chosen record.
struct Killed {};

/// Four robots and a network with delays, driven by an event queue in simulated time; the
/// auctioneer can be killed and restarted. Robots behave as TaskBidder and AuctionSession do:
/// bid for announced tasks while free, ignore an assignment they already took, and report the end
/// of a task again when an assignment of a task they finished comes again (a restarted
/// auctioneer sends every open assignment once).
class Team : public AuctionOutput {
 public:
  struct Robot {
    std::string id;
    std::string busy;                  // task it executes or helps with
    std::set<std::pair<std::string, int>> taken;  // (task, auction) it executed
    std::map<std::pair<std::string, int>, iq_lcm::task_status_t> ended;
  };

  explicit Team(std::function<JournalSink*()> journal) : journal_(std::move(journal)) {
    for (const char* r : {"r1", "r2", "r3", "r4"}) robots_.push_back({r, "", {}, {}});
  }

  void Start() {
    auctioneer_ = std::make_unique<Auctioneer>(Tasks(), Options(), *this, 0.0);
    auctioneer_->AttachJournal(journal_(), now_);
  }
  /// The process dies: its memory goes; what robots send meanwhile is lost.
  void Kill() { auctioneer_.reset(); }
  /// A new process: reads `path`, replays, attaches the journal (a resume).
  JournalRead Restart(const std::string& path, std::unique_ptr<JournalWriter>& writer) {
    JournalRead r = ReadJournal(path);
    auctioneer_ = std::make_unique<Auctioneer>(Tasks(), Options(), *this, 12345.0 /* replaced by the header */);
    const auto rep = auctioneer_->Replay(r.records);
    EXPECT_EQ(rep.mismatches, 0) << rep.first_mismatch;
    writer = std::make_unique<JournalWriter>(path, r.problem.empty() ? std::nullopt : std::optional<std::uint64_t>(r.good_bytes),
                                             false);
    auctioneer_->AttachJournal(writer.get(), now_, r.problem);
    return r;
  }

  /// Runs until `until`, every task done, or `stop()` holds after an event (a kill point).
  void Run(double until, const std::function<bool()>& stop = [] { return false; }) {
    while (now_ < until) {
      if (auctioneer_ && auctioneer_->Finished()) return;
      double next = events_.empty() ? until : events_.begin()->first;
      if (auctioneer_) next = std::min(next, auctioneer_->NextEventTime());
      next = std::min(next, until);
      now_ = std::max(now_, next);
      if (auctioneer_ && auctioneer_->NextEventTime() <= now_) {
        if (!Guard([&] { auctioneer_->Step(now_); })) return;
        if (stop()) return;
      }
      while (!events_.empty() && events_.begin()->first <= now_) {
        auto f = std::move(events_.begin()->second);
        events_.erase(events_.begin());
        if (!Guard(f)) return;
        if (stop()) return;
      }
    }
  }

  double now() const { return now_; }
  Auctioneer* auctioneer() { return auctioneer_.get(); }
  int lost() const { return lost_; }
  const std::vector<std::string>& violations() const { return violations_; }
  int executions(const std::string& task) const { return executions_.count(task) ? executions_.at(task) : 0; }
  int dones(const std::string& task) const { return dones_.count(task) ? dones_.at(task) : 0; }
  bool killed() const { return killed_; }
  void clear_killed() { killed_ = false; }

  // AuctionOutput: the auctioneer's messages reach every robot 50 ms later.
  void Announce(const iq_lcm::task_announce_t& m) override { At(now_ + 0.05, [this, m] { OnAnnounce(m); }); }
  void Assign(const iq_lcm::task_assign_t& m) override { At(now_ + 0.05, [this, m] { OnAssign(m); }); }
  void Plan(const iq_lcm::ims_plan_t&) override {}

 private:
  /// Runs `f`; a Killed thrown by the journal sink kills the auctioneer (false).
  bool Guard(const std::function<void()>& f) {
    try {
      f();
      return true;
    } catch (const Killed&) {
      killed_ = true;
      Kill();
      return false;
    }
  }
  void At(double t, std::function<void()> f) { events_.emplace(t, std::move(f)); }
  Robot* Find(const std::string& id) {
    for (auto& r : robots_)
      if (r.id == id) return &r;
    return nullptr;
  }
  /// To the auctioneer, 50 ms later; lost while it is down.
  void SendBid(iq_lcm::bid_t b) {
    b.utime = static_cast<std::int64_t>(now_ * 1e6);
    FixCounts(b);
    At(now_ + 0.05, [this, b] {
      if (auctioneer_) auctioneer_->OnBid(b, now_);
      else ++lost_;
    });
  }
  void SendStatus(iq_lcm::task_status_t s) {
    s.utime = static_cast<std::int64_t>(now_ * 1e6);
    s.progress = 0.0;
    At(now_ + 0.05, [this, s] {
      if (auctioneer_) auctioneer_->OnStatus(s, now_);
      else ++lost_;
    });
  }

  void OnAnnounce(const iq_lcm::task_announce_t& m) {
    if (m.ims) {  // IMS Auction for x: r1 needs F_R(r1, r2), which r2 or r3 can make available
      if (m.task_id != "x") return;
      iq_lcm::bid_t b{};
      b.auction_id = m.auction_id;
      b.task_id = m.task_id;
      b.robot = "r1";
      b.reward = m.reward;
      b.missing = {"find-entity:F_R(r1,r2)"};
      b.cost = b.quality = b.expected_cost = 0.0;
      SendBid(b);
      return;
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      if (!r.busy.empty()) continue;
      const bool ims_task = !m.parent_task_id.empty();
      if (ims_task && r.id != "r2" && r.id != "r3") continue;
      if (m.task_id == "x" && !x_possible_) continue;  // no executable coalition yet
      iq_lcm::bid_t b{};
      b.auction_id = m.auction_id;
      b.task_id = m.task_id;
      b.robot = r.id;
      b.members = {r.id};
      if (m.task_id == "a" && r.id == "r1") b.members.push_back("r4");
      b.cost = (ims_task ? 2.0 : 10.0) + 3.0 * static_cast<double>(i) + static_cast<double>(m.task_id.size() + m.task_id[0] % 5);
      b.quality = 1.0;
      b.expected_cost = b.cost;
      b.reward = m.reward;
      SendBid(b);
    }
  }

  void OnAssign(const iq_lcm::task_assign_t& m) {
    if (m.winner.empty()) return;
    Robot& w = *Find(m.winner);
    const auto key = std::make_pair(m.task_id, m.auction_id);
    if (const auto it = w.ended.find(key); it != w.ended.end()) {
      SendStatus(it->second);  // it finished this one: the auctioneer did not hear it
      return;
    }
    if (w.taken.count(key)) return;  // a re-send of what it executes
    if (!w.busy.empty()) {
      violations_.push_back(w.id + " assigned " + m.task_id + " while busy with " + w.busy);
      return;
    }
    w.taken.insert(key);
    for (const auto& id : m.members) {
      Robot& r = *Find(id);
      if (!r.busy.empty() && r.busy != m.task_id)
        violations_.push_back(id + " in " + m.task_id + " while busy with " + r.busy);
      r.busy = m.task_id;
    }
    if (++running_[m.task_id] > 1) violations_.push_back(m.task_id + " executed twice at once");
    ++executions_[m.task_id];
    iq_lcm::task_status_t s{};
    s.task_id = m.task_id;
    s.robot = w.id;
    s.status = iq_lcm::task_status_t::STARTED;
    if (m.task_id != "b") SendStatus(s);  // b's STARTED is "lost": the auctioneer re-sends b's assignment
    const std::vector<std::string> members = m.members;
    At(now_ + 3.0, [this, key, members, robot = w.id] {
      iq_lcm::task_status_t e{};
      e.task_id = key.first;
      e.robot = robot;
      const bool fail = key.first == "c" && !c_failed_;
      c_failed_ = c_failed_ || fail;
      e.status = fail ? iq_lcm::task_status_t::FAILED : iq_lcm::task_status_t::DONE;
      e.detail = fail ? "scripted failure" : "at goal";
      if (!fail) ++dones_[key.first];
      if (key.first.rfind("x/ims", 0) == 0 && !fail) x_possible_ = true;
      --running_[key.first];
      for (const auto& id : members) Find(id)->busy.clear();
      Find(robot)->ended[key] = e;
      SendStatus(e);
    });
  }

  std::function<JournalSink*()> journal_;
  std::unique_ptr<Auctioneer> auctioneer_;
  std::vector<Robot> robots_;
  std::multimap<double, std::function<void()>> events_;
  double now_{0.0};
  int lost_{0};
  bool x_possible_{false};
  bool c_failed_{false};
  bool killed_{false};
  std::map<std::string, int> running_, executions_, dones_;
  std::vector<std::string> violations_;
};

/// Keeps the records in memory and the auctioneer's state right after each.
struct SnapshotSink : JournalSink {
  Team* team{nullptr};
  std::vector<json> records, states;
  void Append(const json& r) override {
    records.push_back(r);
    states.push_back(State(*team->auctioneer()));
  }
};

TEST(AuctioneerJournal, TheScriptedRunDoesEverythingOnce) {
  SnapshotSink sink;
  Team team([&] { return &sink; });
  sink.team = &team;
  team.Start();
  team.Run(200.0);
  ASSERT_TRUE(team.auctioneer()->AllDone()) << team.auctioneer()->Summary(0)["messages"].dump();
  EXPECT_TRUE(team.violations().empty()) << team.violations().front();
  for (const char* t : {"a", "b", "c", "x"}) EXPECT_EQ(team.dones(t), 1) << t;
  EXPECT_EQ(team.executions("c"), 2);  // failed once
  std::set<std::string> kinds, changes;
  for (const auto& r : sink.records) {
    kinds.insert(r["k"].get<std::string>());
    if (r.contains("changes"))
      for (const auto& c : r["changes"]) changes.insert(c.get<std::string>());
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"header", "step", "bid", "status"}));
  EXPECT_EQ(changes, (std::set<std::string>{"announce", "close-round", "resend"}));
  const json s = State(*team.auctioneer());
  EXPECT_FALSE(s["ims_plans"].empty()) << "the run has no IMS plan";
  EXPECT_GT(sink.records.size(), 30u);
}

TEST(AuctioneerJournal, ReplayOfTheFirstKRecordsIsTheStateAfterRecordK) {
  SnapshotSink sink;
  Team team([&] { return &sink; });
  sink.team = &team;
  team.Start();
  team.Run(200.0);
  ASSERT_TRUE(team.auctioneer()->AllDone());
  Team sink_for_replay([] { return nullptr; });  // an output nobody reads
  for (std::size_t k = 1; k <= sink.records.size(); ++k) {
    Auctioneer fresh(Tasks(), Options(), sink_for_replay, 777.0);
    const std::vector<json> prefix(sink.records.begin(), sink.records.begin() + static_cast<long>(k));
    const auto rep = fresh.Replay(prefix);
    EXPECT_EQ(rep.records, static_cast<int>(k));
    EXPECT_EQ(rep.mismatches, 0) << rep.first_mismatch;
    const json got = State(fresh), want = sink.states[k - 1];
    ASSERT_EQ(got, want) << "after record " << k << " (" << sink.records[k - 1].dump() << ")\n"
                         << json::diff(want, got).dump(1);
  }
}

TEST(AuctioneerJournal, AJournalOfOtherTasksOrOptionsIsRefused) {
  SnapshotSink sink;
  Team team([&] { return &sink; });
  sink.team = &team;
  team.Start();
  team.Run(5.0);
  Team out([] { return nullptr; });
  auto tasks = Tasks();
  tasks.pop_back();
  Auctioneer other_tasks(tasks, Options(), out, 0.0);
  try {
    other_tasks.Replay(sink.records);
    ADD_FAILURE() << "replayed a journal of other tasks";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("journal record 1: written for the tasks"), std::string::npos) << e.what();
  }
  auto o = Options();
  o.bid_time_s = 2.0;
  Auctioneer other_options(Tasks(), o, out, 0.0);
  EXPECT_THROW(other_options.Replay(sink.records), std::runtime_error);
  std::vector<json> headless(sink.records.begin() + 1, sink.records.end());
  Auctioneer no_header(Tasks(), Options(), out, 0.0);
  EXPECT_THROW(no_header.Replay(headless), std::runtime_error);
  Auctioneer used(Tasks(), Options(), out, 0.0);
  used.Step(0.0);
  EXPECT_THROW(used.Replay(sink.records), std::logic_error);
}

/// The file sink of a run that is killed at record `kill_at`: before that record's messages go
/// out (mode 0), right after them (mode 1), or in the middle of writing it (mode 2: a torn tail).
struct KillingSink : JournalSink {
  std::unique_ptr<JournalWriter>* writer{nullptr};
  std::string path;
  int kill_at{0}, mode{0}, count{0};
  bool armed{true};
  Team* team{nullptr};
  void Append(const json& r) override {
    ++count;
    if (armed && count == kill_at && mode == 2) {
      armed = false;
      const std::string line = FrameRecord(r);
      std::ofstream(path, std::ios::binary | std::ios::app) << line.substr(0, line.size() / 2);
      throw Killed{};
    }
    (*writer)->Append(r);
    if (armed && count == kill_at) {
      armed = false;
      if (mode == 0) throw Killed{};
      kill_now = true;  // after the call that wrote it returns
    }
  }
  bool kill_now{false};
};

TEST(AuctioneerJournal, KilledAfterEveryRecordAndRestartedNothingIsLostOrDoneTwice) {
  // The records of an uninterrupted run: the kill points.
  SnapshotSink ref;
  Team ref_team([&] { return &ref; });
  ref.team = &ref_team;
  ref_team.Start();
  ref_team.Run(200.0);
  ASSERT_TRUE(ref_team.auctioneer()->AllDone());
  const int n = static_cast<int>(ref.records.size());
  int torn_reported = 0, resumed = 0;
  for (int k = 2; k <= n; ++k) {
    const int mode = k % 3;
    TempDir dir;
    const std::string path = dir.File("auction.journal");
    std::unique_ptr<JournalWriter> writer = std::make_unique<JournalWriter>(path, std::nullopt, false);
    KillingSink sink;
    sink.writer = &writer;
    sink.path = path;
    sink.kill_at = k;
    sink.mode = mode;
    Team team([&]() -> JournalSink* { return &sink; });
    sink.team = &team;
    team.Start();
    team.Run(200.0, [&] {
      if (sink.kill_now) {
        sink.kill_now = false;
        team.Kill();
        return true;
      }
      return team.killed();
    });
    if (!team.killed() && !team.auctioneer()) {
      // killed by the stop hook (mode 1)
    }
    const bool was_killed = team.auctioneer() == nullptr;
    ASSERT_TRUE(was_killed || k > n) << "k=" << k << ": never killed";
    // Down for 2.5 s: robots go on executing, what they send is lost.
    team.Run(team.now() + 2.5);
    std::unique_ptr<JournalWriter> writer2;
    const JournalRead read = team.Restart(path, writer2);
    ++resumed;
    if (mode == 2) {
      EXPECT_EQ(static_cast<int>(read.records.size()), k - 1) << "k=" << k;
      EXPECT_NE(read.problem.find("record " + std::to_string(k) + " at byte"), std::string::npos)
          << "k=" << k << ": " << read.problem;
      torn_reported += !read.problem.empty();
    } else {
      EXPECT_TRUE(read.problem.empty()) << "k=" << k << ": " << read.problem;
      EXPECT_EQ(static_cast<int>(read.records.size()), k) << "k=" << k;
    }
    EXPECT_EQ(team.auctioneer()->restarts(), 1);
    team.Run(400.0);
    ASSERT_TRUE(team.auctioneer()->AllDone()) << "k=" << k << " mode " << mode << ": " << Outcomes(*team.auctioneer());
    EXPECT_TRUE(team.violations().empty()) << "k=" << k << ": " << team.violations().front();
    for (const char* t : {"a", "b", "c", "x"}) EXPECT_EQ(team.dones(t), 1) << "k=" << k << " task " << t;
    EXPECT_EQ(team.executions("c"), 2) << "k=" << k;
    // The journal of the whole run (both processes) reads back clean and replays to the end state.
    const JournalRead all = ReadJournal(path);
    EXPECT_TRUE(all.problem.empty()) << "k=" << k << ": " << all.problem;
    Team out([] { return nullptr; });
    Auctioneer replayed(Tasks(), Options(), out, 0.0);
    const auto rep = replayed.Replay(all.records);
    EXPECT_EQ(rep.mismatches, 0) << "k=" << k << ": " << rep.first_mismatch;
    EXPECT_EQ(State(replayed), State(*team.auctioneer())) << "k=" << k;
    if (HasFatalFailure() || HasFailure()) break;
  }
  EXPECT_EQ(resumed, n - 1);
  EXPECT_GT(torn_reported, 0);
}


// --- a robot restarted (issue 15, item 5): its incarnation on IQ_HEARTBEAT ----------------------

struct RecordingOutput : AuctionOutput {
  std::vector<iq_lcm::task_announce_t> announces;
  std::vector<iq_lcm::task_assign_t> assigns;
  void Announce(const iq_lcm::task_announce_t& m) override { announces.push_back(m); }
  void Assign(const iq_lcm::task_assign_t& m) override { assigns.push_back(m); }
  void Plan(const iq_lcm::ims_plan_t&) override {}
};

struct RecordsSink : JournalSink {
  std::vector<json> records;
  void Append(const json& r) override { records.push_back(r); }
};

iq_lcm::heartbeat_t Beat(const std::string& robot, std::int64_t incarnation) {
  iq_lcm::heartbeat_t h{};
  h.robot = robot;
  h.incarnation = incarnation;
  return h;
}

iq_lcm::bid_t CoalitionBid(const iq_lcm::task_announce_t& a, const std::string& leader, std::vector<std::string> members) {
  iq_lcm::bid_t b{};
  b.auction_id = a.auction_id;
  b.task_id = a.task_id;
  b.robot = leader;
  b.members = std::move(members);
  b.cost = b.expected_cost = 10.0;
  b.quality = 1.0;
  b.reward = a.reward;
  FixCounts(b);
  return b;
}

iq_lcm::task_status_t Status(const std::string& task, const std::string& robot, std::int8_t status) {
  iq_lcm::task_status_t s{};
  s.task_id = task;
  s.robot = robot;
  s.status = status;
  return s;
}

// The winner of a task restarts (kill -9, started again): its new run knows nothing of the task
// and would never end it. The auctioneer hears the new incarnation, takes the task back (an
// assignment of the old auction with no winner frees the members) and announces it again; it is
// won again and done. A restarted member is sent the assignment again; a repeated or a smaller
// incarnation changes nothing. The journal replays it all.
TEST(AuctioneerRobotRestart, AWinnersTaskIsTakenBackAndAnnouncedAgainAMembersIsSentAgain) {
  std::vector<TaskSpec> tasks(1);
  tasks[0].id = "a";
  tasks[0].type = "goto";
  tasks[0].ms_class = "goto-global";
  tasks[0].reward = 100.0;
  RecordingOutput out;
  RecordsSink sink;
  Auctioneer a(tasks, Options(), out, 0.0);
  a.AttachJournal(&sink, 0.0);
  a.Step(0.0);
  ASSERT_EQ(out.announces.size(), 1u);
  const int first_auction = out.announces[0].auction_id;
  a.OnBid(CoalitionBid(out.announces[0], "r1", {"r1", "r4"}), 0.2);
  a.Step(1.0);
  ASSERT_EQ(out.assigns.size(), 1u);
  EXPECT_EQ(out.assigns[0].winner, "r1");
  a.OnStatus(Status("a", "r1", iq_lcm::task_status_t::STARTED), 1.1);
  // First heartbeats: recorded, nothing sent.
  a.OnHeartbeat(Beat("r1", 100), 1.2);
  a.OnHeartbeat(Beat("r4", 200), 1.2);
  const std::size_t records = sink.records.size();
  a.OnHeartbeat(Beat("r1", 100), 1.7);  // the same run
  a.OnHeartbeat(Beat("r1", 90), 1.7);   // a stale beat of an older run
  a.OnHeartbeat(Beat("r1", 0), 1.7);    // no incarnation announced
  EXPECT_EQ(sink.records.size(), records);
  EXPECT_EQ(out.assigns.size(), 1u);
  // The member r4 restarts: the assignment goes out again, the task stays r1's.
  a.OnHeartbeat(Beat("r4", 201), 2.0);
  ASSERT_EQ(out.assigns.size(), 2u);
  EXPECT_EQ(out.assigns[1].winner, "r1");
  EXPECT_EQ(out.assigns[1].members, (std::vector<std::string>{"r1", "r4"}));
  a.Step(2.5);
  EXPECT_EQ(out.announces.size(), 1u);
  // The winner r1 restarts: taken back, announced again at the next step.
  a.OnHeartbeat(Beat("r1", 101), 3.0);
  ASSERT_EQ(out.assigns.size(), 3u);
  EXPECT_EQ(out.assigns[2].winner, "");
  EXPECT_EQ(out.assigns[2].auction_id, first_auction);
  EXPECT_TRUE(out.assigns[2].members.empty());
  // The dead run's status is not the winner's any more.
  a.OnStatus(Status("a", "r1", iq_lcm::task_status_t::DONE), 3.05);
  EXPECT_FALSE(a.AllDone());
  a.Step(3.1);
  ASSERT_EQ(out.announces.size(), 2u);
  EXPECT_NE(out.announces[1].auction_id, first_auction);
  a.OnBid(CoalitionBid(out.announces[1], "r1", {"r1", "r4"}), 3.3);
  a.Step(4.1);
  ASSERT_EQ(out.assigns.size(), 4u);
  EXPECT_EQ(out.assigns[3].winner, "r1");
  EXPECT_EQ(out.assigns[3].auction_id, out.announces[1].auction_id);
  a.OnStatus(Status("a", "r1", iq_lcm::task_status_t::DONE), 6.0);
  EXPECT_TRUE(a.AllDone());
  const json s = a.Summary(6.0);
  EXPECT_EQ(s["robot_restarts"]["winners"], 1);
  EXPECT_EQ(s["robot_restarts"]["members"], 1);
  std::vector<std::string> events;
  for (const auto& e : s["tasks"][0]["history"]) events.push_back(e["event"].get<std::string>());
  EXPECT_NE(std::find(events.begin(), events.end(), "winner-restarted"), events.end());
  EXPECT_NE(std::find(events.begin(), events.end(), "member-restarted"), events.end());
  // A restarted auctioneer replays the heartbeat records to the same state.
  RecordingOutput nobody;
  Auctioneer fresh(tasks, Options(), nobody, 5.0);
  const auto rep = fresh.Replay(sink.records);
  EXPECT_EQ(rep.mismatches, 0) << rep.first_mismatch;
  EXPECT_EQ(State(fresh), State(a));
}

// A member's AuctionClient: its task's auction announced with no winner (the auctioneer took the
// task back from its restarted winner) frees it; another auction's "nobody won" does not.
TEST(AuctioneerRobotRestart, AMemberIsFreedByItsAuctionWithNoWinner) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sent;
  AuctionClient::Options o;
  o.robot_id = "r4";
  o.publish = [&](const std::string& ch, const std::vector<std::uint8_t>& b) { sent.emplace_back(ch, b); };
  AuctionClient client("", o);
  const auto deliver = [&](const iq_lcm::task_assign_t& m) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    client.Deliver(kAssignChannel, bytes.data(), bytes.size());
  };
  iq_lcm::task_assign_t m{};
  m.auction_id = 3;
  m.task_id = "a";
  m.winner = "r1";
  m.members = {"r1", "r4"};
  m.num_members = 2;
  m.utility = 90.0;
  deliver(m);
  ASSERT_TRUE(client.busy());
  iq_lcm::task_assign_t none = m;
  none.winner = "";
  none.members.clear();
  none.num_members = 0;
  none.utility = 0.0;
  none.auction_id = 2;  // an older auction of the task
  deliver(none);
  EXPECT_TRUE(client.busy());
  none.auction_id = 3;
  none.task_id = "b";  // another task
  deliver(none);
  EXPECT_TRUE(client.busy());
  none.task_id = "a";
  deliver(none);
  EXPECT_FALSE(client.busy());
}

}  // namespace
}  // namespace iq::auction
