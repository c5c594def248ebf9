// agent_bench: time to coalition of the distributed search (Alg. 2) for a column of N robots
// (Fig. 7.3), each robot its own process on real LCM multicast; and agent CPU and memory at
// steady state. The robots' sensing is fixed (robot i sees robot i+1 ahead, only the front robot
// has a GPS): this measures the search and the network layer alone; the end-to-end run with the
// simulator and perception is `iq_run config/scenarios/column_*.yaml`.
// Each sighting's quality is the sensor quality model of Sec. 4.1.2 at the column's spacing, dead
// ahead (bearing 0; --quality-form, --a, --range, --fov-deg); the front robot's GPS has quality 1.
// The defaults are Fig. 7.30/7.31's setting (Sec. 7.5.1): Eq. 4.1 with a = 0.5, l_max = 4 m,
// theta_max = 90 degrees (the 180 degree, 4 m fiducial of Sec. 7.5) and 2 m between robots give
// 0.75 per sighting, so the back robot's coalition quality is 0.75^(N-1) for N robots.
#include <CLI/CLI.hpp>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <numeric>
#include <sstream>
#include <thread>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/lcm_transport.hpp"
#include "iq/core/config.hpp"
#include "iq/core/iq_measure.hpp"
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
  double steady_sent_per_s{0}, steady_received_per_s{0};  ///< over the steady-state window
  double quality{-1};  ///< the back robot's coalition quality at set-up
};

/// The column's geometry and sensor model.
struct Column {
  double spacing{2.0};
  iq::SensorModel model;
  double SightingQuality() const { return iq::SensorQuality(model, iq::Polar{spacing, 0.0}); }
};

/// One robot of the column, run in a child process. Robot 0 is at the back, robot n-1 in front.
std::size_t g_max_pos = 5000;  ///< AgentConfig::max_potential_solutions (--max-pos)
double g_unsolved_period_s = 0.5;  ///< AgentConfig::unsolved_period_s (--unsolved-period)
double g_temporary_period_s = -1.0;  ///< AgentConfig::temporary_provide_period_s (--temporary-period; <0: its default)

/// Shared between the robots of one run (an anonymous shared mapping made before the fork): the
/// back robot sets it when its coalition forms. The other robots keep running until then (or
/// the timeout): before, each left after --settle + --steady seconds whatever the back robot's
/// state, so a search that needed longer lost its helpers and could never finish (issue 18:
/// "no coalition beyond 11 robots" was this at --settle 3 --steady 1).
struct RunShared {
  volatile int coalition_formed{0};
};
RunShared* g_shared = nullptr;

