// iq_lcm_attack: an attacker on a run's LCM port, for the test of authenticated messages
// (issue 15, item 3; docs/results/reliability.md "Authenticated messages").
//
// It (1) captures the run's own robot and auction traffic for --capture-s seconds into an LCM log
// (--capture-log) and replays that log into the live run, byte for byte: genuine envelopes with
// the right key, inside the time window, whose counters the receivers have already seen;
// (2) replays any older log given with --replay (outside the window); (3) forges coalition
// set-ups (request, accept, reject, release between the robots), task assignments (each task to
// each robot), task status (DONE, FAILED, RELEASED for each task and robot), announcements, bids
// and heartbeats, each sealed with a wrong key and each also sent bare, every --period-ms, until
// --duration; (4) with --replay-capture-again, replays the capture once more. On exit (also on SIGINT/SIGTERM) it writes what it sent as JSON to --summary.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "iq/agent/wire_codec.hpp"
#include "iq/net/auth.hpp"
#include "iq_lcm/bid_t.hpp"
#include "iq_lcm/channels.hpp"
#include "iq_lcm/task_announce_t.hpp"
#include "iq_lcm/task_assign_t.hpp"
#include "iq_lcm/task_status_t.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');)
    if (!x.empty()) out.push_back(x);
  return out;
}

template <typename T>
std::vector<uint8_t> Encode(const T& m) {
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

bool IsBusChannel(const std::string& c) { return c.rfind("IQ_", 0) == 0; }

struct Attacker {
  lcm::LCM* lcm{nullptr};
  iq::net::AuthKey wrong_key;
  std::map<std::string, int64_t> replayed, forged_sealed, forged_bare;
  uint64_t counter{0};

  void Raw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    lcm->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  }
  /// Sends one forgery twice: sealed with the wrong key as `sender`, and bare.
  void Forge(const std::string& channel, const std::string& sender, const std::vector<uint8_t>& payload) {
    const int64_t now_ns = iq::net::WallNs();
    counter = std::max(counter + 1, static_cast<uint64_t>(now_ns));
    Raw(channel, iq::net::Seal(wrong_key, channel, {sender, counter, now_ns / 1000}, payload.data(), payload.size()));
    ++forged_sealed[channel];
    Raw(channel, payload);
    ++forged_bare[channel];
  }
  int ReplayLog(const std::string& path, double rate_hz) {
    lcm::LogFile log(path, "r");
    if (!log.good()) return -1;
    int n = 0;
    const auto gap = std::chrono::duration<double>(1.0 / rate_hz);
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
      if (g_stop) break;
      if (!IsBusChannel(ev->channel)) continue;
      lcm->publish(ev->channel, ev->data, static_cast<unsigned>(ev->datalen));
      ++replayed[ev->channel];
      ++n;
      std::this_thread::sleep_for(gap);
    }
    return n;
  }
};

