/// @file
/// `auctioneer`: the auctioneer process of Zhang 2012, Algorithm 11, over LCM. Reads a tasks
/// file, announces tasks, collects bids, allocates with iq_alloc, assigns winners, tracks status,
/// runs the IMS phase (Sec. 6.1.2), and on exit prints (and optionally writes) a JSON summary.

#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <memory>
#include <optional>

#include "iq/auction/auctioneer.hpp"
#include "iq/auction/journal.hpp"
#include "iq/auction/protocol.hpp"
#include "iq/auction/task_file.hpp"
#include "iq/net/auth.hpp"
#include "iq/net/faults.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Publishes the auctioneer's messages on their LCM channels.
class LcmOutput : public iq::auction::AuctionOutput {
 public:
  LcmOutput(lcm::LCM& lcm, iq::net::Authenticator& auth) : lcm_(lcm), auth_(auth) {}
  void Announce(const iq_lcm::task_announce_t& m) override { Publish(iq::auction::kAnnounceChannel, m); }
  void Assign(const iq_lcm::task_assign_t& m) override { Publish(iq::auction::kAssignChannel, m); }
  void Plan(const iq_lcm::ims_plan_t& m) override { Publish(iq::auction::kImsPlanChannel, m); }
  std::int64_t sent() const { return sent_; }

 private:
  template <typename T>
  void Publish(const char* channel, const T& m) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    if (auth_.keyed()) bytes = auth_.Wrap(channel, bytes.data(), bytes.size());
    if (lcm_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size())) != 0)
      spdlog::error("LCM publish on {} failed", channel);
    ++sent_;
  }
  lcm::LCM& lcm_;
  iq::net::Authenticator& auth_;
  std::int64_t sent_{0};
};

