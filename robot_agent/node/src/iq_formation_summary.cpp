// iq_formation_summary: the Fig. 7.12 measures from iq_run output directories of a formation
// scenario (config/scenarios/fig7_12.yaml): for every follower with a maintain-formation task, the
// formation error over time from the simulator's ground truth in run.lcm (distance between the
// robot and its place, the reference robot's pose composed with the task's offset), per stage
// (before the first fault, between the faults, after the last), and for every robot whose sensor
// failed the time from the fault (as sim_ode logged it, else the scripted event) to its first
// coalition with another robot. Writes DIR/<name>.csv (per run and stage), DIR/<name>_error.csv
// (the time series) and DIR/<name>_error.png.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include "iq/yaml/reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "iq_lcm/channels.hpp"
#include "iq_lcm/safe_decode.hpp"
#include "iq_lcm/ground_truth_t.hpp"
#include "plot.hpp"

namespace {

struct Follower {
  std::string id, reference;
  double ox{0}, oy{0};
};

struct Fault {
  std::string robot;
  double at_s{0};
};

struct Pose {
  double x, y, yaw;
};

/// Ground truth of the robots, one sample per `dt` simulated seconds.
std::map<double, std::map<std::string, Pose>> ReadTruth(const std::string& path, double dt) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error("cannot read LCM log " + path);
  std::map<double, std::map<std::string, Pose>> out;
  double last = -1e9;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel != iq::kGroundTruthChannel) continue;
    iq_lcm::ground_truth_t g{};
    if (!iq_lcm::SafeDecode(ev->data, static_cast<std::size_t>(ev->datalen), g)) continue;
    const double t = static_cast<double>(g.utime) * 1e-6;
    if (t - last < dt) continue;
    last = t;
    auto& row = out[t];
    for (int i = 0; i < g.num_bodies; ++i)
      if (g.kind[i] == "robot") row[g.name[i]] = Pose{g.x[i], g.y[i], g.yaw[i]};
  }
  return out;
}

