// iq_run: runs a scenario end to end as real processes: roscore (on a free port unless told),
// sim_ode, one robot_agent per robot, the auctioneer (when the scenario has an `auction:` block)
// and lcm-logger, all on the scenario's LCM URL; waits until every task is done or the timeout;
// stops everything it started (process groups, SIGINT then SIGKILL); writes DIR/run.lcm,
// DIR/report.json, DIR/trajectories.png and DIR/timeline.png (and DIR/auction.json).
// For robots on separate hosts (scripts/netns_hosts.sh) each robot's agent can be started
// through a prefix command (--robot-prefix, e.g. `ip netns exec HOST env ROS_IP=...`), the
// master and this host's nodes given an address (--ros-ip), the LCM URL given whole (--lcm-url,
// e.g. ttl=1), and shell commands run at simulated times (--at, e.g. a link taken down).
#include <CLI/CLI.hpp>
#include <arpa/inet.h>
#include <fcntl.h>
#include <lcm/lcm-cpp.hpp>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <optional>
#include <set>
#include <sstream>
#include <cstdlib>
#include <thread>

#include "iq_lcm/channels.hpp"
#include "iq_lcm/safe_decode.hpp"
#include "iq/core/config.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/ms_registry.hpp"
#include "iq/exec/track.hpp"
#include "iq/sim/world.h"
#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/task_assign_t.hpp"
#include "iq_lcm/task_status_t.hpp"
#include "report_scene.hpp"
#include "run_report.hpp"
#include "iq/yaml/reader.hpp"

namespace fs = std::filesystem;

namespace {

/// The capabilities of the robot config at `path` (its types, sensors, rules, MS classes).
iq::RobotCapabilities LoadCapabilities(const std::string& path) {
  const iq::yaml::Node n = iq::yaml::LoadFile(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const iq::TypeRegistry types = iq::LoadTypesAt(n.Required("types"), dir);
  return iq::LoadRobot(n.Required("robot"), types, dir);
}

/// `iq_run --check` for a robot's push task: every instance of the MS's required set (the
/// approximated MinIIS, Alg. 5: what all its implementations need) that is about this robot itself
/// (its last referent is `local`: its contact with the box, its own position) needs a source on the
/// robot: a sensor yielding its type, an a-priori value of it, or one of its rules deriving its
/// type. Fails at `task` otherwise, naming the instance and what would supply it. (A teammate
/// cannot sense this robot's contact; deriving it would take this robot's geometry a priori.)
void CheckOwnSources(const std::string& robot_id, const std::string& config, const std::string& ms_class,
                     const std::string& box, const iq::yaml::Node& task) {
  iq::RobotCapabilities self;
  try {
    self = LoadCapabilities(config);
  } catch (const std::exception& e) {
    task.Fail(std::string("cannot check the task's information against the robot configs: ") + e.what());
  }
  bool has_class = false;
  for (const auto& c : self.ms_classes) has_class |= c.name == ms_class;
  if (!has_class) return;  // an MS class the config does not implement is robot_agent's error
  const iq::Iis need = iq::exec::RequiredInformation(self, ms_class, "", box);
  for (const auto& inst : need) {
    if (inst.referents.empty() || !inst.referents.back().IsLocal()) continue;
    bool found = false;
    for (const auto& sensor : self.sensors)
      for (const auto& y : sensor.yields) found |= y.type == inst.type;
    for (const auto& a : self.a_priori) found |= a.type == inst.type;
    for (const auto& rule : self.rules) found |= rule.output.type == inst.type;
    if (found) continue;
    const std::string hint = inst.type == "F_B"
                                 ? " (give it a bumper, or the third RPS of Table 7.6, F_R(X, Y) + F_O(X) + F_O(Y) => "
                                   "F_B(X, Y), in its rules)"
                                 : " (give it a sensor yielding " + inst.type + ", or a rule deriving it)";
    task.Fail("robot " + robot_id + " (" + config + ") is assigned " + ms_class + ", all of whose implementations need " +
              inst.ToString() + ", but no sensor of it yields " + inst.type + " and no rule of it derives it" +
              hint + ": no feasible solution");
  }
}


volatile sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct Child {
  std::string name;
  pid_t pid{-1};
};

std::vector<Child> g_children;

pid_t Spawn(const std::string& name, const std::vector<std::string>& args, const std::string& log,
            const std::map<std::string, std::string>& env) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  g_children.push_back({name, pid});
  return pid;
}

bool Alive(pid_t pid) { return waitpid(pid, nullptr, WNOHANG) == 0; }

void StopGroup(const Child& c, double grace_s) {
  if (c.pid <= 0) return;
  kill(-c.pid, SIGINT);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(c.pid, nullptr, WNOHANG) != 0) {
      kill(-c.pid, SIGKILL);  // stragglers of the group (roscore's rosmaster, rosout)
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(-c.pid, SIGKILL);
  waitpid(c.pid, nullptr, 0);
}

void StopAll() {
  // Agents and the simulator first, the logger after them, roscore last.
  for (auto it = g_children.rbegin(); it != g_children.rend(); ++it) {
    if (it->name == "roscore" || it->name == "lcm-logger") continue;
    StopGroup(*it, 3.0);
  }
  for (const auto& c : g_children)
    if (c.name == "lcm-logger") StopGroup(c, 3.0);
  for (const auto& c : g_children)
    if (c.name == "roscore") StopGroup(c, 5.0);
  g_children.clear();
}

int FreePort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  socklen_t len = sizeof(a);
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  close(s);
  return port;
}

bool PortOpen(int port) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  close(s);
  return ok;
}