void RunRobot(int index, int n, const std::string& url, double tg, double tc, double steady_s,
              double settle_s, double timeout_s, const Column& column, int out_fd) {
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
  cfg.max_potential_solutions = g_max_pos;
  cfg.unsolved_period_s = g_unsolved_period_s;
  if (g_temporary_period_s >= 0) cfg.temporary_provide_period_s = g_temporary_period_s;
  iq::agent::LcmTransport transport(url, id, Types());
  if (!transport.good()) _exit(3);
  iq::agent::CoalitionAgent agent(r, iq::SchemaCosts{}, iq::EntityCatalog{}, iq::ReasoningOptions{},
                                  cfg, transport);
  transport.SetSink(&agent);
  auto sense = [&](double now) {
    std::vector<iq::agent::SensedValue> v;
    if (index + 1 < n)
      v.push_back({iq::ParseInstance("F_R(c" + std::to_string(index + 1) + ", local)"), "fiducial",
                   {column.spacing, 0.0, 0.0}, column.SightingQuality()});
    if (index == n - 1)
      v.push_back({iq::ParseInstance("F_G(local)"), "gps", {index * column.spacing, 0, 0}, 1.0});
    agent.UpdateSensed(std::move(v), now);
  };
  // Let every process join the multicast group before the search starts.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double start = Now();
  sense(start);
  if (index == 0) agent.StartMs("goto", {iq::ParseInstance("F_G(local)")}, start);
  Result res;
  double steady_from = -1, cpu_from = 0, formed_at = -1;
  long sent_from = 0, received_from = 0;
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
      res.quality = agent.coalition()->quality;
      g_shared->coalition_formed = 1;
      formed_at = now;
    }
    if (index != 0 && formed_at < 0 && g_shared->coalition_formed) formed_at = now;
    // Steady state: after the back robot's coalition formed and the temporary activations
    // expired (--settle after the start, and at least 1 s after the coalition formed).
    if (steady_from < 0 && formed_at >= 0 && now - start > settle_s && now - formed_at >= 1.0) {
      steady_from = now;
      cpu_from = CpuSeconds();
      sent_from = agent.stats().messages_sent;
      received_from = agent.stats().messages_received;
    }
    if (steady_from >= 0 && now - steady_from >= steady_s) break;
  }
  if (steady_from >= 0) {
    const double span = std::max(1e-9, Now() - steady_from);
    res.cpu_fraction = (CpuSeconds() - cpu_from) / span;
    res.steady_sent_per_s = (agent.stats().messages_sent - sent_from) / span;
    res.steady_received_per_s = (agent.stats().messages_received - received_from) / span;
  }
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
  int n_min = 2, n_max = 10, runs = 3, port = 7790, port_span = 50;
  double tg = 0.0, tc = 0.0, steady = 3.0, settle = 6.0, timeout = 60.0;
  std::string csv, png, quality_form = "weighted_sum";
  Column column;
  double fov_deg = 180.0;
  app.add_option("--min", n_min, "smallest column")->check(CLI::Range(2, 30));
  app.add_option("--max", n_max, "largest column")->check(CLI::Range(2, 30));
  app.add_option("--runs", runs, "runs per column size")->check(CLI::PositiveNumber);
  app.add_option("--tg", tg, "T_G, seconds between checking consecutive potential solutions");
  app.add_option("--tc", tc, "T_C, seconds between processing queued messages");
  app.add_option("--steady", steady, "seconds of steady state measured after the coalition forms");
  app.add_option("--settle", settle, "seconds after the start before steady state is measured "
                                     "(requests expire after 5 s; at least 1 s after the back robot's "
                                     "coalition formed; every robot runs until then or --timeout)");
  app.add_option("--timeout", timeout, "give up after this many seconds per run");
  app.add_option("--unsolved-period", g_unsolved_period_s,
                 "AgentConfig::unsolved_period_s of every robot (0: every provide period; docs/scaling.md "
                 "was measured with 0.5)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--temporary-period", g_temporary_period_s,
                 "AgentConfig::temporary_provide_period_s of every robot (0: every provide period; "
                 "default: the AgentConfig default)")
      ->check(CLI::Range(0.0, 2.0));
  app.add_option("--max-pos", g_max_pos, "AgentConfig::max_potential_solutions of every robot")->check(CLI::PositiveNumber);
  app.add_option("--port", port, "LCM multicast port (run i uses port + i modulo --port-span)");
  app.add_option("--port-span", port_span, "number of ports the runs cycle through")->check(CLI::PositiveNumber);
  app.add_option("--spacing", column.spacing, "metres between adjacent robots (centre to centre)")
      ->check(CLI::PositiveNumber);
  app.add_option("--quality-form", quality_form,
                 "sensor quality model: weighted_sum (Eq. 4.1) or product (Sec. 7.2)")
      ->check(CLI::IsMember({"weighted_sum", "product"}));
  app.add_option("--a", column.model.a, "weighting factor a of Eq. 4.1")->check(CLI::Range(0.0, 1.0));
  app.add_option("--range", column.model.max_range, "l_max, the fiducial's range (m)")->check(CLI::PositiveNumber);
  app.add_option("--fov-deg", fov_deg, "the fiducial's field of view (theta_max is half of it)")
      ->check(CLI::Range(1.0, 360.0));
  app.add_option("--csv", csv, "also write the rows as CSV to this file");
  app.add_option("--png", png,
                 "also plot mean time to coalition and the back robot's coalition quality against the "
                 "number of followers N - 1 (Fig. 7.31; Fig. 7.3 is the time against N) as PNG");
  CLI11_PARSE(app, argc, argv);
  column.model.form = quality_form == "product" ? iq::SensorModel::QualityForm::kProduct
                                                : iq::SensorModel::QualityForm::kWeightedSum;
  column.model.max_angle = fov_deg / 2 * M_PI / 180.0;
  std::printf("sighting quality %.4f (spacing %.2f m, %s, a %.2f, l_max %.2f m, theta_max %.1f deg)\n",
              column.SightingQuality(), column.spacing, quality_form.c_str(), column.model.a,
              column.model.max_range, fov_deg / 2);

  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    csv_out << "n,followers,run,time_to_coalition_s,members,quality,quality_0_75_pow,back_cpu_fraction,"
               "max_cpu_fraction,max_rss_kb,messages_sent_back,messages_sent_per_robot,messages_received_per_robot,"
               "messages_sent_max,steady_sent_per_s_per_robot,steady_received_per_s_per_robot\n";
  }
  std::printf("%3s %4s %10s %8s %8s %10s %10s %10s %10s %10s %10s %10s %10s\n", "N", "run", "T_coal(s)", "members",
              "quality", "cpu_back", "cpu_max", "rss_kB", "sent/robot", "recv/robot", "sent_max", "steady_tx/s",
              "steady_rx/s");
  int run_index = 0;
  std::vector<double> ns, means, sds, qn, qmean, qref;
  for (int n = n_min; n <= n_max; ++n) {
    std::vector<double> times, qualities;
    for (int run = 0; run < runs; ++run, ++run_index) {
      const std::string url = "udpm://239.255.76.67:" + std::to_string(port + run_index % port_span) + "?ttl=0";
      void* mem = mmap(nullptr, sizeof(RunShared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
      if (mem == MAP_FAILED) {
        std::perror("agent_bench: mmap");
        return 1;
      }
      g_shared = new (mem) RunShared{};
      std::vector<pid_t> pids;
      std::vector<int> fds;
      for (int i = 0; i < n; ++i) {
        int p[2];
        if (pipe(p) != 0) return 1;
        const pid_t pid = fork();
        if (pid == 0) {
          close(p[0]);
          RunRobot(i, n, url, tg, tc, steady, settle, timeout, column, p[1]);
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
      munmap(mem, sizeof(RunShared));
      g_shared = nullptr;
      double cpu_max = 0;
      long rss = 0;
      double sent = 0, received = 0;
      long sent_max = 0;
      double steady_sent = 0, steady_received = 0;
      for (const auto& r : results) {
        cpu_max = std::max(cpu_max, r.cpu_fraction);
        rss = std::max(rss, r.max_rss_kb);
        sent += static_cast<double>(r.messages_sent) / n;
        received += static_cast<double>(r.messages_received) / n;
        sent_max = std::max(sent_max, r.messages_sent);
        steady_sent += r.steady_sent_per_s / n;
        steady_received += r.steady_received_per_s / n;
      }
      std::printf("%3d %4d %10.3f %8d %8.4f %9.2f%% %9.2f%% %10ld %10.1f %10.1f %10ld %10.1f %10.1f\n", n, run,
                  results[0].time_to_coalition_s, results[0].members, results[0].quality,
                  100 * results[0].cpu_fraction, 100 * cpu_max, rss, sent, received, sent_max, steady_sent,
                  steady_received);
      std::fflush(stdout);
      std::fprintf(stderr, "agent_bench: N=%d run %d/%d done\n", n, run + 1, runs);
      if (results[0].time_to_coalition_s >= 0) {
        times.push_back(results[0].time_to_coalition_s);
        qualities.push_back(results[0].quality);
      }
      if (csv_out) csv_out << n << "," << n - 1 << "," << run << "," << results[0].time_to_coalition_s << ","
                           << results[0].members << "," << results[0].quality << "," << std::pow(0.75, n - 1)
                           << "," << results[0].cpu_fraction << "," << cpu_max << "," << rss << ","
                           << results[0].messages_sent << "," << sent << "," << received << "," << sent_max << ","
                           << steady_sent << "," << steady_received << "\n";
    }
    if (!times.empty()) {
      const double mean = std::accumulate(times.begin(), times.end(), 0.0) / times.size();
      double var = 0;
      for (double t : times) var += (t - mean) * (t - mean);
      ns.push_back(n);
      means.push_back(mean);
      sds.push_back(times.size() > 1 ? std::sqrt(var / (times.size() - 1)) : 0.0);
      qn.push_back(n - 1);
      qmean.push_back(std::accumulate(qualities.begin(), qualities.end(), 0.0) / qualities.size());
      qref.push_back(std::pow(0.75, n - 1));
    }
  }
  if (!png.empty()) {
#ifdef IQ_HAVE_PLOT
    namespace plot = iq::alloc::plot;
    cv::Mat fig = plot::NewFigure(1400, 560, "Fig. 7.31: a line of followers behind one leader");
    std::vector<double> followers;
    for (double x : ns) followers.push_back(x - 1);
    plot::Panel panel;
    panel.title = "time to the grand coalition, T_G = " + std::to_string(tg).substr(0, 4) +
                  " s, T_C = " + std::to_string(tc).substr(0, 4) + " s";
    panel.x_label = "followers (N)";
    panel.y_label = "seconds (mean +/- sd)";
    panel.y_min = 0.0;
    panel.series.push_back(plot::Series{"last follower", plot::MethodColor(0), followers, means, sds, true, 0});
    plot::DrawPanel(fig, cv::Rect(0, 50, 700, 500), panel);
    plot::Panel qp;
    qp.title = "coalition quality";
    qp.x_label = "followers (N)";
    qp.y_label = "quality";
    qp.y_min = 0.0;
    qp.series.push_back(plot::Series{"measured (mean)", plot::MethodColor(1), qn, qmean, {}, true, 0});
    qp.series.push_back(plot::Series{"dissertation 0.75^N", plot::MethodColor(2), qn, qref, {}, false, 1});
    plot::DrawPanel(fig, cv::Rect(700, 50, 700, 500), qp);
    plot::Save(fig, png);
#else
    std::fprintf(stderr, "agent_bench: built without the plotting code (IQ_BUILD_ALLOCATION=OFF)\n");
    return 2;
#endif
  }
  return 0;
}