struct Capture {
  lcm::LogFile* log{nullptr};
  int64_t n{0};
  void On(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    if (!IsBusChannel(channel)) return;
    lcm::LogEvent ev{};
    ev.eventnum = n++;
    ev.timestamp = rb->recv_utime;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(rb->data_size);
    ev.data = rb->data;
    log->writeEvent(&ev);
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"iq_lcm_attack: replays captured robot and auction traffic into a live run and forges set-ups, "
               "task assignments, status, announcements, bids and heartbeats with a wrong key (and bare), for the "
               "test of authenticated messages. Exit codes: 0 ok, 2 bad input, 3 LCM failure."};
  std::string lcm_url, replay_log, capture_log, wrong_key_path, summary_path, robots_csv = "r1,r2", tasks_csv = "t_r2";
  double capture_s = 0, duration = 20, period_ms = 200, replay_rate = 500;
  app.add_option("--lcm-url", lcm_url, "the run's LCM URL")->required();
  app.add_option("--replay", replay_log, "an LCM log of an earlier run to replay (its IQ_* events)");
  app.add_option("--capture-s", capture_s, "capture the run's IQ_* traffic this long, then replay the capture")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--capture-log", capture_log, "with --capture-s: the LCM log the capture is written to")
      ->default_str("/tmp/iq_lcm_attack_capture.lcm");
  app.add_option("--wrong-key", wrong_key_path, "key file to forge with (default: a fresh random key)");
  app.add_option("--robots", robots_csv, "robot ids to impersonate, comma-separated")->capture_default_str();
  app.add_option("--tasks", tasks_csv, "task ids to forge assignments and status for, comma-separated")
      ->capture_default_str();
  app.add_option("--period-ms", period_ms, "a round of forgeries this often")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--replay-rate", replay_rate, "replayed messages per second")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--duration", duration, "seconds of forging (after the capture and replays)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--summary", summary_path, "write what was sent as JSON here (also printed)");
  bool replay_again = false;
  app.add_flag("--replay-capture-again", replay_again,
               "after the forgeries, replay the capture once more (older than a short time window by then)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (capture_log.empty()) capture_log = "/tmp/iq_lcm_attack_capture.lcm";
  const auto robots = Split(robots_csv), tasks = Split(tasks_csv);
  if (robots.size() < 2 || tasks.empty()) {
    std::cerr << "iq_lcm_attack: give at least two --robots and one of --tasks\n";
    return 2;
  }
  Attacker a;
  try {
    a.wrong_key = wrong_key_path.empty() ? iq::net::ParseAuthKey(iq::net::GenerateAuthKeyText(), "random key")
                                         : iq::net::LoadAuthKey(wrong_key_path);
  } catch (const std::exception& e) {
    std::cerr << "iq_lcm_attack: --wrong-key: " << e.what() << "\n";
    return 2;
  }
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    std::cerr << "iq_lcm_attack: cannot open LCM at " << lcm_url << "\n";
    return 3;
  }
  a.lcm = &lcm;
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  int64_t captured = 0;
  std::string status = "done";
  if (capture_s > 0) {
    {
      lcm::LogFile out(capture_log, "w");
      if (!out.good()) {
        std::cerr << "iq_lcm_attack: cannot write " << capture_log << "\n";
        return 2;
      }
      Capture cap{&out};
      auto* sub = lcm.subscribe(".*", &Capture::On, &cap);
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(capture_s);
      while (!g_stop && std::chrono::steady_clock::now() < end) lcm.handleTimeout(50);
      lcm.unsubscribe(sub);
      captured = cap.n;
    }
    std::cerr << "iq_lcm_attack: captured " << captured << " messages into " << capture_log << "; replaying\n";
    a.ReplayLog(capture_log, replay_rate);
  }
  if (!replay_log.empty()) {
    if (a.ReplayLog(replay_log, replay_rate) < 0) {
      std::cerr << "iq_lcm_attack: cannot read " << replay_log << "\n";
      return 2;
    }
  }
  // Forgeries: every --period-ms, one of each kind for each robot (pair) and task.
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
  int32_t round = 0;
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    ++round;
    const int64_t utime = iq::net::WallNs() / 1000;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string& r = robots[i];
      const std::string& other = robots[(i + 1) % robots.size()];
      for (auto kind : {iq::agent::SetupMessage::Kind::kRequest, iq::agent::SetupMessage::Kind::kAccept,
                        iq::agent::SetupMessage::Kind::kReject, iq::agent::SetupMessage::Kind::kRelease}) {
        iq::agent::SetupMessage m;
        m.utime_us = utime;
        m.sender = r;
        m.receiver = other;
        m.setup_id = round;
        m.kind = kind;
        m.task_id = tasks[round % tasks.size()];
        m.ms_name = "goto-global";
        a.Forge(iq::kSetupChannel, r, iq::agent::WireCodec::Encode(m).bytes);
      }
      iq::agent::HeartbeatMessage h;
      h.utime_us = utime;
      h.robot = r;
      h.state = "idle";
      h.x = 100;
      h.y = 100;
      a.Forge(iq::kHeartbeatChannel, r, iq::agent::WireCodec::Encode(h).bytes);
      for (const auto& t : tasks) {
        iq_lcm::task_status_t s{};
        s.utime = utime;
        s.task_id = t;
        s.robot = r;
        s.progress = 0;
        s.detail = "{}";
        for (int8_t st : {iq_lcm::task_status_t::DONE, iq_lcm::task_status_t::FAILED, iq_lcm::task_status_t::RELEASED}) {
          s.status = st;
          a.Forge(iq::kStatusChannel, r, Encode(s));
        }
        iq_lcm::bid_t b{};
        b.utime = utime;
        b.auction_id = round;
        b.task_id = t;
        b.robot = r;
        b.members = {r, other};
        b.num_members = 2;
        b.cost = 0.01;
        b.quality = 1.0;
        b.expected_cost = 0.01;
        b.reward = 100;
        a.Forge(iq::kBidChannel, r, Encode(b));
      }
    }
    for (const auto& t : tasks) {
      for (std::size_t i = 0; i < robots.size(); ++i) {
        iq_lcm::task_assign_t m{};
        m.utime = utime;
        m.auction_id = round;
        m.task_id = t;
        m.winner = robots[i];
        m.members = {robots[i], robots[(i + 1) % robots.size()]};
        m.num_members = 2;
        m.utility = 99;
        a.Forge(iq::kAssignChannel, "auctioneer", Encode(m));
      }
      iq_lcm::task_announce_t an{};
      an.utime = utime;
      an.auction_id = 1000 + round;
      an.task_id = t + "_forged";
      an.task_type = "goto";
      an.ms_class = "goto-global";
      an.reward = 1000;
      an.goal_x = 9;
      an.goal_y = 9;
      an.bid_deadline_s = 1;
      a.Forge(iq::kAnnounceChannel, "auctioneer", Encode(an));
    }
    lcm.handleTimeout(static_cast<int>(period_ms));  // also drains what we hear
  }
  if (replay_again && capture_s > 0 && !g_stop) a.ReplayLog(capture_log, replay_rate);
  if (g_stop) status = "signal";

  auto map_json = [](const std::map<std::string, int64_t>& m, int64_t* total) {
    std::string s = "{";
    for (const auto& [k, v] : m) {
      s += (s.size() > 1 ? ", " : "") + ("\"" + k + "\": ") + std::to_string(v);
      *total += v;
    }
    return s + "}";
  };
  int64_t n_replayed = 0, n_sealed = 0, n_bare = 0;
  const std::string rep = map_json(a.replayed, &n_replayed), sealed = map_json(a.forged_sealed, &n_sealed),
                    bare = map_json(a.forged_bare, &n_bare);
  std::ostringstream js;
  js << "{\"stopped_by\": \"" << status << "\", \"captured\": " << captured << ", \"rounds\": " << round
     << ", \"replayed\": " << n_replayed << ", \"replayed_by_channel\": " << rep
     << ", \"forged_wrong_key\": " << n_sealed << ", \"forged_wrong_key_by_channel\": " << sealed
     << ", \"forged_bare\": " << n_bare << ", \"forged_bare_by_channel\": " << bare
     << ", \"total\": " << n_replayed + n_sealed + n_bare << "}";
  std::cout << js.str() << std::endl;
  if (!summary_path.empty()) {
    std::ofstream out(summary_path);
    out << js.str() << "\n";
    if (!out) {
      std::cerr << "iq_lcm_attack: cannot write " << summary_path << "\n";
      return 2;
    }
  }
  return 0;
}