/// Splits a command on blanks (no quoting: prefixes are plain words).
std::vector<std::string> Words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string Num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, out_dir;
  int ros_port = -1;
  int lcm_port_override = -1;
  double timeout_override = -1;
  CLI::App app{"iq_run: run a scenario (sim_ode + one robot_agent per robot + the auctioneer if the scenario has "
               "an auction block + lcm-logger) and report"};
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required();
  app.add_option("--out", out_dir, "output directory (default: out/<scenario name>)");
  app.add_option("--ros-port", ros_port, "use this roscore port (default: the scenario's, else a free one)");
  app.add_option("--lcm-port", lcm_port_override,
                 "use this LCM multicast port instead of the scenario's (e.g. a test run beside another)");
  app.add_option("--timeout", timeout_override, "simulated seconds before giving up (overrides the scenario)");
  std::string lcm_url_override, ros_ip;
  app.add_option("--lcm-url", lcm_url_override,
                 "use this LCM URL (e.g. udpm://239.255.76.67:7667?ttl=1 across hosts) instead of the scenario's");
  app.add_option("--ros-ip", ros_ip,
                 "address of this host: the master's URI and ROS_IP of every process started here "
                 "(default: 127.0.0.1, no ROS_IP)");
  std::vector<std::string> robot_prefix_opts, at_opts;
  app.add_option("--robot-prefix", robot_prefix_opts,
                 "ROBOT=COMMAND: start ROBOT's robot_agent through COMMAND (blank-separated words, e.g. "
                 "'r1=ip netns exec iqh_r1 env ROS_IP=10.0.0.11'); repeatable");
  app.add_option("--at", at_opts,
                 "T=COMMAND: run the shell command COMMAND at simulated time T s (recorded in the report's "
                 "events); repeatable");
  double net_loss_override = -1;
  int64_t net_seed_override = -1;
  app.add_option("--net-loss", net_loss_override,
                 "inject this message loss on receive in every process (overrides the scenario's network.loss)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-seed", net_seed_override, "seed of the injected message faults (overrides network.seed)")
      ->check(CLI::NonNegativeNumber);
  std::string auth_key_override;
  app.add_option("--auth-key", auth_key_override,
                 "team key file of authenticated messages for every process (overrides the scenario's auth.key)");
  long long seed_override = -1;
  app.add_option("--seed", seed_override,
                 "seed of the run: the world's (sensor noise) and every robot's execution seed (robot k gets "
                 "SEED * 100 + k) instead of the files' (repeated runs of one scenario)")
      ->check(CLI::NonNegativeNumber);
  std::string tracker_override;
  app.add_option("--tracker", tracker_override,
                 "the tracker of every track task: iq (Algorithm 4, the default) or vfh (the VFH baseline); "
                 "overrides the tasks' 'tracker'");
  std::string strategy = "miniis";
  app.add_option("--strategy", strategy,
                 "the required information of every task's MS: miniis (the approximated MinIIS, Alg. 5) or "
                 "select-one (only the first MS implementation, the baseline of Sec. 7.2.2, Fig. 7.17)")
      ->check(CLI::IsMember({"miniis", "select-one"}))
      ->capture_default_str();
  // Restarts of the auctioneer (issue 15, item 4): kill -9 at these simulated times, restart it
  // after --auctioneer-down-s wall seconds; it resumes from its journal (out/auction.journal).
  std::vector<double> auctioneer_kill_at;
  int auctioneer_kills = 0;
  std::uint64_t auctioneer_kill_seed = 1;
  std::vector<double> auctioneer_kill_window{2.0, 30.0};
  double auctioneer_down_s = 2.0;
  app.add_option("--auctioneer-kill-at", auctioneer_kill_at,
                 "kill -9 the auctioneer at these simulated times (s) and restart it (it resumes from its journal, "
                 "out/auction.journal); repeatable")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--auctioneer-kills", auctioneer_kills,
                 "kill -9 and restart the auctioneer at this many times drawn uniformly (seeded: "
                 "--auctioneer-kill-seed) from --auctioneer-kill-window")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--auctioneer-kill-seed", auctioneer_kill_seed, "seed of the drawn kill times")->capture_default_str();
  app.add_option("--auctioneer-kill-window", auctioneer_kill_window, "simulated [from, to] s of the drawn kill times")
      ->expected(2)
      ->capture_default_str();
  app.add_option("--auctioneer-down-s", auctioneer_down_s,
                 "wall seconds a killed auctioneer stays down before it is restarted (the robots go on)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  // Restarts of robots (issue 15, item 5): kill -9 a robot's agent at simulated times and start
  // it again --robot-down-s wall seconds later (a new process, a new incarnation: it rejoins
  // through its heartbeats). Its body stays in the simulator (the process crashed, not the robot).
  std::vector<std::string> robot_kill_at_opts;
  int robot_kills = 0;
  std::uint64_t robot_kill_seed = 1;
  std::vector<double> robot_kill_window{5.0, 20.0};
  std::string robot_kill_robots;
  double robot_down_s = 1.0;
  app.add_option("--robot-kill-at", robot_kill_at_opts,
                 "ROBOT=T: kill -9 ROBOT's robot_agent at simulated time T s and start it again after "
                 "--robot-down-s; repeatable")
      ->type_name("ROBOT=T");
  app.add_option("--robot-kills", robot_kills,
                 "kill -9 and restart this many robot agents at times drawn uniformly (seeded: --robot-kill-seed) "
                 "from --robot-kill-window, each a robot drawn from --robot-kill-robots")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--robot-kill-seed", robot_kill_seed, "seed of the drawn robot kills")->capture_default_str();
  app.add_option("--robot-kill-window", robot_kill_window, "simulated [from, to] s of the drawn robot kills")
      ->expected(2)
      ->capture_default_str();
  app.add_option("--robot-kill-robots", robot_kill_robots,
                 "comma-separated robots the drawn kills choose from (default: every robot of the scenario)");
  app.add_option("--robot-down-s", robot_down_s, "wall seconds a killed robot agent stays down before it is started again")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  bool check_only = false;
  app.add_flag("--check", check_only,
               "validate the scenario, its world (sim_ode --check), every robot config with its task "
               "(robot_agent --check) and the auction's tasks (auctioneer --check), then exit; starts nothing else");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (auctioneer_kill_window.size() != 2 || auctioneer_kill_window[0] < 0 ||
      auctioneer_kill_window[1] < auctioneer_kill_window[0]) {
    std::cerr << "iq_run: --auctioneer-kill-window: give FROM TO with 0 <= FROM <= TO\n";
    return 2;
  }
  if (auctioneer_kills > 0) {
    std::mt19937_64 rng(auctioneer_kill_seed);
    std::uniform_real_distribution<double> u(auctioneer_kill_window[0], auctioneer_kill_window[1]);
    for (int i = 0; i < auctioneer_kills; ++i) auctioneer_kill_at.push_back(std::round(u(rng) * 100.0) / 100.0);
  }
  std::sort(auctioneer_kill_at.begin(), auctioneer_kill_at.end());
  if (robot_kill_window.size() != 2 || robot_kill_window[0] < 0 || robot_kill_window[1] < robot_kill_window[0]) {
    std::cerr << "iq_run: --robot-kill-window: give FROM TO with 0 <= FROM <= TO\n";
    return 2;
  }
  if (!tracker_override.empty()) {
    try {
      iq::exec::CheckTracker(tracker_override);
    } catch (const std::exception& e) {
      std::cerr << "iq_run: --tracker: " << e.what() << "\n";
      return 2;
    }
  }

  // --- scenario --------------------------------------------------------------------------
  std::string name, world, lcm_url;
  double timeout = 120, rate_factor = 1.0;
  struct RobotEntry {
    std::string id, config;
    std::vector<std::string> extra;
    std::string where;  ///< "SCENARIO:LINE" of its entry
  };
  std::vector<RobotEntry> robots;
  /// A scripted event: at simulated time `at_s`, kill a robot's agent process (a crashed robot;
  /// its body also stops in the simulator) or inject a sensor fault into sim_ode. The robot is
  /// named, or resolved at run time as the helper of a task: the first member other than the
  /// task's robot of the coalition the task's robot reported last.
  struct Event {
    double at_s{0};
    std::string action;  // kill | fault
    std::string robot, helper_of, sensor, mode;
    bool fired{false};
  };
  std::vector<Event> events;
  nlohmann::json expected = nlohmann::json::array();
  std::set<std::string> task_ids;
  std::set<std::string> track_tasks;  ///< tasks of ms_class track: they run until the timeout
  // `auction:` block: tasks come from the auctioneer (Alg. 11) and robots bid (Alg. 12).
  std::string auction_tasks;
  std::vector<std::string> auction_args;
  bool auction_journal = false;
  // Message faults injected on receive in every robot and the auctioneer (--net-*), seeded per
  // process.
  std::vector<std::string> network_args;
  uint64_t network_seed = 1;
  nlohmann::json network_json;  ///< what was injected, for the report
  // `auth: {key: FILE, window_s: S}`: the team key every process seals and verifies with.
  std::string auth_key_path;
  double auth_window = 30.0;
  std::optional<iq::net::AuthKey> auth_key;
  try {
    using iq::yaml::Range;
    const iq::yaml::Node s = iq::yaml::LoadFile(scenario_path);
    const fs::path base = fs::absolute(scenario_path).parent_path();
    s.CheckKeys({"name", "description", "world", "lcm_port", "lcm_url", "ros_port", "timeout_s", "rate_factor",
                 "robots", "events", "auction", "network", "auth"},
                "scenario");
    if (const auto a = s["auth"]) {
      a.CheckKeys({"key", "window_s"}, "auth");
      const auto k = a.Required("key");
      auth_key_path = (base / k.As<std::string>()).lexically_normal().string();
      try {
        auth_key = iq::net::LoadAuthKey(auth_key_path);
      } catch (const std::runtime_error& e) {
        k.Fail(std::string("auth.key: ") + e.what());
      }
      a.Read("window_s", &auth_window, Range::Positive());
    }
    if (const auto n = s["network"]) {
      n.CheckKeys({"loss", "delay_ms", "duplicate", "reorder", "seed"}, "network");
      if (net_loss_override < 0)
        if (const auto v = n.Opt<double>("loss", Range::Closed(0, 1))) {
          network_args.insert(network_args.end(), {"--net-loss", Num(*v)});
          network_json["loss"] = *v;
        }
      if (const auto d = n["delay_ms"]) {
        const auto ms = d.Numbers<2>("[mean, sd]");
        if (ms[0] < 0 || ms[1] < 0) d.Fail("delay_ms [mean, sd] must be >= 0");
        network_args.insert(network_args.end(), {"--net-delay-ms", Num(ms[0]), Num(ms[1])});
        network_json["delay_ms"] = {ms[0], ms[1]};
      }
      if (const auto v = n.Opt<double>("duplicate", Range::Closed(0, 1))) {
        network_args.insert(network_args.end(), {"--net-duplicate", Num(*v)});
        network_json["duplicate"] = *v;
      }
      if (const auto v = n.Opt<double>("reorder", Range::Closed(0, 1))) {
        network_args.insert(network_args.end(), {"--net-reorder", Num(*v)});
        network_json["reorder"] = *v;
      }
      if (const auto v = n.Opt<unsigned>("seed")) network_seed = *v;
    }
    if (net_loss_override >= 0) {
      network_args.insert(network_args.end(), {"--net-loss", Num(net_loss_override)});
      network_json["loss"] = net_loss_override;
    }
    if (net_seed_override >= 0) network_seed = static_cast<uint64_t>(net_seed_override);
    if (!network_args.empty()) network_json["seed"] = network_seed;
    std::string decide_after;
    if (const auto a = s["auction"]) {
      a.CheckKeys({"tasks", "method", "bid_time_s", "retry_s", "ims_after_s", "seed", "decide_after_s", "journal"});
      // journal: true: the auctioneer journals its state to out/auction.journal (and resumes from
      // it when restarted); --auctioneer-kill-at implies it.
      if (const auto v = a.Opt<bool>("journal")) auction_journal = *v;
      const auto tasks = a.Required("tasks");
      auction_tasks = (base / tasks.As<std::string>()).lexically_normal().string();
      if (!fs::exists(auction_tasks)) tasks.Fail("no such tasks file " + auction_tasks);
      if (const auto m = a["method"]) auction_args.insert(auction_args.end(), {"--method", m.OneOf({"rca", "rc", "au", "mu", "opt"})});
      if (const auto v = a.Opt<double>("bid_time_s", Range::Positive())) auction_args.insert(auction_args.end(), {"--bid-time", Num(*v)});
      if (const auto v = a.Opt<double>("retry_s", Range::NonNegative())) auction_args.insert(auction_args.end(), {"--retry", Num(*v)});
      if (const auto v = a.Opt<double>("ims_after_s", Range::NonNegative())) auction_args.insert(auction_args.end(), {"--ims-after", Num(*v)});
      if (const auto v = a.Opt<unsigned>("seed")) auction_args.insert(auction_args.end(), {"--seed", std::to_string(*v)});
      if (const auto v = a.Opt<double>("decide_after_s", Range::NonNegative())) decide_after = Num(*v);
      // The tasks the run waits for: every task of the file (IMS tasks the auctioneer may add
      // are not waited for). The file itself is checked by `auctioneer --check`.
      const iq::yaml::Node tf = iq::yaml::LoadFile(auction_tasks);
      if (!tf["tasks"].IsSequence()) tf.Fail("missing 'tasks' list");
      for (const auto& t : tf["tasks"].Items()) {
        const auto id = t.Required("id");
        const auto tid = id.As<std::string>();
        if (!task_ids.insert(tid).second) id.Fail("task id used twice");
        expected.push_back({{"task_id", tid},
                            {"robot", t.Get<std::string>("target", "")},
                            {"ms_class", t.Get<std::string>("ms_class", "")}});
      }
    }
    const bool auction_mode = !auction_tasks.empty();
    for (const char* k : {"name", "world", "robots"}) s.Required(k);
    name = s.Get<std::string>("name");
    world = (base / s.Get<std::string>("world")).lexically_normal().string();
    if (!fs::exists(world)) s["world"].Fail("no such world " + world);
    if (s.Has("lcm_url")) lcm_url = s.Get<std::string>("lcm_url");
    else if (s.Has("lcm_port")) lcm_url = "udpm://239.255.76.67:" + std::to_string(s.Get<int>("lcm_port", Range::Closed(1, 65535))) + "?ttl=0";
    else s.Fail("give lcm_port or lcm_url (one per scenario)");
    s.Read("timeout_s", &timeout, Range::Positive());
    s.Read("rate_factor", &rate_factor, Range::Positive());
    if (s.Has("ros_port")) {
      const int port = s.Get<int>("ros_port", Range::Closed(1, 65535));
      if (ros_port < 0) ros_port = port;
    }
    std::optional<iq::sim::World> push_world;  // the world, loaded once when a check needs it (boxes, targets, GPS robots)
    for (const auto& r : s["robots"].Items()) {
      r.CheckKeys({"id", "config", "start_yaw_deg", "task", "v_max"}, "robot");
      RobotEntry e{r.Get<std::string>("id"), (base / r.Get<std::string>("config")).lexically_normal().string(), {},
                   r.Where()};
      if (!network_args.empty()) {
        e.extra = network_args;
        e.extra.insert(e.extra.end(), {"--net-seed", std::to_string(network_seed * 1000 + robots.size())});
      }
      if (!fs::exists(e.config)) r["config"].Fail("no such config " + e.config);
      if (const auto v = r.Opt<double>("start_yaw_deg")) {
        e.extra.insert(e.extra.end(), {"--start-yaw-deg", Num(*v)});
      } else {
        // GPS gives position only: a GPS robot's heading comes from its track, and before it has
        // moved from the operator's start heading (default 0). A robot placed otherwise serves
        // a wrong F_G heading until it moves (fig7_2_monitoring's r4 at 90 degrees: target
        // positions 10 m off in the first seconds).
        if (!push_world) push_world = iq::sim::LoadWorld(world);
        for (const auto& w : push_world->robots)
          if (w.id == e.id && w.gps && std::abs(std::remainder(w.pose.yaw, 2 * M_PI)) > 1e-6)
            std::cerr << "iq_run: warning: " << r.Where() << ": robot " << e.id << " has GPS and starts at yaw "
                      << Num(w.pose.yaw * 180.0 / M_PI)
                      << " deg in the world, but no start_yaw_deg: its heading prior is 0 deg until it has moved\n";
      }
      if (const auto v = r.Opt<double>("v_max", Range::Positive())) e.extra.insert(e.extra.end(), {"--v-max", Num(*v)});
      if (auction_mode) {
        if (r.Has("task"))
          r["task"].Fail("a robot of an auction scenario gets its task from the auctioneer (remove 'task')");
        e.extra.push_back("--auction");
        if (!decide_after.empty()) e.extra.insert(e.extra.end(), {"--decide-after", decide_after});
      }
      if (const auto t = r["task"]) {
        t.CheckKeys({"id", "ms_class", "goal", "goal_offset", "goal_entity", "reference", "offset", "box",
                     "goal_clearance", "push_heading_deg", "push_distance", "push_offset", "target", "tracker"},
                    "task");
        const auto tid = t.Get<std::string>("id");
        if (!task_ids.insert(tid).second) t["id"].Fail("task id used twice");
        const auto ms_class = t.Get<std::string>("ms_class");
        e.extra.insert(e.extra.end(), {"--task-id", tid, "--ms-class", ms_class});
        nlohmann::json task{{"task_id", tid}, {"robot", e.id}, {"ms_class", ms_class}};
        if (const auto g = t["goal"]) {
          const auto goal = g.Numbers<2>("[x, y]");
          e.extra.insert(e.extra.end(), {"--goal", Num(goal[0]), Num(goal[1])});
          // Where the robot is to stop: the goal plus its place there, map frame.
          task["goal"] = {goal[0], goal[1]};
        }
        if (const auto o = t["goal_offset"]) {
          const auto offset = o.Numbers<2>("[x, y]");
          if (!t.Has("goal")) o.Fail("goal_offset needs a goal");
          e.extra.insert(e.extra.end(), {"--goal-offset", Num(offset[0]), Num(offset[1])});
          task["goal"] = {task["goal"][0].get<double>() + offset[0], task["goal"][1].get<double>() + offset[1]};
        }
        if (const auto v = t.Opt<std::string>("goal_entity")) e.extra.insert(e.extra.end(), {"--goal-entity", *v});
        if (const auto v = t.Opt<std::string>("reference")) e.extra.insert(e.extra.end(), {"--reference", *v});
        const bool pushes = ms_class == "push-box-to-goal" || ms_class == "push-box-in-line";
        if (pushes) {
          // The box must be in the world, seen by its AprilTags; push-box-to-goal's goal marker too.
          if (!t.Has("box")) t.Fail(ms_class + " needs 'box' (a box of the world)");
          if (!push_world) push_world = iq::sim::LoadWorld(world);
          const std::string box = t.Get<std::string>("box");
          const iq::sim::BoxSpec* spec = nullptr;
          std::string boxes;
          for (const auto& b : push_world->boxes) {
            boxes += (boxes.empty() ? "" : ", ") + b.name;
            if (b.name == box) spec = &b;
          }
          if (!spec) t["box"].Fail("no box '" + box + "' in world " + world + " (boxes: " + (boxes.empty() ? "none" : boxes) + ")");
          if (spec->tags.empty())
            t["box"].Fail("box '" + box + "' of world " + world + " (line " + std::to_string(spec->line) +
                          ") carries no AprilTag: no robot can see it (give it tags)");
          // Every instance the robot needs about itself must have a source on it: a sensor, its
          // a-priori information, or a rule deriving that type. A robot assigned push-box-in-line
          // without a bumper and without the third RPS of Table 7.6 cannot know whether it
          // touches the box: no feasible solution, said here and not at run time.
          CheckOwnSources(e.id, e.config, ms_class, box, t);
          if (ms_class == "push-box-in-line") {
            if (!t.Has("push_distance")) t.Fail("push-box-in-line needs 'push_distance' (how far to push the box, m)");
            const double d = t.Get<double>("push_distance", Range::Positive());
            const double hdeg = t.Get<double>("push_heading_deg", 0.0);
            if (t.Has("goal") || t.Has("goal_clearance") || t.Has("goal_entity"))
              t.Fail("push-box-in-line pushes in a direction: give push_heading_deg and push_distance, not a goal");
            e.extra.insert(e.extra.end(), {"--push-heading-deg", Num(hdeg), "--push-distance", Num(d)});
            // report.json measures the box against the line from its start: the goal is its end.
            const double hr = hdeg * M_PI / 180.0;
            task["goal"] = {spec->pose.x + d * std::cos(hr), spec->pose.y + d * std::sin(hr)};
            task["push_heading_deg"] = hdeg;
            task["push_distance"] = d;
          }
        } else if (t.Has("push_distance") || t.Has("push_heading_deg")) {
          t.Fail("'push_distance' and 'push_heading_deg' are for ms_class push-box-in-line");
        }
        if (ms_class == "push-box-to-goal") {
          const std::string goal_entity = t.Get<std::string>("goal_entity", "goal");
          bool has_goal = false;
          std::string markers;
          for (const auto& st : push_world->statics) {
            if (st.kind != "goal" && st.kind != "target") continue;
            markers += (markers.empty() ? "" : ", ") + st.name;
            has_goal |= st.name == goal_entity && !st.tags.empty();
          }
          if (!has_goal)
            (t.Has("goal_entity") ? t["goal_entity"] : t).Fail(
                "the goal '" + goal_entity + "' is not a tagged marker of world " + world +
                " (markers: " + (markers.empty() ? "none" : markers) + ")");
        }
        if (ms_class == "monitor") {
          // Fig. 7.2: the target whose global position the task provides, a target of the world.
          if (!t.Has("target")) t.Fail("monitor needs 'target' (a target of the world)");
          if (t.Has("tracker")) t["tracker"].Fail("'tracker' is for ms_class track");
          if (!push_world) push_world = iq::sim::LoadWorld(world);
          const std::string target = t.Get<std::string>("target");
          std::string targets;
          bool found = false;
          for (const auto& st : push_world->statics) {
            if (st.kind != "target") continue;
            targets += (targets.empty() ? "" : ", ") + st.name;
            found |= st.name == target;
          }
          if (!found)
            t["target"].Fail("no target '" + target + "' in world " + world + " (targets: " + (targets.empty() ? "none" : targets) + ")");
          e.extra.insert(e.extra.end(), {"--target", target});
          task["target"] = target;
        }
        if (iq::exec::MsRegistry::Default().Continuous(ms_class)) track_tasks.insert(tid);
        if (ms_class == "monitor") {
        } else if (ms_class == "track") {
          // The target must be a target of the world carrying AprilTags; the tracker registered.
          if (!t.Has("target")) t.Fail("track needs 'target' (a target of the world)");
          if (!push_world) push_world = iq::sim::LoadWorld(world);
          const std::string target = t.Get<std::string>("target");
          const iq::sim::StaticSpec* spec = nullptr;
          std::string targets;
          for (const auto& st : push_world->statics) {
            if (st.kind != "target") continue;
            targets += (targets.empty() ? "" : ", ") + st.name;
            if (st.name == target) spec = &st;
          }
          if (!spec)
            t["target"].Fail("no target '" + target + "' in world " + world + " (targets: " + (targets.empty() ? "none" : targets) + ")");
          std::string tracker = t.Get<std::string>("tracker", "iq");
          try {
            iq::exec::CheckTracker(tracker);
          } catch (const std::exception& ex) {
            t["tracker"].Fail(ex.what());
          }
          if (!tracker_override.empty()) tracker = tracker_override;
          e.extra.insert(e.extra.end(), {"--target", target, "--tracker", tracker});
          task["target"] = target;
          task["tracker"] = tracker;
          track_tasks.insert(tid);
        } else if (t.Has("target") || t.Has("tracker")) {
          t.Fail("'target' and 'tracker' are for ms_class track");
        }
        if (strategy != "miniis") {
          e.extra.insert(e.extra.end(), {"--strategy", strategy});
          task["strategy"] = strategy;
        }
        if (const auto v = t.Opt<std::string>("box")) {
          e.extra.insert(e.extra.end(), {"--box", *v});
          task["box"] = *v;  // report.json's boxes list follows it
        }
        if (const auto v = t.Opt<double>("push_offset")) {
          if (ms_class != "push-box-to-goal") t["push_offset"].Fail("'push_offset' is for ms_class push-box-to-goal");
          e.extra.insert(e.extra.end(), {"--push-offset", Num(*v)});
        }
        if (const auto v = t.Opt<double>("goal_clearance", Range::NonNegative())) {
          e.extra.insert(e.extra.end(), {"--goal-clearance", Num(*v)});
          task["goal_clearance"] = *v;
        }
        if (const auto o = t["offset"]) {
          const auto offset = o.Numbers<2>("[x, y]");
          e.extra.insert(e.extra.end(), {"--offset", Num(offset[0]), Num(offset[1])});
        }
        expected.push_back(task);
      }
      robots.push_back(e);
    }
    for (const auto& ev : s["events"].Items()) {
      ev.CheckKeys({"at_s", "action", "robot", "helper_of", "sensor", "mode"}, "event");
      Event e;
      if (!ev.Has("at_s") || !ev.Has("action")) ev.Fail("an event needs at_s and action");
      e.at_s = ev.Get<double>("at_s", Range::NonNegative());
      e.action = ev["action"].OneOf({"kill", "fault"});
      e.robot = ev.Get<std::string>("robot", "");
      e.helper_of = ev.Get<std::string>("helper_of", "");
      e.sensor = ev.Get<std::string>("sensor", "");
      e.mode = ev.Has("mode") ? ev["mode"].OneOf({"stop", "garbage", "die"}) : "stop";
      if (e.robot.empty() == e.helper_of.empty()) ev.Fail("give exactly one of robot and helper_of");
      if (!e.helper_of.empty() && !task_ids.count(e.helper_of)) ev["helper_of"].Fail("no task " + e.helper_of);
      if (e.action == "fault" && e.sensor.empty()) ev.Fail("a fault needs a sensor");
      events.push_back(e);
    }
  } catch (const iq::yaml::Error& e) {
    std::cerr << "iq_run: " << e.what() << "\n";
    return 2;
  }
  // The robot kills: (simulated time, robot), in time order.
  struct RobotKill {
    double at_s;
    std::string robot;
  };
  std::vector<RobotKill> robot_kills_plan;
  {
    auto known = [&](const std::string& id) {
      return std::any_of(robots.begin(), robots.end(), [&](const RobotEntry& r) { return r.id == id; });
    };
    for (const auto& o : robot_kill_at_opts) {
      const auto eq = o.find('=');
      const std::string when = eq == std::string::npos ? "" : o.substr(eq + 1);
      char* end = nullptr;
      const double t = when.empty() ? -1 : std::strtod(when.c_str(), &end);
      if (eq == std::string::npos || !known(o.substr(0, eq)) || !(t >= 0) || *end != '\0') {
        std::cerr << "iq_run: --robot-kill-at '" << o << "': give ROBOT=T with a robot of the scenario and T >= 0 s\n";
        return 2;
      }
      robot_kills_plan.push_back({t, o.substr(0, eq)});
    }
    std::vector<std::string> pool;
    {
      std::istringstream in(robot_kill_robots);
      for (std::string w; std::getline(in, w, ',');) {
        if (w.empty()) continue;
        if (!known(w)) {
          std::cerr << "iq_run: --robot-kill-robots: no robot '" << w << "' in the scenario\n";
          return 2;
        }
        pool.push_back(w);
      }
    }
    if (pool.empty())
      for (const auto& r : robots) pool.push_back(r.id);
    if (robot_kills > 0) {
      std::mt19937_64 rng(robot_kill_seed);
      std::uniform_real_distribution<double> u(robot_kill_window[0], robot_kill_window[1]);
      std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
      for (int i = 0; i < robot_kills; ++i) {
        const double t = std::round(u(rng) * 100.0) / 100.0;
        robot_kills_plan.push_back({t, pool[pick(rng)]});
      }
    }
    std::stable_sort(robot_kills_plan.begin(), robot_kills_plan.end(),
                     [](const RobotKill& a, const RobotKill& b) { return a.at_s < b.at_s; });
  }
  if (!auth_key_override.empty()) {
    auth_key_path = fs::absolute(auth_key_override).lexically_normal().string();
    try {
      auth_key = iq::net::LoadAuthKey(auth_key_path);
    } catch (const std::runtime_error& e) {
      std::cerr << "iq_run: --auth-key: " << e.what() << "\n";
      return 2;
    }
  }
  // Every robot and the auctioneer get the key file (its path only; the key is never logged).
  std::vector<std::string> auth_args;
  if (auth_key) auth_args = {"--auth-key", auth_key_path, "--auth-window", Num(auth_window)};
  if (timeout_override > 0) timeout = timeout_override;
  std::map<std::string, std::vector<std::string>> robot_prefix;
  for (const auto& o : robot_prefix_opts) {
    const auto eq = o.find('=');
    const std::string id = o.substr(0, eq);
    const bool known = std::any_of(robots.begin(), robots.end(), [&](const RobotEntry& r) { return r.id == id; });
    if (eq == std::string::npos || Words(o.substr(eq + 1)).empty() || !known) {
      std::cerr << "iq_run: --robot-prefix '" << o << "': give ROBOT=COMMAND with a robot of the scenario\n";
      return 2;
    }
    robot_prefix[id] = Words(o.substr(eq + 1));
  }
  struct AtCommand {
    double at_s;
    std::string command;
    bool fired{false};
  };
  std::vector<AtCommand> at_commands;
  for (const auto& o : at_opts) {
    const auto eq = o.find('=');
    const std::string when = eq == std::string::npos ? "" : o.substr(0, eq);  // alive while `end` is read
    char* end = nullptr;
    const double t = when.empty() ? -1 : std::strtod(when.c_str(), &end);
    if (eq == std::string::npos || !(t >= 0) || *end != '\0' || o.size() == eq + 1) {
      std::cerr << "iq_run: --at '" << o << "': give T=COMMAND with T >= 0 simulated seconds\n";
      return 2;
    }
    at_commands.push_back({t, o.substr(eq + 1)});
  }
  if (lcm_port_override > 0) {
    if (lcm_port_override > 65535) {
      std::cerr << "iq_run: --lcm-port must be in 1..65535\n";
      return 2;
    }
    lcm_url = "udpm://239.255.76.67:" + std::to_string(lcm_port_override) + "?ttl=0";
  }
  if (!lcm_url_override.empty()) lcm_url = lcm_url_override;
  if (check_only) {
    const fs::path bin_dir = fs::canonical("/proc/self/exe").parent_path();
    // Each check with where the scenario names what it checks, for the error.
    std::vector<std::pair<std::vector<std::string>, std::string>> checks{
        {{(bin_dir / "sim_ode").string(), "--world", world, "--check"}, scenario_path + ": world " + world}};
    for (const auto& r : robots) {
      std::vector<std::string> args{(bin_dir / "robot_agent").string(), "--config", r.config, "--id", r.id, "--check"};
      args.insert(args.end(), r.extra.begin(), r.extra.end());
      checks.emplace_back(args, r.where + ": robot " + r.id + " (its config and task)");
    }
    if (!auction_tasks.empty())
      checks.emplace_back(std::vector<std::string>{(bin_dir / "auctioneer").string(), "--tasks", auction_tasks, "--check"},
                          scenario_path + ": auction tasks " + auction_tasks);
    int bad = 0;
    for (const auto& [args, what] : checks) {
      const pid_t pid = fork();
      if (pid == 0) {
        std::vector<char*> argv_c;
        for (const auto& a : args) argv_c.push_back(const_cast<char*>(a.c_str()));
        argv_c.push_back(nullptr);
        execv(argv_c[0], argv_c.data());
        _exit(127);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        ++bad;
        std::cerr << what << ": invalid (the error above)\n";
      }
    }
    std::cout << scenario_path << ": " << (bad ? "INVALID (" + std::to_string(bad) + " checks failed)" : "ok") << "\n";
    return bad ? 2 : 0;
  }
  if (out_dir.empty()) out_dir = "out/" + name;
  fs::create_directories(out_dir + "/logs");
  out_dir = fs::absolute(out_dir).string();
  const fs::path bin = fs::canonical("/proc/self/exe").parent_path();
  if (ros_port <= 0) ros_port = FreePort();

  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
  std::map<std::string, std::string> env{
      {"PATH", "/usr/bin:/bin:/usr/sbin:/sbin"},
      {"ROS_MASTER_URI", "http://" + (ros_ip.empty() ? std::string("127.0.0.1") : ros_ip) + ":" + std::to_string(ros_port)},
      {"ROS_HOME", out_dir + "/ros_home"},
      {"ROS_LOG_DIR", out_dir + "/ros_home/log"},
      {"PYTHONPATH", ""}};
  if (!ros_ip.empty()) env["ROS_IP"] = ros_ip;
  int rc = 0;
  nlohmann::json fired_events = nlohmann::json::array();
  std::vector<std::string> auctioneer_args;
  std::map<std::string, std::vector<std::string>> robot_args;  // each robot_agent's command, for restarts
  std::size_t next_robot_kill = 0;
  struct RobotDown {
    std::string robot;
    double restart_wall{0};
    std::size_t record{0};  // index in robot_restarts
  };
  std::vector<RobotDown> robots_down;
  nlohmann::json robot_restarts = nlohmann::json::array();
  std::size_t next_kill = 0;
  double auctioneer_restart_at = -1;  // wall s of the pending restart
  double auctioneer_up_since = 0;     // wall s of the last (re)start
  nlohmann::json restarts = nlohmann::json::array();
  struct AssignLog {
    std::map<std::string, std::set<std::pair<int, std::string>>> won;  // task -> (auction, winner)
    std::map<std::string, std::set<std::string>> given_back;           // task -> FAILED/RELEASED/taken back
  } assign_log;
  try {
    if (auth_key)
      std::cerr << "iq_run: authenticated messages, team key " << auth_key_path << ", window " << auth_window << " s\n";
    else
      std::cerr << "iq_run: warning: no auth.key: robot and auction messages are neither sealed nor verified\n";
    std::cerr << "iq_run: scenario " << name << ", roscore on port " << ros_port << ", LCM " << lcm_url << "\n";
    Spawn("roscore", {"/usr/bin/roscore", "-p", std::to_string(ros_port)}, out_dir + "/logs/roscore.log", env);
    for (int i = 0; i < 200 && !PortOpen(ros_port) && !g_stop; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!PortOpen(ros_port)) throw std::runtime_error("roscore did not come up (see logs/roscore.log)");
    // The port can be open before the master answers (or be another process's): every node needs
    // /use_sim_time, so setting it is the check that the master works. A few tries, then an error
    // (a run without a master forms nothing and would look like a protocol failure).
    bool sim_time_set = false;
    for (int attempt = 0; attempt < 5 && !sim_time_set && !g_stop; ++attempt) {
      if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const pid_t ps = Spawn("rosparam", {"/usr/bin/rosparam", "set", "/use_sim_time", "true"},
                             out_dir + "/logs/rosparam.log", env);
      int status = 0;
      waitpid(ps, &status, 0);
      g_children.pop_back();
      sim_time_set = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    if (!sim_time_set)
      throw std::runtime_error("the ROS master on port " + std::to_string(ros_port) +
                               " does not answer: `rosparam set /use_sim_time true` failed 5 times (see logs/rosparam.log, "
                               "logs/roscore.log)");
    fs::remove(out_dir + "/run.lcm");
    Spawn("lcm-logger", {"/usr/bin/lcm-logger", "--lcm-url=" + lcm_url, "-f", out_dir + "/run.lcm"},
          out_dir + "/logs/lcm-logger.log", env);
    for (const auto& r : robots) {
      std::vector<std::string> args;
      if (const auto p = robot_prefix.find(r.id); p != robot_prefix.end()) args = p->second;
      for (const auto& a : {(bin / "robot_agent").string(), std::string("--config"), r.config, std::string("--id"), r.id,
                            std::string("--lcm-url"), lcm_url})
        args.push_back(a);
      args.insert(args.end(), r.extra.begin(), r.extra.end());
      args.insert(args.end(), auth_args.begin(), auth_args.end());
      if (seed_override >= 0) {
        const auto k = static_cast<long long>(&r - robots.data());
        args.insert(args.end(), {"--seed", std::to_string(seed_override * 100 + k)});
      }
      robot_args[r.id] = args;
      Spawn("robot_agent " + r.id, args, out_dir + "/logs/" + r.id + ".log", env);
    }
    std::vector<std::string> sim_args{(bin / "sim_ode").string(), "--world", world, "--rate-factor", Num(rate_factor),
                                      "--duration", Num(timeout + 10), "--lcm-url", lcm_url};
    if (seed_override >= 0) sim_args.insert(sim_args.end(), {"--seed", std::to_string(seed_override)});
    Spawn("sim_ode", sim_args, out_dir + "/logs/sim_ode.log", env);
    if (!auction_tasks.empty()) {
      fs::remove(out_dir + "/auction.json");
      std::vector<std::string> args{(bin / "auctioneer").string(), "--tasks", auction_tasks, "--lcm", lcm_url,
                                    "--log-json", out_dir + "/auction.json"};
      args.insert(args.end(), auction_args.begin(), auction_args.end());
      args.insert(args.end(), auth_args.begin(), auth_args.end());
      // The auctioneer's radio has the same faults as the robots' (the scenario's network:), its
      // own random stream after the robots' (seed * 1000 + 999).
      if (!network_args.empty()) {
        args.insert(args.end(), network_args.begin(), network_args.end());
        args.insert(args.end(), {"--net-seed", std::to_string(network_seed * 1000 + 999)});
      }
      if (!auctioneer_kill_at.empty()) auction_journal = true;
      if (auction_journal) {
        fs::remove(out_dir + "/auction.journal");
        fs::remove(out_dir + "/auction.journal.corrupt");
        args.insert(args.end(), {"--journal", out_dir + "/auction.journal"});
      }
      auctioneer_args = args;
      Spawn("auctioneer", args, out_dir + "/logs/auctioneer.log", env);
    } else if (!auctioneer_kill_at.empty()) {
      throw std::runtime_error("--auctioneer-kill-at: the scenario has no auction block");
    }

    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM " + lcm_url);
    // Every assignment with a winner, for the restart check: a task must not be won in two
    // auctions unless it failed or was released in between.
    lcm.subscribeFunction(
        iq::kAssignChannel, +[](const lcm::ReceiveBuffer* rb, const std::string&, AssignLog* l) {
          iq_lcm::task_assign_t m{};
          if (!iq_lcm::SafeDecode(rb->data, rb->data_size, m)) return;
          if (!m.winner.empty()) {
            l->won[m.task_id].insert({m.auction_id, m.winner});
            return;
          }
          // No winner for an auction the task was won in: taken back (its winner restarted).
          const auto w = l->won.find(m.task_id);
          if (w == l->won.end()) return;
          for (const auto& [auction, winner] : w->second)
            if (auction == m.auction_id) l->given_back[m.task_id].insert("auctioneer@" + std::to_string(auction));
        }, &assign_log);
    lcm.subscribeFunction(
        iq::kStatusChannel, +[](const lcm::ReceiveBuffer* rb, const std::string&, AssignLog* l) {
          iq_lcm::task_status_t m{};
          if (!iq_lcm::SafeDecode(rb->data, rb->data_size, m)) return;
          if (m.status == iq_lcm::task_status_t::FAILED || m.status == iq_lcm::task_status_t::RELEASED)
            l->given_back[m.task_id].insert(m.robot + "@" + std::to_string(m.utime));
        }, &assign_log);
    double sim_t = 0;
    std::set<std::string> done;
    // Raw handlers with SafeDecode: a corrupt datagram on the scenario's port is ignored, never
    // thrown out of the generated decoder.
    lcm.subscribeFunction(
        iq::kGroundTruthChannel, +[](const lcm::ReceiveBuffer* rb, const std::string&, double* t) {
          iq_lcm::ground_truth_t g{};
          if (iq_lcm::SafeDecode(rb->data, rb->data_size, g)) *t = static_cast<double>(g.utime) * 1e-6;
        }, &sim_t);
    // Tasks that ended: done, or failed (with the robot's reason); a failed task ends the wait
    // for it, and the run exits non-zero.
    // Each handler verifies on its own (its own replay state: both see every datagram).
    const iq::net::Authenticator::Options auth_options{auth_key, "iq_run", auth_window};
    struct Ended {
      std::set<std::string>* done;
      std::set<std::string> failed;
      iq::net::Authenticator auth;
    } ended{&done, {}, iq::net::Authenticator(auth_options)};
    lcm.subscribeFunction(
        iq::kStatusChannel, +[](const lcm::ReceiveBuffer* rb, const std::string& channel, Ended* e) {
          const iq::net::Opened o = e->auth.Unwrap(channel, rb->data, rb->data_size);
          iq_lcm::task_status_t msg{};
          if (!o.ok || !iq_lcm::SafeDecode(o.payload, o.size, msg)) return;
          const iq_lcm::task_status_t* s = &msg;
          if (s->status == iq_lcm::task_status_t::DONE && e->done->insert(s->task_id).second)
            std::cerr << "iq_run: task " << s->task_id << " (" << s->robot << ") done at t=" << s->utime * 1e-6 << " s\n";
          if (s->status == iq_lcm::task_status_t::FAILED && e->done->insert(s->task_id).second) {
            e->failed.insert(s->task_id);
            const auto d = nlohmann::json::parse(s->detail, nullptr, false);
            std::cerr << "iq_run: task " << s->task_id << " (" << s->robot << ") FAILED at t=" << s->utime * 1e-6
                      << " s: " << (d.is_object() && d.contains("reason") && d["reason"].is_string() ? d["reason"].get<std::string>() : "")
                      << "\n";
          }
        }, &ended);
    // The last coalition each task's robot reported (for events aimed at a task's helper).
    struct LastCoalition {
      std::map<std::string, std::pair<std::string, std::vector<std::string>>> by_task;  // task -> (robot, members)
      iq::net::Authenticator auth;
      struct Formed {
        double t;  // the robot's simulated time
        std::string robot;
        std::vector<std::string> members;
      };
      std::vector<Formed> history;  // every coalition reported, for the robot restarts
    } last{{}, iq::net::Authenticator(auth_options), {}};
    lcm.subscribeFunction(
        iq::kStatusChannel, +[](const lcm::ReceiveBuffer* rb, const std::string& channel, LastCoalition* l) {
          const iq::net::Opened o = l->auth.Unwrap(channel, rb->data, rb->data_size);
          iq_lcm::task_status_t s{};
          if (!o.ok || !iq_lcm::SafeDecode(o.payload, o.size, s)) return;
          const auto d = nlohmann::json::parse(s.detail, nullptr, false);
          if (!d.is_object() || d.value("event", "") != "coalition" || !d.contains("members") || !d["members"].is_array())
            return;
          std::vector<std::string> members;
          for (const auto& m : d["members"])
            if (m.is_string()) members.push_back(m.get<std::string>());
          l->by_task[s.task_id] = {s.robot, members};
          l->history.push_back({static_cast<double>(s.utime) * 1e-6, s.robot, members});
        }, &last);
    // Every robot's incarnations (heartbeat_t.incarnation) and when each was first heard: a
    // restarted robot is seen again when a heartbeat of a new incarnation arrives. This process
    // hears the group as every teammate does.
    struct Incarnations {
      std::map<std::string, int64_t> latest;                           // robot -> incarnation
      std::map<std::pair<std::string, int64_t>, double> first_heard_s;  // (robot, incarnation) -> sim s
      iq::net::Authenticator auth;
      const double* sim_t;
    } incarnations{{}, {}, iq::net::Authenticator(auth_options), &sim_t};
    lcm.subscribeFunction(
        iq::kHeartbeatChannel, +[](const lcm::ReceiveBuffer* rb, const std::string& channel, Incarnations* in) {
          const iq::net::Opened o = in->auth.Unwrap(channel, rb->data, rb->data_size);
          iq_lcm::heartbeat_t h{};
          if (!o.ok || !iq_lcm::SafeDecode(o.payload, o.size, h) || h.incarnation <= 0) return;
          in->first_heard_s.emplace(std::make_pair(h.robot, h.incarnation), static_cast<double>(h.utime) * 1e-6);
          auto& l = in->latest[h.robot];
          l = std::max(l, h.incarnation);
        }, &incarnations);
    const auto wall0 = std::chrono::steady_clock::now();
    double last_progress = -10;
    while (!g_stop) {
      lcm.handleTimeout(100);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (sim_t - last_progress >= 10) {
        last_progress = sim_t;
        std::cerr << "iq_run: t=" << static_cast<int>(sim_t) << " s simulated (" << static_cast<int>(wall)
                  << " s wall), tasks done " << std::count_if(done.begin(), done.end(), [&](const std::string& t) {
                       return task_ids.count(t) > 0;
                     }) << "/" << task_ids.size() << "\n";
      }
      for (auto& ev : events) {
        if (ev.fired || sim_t < ev.at_s) continue;
        std::string robot = ev.robot;
        if (!ev.helper_of.empty()) {
          const auto it = last.by_task.find(ev.helper_of);
          if (it == last.by_task.end()) continue;  // no coalition yet: wait for one
          for (const auto& m : it->second.second)
            if (m != it->second.first) { robot = m; break; }
          if (robot.empty()) continue;
        }
        ev.fired = true;
        std::cerr << "iq_run: t=" << sim_t << " s: " << ev.action << " " << robot
                  << (ev.sensor.empty() ? "" : " " + ev.sensor) << "\n";
        fired_events.push_back({{"at_s", sim_t}, {"action", ev.action}, {"robot", robot}, {"sensor", ev.sensor}});
        const std::string fault = ev.action == "kill" ? "{robot: " + robot + ", mode: die}"
                                                      : "{robot: " + robot + ", sensor: " + ev.sensor + ", mode: " + ev.mode + "}";
        if (ev.action == "kill") {
          for (auto& c : g_children) {
            if (c.name != "robot_agent " + robot || c.pid <= 0) continue;
            kill(-c.pid, SIGKILL);  // a crash: no goodbye, no more heartbeats
            waitpid(c.pid, nullptr, 0);
            c.pid = -1;
          }
        }
        const pid_t pub = Spawn("rostopic", {"/usr/bin/rostopic", "pub", "-1", "/sim/inject_fault", "std_msgs/String",
                                             "data: '" + fault + "'"},
                                out_dir + "/logs/inject_" + robot + ".log", env);
        (void)pub;
      }
      // The auctioneer's restarts: kill -9 (no summary, no goodbye), down for a while, then a new
      // process on the same journal.
      // A kill point that came due while it was down waits until it has been up 2 s (wall),
      // long enough to have read its journal: kill points of the protocol, not of its start-up.
      if (next_kill < auctioneer_kill_at.size() && auctioneer_restart_at < 0 && sim_t >= auctioneer_kill_at[next_kill] &&
          wall - auctioneer_up_since >= 2.0) {
        for (auto& c : g_children) {
          if (c.name != "auctioneer" || c.pid <= 0) continue;
          kill(-c.pid, SIGKILL);
          waitpid(c.pid, nullptr, 0);
          c.pid = -1;
        }
        std::cerr << "iq_run: t=" << sim_t << " s: kill -9 the auctioneer (" << next_kill + 1 << "/"
                  << auctioneer_kill_at.size() << ")\n";
        restarts.push_back({{"planned_s", auctioneer_kill_at[next_kill]}, {"killed_at_s", sim_t}});
        ++next_kill;
        auctioneer_restart_at = wall + auctioneer_down_s;
      }
      if (auctioneer_restart_at >= 0 && wall >= auctioneer_restart_at) {
        auctioneer_restart_at = -1;
        auctioneer_up_since = wall;
        const std::string log = out_dir + "/logs/auctioneer_" + std::to_string(restarts.size()) + ".log";
        Spawn("auctioneer", auctioneer_args, log, env);
        restarts.back()["restarted_at_s"] = sim_t;
        std::cerr << "iq_run: t=" << sim_t << " s: auctioneer restarted (" << log << ")\n";
      }
      // Robot restarts (issue 15, item 5): kill -9 (no goodbye, no release), down for
      // --robot-down-s, then the same command again: a new process with a new incarnation.
      while (next_robot_kill < robot_kills_plan.size() && sim_t >= robot_kills_plan[next_robot_kill].at_s) {
        const RobotKill& k = robot_kills_plan[next_robot_kill];
        const bool down = std::any_of(robots_down.begin(), robots_down.end(),
                                      [&](const RobotDown& d) { return d.robot == k.robot; });
        if (down) break;  // comes due once it is back
        for (auto& c : g_children) {
          if (c.name != "robot_agent " + k.robot || c.pid <= 0) continue;
          kill(-c.pid, SIGKILL);
          waitpid(c.pid, nullptr, 0);
          c.pid = -1;
        }
        const auto inc = incarnations.latest.find(k.robot);
        std::cerr << "iq_run: t=" << sim_t << " s: kill -9 robot_agent " << k.robot << " (" << next_robot_kill + 1
                  << "/" << robot_kills_plan.size() << ")\n";
        robot_restarts.push_back({{"robot", k.robot},
                                  {"planned_s", k.at_s},
                                  {"killed_at_s", sim_t},
                                  {"old_incarnation", inc == incarnations.latest.end() ? 0 : inc->second}});
        robots_down.push_back({k.robot, wall + robot_down_s, robot_restarts.size() - 1});
        ++next_robot_kill;
      }
      for (auto it = robots_down.begin(); it != robots_down.end();) {
        if (wall < it->restart_wall) {
          ++it;
          continue;
        }
        nlohmann::json& rec = robot_restarts[it->record];
        const std::string log = out_dir + "/logs/" + it->robot + "_restart" + std::to_string(it->record + 1) + ".log";
        Spawn("robot_agent " + it->robot, robot_args[it->robot], log, env);
        rec["restarted_at_s"] = sim_t;
        rec["log"] = log;
        std::cerr << "iq_run: t=" << sim_t << " s: robot_agent " << it->robot << " started again (" << log << ")\n";
        it = robots_down.erase(it);
      }
      for (auto& c : at_commands) {
        if (c.fired || sim_t < c.at_s) continue;
        c.fired = true;
        std::cerr << "iq_run: t=" << sim_t << " s: run '" << c.command << "'\n";
        const int n = static_cast<int>(fired_events.size());
        const pid_t pid = Spawn("at-command", {"/bin/sh", "-c", c.command},
                                out_dir + "/logs/at_" + std::to_string(n) + ".log", env);
        int status = 0;
        waitpid(pid, &status, 0);
        g_children.pop_back();
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (code != 0) std::cerr << "iq_run: the command exited " << code << " (logs/at_" << n << ".log)\n";
        fired_events.push_back({{"at_s", sim_t}, {"action", "command"}, {"command", c.command}, {"exit", code}});
      }
      std::size_t expected_done = 0;
      for (const auto& t : done) expected_done += task_ids.count(t);
      if (!task_ids.empty() && expected_done == task_ids.size()) {
        if (auctioneer_restart_at >= 0) {
          // Done while the auctioneer was down: it comes back (and hears the ends again) so
          // that its summary is written.
          auctioneer_restart_at = -1;
          Spawn("auctioneer", auctioneer_args, out_dir + "/logs/auctioneer_" + std::to_string(restarts.size()) + ".log", env);
          restarts.back()["restarted_at_s"] = sim_t;
          for (int i = 0; i < 30; ++i) lcm.handleTimeout(100);
        }
        // Let the logger catch the last heartbeats.
        for (int i = 0; i < 10; ++i) lcm.handleTimeout(100);
        if (!ended.failed.empty()) rc = 1;
        break;
      }
      if (sim_t >= timeout) {
        // Track tasks have no end of their own: they end at the timeout, and that is no failure.
        bool only_tracking = !track_tasks.empty();
        for (const auto& id : task_ids) only_tracking &= done.count(id) > 0 || track_tasks.count(id) > 0;
        std::cerr << "iq_run: timeout at t=" << sim_t << " s" << (only_tracking ? " (the end of the track tasks)" : "") << "\n";
        if (!only_tracking) rc = 1;
        break;
      }
      if (wall > 4 * timeout + 60) {
        std::cerr << "iq_run: wall-clock limit reached (simulation too slow)\n";
        rc = 1;
        break;
      }
      for (auto& c : g_children) {
        if (c.name == "sim_ode" && !Alive(c.pid)) {
          std::cerr << "iq_run: sim_ode exited (see logs/sim_ode.log)\n";
          g_stop = 1;
          rc = 1;
        }
        // A robot_agent that exits with an error of its own (a bad option or config, not a kill
        // of the scenario's, which is a signal) ends the run: waiting for its task would hang.
        if (c.name.rfind("robot_agent ", 0) == 0 && c.pid > 0) {
          int status = 0;
          if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
            c.pid = -1;
            if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
              const std::string id = c.name.substr(12);
              std::cerr << "iq_run: " << c.name << " exited with code " << WEXITSTATUS(status) << " (see logs/" << id
                        << ".log)\n";
              g_stop = 1;
              rc = 1;
            }
          }
        }
      }
    }
    // Issue 15, item 5: when each restarted robot was heard again (its first heartbeat of a
    // new incarnation, at its own simulated time), and when a coalition with it formed again.
    for (auto& rec : robot_restarts) {
      const std::string robot = rec["robot"];
      const int64_t old_inc = rec["old_incarnation"];
      const double killed = rec["killed_at_s"];
      if (!rec.contains("restarted_at_s")) {
        rec["seen_again"] = false;
        continue;
      }
      std::optional<double> seen;
      int64_t new_inc = 0;
      for (const auto& [key, t] : incarnations.first_heard_s)
        if (key.first == robot && key.second > old_inc && t >= killed && (!seen || t < *seen)) {
          seen = t;
          new_inc = key.second;
        }
      rec["seen_again"] = seen.has_value();
      if (seen) {
        rec["new_incarnation"] = new_inc;
        rec["seen_again_at_s"] = *seen;
        rec["seen_again_after_kill_s"] = *seen - killed;
        rec["seen_again_after_restart_s"] = *seen - rec["restarted_at_s"].get<double>();
        for (const auto& f : last.history) {
          if (f.t < *seen) continue;
          if (f.robot != robot && std::find(f.members.begin(), f.members.end(), robot) == f.members.end()) continue;
          if (f.members.size() < 2) continue;
          rec["coalition_again_at_s"] = f.t;
          rec["coalition_again"] = {{"robot", f.robot}, {"members", f.members}};
          break;
        }
      }
    }
    if (g_stop && rc == 0) rc = 130;
  } catch (const std::exception& e) {
    std::cerr << "iq_run: " << e.what() << "\n";
    rc = 3;
  }
  StopAll();
  try {
    // The scenario gives the picture its walls, obstacles and cameras; if it cannot be read
    // (it was read above, so hardly), the report is still written, without them.
    nlohmann::json report;
    try {
      report = iq::node::BuildReport(out_dir + "/run.lcm", out_dir, &expected, scenario_path, auth_key, auth_window);
    } catch (const iq::node::SceneError& e) {
      std::cerr << "iq_run: report without the world: " << e.what() << "\n";
      report = iq::node::BuildReport(out_dir + "/run.lcm", out_dir, &expected, "", auth_key, auth_window);
    }
    bool rewrite = false;
    if (!network_json.is_null()) {
      report["network"] = network_json;
      rewrite = true;
    }
    if (!fired_events.empty()) {
      report["events"] = fired_events;
      rewrite = true;
    }
    // Issue 15, items 4 and 5: what the restarts cost. A task assigned twice: won in more
    // auctions than one plus the times it was given back (FAILED, RELEASED, taken back by the
    // auctioneer from a restarted winner).
    nlohmann::json twice = nlohmann::json::array();
    for (const auto& [task, won] : assign_log.won) {
      std::set<int> auctions;
      for (const auto& w : won) auctions.insert(w.first);
      const auto gb = assign_log.given_back.find(task);
      const std::size_t allowed = 1 + (gb == assign_log.given_back.end() ? 0 : gb->second.size());
      if (auctions.size() > allowed) twice.push_back(task);
    }
    if (!auctioneer_kill_at.empty()) {
      report["auctioneer_restarts"] = {{"planned_s", auctioneer_kill_at}, {"kills", restarts},
                                       {"down_s", auctioneer_down_s}, {"assigned_twice", twice}};
      rewrite = true;
    }
    if (!robot_kills_plan.empty()) {
      report["robot_restarts"] = {{"planned", nlohmann::json::array()}, {"kills", robot_restarts},
                                  {"down_s", robot_down_s}};
      if (!auction_tasks.empty()) report["robot_restarts"]["assigned_twice"] = twice;
      for (const auto& k : robot_kills_plan)
        report["robot_restarts"]["planned"].push_back({{"robot", k.robot}, {"at_s", k.at_s}});
      rewrite = true;
    }
    if (!auction_tasks.empty()) {
      // The auctioneer's own summary (rounds, bids, assignments, IMS tasks), written on SIGINT.
      std::ifstream in(out_dir + "/auction.json");
      const auto a = nlohmann::json::parse(in, nullptr, false);
      report["auction"] = a.is_discarded() ? nlohmann::json{{"error", "no auction.json (see logs/auctioneer.log)"}} : a;
      rewrite = true;
    }
    if (rewrite) std::ofstream(out_dir + "/report.json") << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    int ok = 0, tracking = 0, running = 0;
    // A track task has no end of its own: it tracks until the timeout (report.json's tracking).
    for (const auto& t : report["tasks"]) {
      const bool track = t.value("ms_class", "") == "track";
      tracking += track;
      // explore and monitor (Fig. 7.2) have no end either: they run until the timeout unless they fail.
      const bool continuous = iq::exec::MsRegistry::Default().Continuous(t.value("ms_class", "")) &&
                              t.value("outcome", "") != "failed";
      running += continuous && !track;
      ok += t["outcome"] == "done" || track || continuous;
    }
    std::cerr << "iq_run: " << ok << "/" << report["tasks"].size() << " tasks done"
              << (tracking ? " (track tasks: tracked until the timeout)" : "")
              << (running ? " (explore/monitor tasks: ran until the timeout)" : "") << "; wrote " << out_dir
              << "/{run.lcm, report.json, trajectories.png, timeline.png}\n";
    if (rc == 0 && ok != static_cast<int>(report["tasks"].size())) rc = 1;
  } catch (const std::exception& e) {
    std::cerr << "iq_run: report: " << e.what() << "\n";
    if (rc == 0) rc = 3;
  }
  return rc;
}
