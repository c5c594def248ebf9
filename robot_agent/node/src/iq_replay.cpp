// iq_replay: rebuilds report.json, trajectories.png and timeline.png of a run from its LCM log
// (ground truth, task status and heartbeats are all in it). The log does not carry the world's
// geometry nor the robots' cameras: they come from the run's scenario (--scenario, or the
// "scenario" that iq_run recorded in the report.json beside the log).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "report_scene.hpp"
#include "run_report.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::string log, out = ".", scenario;
  bool no_scenario = false;
  CLI::App app{"iq_replay: report, trajectory picture and message timeline from a run's LCM log"};
  app.add_option("log", log, "run.lcm written by iq_run (or any lcm-logger log of a run)")->required();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--scenario", scenario,
                 "the run's scenario YAML (or its world YAML): trajectories.png then draws the walls and obstacles "
                 "and each robot's camera view (default: the scenario recorded in report.json beside the log, if any)");
  app.add_flag("--no-scenario", no_scenario, "do not look for the scenario in report.json beside the log");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!fs::exists(log)) {
    std::cerr << "iq_replay: no such LCM log " << log << "\n";
    return 2;
  }
  bool guessed = false;
  if (scenario.empty() && !no_scenario) {
    const fs::path beside = fs::path(log).parent_path() / "report.json";
    std::ifstream in(beside);
    const auto j = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (j.is_object() && j.contains("scenario") && j["scenario"].is_string()) {
      scenario = j["scenario"].get<std::string>();
      guessed = true;
      if (!fs::exists(scenario)) {
        std::cerr << "iq_replay: " << beside.string() << " names scenario " << scenario
                  << ", which does not exist: no walls or cameras drawn (give --scenario)\n";
        scenario.clear();
      } else {
        std::cerr << "iq_replay: scenario " << scenario << " (from " << beside.string() << ")\n";
      }
    }
  }
  try {
    nlohmann::json r;
    try {
      r = iq::node::BuildReport(log, out, nullptr, scenario);
    } catch (const iq::node::SceneError& e) {
      if (!guessed) throw;
      std::cerr << "iq_replay: " << e.what() << "\niq_replay: the report without the world (give --scenario)\n";
      r = iq::node::BuildReport(log, out, nullptr, "");
    }
    std::cout << r.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "iq_replay: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