/// Fault times as the simulator applied them ("fault at t=21.830: r2 camera stops").
std::vector<Fault> SimFaults(const std::string& log_path) {
  std::vector<Fault> out;
  std::ifstream f(log_path);
  const std::regex re(R"(fault at t=([0-9.]+): (\S+) )");
  std::string line;
  while (std::getline(f, line)) {
    std::smatch m;
    if (std::regex_search(line, m, re)) out.push_back(Fault{m[2], std::stod(m[1])});
  }
  return out;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> runs;
  std::string scenario, out = ".", name = "fig7_12";
  double settle_s = 10.0;
  CLI::App app{"iq_formation_summary: formation error and relaxation times of formation runs (Fig. 7.12)"};
  app.add_option("runs", runs, "iq_run output directories (report.json, run.lcm, logs/sim_ode.log)")->required();
  app.add_option("--scenario", scenario, "the scenario the runs ran (offsets of the maintain-formation tasks)")
      ->required();
  app.add_option("--out", out, "where to write the CSV files and the picture")->capture_default_str();
  app.add_option("--name", name, "file name stem")->capture_default_str();
  app.add_option("--settle", settle_s, "the first stage starts this many seconds into the run (the formation forms)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::vector<Follower> followers;
  try {
    const iq::yaml::Node s = iq::yaml::LoadFile(scenario);
    for (const auto& r : s.Required("robots").Items()) {
      const auto t = r["task"];
      if (!t || t.Get<std::string>("ms_class") != "maintain-formation") continue;
      const auto offset = t.Required("offset").Numbers<2>("[x, y]");
      followers.push_back(Follower{r.Get<std::string>("id"), t.Get<std::string>("reference"), offset[0], offset[1]});
    }
  } catch (const iq::yaml::Error& e) {
    std::cerr << "iq_formation_summary: " << e.what() << "\n";
    return 2;
  }
  if (followers.empty()) {
    std::cerr << "iq_formation_summary: " << scenario << " has no maintain-formation task\n";
    return 2;
  }

  namespace plot = iq::alloc::plot;
  std::vector<plot::Panel> panels;
  std::ofstream csv(out + "/" + name + ".csv"), series_csv(out + "/" + name + "_error.csv");
  csv << "run,robot,stage,from_s,to_s,mean_error_m,max_error_m\n";
  series_csv << "run,t_s";
  for (const auto& f : followers) series_csv << ",error_" << f.id;
  series_csv << "\n";
  int run_index = 0;
  for (const auto& dir : runs) {
    ++run_index;
    std::ifstream rf(dir + "/report.json");
    const auto report = nlohmann::json::parse(rf, nullptr, false);
    if (!report.is_object() || !report.contains("tasks")) {
      std::cerr << "iq_formation_summary: " << dir << "/report.json: not an iq_run report\n";
      return 2;
    }
    std::vector<Fault> faults = SimFaults(dir + "/logs/sim_ode.log");
    if (faults.empty() && report.contains("events"))
      for (const auto& e : report["events"])
        if (e.value("action", "") == "fault") faults.push_back(Fault{e["robot"], e["at_s"].get<double>()});
    std::sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
    std::map<double, std::map<std::string, Pose>> truth;
    try {
      truth = ReadTruth(dir + "/run.lcm", 0.2);
    } catch (const std::exception& e) {
      std::cerr << "iq_formation_summary: " << e.what() << "\n";
      return 2;
    }
    const double end = truth.empty() ? 0.0 : truth.rbegin()->first;
    std::vector<double> bounds{settle_s};
    for (const auto& f : faults) bounds.push_back(f.at_s);
    bounds.push_back(end);

    std::cout << "run " << run_index << " (" << dir << "), " << Fixed(end, 1) << " s\n";
    // Coalitions and relaxations of every follower.
    for (const auto& t : report["tasks"]) {
      std::cout << "  " << t.value("robot", "?") << ": relaxations " << t.value("relaxations", 0) << ", coalitions";
      for (const auto& c : t["coalitions"]) {
        std::string members;
        for (const auto& m : c["members"]) members += (members.empty() ? "" : ", ") + m.get<std::string>();
        std::cout << " {" << members << "}@" << Fixed(c["formed_at_s"].get<double>(), 1);
      }
      std::cout << "\n";
    }
    for (const auto& f : faults) {
      double relaxed = std::numeric_limits<double>::quiet_NaN();
      std::string with;
      for (const auto& t : report["tasks"]) {
        if (t.value("robot", "") != f.robot) continue;
        for (const auto& c : t["coalitions"]) {
          if (c["formed_at_s"].get<double>() < f.at_s || c["members"].size() < 2) continue;
          relaxed = c["formed_at_s"].get<double>() - f.at_s;
          for (const auto& m : c["members"]) with += (with.empty() ? "" : ", ") + m.get<std::string>();
          break;
        }
      }
      std::cout << "  fault of " << f.robot << " at " << Fixed(f.at_s, 2) << " s: "
                << (std::isfinite(relaxed) ? "coalition {" + with + "} after " + Fixed(relaxed, 2) + " s"
                                           : std::string("no coalition with another robot after it"))
                << "\n";
    }
    // Formation error.
    plot::Panel panel;
    panel.title = "run " + std::to_string(run_index);
    panel.x_label = "simulated time (s)";
    panel.y_label = "formation error (m)";
    panel.y_min = 0.0;
    std::map<std::string, plot::Series> series;
    int k = 0;
    for (const auto& f : followers) {
      plot::Series s{f.id, plot::MethodColor(k++), {}, {}, {}};
      series[f.id] = s;
    }
    std::map<std::string, std::vector<std::pair<double, double>>> errors;
    for (const auto& [t, row] : truth) {
      series_csv << run_index << "," << Fixed(t, 2);
      for (const auto& f : followers) {
        auto r = row.find(f.reference);
        auto me = row.find(f.id);
        double e = std::numeric_limits<double>::quiet_NaN();
        if (r != row.end() && me != row.end()) {
          const Pose& p = r->second;
          const double px = p.x + std::cos(p.yaw) * f.ox - std::sin(p.yaw) * f.oy;
          const double py = p.y + std::sin(p.yaw) * f.ox + std::cos(p.yaw) * f.oy;
          e = std::hypot(me->second.x - px, me->second.y - py);
          errors[f.id].push_back({t, e});
          series[f.id].x.push_back(t);
          series[f.id].y.push_back(e);
        }
        series_csv << "," << Fixed(e, 3);
      }
      series_csv << "\n";
    }
    for (const auto& f : followers) {
      std::cout << "  formation error of " << f.id << " (mean / max, m):";
      for (size_t b = 0; b + 1 < bounds.size(); ++b) {
        double sum = 0, mx = 0;
        int n = 0;
        for (const auto& [t, e] : errors[f.id]) {
          if (t < bounds[b] || t >= bounds[b + 1]) continue;
          sum += e;
          mx = std::max(mx, e);
          ++n;
        }
        const double mean = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
        std::cout << "  stage " << b + 1 << " [" << Fixed(bounds[b], 0) << ", " << Fixed(bounds[b + 1], 0)
                  << ") " << Fixed(mean, 2) << " / " << Fixed(n ? mx : mean, 2);
        csv << run_index << "," << f.id << "," << b + 1 << "," << Fixed(bounds[b], 2) << ","
            << Fixed(bounds[b + 1], 2) << "," << Fixed(mean, 3) << "," << Fixed(n ? mx : mean, 3) << "\n";
      }
      std::cout << "\n";
    }
    for (auto& [id, s] : series) {
      s.marker = 0;
      panel.series.push_back(s);
    }
    panels.push_back(panel);
  }
  const int w = 900, h = 330;
  cv::Mat fig = plot::NewFigure(w, 40 + h * static_cast<int>(panels.size()),
                                "Fig. 7.12: formation error of each follower (ground truth)");
  for (size_t i = 0; i < panels.size(); ++i)
    plot::DrawPanel(fig, cv::Rect(0, 40 + h * static_cast<int>(i), w, h), panels[i]);
  try {
    plot::Save(fig, out + "/" + name + "_error.png");
  } catch (const std::exception& e) {
    std::cerr << "iq_formation_summary: " << e.what() << "\n";
    return 3;
  }
  std::cout << "wrote " << out << "/" << name << ".csv, " << name << "_error.csv and " << name << "_error.png\n";
  return 0;
}
