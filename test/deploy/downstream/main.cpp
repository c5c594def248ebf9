// iq_downstream: uses the installed libraries as a downstream project would. It loads a
// reasoning experiment and builds its solution space (iq::core), runs ResourceCentric on an
// allocation instance (iq::alloc) and loads a tag map (iq::perception), and prints one line each;
// test/deploy/install_downstream.sh compares them with the installed tools' answers.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/instance_io.hpp"
#include "iq/core/config.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/solution_space.hpp"
#include "iq/perception/tag_map.h"

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--help") == 0) {
    std::cout << "usage: iq_downstream EXPERIMENT.yaml INSTANCE.json TAGMAP.yaml\n"
                 "  (default config: " IQ_CONFIG_DIR ")\n";
    return 0;
  }
  if (argc != 4) {
    std::cerr << "usage: iq_downstream EXPERIMENT.yaml INSTANCE.json TAGMAP.yaml\n";
    return 2;
  }
  try {
    const iq::ReasoningExperiment e = iq::LoadReasoningExperiment(argv[1]);
    iq::Iis required = e.require;
    if (e.ms_class) {  // as iq_reason does: the MS class's IIS, or a kernel of its MinIIS
      const iq::Iis min_iis = iq::ApproximateMinIis(*e.ms_class, e.robot.rules);
      if (e.use_min_iis) {
        iq::Iis prefer;
        for (const auto& s : e.robot.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
        required = iq::KernelIis(min_iis, e.robot.rules, prefer);
      } else if (required.empty()) {
        required = e.ms_class->implementations.front().requires;
      }
    }
    const iq::SolutionSpaceBuilder builder(e.robot, e.costs, e.entities, e.options);
    const std::string ms = e.ms_class ? e.ms_class->name : "MS";
    const iq::SearchCounts counts = iq::CountSearch(builder, ms, required);
    std::cout << "potential_solutions " << counts.potential << "\n";

    const iq::alloc::Problem problem = iq::alloc::LoadProblem(argv[2]);
    const iq::alloc::AssignmentSpace space(problem);
    const iq::alloc::Allocation a = iq::alloc::SolveGreedy(space, iq::alloc::Method::kResourceCentric);
    std::printf("rc_assignments %zu\nrc_utility %.6f\n", a.assignments.size(), a.total_utility);

    const iq::perception::TagMap tags = iq::perception::LoadTagMap(argv[3]);
    std::cout << "tags " << tags.size() << "\n";
  } catch (const iq::ConfigError& err) {  // the reader's error type, from the installed headers
    std::cerr << "iq_downstream: " << err.what() << "\n";
    return 2;
  } catch (const std::exception& err) {
    std::cerr << "iq_downstream: " << err.what() << "\n";
    return 3;
  }
  return 0;
}
