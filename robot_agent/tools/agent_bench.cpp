// agent_bench: time to coalition of the distributed search (Alg. 2) for a column of N robots
// (Fig. 7.3), each robot its own process on real LCM multicast; and agent CPU and memory at
// steady state. The robots' sensing is fixed (robot i sees robot i+1 ahead, only the front robot
// has a GPS): this measures the search and the network layer alone; the end-to-end run with the
// simulator and perception is `iq_run config/scenarios/column_*.yaml`.
#include <CLI/CLI.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <thread>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/lcm_transport.hpp"
#include "iq/core/config.hpp"
#ifdef IQ_HAVE_PLOT
#include "plot.hpp"
#endif

#ifndef IQ_SOURCE_DIR
#define IQ_SOURCE_DIR "."
#endif

namespace {

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_utime.tv_usec * 1e-6 + u.ru_stime.tv_sec + u.ru_stime.tv_usec * 1e-6;
}

iq::TypeRegistry Types() {
  iq::TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

struct Result {
  double time_to_coalition_s{-1};
  int members{0};
  double cpu_fraction{0};
  long max_rss_kb{0};
  long messages_sent{0}, messages_received{0};
};

/// One robot of the column, run in a child process. Robot 0 is at the back, robot n-1 in front.
void RunRobot(int index, int n, const std::string& url, double tg, double tc, double steady_s,
              double settle_s, double timeout_s, int out_fd) {
  const std::string id = "c" + std::to_string(index);
  iq::RobotCapabilities r;
  r.id = id;
  r.sensors.push_back(iq::SensorSpec{"fiducial", {iq::ParseInstance("F_R(X, local)")}, std::nullopt});
  if (index == n - 1) r.sensors.push_back(iq::SensorSpec{"gps", {iq::ParseInstance("F_G(local)")}, std::nullopt});
  r.rules = iq::LoadRulesFile(std::string(IQ_SOURCE_DIR) + "/config/rules/table3_1.rules", Types());
  iq::agent::AgentConfig cfg;
  cfg.robot_id = id;
  cfg.t_g = tg;
  cfg.t_c = tc;
  cfg.search_time_s = 0.0;
  iq::agent::LcmTransport transport(url, id, Types());
  if (!transport.good()) _exit(3);
  iq::agent::CoalitionAgent agent(r, iq::SchemaCosts{}, iq::EntityCatalog{}, iq::ReasoningOptions{},
                                  cfg, transport);
  transport.SetSink(&agent);
  auto sense = [&](double now) {
    std::vector<iq::agent::SensedValue> v;
    if (index + 1 < n)
      v.push_back({iq::ParseInstance("F_R(c" + std::to_string(index + 1) + ", local)"), "fiducial",
                   {1.0, 0.0, 0.0}, 0.9});
    if (index == n - 1) v.push_back({iq::ParseInstance("F_G(local)"), "gps", {double(index), 0, 0}, 1.0});
    agent.UpdateSensed(std::move(v), now);
  };
  // Let every process join the multicast group before the search starts.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double start = Now();
  sense(start);
  if (index == 0) agent.StartMs("goto", {iq::ParseInstance("F_G(local)")}, start);
  Result res;
  double steady_from = -1, cpu_from = 0;
  const double end = start + timeout_s;
  while (Now() < end) {
    const double now = Now();
    sense(now);
    transport.Handle(5, now);
    agent.Step(now);
    if (index == 0 && res.time_to_coalition_s < 0 &&
        agent.state() == iq::agent::CoalitionAgent::State::kExecuting) {
      res.time_to_coalition_s = now - start;
      res.members = static_cast<int>(agent.coalition()->members.size());
    }
    // Steady state: after the coalition formed and the temporary activations expired.
    if (steady_from < 0 && (index != 0 || res.time_to_coalition_s >= 0) && now - start > settle_s) {
      steady_from = now;
      cpu_from = CpuSeconds();
    }
    if (steady_from >= 0 && now - steady_from >= steady_s) break;
  }
  if (steady_from >= 0) res.cpu_fraction = (CpuSeconds() - cpu_from) / std::max(1e-9, Now() - steady_from);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  res.max_rss_kb = u.ru_maxrss;
  res.messages_sent = agent.stats().messages_sent;
  res.messages_received = agent.stats().messages_received;
  if (write(out_fd, &res, sizeof(res)) != static_cast<ssize_t>(sizeof(res))) _exit(4);
  _exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"agent_bench: time to coalition for a column of N robots (Zhang 2012, Fig. 7.3), one\n"
               "process per robot on real LCM multicast, and agent CPU / memory at steady state."};
  int n_min = 2, n_max = 10, runs = 3, port = 7790;
  double tg = 0.0, tc = 0.0, steady = 3.0, settle = 6.0, timeout = 60.0;
  std::string csv, png;
  app.add_option("--min", n_min, "smallest column")->check(CLI::Range(2, 30));
  app.add_option("--max", n_max, "largest column")->check(CLI::Range(2, 30));
  app.add_option("--runs", runs, "runs per column size")->check(CLI::PositiveNumber);
  app.add_option("--tg", tg, "T_G, seconds between checking consecutive potential solutions");
  app.add_option("--tc", tc, "T_C, seconds between processing queued messages");
  app.add_option("--steady", steady, "seconds of steady state measured after the coalition forms");
  app.add_option("--settle", settle, "seconds after the start before steady state is measured "
                                     "(requests expire after 5 s)");
  app.add_option("--timeout", timeout, "give up after this many seconds per run");
  app.add_option("--port", port, "LCM multicast port (each run uses port + run index)");
  app.add_option("--csv", csv, "also write the rows as CSV to this file");
  app.add_option("--png", png, "also plot mean time to coalition against N (Fig. 7.3, top) as PNG");
  CLI11_PARSE(app, argc, argv);

  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    csv_out << "n,run,time_to_coalition_s,members,back_cpu_fraction,max_cpu_fraction,max_rss_kb,messages_sent_back\n";
  }
  std::printf("%3s %4s %10s %8s %10s %10s %10s\n", "N", "run", "T_coal(s)", "members", "cpu_back", "cpu_max", "rss_kB");
  int run_index = 0;
  std::vector<double> ns, means, sds;
  for (int n = n_min; n <= n_max; ++n) {
    std::vector<double> times;
    for (int run = 0; run < runs; ++run, ++run_index) {
      const std::string url = "udpm://239.255.76.67:" + std::to_string(port + run_index % 50) + "?ttl=0";
      std::vector<pid_t> pids;
      std::vector<int> fds;
      for (int i = 0; i < n; ++i) {
        int p[2];
        if (pipe(p) != 0) return 1;
        const pid_t pid = fork();
        if (pid == 0) {
          close(p[0]);
          RunRobot(i, n, url, tg, tc, steady, settle, timeout, p[1]);
        }
        close(p[1]);
        pids.push_back(pid);
        fds.push_back(p[0]);
      }
      std::vector<Result> results(n);
      for (int i = 0; i < n; ++i) {
        if (read(fds[i], &results[i], sizeof(Result)) != static_cast<ssize_t>(sizeof(Result)))
          results[i].time_to_coalition_s = -2;
        close(fds[i]);
        int status = 0;
        waitpid(pids[i], &status, 0);
      }
      double cpu_max = 0;
      long rss = 0;
      for (const auto& r : results) {
        cpu_max = std::max(cpu_max, r.cpu_fraction);
        rss = std::max(rss, r.max_rss_kb);
      }
      std::printf("%3d %4d %10.3f %8d %9.2f%% %9.2f%% %10ld\n", n, run, results[0].time_to_coalition_s,
                  results[0].members, 100 * results[0].cpu_fraction, 100 * cpu_max, rss);
      std::fflush(stdout);
      std::fprintf(stderr, "agent_bench: N=%d run %d/%d done\n", n, run + 1, runs);
      if (results[0].time_to_coalition_s >= 0) times.push_back(results[0].time_to_coalition_s);
      if (csv_out) csv_out << n << "," << run << "," << results[0].time_to_coalition_s << "," << results[0].members
                           << "," << results[0].cpu_fraction << "," << cpu_max << "," << rss << ","
                           << results[0].messages_sent << "\n";
    }
    if (!times.empty()) {
      const double mean = std::accumulate(times.begin(), times.end(), 0.0) / times.size();
      double var = 0;
      for (double t : times) var += (t - mean) * (t - mean);
      ns.push_back(n);
      means.push_back(mean);
      sds.push_back(times.size() > 1 ? std::sqrt(var / (times.size() - 1)) : 0.0);
    }
  }
  if (!png.empty()) {
#ifdef IQ_HAVE_PLOT
    namespace plot = iq::alloc::plot;
    cv::Mat fig = plot::NewFigure(900, 560, "Time to the last robot's coalition, column of N robots");
    plot::Panel panel;
    panel.title = "T_G = " + std::to_string(tg).substr(0, 4) + " s, T_C = " + std::to_string(tc).substr(0, 4) + " s";
    panel.x_label = "robots in the column (N)";
    panel.y_label = "seconds (mean +/- sd)";
    panel.y_min = 0.0;
    panel.series.push_back(plot::Series{"back robot", plot::MethodColor(0), ns, means, sds, true, 0});
    plot::DrawPanel(fig, cv::Rect(0, 50, 900, 500), panel);
    plot::Save(fig, png);
#else
    std::fprintf(stderr, "agent_bench: built without the plotting code (IQ_BUILD_ALLOCATION=OFF)\n");
    return 2;
#endif
  }
  return 0;
}