/// Feeds raw IQ_BID, IQ_TASK_STATUS and IQ_HEARTBEAT payloads to the auctioneer, through the injected message
/// faults when there are any (--net-*), then the authentication (--auth-key).
struct Inbox {
  iq::auction::Auctioneer* auctioneer{nullptr};
  iq::net::Authenticator* auth{nullptr};
  std::unique_ptr<iq::net::FaultyLink> link;
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (link) {
      link->Arrive(channel, static_cast<const std::uint8_t*>(rbuf->data), rbuf->data_size, Now());
      return;
    }
    Dispatch(channel, rbuf->data, rbuf->data_size);
  }
  void Dispatch(const std::string& channel, const void* raw, std::size_t raw_size) {
    if (channel != iq::auction::kBidChannel && channel != iq::auction::kStatusChannel &&
        channel != iq::auction::kHeartbeatChannel)
      return;
    const iq::net::Opened o = auth->Unwrap(channel, raw, raw_size);
    if (!o.ok) {
      spdlog::debug("dropped a message on {}: {}", channel, o.reason);
      return;
    }
    const void* data = o.payload;
    const std::size_t size = o.size;
    if (channel == iq::auction::kBidChannel) auctioneer->HandleBid(data, size, Now());
    else if (channel == iq::auction::kStatusChannel) auctioneer->HandleStatus(data, size, Now());
    else auctioneer->HandleHeartbeat(data, size, Now());  // a robot's restart (its incarnation)
  }
  void DeliverDue() {
    if (!link) return;
    for (const auto& d : link->TakeDue(Now())) Dispatch(d.channel, d.bytes.data(), d.bytes.size());
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Auctioneer (Zhang 2012, Alg. 11): announces the tasks of TASKS.yaml over LCM (Easy Auction), "
      "collects bids, allocates them with iq_alloc, assigns winners (a robot wins at most one task "
      "at a time), re-announces tasks nobody won, and turns tasks with no executable coalition into "
      "IMS tasks with a partial-order plan (Sec. 6.1.2). Prints a JSON summary on exit "
      "(SIGINT/SIGTERM, --exit-when-done, --timeout). With --journal it survives restarts: every state change "
      "is appended (fsync'd) to the journal before its messages go out, and a restarted auctioneer resumes from it. "
      "Exit codes: 0 ok, 2 bad input (a journal for other tasks or options included), 3 LCM failure, "
      "4 the journal cannot be written."};
  std::string tasks_path, lcm_url = iq::auction::kDefaultLcmUrl, method = "rca", log_json;
  double bid_time = 1.0, retry = 2.0, ims_after = 3.0, opt_limit = 10.0, timeout = 0.0;
  int max_ims_depth = 2, max_empty_ims = 2, max_unserved = 30, max_failures = 3;
  std::uint64_t seed = 0;
  bool exit_when_done = false, verbose = false;
  app.add_option("--tasks", tasks_path, "tasks file (YAML, see auctioneer/README.md)")->required();
  app.add_option("--lcm", lcm_url, "LCM URL")->capture_default_str();
  app.add_option("--method", method, "allocation method: rca, rc, au, mu or opt (CBC optimum)")
      ->check(CLI::IsMember({"rca", "rc", "au", "mu", "opt"}))
      ->capture_default_str();
  app.add_option("--bid-time", bid_time, "seconds a round collects bids")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--retry", retry, "seconds before a task nobody won is announced again")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--ims-after", ims_after,
                 "seconds without an executable coalition before the IMS Auction (0: never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--max-ims-depth", max_ims_depth, "levels of IMS tasks")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--max-empty-ims-auctions", max_empty_ims,
                 "a task whose IMS auctions got no information task request this many times is unallocatable (0: never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--max-unserved-rounds", max_unserved,
                 "a task nobody won in this many rounds in a row is unallocatable (0: never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--max-failures", max_failures, "a task reported FAILED this many times is unallocatable (0: never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--opt-time-limit", opt_limit, "CBC time limit per round for --method opt (0: none)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--seed", seed, "tie-breaking order of robots: 0 by id, else a seeded shuffle")
      ->capture_default_str();
  app.add_option("--log-json", log_json, "also write the JSON summary to this file");
  std::string journal_path;
  app.add_option("--journal", journal_path,
                 "journal FILE: append every state change (announce, bid, assignment, status, plan) to it, "
                 "fsync'd, and resume from it on start; a corrupt tail is reported (record number, byte "
                 "offset), kept as FILE.corrupt, and dropped (docs/auction_journal.md)");
  app.add_flag("--exit-when-done", exit_when_done,
               "exit when every task (IMS tasks included) is DONE or unallocatable");
  app.add_option("--timeout", timeout, "exit after this many seconds (0: run until a signal)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("-v,--verbose", verbose, "debug logging (every bid)");
  iq::net::NetFaults faults;
  std::vector<double> net_delay_ms;
  app.add_option("--net-loss", faults.loss, "injected on receive: probability a message is lost")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-delay-ms", net_delay_ms, "injected on receive: delay mean and sd, ms")->expected(2);
  app.add_option("--net-duplicate", faults.duplicate, "injected on receive: probability a message arrives twice")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-reorder", faults.reorder,
                 "injected on receive: probability a message is overtaken by later ones")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-seed", faults.seed, "seed of the injected message faults")->capture_default_str();
  std::string auth_key_path;
  double auth_window = 30.0;
  app.add_option("--auth-key", auth_key_path,
                 "team key file (64 hex digits): seal what is sent, accept only what verifies (docs/deploy.md)");
  app.add_option("--auth-window", auth_window, "with --auth-key: seconds a message's timestamp may differ from now")
      ->check(CLI::PositiveNumber)->capture_default_str();
  bool check_only = false;
  app.add_flag("--check", check_only, "load and validate the tasks file, print a summary and exit (no LCM)");
  // roslaunch appends ROS remappings (__name:=, __log:=); the auctioneer is no ROS node and
  // ignores every NAME:=VALUE argument, so that launch/auctioneer.launch can start it.
  std::vector<char*> cli_args{argv[0]};
  for (int i = 1; i < argc; ++i)
    if (!std::strstr(argv[i], ":=")) cli_args.push_back(argv[i]);
  try {
    app.parse(static_cast<int>(cli_args.size()), cli_args.data());
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  if (net_delay_ms.size() == 2) {
    faults.delay_mean_ms = net_delay_ms[0];
    faults.delay_sd_ms = net_delay_ms[1];
  }
  try {
    faults.Validate();
  } catch (const std::exception& e) {
    std::cerr << "error: --net-*: " << e.what() << "\n";
    return 2;
  }

  auto logger = spdlog::stderr_color_mt("auctioneer");
  spdlog::set_default_logger(logger);
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);

  std::vector<iq::auction::TaskSpec> tasks;
  try {
    tasks = iq::auction::LoadTasks(tasks_path);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::optional<iq::net::AuthKey> auth_key;
  if (!auth_key_path.empty()) {
    try {
      auth_key = iq::net::LoadAuthKey(auth_key_path);
    } catch (const std::exception& e) {
      std::cerr << "error: --auth-key: " << e.what() << "\n";
      return 2;
    }
  }
  if (check_only) {
    std::cout << tasks_path << ": " << tasks.size() << " tasks ok\n";
    return 0;
  }

  iq::auction::AuctioneerOptions options;
  options.bid_time_s = bid_time;
  options.retry_s = retry;
  options.ims_after_s = ims_after;
  options.max_ims_depth = max_ims_depth;
  options.max_empty_ims_auctions = max_empty_ims;
  options.max_unserved_rounds = max_unserved;
  options.max_failures = max_failures;
  options.allocation.optimum = method == "opt";
  if (!options.allocation.optimum) options.allocation.method = *iq::alloc::ParseMethod(method);
  options.allocation.optimum_time_limit_s = opt_limit;
  options.allocation.seed = seed;

  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) {
    std::cerr << "error: cannot open LCM at '" << lcm_url << "'\n";
    return 3;
  }
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  iq::net::Authenticator auth({auth_key, "auctioneer", auth_window});
  if (!auth_key)
    spdlog::warn("no --auth-key: messages are sent bare and accepted unverified (anyone on the LCM port can forge them)");
  else
    spdlog::info("authenticated messages: team key {}, window {} s", auth_key_path, auth_window);
  LcmOutput output(lcm, auth);
  const double start = Now();
  iq::auction::Auctioneer auctioneer(tasks, options, output, start);
  Inbox inbox;
  inbox.auctioneer = &auctioneer;
  inbox.auth = &auth;
  if (faults.active()) inbox.link = std::make_unique<iq::net::FaultyLink>(faults);
  lcm.subscribe(iq::auction::kBidChannel, &Inbox::OnMessage, &inbox);
  lcm.subscribe(iq::auction::kStatusChannel, &Inbox::OnMessage, &inbox);
  lcm.subscribe(iq::auction::kHeartbeatChannel, &Inbox::OnMessage, &inbox);
  std::unique_ptr<iq::auction::JournalWriter> journal;
  nlohmann::json journal_json;
  if (!journal_path.empty()) {
    iq::auction::JournalRead read;
    iq::auction::Auctioneer::ReplayReport replay;
    try {
      read = iq::auction::ReadJournal(journal_path);
      if (!read.problem.empty()) {
        // The whole file is kept for a post-mortem; the journal goes on from its good records.
        std::filesystem::copy_file(journal_path, journal_path + ".corrupt",
                                   std::filesystem::copy_options::overwrite_existing);
        spdlog::error("journal {}: {}; resuming from the {} good records before it (the file as it was: {}.corrupt)",
                      journal_path, read.problem, read.records.size(), journal_path);
        if (read.records.empty())
          spdlog::error("journal {}: no good record at all: this auctioneer starts with no state", journal_path);
      }
      replay = auctioneer.Replay(read.records);
    } catch (const std::exception& e) {
      std::cerr << "error: journal " << journal_path << ": " << e.what() << "\n";
      return 2;
    }
    if (replay.mismatches > 0)
      spdlog::error("journal {}: {} records did not replay as recorded; first: {}", journal_path, replay.mismatches,
                    replay.first_mismatch);
    try {
      journal = std::make_unique<iq::auction::JournalWriter>(
          journal_path, read.problem.empty() ? std::nullopt : std::optional<std::uint64_t>(read.good_bytes));
      auctioneer.AttachJournal(journal.get(), Now(), read.problem);
    } catch (const std::exception& e) {
      std::cerr << "error: journal " << journal_path << ": " << e.what() << "\n";
      return 4;
    }
    if (read.records.empty()) {
      spdlog::info("journal {}: new", journal_path);
    } else {
      const auto s = auctioneer.Summary(replay.last_t < 0 ? Now() : replay.last_t);
      int done = 0;
      for (const auto& t : s["tasks"]) done += t["outcome"] == "done";
      spdlog::warn("journal {}: resumed (restart {}) from {} records up to +{:.2f} s: {} rounds, {}/{} tasks done",
                   journal_path, auctioneer.restarts(), replay.records, s["elapsed_s"].get<double>(),
                   s["rounds"].size(), done, s["tasks"].size());
    }
    journal_json = {{"path", journal_path}, {"replayed_records", replay.records}, {"mismatches", replay.mismatches},
                    {"problem", read.problem}, {"restarts", auctioneer.restarts()}};
  }
  spdlog::info("{} tasks from {}; method {}, bid time {} s, retry {} s, IMS after {} s; LCM {}",
               tasks.size(), tasks_path, method, bid_time, retry, ims_after, lcm_url);

  int rc = 0;
  while (!g_stop) {
    const double now = Now();
    try {
      auctioneer.Step(now);
      inbox.DeliverDue();
    } catch (const std::runtime_error& e) {
      // Fail-stop: an auctioneer that cannot keep its journal must not act on what it forgets.
      spdlog::critical("{}: stopping", e.what());
      rc = 4;
      break;
    }
    if (exit_when_done && auctioneer.Finished()) {
      spdlog::info(auctioneer.AllDone() ? "all tasks done" : "every task done or unallocatable");
      break;
    }
    if (timeout > 0 && now - start >= timeout) {
      spdlog::info("timeout after {} s", timeout);
      break;
    }
    const double wait = std::clamp(auctioneer.NextEventTime() - Now(), 0.0,
                                   inbox.link && inbox.link->pending() > 0 ? 0.005 : 0.1);
    int handled = 0;
    try {
      handled = lcm.handleTimeout(static_cast<int>(std::ceil(wait * 1000.0)));
    } catch (const std::runtime_error& e) {
      spdlog::critical("{}: stopping", e.what());
      rc = 4;
      break;
    }
    if (handled < 0 && errno != EINTR && !g_stop) {
      spdlog::error("LCM receive failed");
      rc = 3;
      break;
    }
  }
  nlohmann::json summary = auctioneer.Summary(Now());
  summary["lcm_url"] = lcm_url;
  summary["tasks_file"] = tasks_path;
  summary["messages"]["sent"] = output.sent();
  // Authentication rejections are drops like the decoder's, per channel and reason.
  {
    const auto& c = auth.counts();
    summary["auth"] = nlohmann::json::parse(iq::net::AuthCountsJson(c, auth.keyed()));
    auto& m = summary["messages"];
    m["received"] = m.value("received", std::int64_t{0}) + c.rejected;
    m["dropped"] = m.value("dropped", std::int64_t{0}) + c.rejected;
    for (const auto& [reason, n] : c.by_reason) m["dropped_by_reason"][reason] = n;
    for (const auto& [channel, reasons] : c.by_channel)
      for (const auto& [reason, n] : reasons) m["dropped_by_channel"][channel][reason] = n;
  }
  if (inbox.link) {
    const auto& c = inbox.link->counts();
    summary["net_faults"] = {{"arrived", c.arrived}, {"lost", c.lost}, {"duplicated", c.duplicated},
                             {"reordered", c.reordered}, {"delivered", c.delivered}};
  }
  if (journal) {
    journal_json["appended"] = journal->appended();
    summary["journal"] = journal_json;
  }
  summary["stopped_by"] = g_stop ? "signal" : (rc ? "error" : (auctioneer.AllDone() ? "done" : auctioneer.Finished() ? "finished" : "timeout"));
  if (rc == 4) summary["stopped_by"] = "journal";
  std::cout << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  if (!log_json.empty()) {
    std::ofstream out(log_json);
    out << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!out) {
      std::cerr << "error: cannot write " << log_json << "\n";
      return 2;
    }
  }
  return rc;
}
