// iq_reason: prints the solution space (Alg. 1) and ordered potential solutions for one robot.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>

#include "iq/core/config.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/solution_space.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "iq_reason: build the IQ-ASyMTRe solution space (Zhang 2012, Alg. 1) for one robot and\n"
      "list its potential solutions in cost order, with the counts of Table 7.5."};
  std::string file, dot_out;
  bool json = false;
  size_t limit = 50;
  app.add_option("FILE", file, "experiment YAML (robot, types, rules, required IIS or MS class)")
      ->required();
  app.add_flag("--json", json, "print one JSON object instead of text");
  app.add_option("--dot", dot_out, "also write the solution space as Graphviz DOT to this file");
  app.add_option("--limit", limit, "list at most this many potential solutions (text and JSON)");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto t0 = std::chrono::steady_clock::now();
    const iq::ReasoningExperiment e = iq::LoadReasoningExperiment(file);
    iq::Iis required = e.require;
    iq::Iis min_iis;
    if (e.ms_class) {
      min_iis = iq::ApproximateMinIis(*e.ms_class, e.robot.rules);
      if (e.use_min_iis) {
        iq::Iis prefer;
        for (const auto& s : e.robot.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
        required = iq::KernelIis(min_iis, e.robot.rules, prefer);
      } else if (required.empty()) {
        required = e.ms_class->implementations.front().requires;
      }
    }
    const iq::SolutionSpaceBuilder builder(e.robot, e.costs, e.entities, e.options);
    const std::string ms_name = e.ms_class ? e.ms_class->name : "MS";
    const iq::SolutionSpace space = builder.BuildForMs(ms_name, required);
    const auto solutions = space.PotentialSolutions();
    const iq::SearchCounts counts = iq::CountSearch(builder, ms_name, required);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (!dot_out.empty()) {
      std::ofstream f(dot_out);
      if (!f) throw std::runtime_error(dot_out + ": cannot write");
      f << space.ToDot();
    }
    if (json) {
      nlohmann::json j;
      j["file"] = file;
      j["robot"] = e.robot.id;
      j["required_iis"] = iq::ToString(required);
      j["num_potential_solutions"] = counts.potential;
      j["num_distinct"] = counts.distinct;
      j["num_searched_with_independence"] = counts.searched_with_independence;
      j["independent_sets"] = nlohmann::json::array();
      for (const auto& part : iq::SplitIndependent(required))
        j["independent_sets"].push_back(iq::ToString(part));
      if (e.ms_class) j["min_iis"] = iq::ToString(min_iis);
      j["potential_solutions"] = nlohmann::json::array();
      for (size_t i = 0; i < solutions.size() && i < limit; ++i) {
        nlohmann::json p;
        p["cost"] = solutions[i].cost;
        p["leaves"] = nlohmann::json::array();
        for (int leaf : solutions[i].leaves) p["leaves"].push_back(space.LeafLabel(leaf));
        j["potential_solutions"].push_back(p);
      }
      j["seconds"] = seconds;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "robot " << e.robot.id << ", required " << iq::ToString(required) << "\n";
    if (e.ms_class) std::cout << "approximated MinIIS of " << e.ms_class->name << ": "
                              << iq::ToString(min_iis) << "\n";
    std::cout << "\nSolution space:\n" << space.ToTree() << "\n";
    std::cout << "Potential solutions (" << counts.potential << " in all, " << counts.distinct
              << " distinct, " << counts.searched_with_independence
              << " searched with independence):\n";
    for (size_t i = 0; i < solutions.size() && i < limit; ++i) {
      std::cout << "  " << (i + 1) << ". ";
      for (size_t k = 0; k < solutions[i].leaves.size(); ++k)
        std::cout << (k ? ", " : "") << space.LeafLabel(solutions[i].leaves[k]);
      std::cout << "   cost " << solutions[i].cost << "\n";
    }
    std::cout << "(" << seconds << " s)\n";
  } catch (const std::exception& ex) {
    std::cerr << "iq_reason: " << ex.what() << "\n";
    return 2;
  }
  return 0;
}
