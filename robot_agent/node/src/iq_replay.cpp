// iq_replay: rebuilds report.json, trajectories.png and timeline.png of a run from its LCM log
// (ground truth, task status and heartbeats are all in it). The log does not carry the world's
// geometry nor the robots' cameras: they come from the run's scenario (--scenario, or the
// "scenario" that iq_run recorded in the report.json beside the log).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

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
  std::string key_path;
  double window = 30.0;
  app.add_option("--key", key_path,
                 "team key file: verify every robot and auction message of the log (tag, counter, time window) "
                 "and leave out what fails; the counts go to report.json's auth and stderr");
  app.add_option("--auth-window", window, "with --key: seconds a message's timestamp may differ from its log time")
      ->check(CLI::PositiveNumber)->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!fs::exists(log)) {
    std::cerr << "iq_replay: no such LCM log " << log << "\n";
    return 2;
  }
  std::optional<iq::net::AuthKey> key;
  if (!key_path.empty()) {
    try {
      key = iq::net::LoadAuthKey(key_path);
    } catch (const std::exception& e) {
      std::cerr << "iq_replay: --key: " << e.what() << "\n";
      return 2;
    }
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
      r = iq::node::BuildReport(log, out, nullptr, scenario, key, window);
    } catch (const iq::node::SceneError& e) {
      if (!guessed) throw;
      std::cerr << "iq_replay: " << e.what() << "\niq_replay: the report without the world (give --scenario)\n";
      r = iq::node::BuildReport(log, out, nullptr, "", key, window);
    }
    const auto& a = r["auth"];
    if (key) {
      std::cerr << "iq_replay: verified with " << key_path << ": " << a.value("accepted", 0) << " messages good, "
                << a.value("rejected", 0) << " rejected";
      for (const auto& [reason, n] : a["rejected_by_reason"].items()) std::cerr << "; " << reason << " " << n;
      std::cerr << "\n";
    } else {
      std::cerr << "iq_replay: warning: no --key: " << a.value("unverified", 0)
                << " robot and auction messages read unverified\n";
    }
    std::cout << r.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "iq_replay: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
