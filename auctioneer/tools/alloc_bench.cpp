// alloc_bench: reproduces the simulation study of Zhang 2012, Sec. 7.3 and 7.4 (Figures 7.19 to
// 7.29, Tables 7.8 to 7.16), and measures the speed targets of issue 3 (--experiment speed).
//   alloc_bench --experiment NAME [--runs N] [--seed S] [--out DIR]
// For every point: per method the mean, standard deviation and worst performance ratio against
// the CBC optimum, and paired t-tests (alpha = 0.05). Writes NAME.csv, NAME_ttests.csv, NAME.png
// and NAME.md into DIR; progress on stderr. Exit code 2 on bad arguments.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/fleet.hpp"
#include "iq/alloc/memory.hpp"
#include "iq/alloc/generators.hpp"
#include "iq/alloc/optimum.hpp"
#include "iq/alloc/stats.hpp"
#include "plot.hpp"

namespace {

using namespace iq::alloc;
using Clock = std::chrono::steady_clock;

const Method kMethods[] = {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentric,
                           Method::kResourceCentricApprox};
const char* const kLabels[] = {"AU", "MU", "RC", "RCA"};

double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t HashName(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

/// One figure of the study.
struct Experiment {
  std::string name;         ///< "fig7.20"
  std::string figure;       ///< "7.20"
  std::string title;
  std::string x_label;
  std::string settings;     ///< human-readable description for the report
  std::vector<double> xs;
  bool td{false};
  enum Kind { kRatio, kTime } kind{kRatio};
  std::vector<int> time_methods;  ///< for kTime: indices into kMethods
  std::function<Problem(double x, std::mt19937_64& rng)> make;
};

RandomInstanceSpec Spec720() {
  RandomInstanceSpec s;
  s.capabilities = 7;
  s.max_coalition_size = 5;
  s.tasks = 10;
  return s;
}

std::vector<Experiment> Experiments() {
  std::vector<Experiment> ex;
  const std::vector<double> robots8{6, 8, 10, 12, 14, 16, 18, 20};
  const std::vector<double> robots5{8, 10, 12, 14, 16};
  const std::vector<double> ks{3, 5, 7, 9, 11};
  auto random_config = [](bool td, double cap_max, bool random_cost) {
    return [=](double x, std::mt19937_64& rng) {
      RandomInstanceSpec s = Spec720();
      s.robots = static_cast<int>(x);
      s.robot_capability_max = cap_max;
      s.dependencies = td;
      s.random_cost = random_cost;
      return GenerateRandomInstance(s, rng);
    };
  };
  auto vary_k = [](bool td) {
    return [=](double x, std::mt19937_64& rng) {
      RandomInstanceSpec s = Spec720();
      s.robots = 12;
      s.max_coalition_size = static_cast<int>(x);
      s.dependencies = td;
      return GenerateRandomInstance(s, rng);
    };
  };
  const std::string base =
      "7 capabilities, each present/required with p = 0.5, values U[0, 8], W U[0, 1], rewards "
      "U[100, 200], Cost = 4n, 10 tasks, k = 5";
  const std::string deps =
      "; dependencies: |Gamma^p|, |Gamma^r| uniform in {0, 1, 2}, each other task with p = 0.2, "
      "v_D^r U[0, 100], v_D^p U[200, 400]";
  ex.push_back({"fig7.19", "7.19", "Limited capability resources", "robots with common capabilities",
                "2 limited capabilities x 2 robots, 2 common capabilities, one capability (value 1) per "
                "robot, k = 3, W = 0, Cost = 4n; 5 tasks needing both limited + one common (reward "
                "U[110, 120]) and 5 needing one limited + both common (reward U[100, 110])",
                {2, 4, 6, 8, 10, 12, 14, 16}, false, Experiment::kRatio, {},
                [](double x, std::mt19937_64& rng) {
                  return GenerateLimitedCapabilityInstance(static_cast<int>(x), 5, rng);
                }});
  ex.push_back({"fig7.20", "7.20", "Random configurations", "robots", base, robots8, false,
                Experiment::kRatio, {}, random_config(false, 8.0, false)});
  ex.push_back({"fig7.21a", "7.21(a)", "Less capable robots (robot values U[0, 4])", "robots",
                base + "; robot capability values U[0, 4]", robots8, false, Experiment::kRatio, {},
                random_config(false, 4.0, false)});
  ex.push_back({"fig7.21b", "7.21(b)", "More capable robots (robot values U[0, 12])", "robots",
                base + "; robot capability values U[0, 12]", robots8, false, Experiment::kRatio, {},
                random_config(false, 12.0, false)});
  ex.push_back({"fig7.22", "7.22", "Varying maximum coalition size", "k", base + "; 12 robots, k varies", ks,
                false, Experiment::kRatio, {}, vary_k(false)});
  ex.push_back({"fig7.23", "7.23", "Random Cost in [0, 4n]", "robots", base + "; Cost U[0, 4n] per (coalition, task)",
                robots5, false, Experiment::kRatio, {}, random_config(false, 8.0, true)});
  ex.push_back({"fig7.24", "7.24", "Task dependencies, random configurations", "robots", base + deps,
                robots8, true, Experiment::kRatio, {}, random_config(true, 8.0, false)});
  ex.push_back({"fig7.25", "7.25", "Task dependencies, varying coalition size", "k",
                base + deps + "; 12 robots, k varies", ks, true, Experiment::kRatio, {}, vary_k(true)});
  ex.push_back({"fig7.26", "7.26", "Task dependencies, random Cost", "robots",
                base + deps + "; Cost U[0, 4n]", robots5, true, Experiment::kRatio, {},
                random_config(true, 8.0, true)});
  ex.push_back({"fig7.27", "7.27", "Varying maximum v_D^p", "maximum v_D^p",
                base + deps + "; 12 robots; v_D^p U[200, max]", {400, 1300, 2200, 3100, 4000}, true,
                Experiment::kRatio, {}, [](double x, std::mt19937_64& rng) {
                  RandomInstanceSpec s = Spec720();
                  s.robots = 12;
                  s.dependencies = true;
                  s.vp_max = x;
                  return GenerateRandomInstance(s, rng);
                }});
  const std::vector<double> time_robots{4, 8, 12, 16, 20, 24};
  for (const bool td : {false, true}) {
    ex.push_back({td ? "fig7.28b" : "fig7.28a", td ? "7.28(b)" : "7.28(a)",
                  td ? "Time, AU / MU / RCA, ST-MR-IA-TD" : "Time, AU / MU / RCA, ST-MR-IA", "robots",
                  base + (td ? deps : std::string()), time_robots, td, Experiment::kTime, {0, 1, 3},
                  random_config(td, 8.0, false)});
  }
  for (const bool td : {false, true}) {
    ex.push_back({td ? "fig7.29b" : "fig7.29a", td ? "7.29(b)" : "7.29(a)",
                  td ? "Time, RC / RCA, ST-MR-IA-TD" : "Time, RC / RCA, ST-MR-IA", "robots",
                  base + (td ? deps : std::string()), time_robots, td, Experiment::kTime, {2, 3},
                  random_config(td, 8.0, false)});
  }
  return ex;
}

struct Options {
  int runs{100};
  std::uint64_t seed{1};
  std::string out{"alloc_results"};
  int points{0};
  double time_limit{120.0};
  std::string command;
};

std::string Fmt(double v, int decimals = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string XLabel(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

Allocation RunMethod(const AssignmentSpace& space, Method m, bool td) {
  return td ? SolveWithDependencies(space, m) : SolveGreedy(space, m);
}

const std::pair<int, int> kPairs[] = {{2, 0}, {2, 1}, {3, 0}, {3, 1}, {2, 3}, {0, 1}};

void RunRatio(const Experiment& e, const Options& o, std::vector<double> xs) {
  const std::filesystem::path dir(o.out);
  std::ofstream csv(dir / (e.name + ".csv"));
  csv << "x,method,mean_ratio,std_ratio,worst_ratio,runs,unproven_optima,mean_seconds,max_cbc_gap\n";
  std::ofstream tcsv(dir / (e.name + "_ttests.csv"));
  tcsv << "x,pair,t,df,p,significant\n";
  std::vector<std::vector<Summary>> summary(4);
  std::vector<std::string> sig(6);
  std::vector<double> opt_seconds;
  int unproven_total = 0;
  std::ostringstream table;
  table << "| " << e.x_label << " | AU mean ± sd (worst) | MU mean ± sd (worst) | RC mean ± sd (worst) | "
           "RCA mean ± sd (worst) | mean \\|M\\| | mean optimum | unproven | max CBC gap |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
  const auto start_all = Clock::now();
  for (std::size_t p = 0; p < xs.size(); ++p) {
    std::vector<std::vector<double>> ratio(4);
    std::vector<double> secs(4, 0.0);
    int unproven = 0;
    double max_gap = 0.0;  // (bound - incumbent) / bound over the unproven instances
    double mean_m = 0.0, mean_opt = 0.0, opt_time = 0.0;
    for (int r = 0; r < o.runs; ++r) {
      std::fprintf(stderr, "\r[%s] point %zu/%zu (%s = %s): run %d/%d   ", e.name.c_str(), p + 1, xs.size(),
                   e.x_label.c_str(), XLabel(xs[p]).c_str(), r + 1, o.runs);
      std::fflush(stderr);
      std::mt19937_64 rng(Mix(o.seed ^ HashName(e.name)) ^ Mix(p * 1000003ULL + r));
      const Problem pb = e.make(xs[p], rng);
      const AssignmentSpace space(pb);
      mean_m += space.size();
      OptimumOptions oo;
      oo.time_limit_seconds = o.time_limit;
      const auto t0 = Clock::now();
      const OptimumResult opt = SolveOptimum(space, e.td, oo);
      opt_time += Seconds(t0);
      const double best = opt.allocation.total_utility;
      if (!opt.proven_optimal) {
        ++unproven;
        if (opt.bound > 0.0) max_gap = std::max(max_gap, (opt.bound - best) / opt.bound);
      }
      mean_opt += best;
      for (int m = 0; m < 4; ++m) {
        const auto t1 = Clock::now();
        const Allocation a = RunMethod(space, kMethods[m], e.td);
        secs[m] += Seconds(t1);
        // With nothing assignable every method is optimal.
        ratio[m].push_back(best > 0.0 ? a.total_utility / best : 1.0);
      }
    }
    mean_m /= o.runs;
    mean_opt /= o.runs;
    opt_seconds.push_back(opt_time / o.runs);
    unproven_total += unproven;
    table << "| " << XLabel(xs[p]);
    for (int m = 0; m < 4; ++m) {
      const Summary s = Summarize(ratio[m]);
      summary[m].push_back(s);
      csv << XLabel(xs[p]) << "," << kLabels[m] << "," << Fmt(s.mean, 6) << "," << Fmt(s.stddev, 6) << ","
          << Fmt(s.min, 6) << "," << s.n << "," << unproven << "," << Fmt(secs[m] / o.runs, 6) << ","
          << Fmt(max_gap, 6) << "\n";
      table << " | " << Fmt(s.mean, 3) << " ± " << Fmt(s.stddev, 3) << " (" << Fmt(s.min, 3) << ")";
    }
    table << " | " << Fmt(mean_m, 0) << " | " << Fmt(mean_opt, 1) << " | " << unproven << " | "
          << Fmt(max_gap, 4) << " |\n";
    for (int q = 0; q < 6; ++q) {
      const TTest t = PairedTTest(ratio[kPairs[q].first], ratio[kPairs[q].second]);
      sig[q] += t.significant ? 'y' : 'n';
      tcsv << XLabel(xs[p]) << "," << kLabels[kPairs[q].first] << "-" << kLabels[kPairs[q].second] << ","
           << Fmt(t.t, 4) << "," << t.df << "," << Fmt(t.p, 6) << "," << (t.significant ? "y" : "n") << "\n";
    }
  }
  std::fprintf(stderr, "\r[%s] done in %.1f s%40s\n", e.name.c_str(), Seconds(start_all), "");

  // Plot: (a) all means; (b) one panel per method with std bars and worst ratios.
  using iq::alloc::plot::Panel;
  using iq::alloc::plot::Series;
  cv::Mat fig = plot::NewFigure(1500, 720, "Figure " + e.figure + " (reproduction): " + e.title + ", " +
                                               std::to_string(o.runs) + " runs per point");
  Panel a{"(a) average performance ratio", e.x_label, "ratio to optimum", {}};
  for (int m = 0; m < 4; ++m) {
    Series s{kLabels[m], plot::MethodColor(m), xs, {}, {}, true, m};
    for (const Summary& v : summary[m]) s.y.push_back(v.mean);
    a.series.push_back(s);
  }
  plot::DrawPanel(fig, cv::Rect(0, 40, 680, 680), a);
  double lo = 1.0;
  for (int m = 0; m < 4; ++m) {
    for (const Summary& v : summary[m]) lo = std::min({lo, v.min, v.mean - v.stddev});
  }
  for (int m = 0; m < 4; ++m) {
    Panel b{std::string("(b) ") + kLabels[m] + ": mean +/- sd, worst (green)", e.x_label, "ratio", {}};
    b.y_min = std::max(-1.0, std::floor(lo * 10.0) / 10.0);
    b.y_max = 1.05;
    Series mean{"mean +/- sd", plot::MethodColor(m), xs, {}, {}, true, m};
    Series worst{"worst", cv::Scalar(40, 170, 40), xs, {}, {}, false, 0};
    for (const Summary& v : summary[m]) {
      mean.y.push_back(v.mean);
      mean.err.push_back(v.stddev);
      worst.y.push_back(v.min);
    }
    b.series = {mean, worst};
    plot::DrawPanel(fig, cv::Rect(690 + (m % 2) * 405, 40 + (m / 2) * 340, 405, 340), b);
  }
  plot::Save(fig, (dir / (e.name + ".png")).string());

  std::ofstream md(dir / (e.name + ".md"));
  md << "## Figure " << e.figure << ": " << e.title << "\n\n"
     << "Settings: " << e.settings << ". " << o.runs << " runs per point; optimum by CBC (time limit "
     << o.time_limit << " s; " << unproven_total << " of " << o.runs * xs.size()
     << " optima not proven, ratio then against the best solution found; the true ratio of such an "
        "instance lies between that value times (1 - gap) and that value, gap = (CBC bound - best found) "
        "/ bound, worst gap per point in the table).\n\n"
     << "Command: `" << o.command << "`\n\n![Figure " << e.figure << "](" << e.name << ".png)\n\n"
     << table.str() << "\nPaired t-tests (alpha = 0.05), one letter per point, left to right (as Tables 7.8-7.16):\n\n"
     << "| paired-sample | RC, AU | RC, MU | RCA, AU | RCA, MU | RC, RCA | AU, MU |\n|---|---|---|---|---|---|---|\n"
     << "| sig. different? |";
  for (int q = 0; q < 6; ++q) md << " " << sig[q] << " |";
  md << "\n\nMean CBC time per instance:";
  for (std::size_t p = 0; p < xs.size(); ++p) md << " " << Fmt(opt_seconds[p], 3) << " s";
  md << ".\n";
}

void RunTime(const Experiment& e, const Options& o, std::vector<double> xs) {
  const std::filesystem::path dir(o.out);
  std::ofstream csv(dir / (e.name + ".csv"));
  csv << "x,method,mean_seconds,std_seconds,max_seconds,runs,mean_assignments\n";
  std::vector<std::vector<Summary>> summary(e.time_methods.size());
  std::ostringstream table;
  table << "| " << e.x_label << " | mean \\|M\\|";
  for (const int m : e.time_methods) table << " | " << kLabels[m] << " mean s (sd)";
  table << " |\n|---|---";
  for (std::size_t i = 0; i < e.time_methods.size(); ++i) table << "|---";
  table << "|\n";
  const auto start_all = Clock::now();
  for (std::size_t p = 0; p < xs.size(); ++p) {
    std::vector<std::vector<double>> secs(e.time_methods.size());
    double mean_m = 0.0;
    for (int r = 0; r < o.runs; ++r) {
      std::fprintf(stderr, "\r[%s] point %zu/%zu (%s = %s): run %d/%d   ", e.name.c_str(), p + 1, xs.size(),
                   e.x_label.c_str(), XLabel(xs[p]).c_str(), r + 1, o.runs);
      std::fflush(stderr);
      std::mt19937_64 rng(Mix(o.seed ^ HashName(e.name)) ^ Mix(p * 1000003ULL + r));
      const Problem pb = e.make(xs[p], rng);
      for (std::size_t i = 0; i < e.time_methods.size(); ++i) {
        // Each method's time includes enumerating its assignment space.
        const auto t0 = Clock::now();
        const AssignmentSpace space(pb);
        const Allocation a = RunMethod(space, kMethods[e.time_methods[i]], e.td);
        secs[i].push_back(Seconds(t0));
        if (i == 0) mean_m += space.size();
        if (a.total_utility < -1e300) std::abort();  // keeps the result observable
      }
    }
    mean_m /= o.runs;
    table << "| " << XLabel(xs[p]) << " | " << Fmt(mean_m, 0);
    for (std::size_t i = 0; i < e.time_methods.size(); ++i) {
      const Summary s = Summarize(secs[i]);
      double mx = 0.0;
      for (const double v : secs[i]) mx = std::max(mx, v);
      summary[i].push_back(s);
      csv << XLabel(xs[p]) << "," << kLabels[e.time_methods[i]] << "," << Fmt(s.mean, 7) << ","
          << Fmt(s.stddev, 7) << "," << Fmt(mx, 7) << "," << s.n << "," << Fmt(mean_m, 1) << "\n";
      table << " | " << Fmt(s.mean, 5) << " (" << Fmt(s.stddev, 5) << ")";
    }
    table << " |\n";
  }
  std::fprintf(stderr, "\r[%s] done in %.1f s%40s\n", e.name.c_str(), Seconds(start_all), "");
  using iq::alloc::plot::Panel;
  using iq::alloc::plot::Series;
  cv::Mat fig = plot::NewFigure(1200, 600, "Figure " + e.figure + " (reproduction): " + e.title + ", " +
                                               std::to_string(o.runs) + " runs per point");
  Panel lin{"(linear) mean time per instance", e.x_label, "seconds", {}};
  Panel lg{"(log scale)", e.x_label, "seconds (log10)", {}};
  lg.log_y = true;
  lin.y_min = 0.0;
  for (std::size_t i = 0; i < e.time_methods.size(); ++i) {
    const int m = e.time_methods[i];
    Series s{kLabels[m], plot::MethodColor(m), xs, {}, {}, true, m};
    for (const Summary& v : summary[i]) s.y.push_back(v.mean);
    lin.series.push_back(s);
    lg.series.push_back(s);
  }
  plot::DrawPanel(fig, cv::Rect(0, 40, 600, 560), lin);
  plot::DrawPanel(fig, cv::Rect(600, 40, 600, 560), lg);
  plot::Save(fig, (dir / (e.name + ".png")).string());
  std::ofstream md(dir / (e.name + ".md"));
  md << "## Figure " << e.figure << ": " << e.title << "\n\nSettings: " << e.settings << ". " << o.runs
     << " runs per point; each time includes building the assignment space; wall clock, one thread.\n\n"
     << "Command: `" << o.command << "`\n\n![Figure " << e.figure << "](" << e.name << ".png)\n\n"
     << table.str();
}

// ---- speed targets of issue 3 ------------------------------------------------------------

struct Measured {
  double seconds{0.0};
  long max_rss_kb{0};
  double value{0.0};
  double solve_seconds{0.0};  ///< the method alone, without enumerating the assignment space
  double warm_seconds{0.0};   ///< the method alone, median of repeated calls after the first
  double extra{0.0};          ///< free for the caller (the CBC bound in the scale experiment)
  double extra2{0.0};         ///< free for the caller (1 when CBC proved optimality)
};

/// Runs `fn` in a forked child so that its peak resident memory is its own. `fn` returns its
/// value and sets the times in the Measured it is given (peak RSS is filled in here).
Measured Isolated(const std::function<double(Measured&)>& fn) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Measured t;
    const double v = fn(t);
    const double s[6] = {t.seconds, v, t.solve_seconds, t.warm_seconds, t.extra, t.extra2};
    if (write(fds[1], s, sizeof s) != static_cast<ssize_t>(sizeof s)) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  double s[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const ssize_t n = read(fds[0], s, sizeof s);
  close(fds[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  if (n != static_cast<ssize_t>(sizeof s) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("measurement child failed");
  }
  return Measured{s[0], ru.ru_maxrss, s[1], s[2], s[3], s[4], s[5]};
}

void RunSpeed(const Options& o) {
  const std::filesystem::path dir(o.out);
  std::ostringstream md;
  md << "## Allocation speed (issue 3 targets)\n\nCommand: `" << o.command << "`\n\n"
     << "Each figure is one process (forked), wall clock on one thread, including the enumeration "
        "of the assignment space; memory is the peak RSS of that process. Repeated "
     << o.runs << " times on different instances; the table shows the median of the times.\n\n";
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  struct Case {
    std::string label;
    int robots, tasks, k;
    std::vector<Method> methods;
    int warm_repeats;
  };
  const std::vector<Case> cases{{"20 robots, 20 tasks, k = 5 (7.20 settings)", 20, 20, 5,
                                 {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentricApprox,
                                  Method::kResourceCentric},
                                 0},
                                {"12 robots, 12 tasks, k = 4 (7.20 settings)", 12, 12, 4,
                                 {Method::kResourceCentric, Method::kResourceCentricOracle},
                                 5}};
  std::ofstream csv(dir / "speed.csv");
  csv << "case,run,method,seconds,solve_seconds,warm_solve_seconds,max_rss_kb,assignments,total_utility\n";
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Case& cs = cases[c];
    std::map<Method, std::vector<double>> secs, solve_secs, warm_secs;
    std::map<Method, long> rss;
    std::vector<double> sizes;
    bool same_rc = true;
    for (int r = 0; r < o.runs; ++r) {
      std::mt19937_64 rng(Mix(o.seed ^ HashName("speed")) ^ Mix(c * 1000003ULL + r));
      RandomInstanceSpec s = Spec720();
      s.robots = cs.robots;
      s.tasks = cs.tasks;
      s.max_coalition_size = cs.k;
      const Problem pb = GenerateRandomInstance(s, rng);
      sizes.push_back(AssignmentSpace(pb).size());
      std::map<Method, double> values;
      for (const Method m : cs.methods) {
        std::fprintf(stderr, "\r[speed] case %zu run %d/%d %s        ", c + 1, r + 1, o.runs, MethodName(m).c_str());
        std::fflush(stderr);
        const Measured x = Isolated([&](Measured& t) {
          const auto t0 = Clock::now();
          const AssignmentSpace space(pb);
          const auto t1 = Clock::now();
          const double value = SolveGreedy(space, m).total_utility;
          t.solve_seconds = Seconds(t1);
          t.seconds = Seconds(t0);
          // Warm: the median of repeated calls on the same space (as Google Benchmark times it).
          std::vector<double> reps;
          for (int i = 0; i < cs.warm_repeats; ++i) {
            const auto t2 = Clock::now();
            if (SolveGreedy(space, m).total_utility != value) throw std::runtime_error("greedy is not deterministic");
            reps.push_back(Seconds(t2));
          }
          t.warm_seconds = reps.empty() ? t.solve_seconds : median(reps);
          return value;
        });
        secs[m].push_back(x.seconds);
        solve_secs[m].push_back(x.solve_seconds);
        warm_secs[m].push_back(x.warm_seconds);
        rss[m] = std::max(rss[m], x.max_rss_kb);
        values[m] = x.value;
        csv << c << "," << r << "," << MethodName(m) << "," << Fmt(x.seconds, 6) << "," << Fmt(x.solve_seconds, 6) << "," << Fmt(x.warm_seconds, 6) << "," << x.max_rss_kb << ","
            << sizes.back() << "," << Fmt(x.value, 6) << "\n";
      }
      if (values.count(Method::kResourceCentricOracle) &&
          std::abs(values[Method::kResourceCentricOracle] - values[Method::kResourceCentric]) > 1e-6) {
        same_rc = false;
      }
    }
    md << "### " << cs.label << "\n\nmedian |M| = " << Fmt(median(sizes), 0) << " assignments\n\n"
       << "| method | median s (enumeration + method) | max s | median s of the method alone (first call)"
       << (cs.warm_repeats > 0 ? " | median s of the method alone (warm, median of " + std::to_string(cs.warm_repeats) + " calls)" : "")
       << " | peak RSS (MiB) |\n|---|---|---|---|" << (cs.warm_repeats > 0 ? "---|" : "") << "---|\n";
    for (const Method m : cs.methods) {
      double mx = 0.0;
      for (const double v : secs[m]) mx = std::max(mx, v);
      md << "| " << MethodName(m) << " | " << Fmt(median(secs[m]), 4) << " | " << Fmt(mx, 4) << " | "
         << Fmt(median(solve_secs[m]), 5) << " | ";
      if (cs.warm_repeats > 0) md << Fmt(median(warm_secs[m]), 5) << " | ";
      md << Fmt(rss[m] / 1024.0, 1) << " |\n";
    }
    if (c == 0) {
      md << "\nRCA / AU median time ratio: "
         << Fmt(median(secs[Method::kResourceCentricApprox]) / median(secs[Method::kAverageUtility]), 2) << "\n\n";
    } else {
      std::vector<double> ratio, solve_ratio, warm_ratio;
      md << "\n| run | \\|M\\| | oracle / fast RC, warm | first call | with the enumeration |\n|---|---|---|---|---|\n";
      for (std::size_t i = 0; i < secs[Method::kResourceCentric].size(); ++i) {
        ratio.push_back(secs[Method::kResourceCentricOracle][i] / secs[Method::kResourceCentric][i]);
        solve_ratio.push_back(solve_secs[Method::kResourceCentricOracle][i] / solve_secs[Method::kResourceCentric][i]);
        warm_ratio.push_back(warm_secs[Method::kResourceCentricOracle][i] / warm_secs[Method::kResourceCentric][i]);
        md << "| " << i << " | " << Fmt(sizes[i], 0) << " | " << Fmt(warm_ratio.back(), 1) << " | "
           << Fmt(solve_ratio.back(), 1) << " | " << Fmt(ratio.back(), 1) << " |\n";
      }
      auto low = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
      md << "\nOracle / fast RC time ratio (same instance, same process): the method alone, warm: median "
         << Fmt(median(warm_ratio), 1) << ", minimum " << Fmt(low(warm_ratio), 1)
         << "; first call of each (cold caches, scratch allocation, the subset table built): median "
         << Fmt(median(solve_ratio), 1) << ", minimum " << Fmt(low(solve_ratio), 1)
         << "; with the enumeration of the assignment space that both share: median " << Fmt(median(ratio), 1)
         << ", minimum " << Fmt(low(ratio), 1) << ". Same total utility in every run: " << (same_rc ? "yes" : "NO")
         << "\n\n";
    }
  }
  std::fprintf(stderr, "\r[speed] done%40s\n", "");
  std::ofstream(dir / "speed.md") << md.str();
  std::cout << md.str();
}


// ---- allocation at fleet size (issue 18) ---------------------------------------------------

/// One method of the scale experiment: a greedy on the fleet path or on today's mask-based path,
/// or the CBC optimum (mask-based space).
struct ScaleMethod {
  std::string label;
  Method method;
  enum Path { kFleet, kMask, kCbc } path;
};

void RunScale(const Options& o, const std::vector<int>& robots, int tasks, int k, double cbc_limit, bool cbc) {
  const std::filesystem::path dir(o.out);
  const std::vector<ScaleMethod> methods{
      {"AU (fleet)", Method::kAverageUtility, ScaleMethod::kFleet},
      {"MU (fleet)", Method::kMaxUtility, ScaleMethod::kFleet},
      {"RCA (fleet)", Method::kResourceCentricApprox, ScaleMethod::kFleet},
      {"AU (mask)", Method::kAverageUtility, ScaleMethod::kMask},
      {"MU (mask)", Method::kMaxUtility, ScaleMethod::kMask},
      {"RCA (mask)", Method::kResourceCentricApprox, ScaleMethod::kMask},
      {"RC (mask)", Method::kResourceCentric, ScaleMethod::kMask},
      {"CBC optimum", Method::kMaxUtility, ScaleMethod::kCbc},
  };
  struct Family {
    std::string name, settings;
    double requirement_max;
  };
  const std::vector<Family> families{
      {"Sec. 7.3 settings", "7 capabilities, p = 0.5, values U[0, 8], W U[0, 1], rewards U[100, 200], Cost = 4n", 8.0},
      {"every pair feasible", "as Sec. 7.3 but no task requires anything (P = 0): |M| = |C| |T|", 0.0},
  };
  std::ofstream csv(dir / "scale.csv");
  csv << "family,robots,tasks,k,run,method,coalitions,assignments,seconds,max_rss_kb,total_utility,cbc_bound,"
         "cbc_proven,same_as_mask_path\n";
  std::ostringstream md;
  md << "## Allocation at fleet size (issue 18)\n\nCommand: `" << o.command << "`\n\n"
     << tasks << " tasks, k = " << k << "; each figure is one forked process, wall clock on one thread, "
     << "enumeration of the assignment space included; memory is that process's peak RSS. `fleet` is "
     << "FleetSpace + RunFleetGreedy (fleet.hpp), `mask` today's AssignmentSpace + GreedySolver (at most "
     << kMaxRobots << " robots); CBC (SolveFleetOptimum, the set-packing model of optimum.hpp on the fleet space) "
     << "has a time limit of " << cbc_limit << " s (bound = its upper bound). "
     << o.runs << " instance(s) per point; the table gives the median time and the largest RSS.\n\n";
  // results[family][method][point] = (median seconds, max rss MiB), NaN when not run
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<std::vector<std::pair<double, double>>>> results(
      families.size(), std::vector<std::vector<std::pair<double, double>>>(methods.size(),
                                                                             std::vector<std::pair<double, double>>(robots.size(), {nan, nan})));
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  for (std::size_t f = 0; f < families.size(); ++f) {
    md << "### " << families[f].name << " (" << families[f].settings << ")\n\n"
       << "| robots | \\|C\\| | \\|M\\| | method | median s | peak RSS MiB | total utility | CBC bound | same choices as mask path |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t p = 0; p < robots.size(); ++p) {
      const int n = robots[p];
      std::vector<std::vector<double>> secs(methods.size());
      std::vector<long> rss(methods.size(), 0);
      std::vector<double> value(methods.size(), nan), bound(methods.size(), nan);
      std::vector<int> proven(methods.size(), 0);
      std::vector<std::string> same(methods.size(), "");
      double coalitions = 0.0, assignments = 0.0;
      for (int r = 0; r < o.runs; ++r) {
        std::mt19937_64 rng(Mix(o.seed ^ HashName("scale")) ^ Mix(f * 1000003ULL + p * 1009ULL + r));
        RandomInstanceSpec spec;
        spec.robots = n;
        spec.tasks = tasks;
        spec.max_coalition_size = k;
        spec.task_requirement_max = families[f].requirement_max;
        const Problem pb = GenerateRandomInstance(spec, rng);
        std::vector<double> run_value(methods.size(), nan);
        for (std::size_t m = 0; m < methods.size(); ++m) {
          const ScaleMethod& sm = methods[m];
          if (sm.path == ScaleMethod::kMask && n > kMaxRobots) continue;
          if (sm.path == ScaleMethod::kCbc && !cbc) continue;
          std::fprintf(stderr, "\r[scale] %s, %d robots, run %d/%d: %-12s      ", families[f].name.c_str(), n, r + 1,
                       o.runs, sm.label.c_str());
          std::fflush(stderr);
          double sizes[2] = {0.0, 0.0};
          int sizes_fd[2];
          if (pipe(sizes_fd) != 0) throw std::runtime_error("pipe failed");
          const Measured x = Isolated([&](Measured& t) {
            close(sizes_fd[0]);
            const auto t0 = Clock::now();
            double v = 0.0, c = 0.0, a = 0.0;
            if (sm.path != ScaleMethod::kMask) {
              const FleetSpace space(pb);
              c = space.num_coalitions();
              a = static_cast<double>(space.size());
              if (sm.path == ScaleMethod::kFleet) {
                v = SolveFleetGreedy(space, sm.method).total_utility;
              } else {
                const FleetOptimumResult opt = SolveFleetOptimum(space, cbc_limit);
                v = opt.allocation.total_utility;
                t.extra = opt.bound;
                t.extra2 = opt.proven_optimal ? 1.0 : 0.0;
              }
            } else {
              const AssignmentSpace space(pb);
              c = space.coalitions().size();
              a = space.size();
              v = SolveGreedy(space, sm.method).total_utility;
            }
            t.seconds = Seconds(t0);
            const double out[2] = {c, a};
            if (write(sizes_fd[1], out, sizeof out) != static_cast<ssize_t>(sizeof out)) _exit(1);
            return v;
          });
          close(sizes_fd[1]);
          if (read(sizes_fd[0], sizes, sizeof sizes) != static_cast<ssize_t>(sizeof sizes)) {
            close(sizes_fd[0]);
            throw std::runtime_error("measurement child sent no sizes");
          }
          close(sizes_fd[0]);
          coalitions = sizes[0];
          assignments = sizes[1];
          secs[m].push_back(x.seconds);
          rss[m] = std::max(rss[m], x.max_rss_kb);
          run_value[m] = x.value;
          value[m] = x.value;
          if (sm.path == ScaleMethod::kCbc) {
            bound[m] = x.extra;
            proven[m] += x.extra2 > 0.5 ? 1 : 0;
          }
          std::string same_here;
          if (sm.path == ScaleMethod::kMask && m >= 3 && methods[m - 3].method == sm.method) {
            same_here = run_value[m - 3] == x.value ? "yes" : "NO";
            same[m - 3] += same_here.substr(0, 1);
          }
          csv << families[f].name << "," << n << "," << tasks << "," << k << "," << r << "," << sm.label << ","
              << Fmt(coalitions, 0) << "," << Fmt(assignments, 0) << "," << Fmt(x.seconds, 6) << "," << x.max_rss_kb
              << "," << Fmt(x.value, 6) << "," << (sm.path == ScaleMethod::kCbc ? Fmt(x.extra, 6) : "") << ","
              << (sm.path == ScaleMethod::kCbc ? (x.extra2 > 0.5 ? "1" : "0") : "") << "," << same_here << "\n";
          csv.flush();
        }
      }
      for (std::size_t m = 0; m < methods.size(); ++m) {
        if (secs[m].empty()) {
          md << "| " << n << " | " << Fmt(coalitions, 0) << " | " << Fmt(assignments, 0) << " | " << methods[m].label
             << " | not run: " << (methods[m].path == ScaleMethod::kCbc ? std::string("--no-cbc")
                                                                          : "more than " + std::to_string(kMaxRobots) + " robots")
             << " | | | | |\n";
          continue;
        }
        results[f][m][p] = {median(secs[m]), rss[m] / 1024.0};
        md << "| " << n << " | " << Fmt(coalitions, 0) << " | " << Fmt(assignments, 0) << " | " << methods[m].label
           << " | " << Fmt(median(secs[m]), 3) << " | " << Fmt(rss[m] / 1024.0, 1) << " | " << Fmt(value[m], 2) << " | ";
        if (methods[m].path == ScaleMethod::kCbc) {
          md << Fmt(bound[m], 2) << (proven[m] == o.runs ? " (proven optimal)" : " (" + std::to_string(o.runs - proven[m]) +
                                                                                  " of " + std::to_string(o.runs) + " not proven)");
        }
        md << " | ";
        if (methods[m].path == ScaleMethod::kFleet) {
          const bool all = !same[m].empty() && same[m].find('N') == std::string::npos;
          md << (same[m].empty() ? "(no mask run)" : all ? "yes (" + std::to_string(same[m].size()) + " of " + std::to_string(same[m].size()) + ")" : "NO: " + same[m]);
        }
        md << " |\n";
      }
    }
    md << "\n";
  }
  std::fprintf(stderr, "\r[scale] done%60s\n", "");

  using iq::alloc::plot::Panel;
  using iq::alloc::plot::Series;
  cv::Mat fig = plot::NewFigure(1400, 1040, "Allocation at fleet size: " + std::to_string(tasks) + " tasks, k = " +
                                                std::to_string(k) + " (time incl. enumeration; peak RSS)");
  std::vector<double> xs(robots.begin(), robots.end());
  for (std::size_t f = 0; f < families.size(); ++f) {
    Panel time{"(" + std::string(1, static_cast<char>('a' + 2 * f)) + ") " + families[f].name + ": wall time", "robots",
               "seconds (log10)", {}};
    time.log_y = true;
    Panel mem{"(" + std::string(1, static_cast<char>('b' + 2 * f)) + ") " + families[f].name + ": peak RSS", "robots",
              "MiB (log10)", {}};
    mem.log_y = true;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      // Colour by method (as in the other figures: AU, MU, RC, RCA), CBC grey; the mask path
      // drawn as unconnected squares over the fleet path's lines.
      const Method me = methods[m].method;
      const int colour = methods[m].path == ScaleMethod::kCbc ? 5
                         : me == Method::kAverageUtility ? 0
                         : me == Method::kMaxUtility     ? 1
                         : me == Method::kResourceCentric ? 2
                                                          : 3;
      const bool mask = methods[m].path == ScaleMethod::kMask;
      Series st{methods[m].label, plot::MethodColor(colour), {}, {}, {}, !mask, mask ? 1 : (methods[m].path == ScaleMethod::kCbc ? 3 : 0)};
      Series sm = st;
      for (std::size_t p = 0; p < robots.size(); ++p) {
        if (std::isnan(results[f][m][p].first)) continue;
        st.x.push_back(xs[p]);
        st.y.push_back(results[f][m][p].first);
        sm.x.push_back(xs[p]);
        sm.y.push_back(results[f][m][p].second);
      }
      if (st.x.empty()) continue;
      time.series.push_back(st);
      mem.series.push_back(sm);
    }
    plot::DrawPanel(fig, cv::Rect(0, 40 + static_cast<int>(f) * 500, 700, 500), time);
    plot::DrawPanel(fig, cv::Rect(700, 40 + static_cast<int>(f) * 500, 700, 500), mem);
  }
  plot::Save(fig, (dir / "scale.png").string());
  md << "![scale](scale.png)\n";
  std::ofstream(dir / "scale.md") << md.str();
  std::cout << md.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reproduces the ST-MR-IA / ST-MR-IA-TD simulations of Zhang 2012, Sec. 7.3-7.4"};
  Options o;
  std::string name;
  app.add_option("--experiment", name,
                 "7.19, 7.20, 7.21a, 7.21b, 7.22, 7.23, 7.24, 7.25, 7.26, 7.27, 7.28a, 7.28b, 7.29a, 7.29b "
                 "(7.21, 7.28, 7.29 run both panels), all, speed, or scale (issue 18: --robots, --tasks, --k)")
      ->required();
  app.add_option("--runs", o.runs, "runs (instances) per point")->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "seed of every random draw");
  app.add_option("--out", o.out, "output directory");
  app.add_option("--points", o.points, "only the first N points (0: all)")->check(CLI::NonNegativeNumber);
  app.add_option("--time-limit", o.time_limit, "CBC time limit per instance, seconds")->check(CLI::PositiveNumber);
  std::vector<int> scale_robots{20, 40, 60, 80, 100};
  int scale_tasks = 100;
  int scale_k = 3;
  app.add_option("--robots", scale_robots, "scale: numbers of robots")->delimiter(',');
  app.add_option("--tasks", scale_tasks, "scale: number of tasks")->check(CLI::NonNegativeNumber);
  app.add_option("--k", scale_k, "scale: largest coalition")->check(CLI::PositiveNumber);
  bool no_cbc = false;
  app.add_flag("--no-cbc", no_cbc, "scale: skip the CBC optimum");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  {
    std::ostringstream cmd;
    cmd << "build/bin/alloc_bench --experiment " << name << " --runs " << o.runs << " --seed " << o.seed;
    if (o.points > 0) cmd << " --points " << o.points;
    if (name == "scale") {
      cmd << " --robots ";
      for (std::size_t i = 0; i < scale_robots.size(); ++i) cmd << (i ? "," : "") << scale_robots[i];
      cmd << " --tasks " << scale_tasks << " --k " << scale_k << (no_cbc ? " --no-cbc" : "");
    }
    cmd << " --time-limit " << o.time_limit << " --out " << o.out;
    o.command = cmd.str();
  }
  const std::vector<Experiment> all = Experiments();
  std::vector<const Experiment*> chosen;
  for (const Experiment& e : all) {
    if (name == "all" || e.figure == name || e.name == "fig" + name ||
        (e.name.size() == 8 && e.name.substr(3, 4) == name)) {
      chosen.push_back(&e);
    }
  }
  if (chosen.empty() && name != "speed" && name != "scale") {
    std::cerr << "alloc_bench: unknown experiment '" << name << "' (see --help)\n";
    return 2;
  }
  try {
    std::filesystem::create_directories(o.out);
    if (name == "speed") {
      RunSpeed(o);
      return 0;
    }
    if (name == "scale") {
      for (const int n : scale_robots) {
        if (n < 1) {
          std::cerr << "alloc_bench: --robots: " << n << " is not a positive number of robots\n";
          return 2;
        }
      }
      // Bad input: an instance too large to hold stops here with its estimated size.
      for (const int n : scale_robots) {
        RandomInstanceSpec spec;
        spec.robots = n;
        spec.tasks = scale_tasks;
        spec.max_coalition_size = scale_k;
        const double bytes = EstimateInstanceBytes(spec);
        try {
          CheckMemory(bytes, 0, "an instance of " + std::to_string(n) + " robots and " + std::to_string(scale_tasks) + " tasks");
          // The fleet space's bound from the counts alone (no instance drawn).
          double count = 0.0, binom = 1.0;
          for (int s = 1; s <= std::min(scale_k, n); ++s) {
            binom = binom * (n - s + 1) / s;
            count += binom;
          }
          const double space_bytes = count * (7.0 * scale_k + 1.0 + 8.0 * ((scale_tasks + 63) / 64) + 1.0);
          CheckMemory(space_bytes, 0, "the coalition tables of " + Fmt(count, 0) + " coalitions of up to " +
                                          std::to_string(scale_k) + " of " + std::to_string(n) + " robots");
        } catch (const MemoryLimitError& e) {
          std::cerr << "alloc_bench: " << e.what() << "\n";
          return 2;
        }
      }
      RunScale(o, scale_robots, scale_tasks, scale_k, o.time_limit, !no_cbc);
      return 0;
    }
    for (const Experiment* e : chosen) {
      std::vector<double> xs = e->xs;
      if (o.points > 0 && static_cast<int>(xs.size()) > o.points) xs.resize(o.points);
      if (e->kind == Experiment::kRatio) {
        RunRatio(*e, o, xs);
      } else {
        RunTime(*e, o, xs);
      }
    }
  } catch (const std::exception& ex) {
    std::cerr << "alloc_bench: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
