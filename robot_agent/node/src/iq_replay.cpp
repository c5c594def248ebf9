// iq_replay: rebuilds report.json, trajectories.png and timeline.png of a run from its LCM log
// alone (ground truth, task status and heartbeats are all in it).
#include <CLI/CLI.hpp>

#include <iostream>

#include "run_report.hpp"

int main(int argc, char** argv) {
  std::string log, out = ".";
  CLI::App app{"iq_replay: report, trajectory picture and message timeline from a run's LCM log"};
  app.add_option("log", log, "run.lcm written by iq_run (or any lcm-logger log of a run)")->required();
  app.add_option("--out", out, "output directory")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    const auto r = iq::node::BuildReport(log, out);
    std::cout << r.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "iq_replay: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
