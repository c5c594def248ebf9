// iq_alloc: runs one allocation method on an instance file (Zhang 2012, Ch. 5).
//   iq_alloc --method au|mu|rc|rca|opt [--td] [--fleet] --instance FILE [--json]
// Exit codes: 0 success, 2 bad input (malformed instance or arguments), 1 other failures.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/fleet.hpp"
#include "iq/alloc/instance_io.hpp"
#include "iq/alloc/optimum.hpp"

namespace {

using iq::alloc::Allocation;

int Run(const std::string& method_name, bool td, bool fleet, const std::string& instance, bool as_json,
        double time_limit) {
  const iq::alloc::Problem problem = iq::alloc::LoadProblem(instance);
  const auto start = std::chrono::steady_clock::now();
  Allocation allocation;
  bool proven = false;
  double bound = 0.0;
  if (fleet) {
    const iq::alloc::FleetSpace space(problem);
    allocation = iq::alloc::SolveFleetGreedy(space, *iq::alloc::ParseMethod(method_name));
  } else if (method_name == "opt") {
    const iq::alloc::AssignmentSpace space(problem);
    iq::alloc::OptimumOptions options;
    options.time_limit_seconds = time_limit;
    const iq::alloc::OptimumResult r = iq::alloc::SolveOptimum(space, td, options);
    allocation = r.allocation;
    proven = r.proven_optimal;
    bound = r.bound;
  } else {
    const iq::alloc::AssignmentSpace space(problem);
    const iq::alloc::Method method = *iq::alloc::ParseMethod(method_name);
    allocation = td ? iq::alloc::SolveWithDependencies(space, method) : iq::alloc::SolveGreedy(space, method);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (as_json) {
    nlohmann::ordered_json out;
    out["method"] = method_name;
    out["td"] = td;
    out["total_utility"] = allocation.total_utility;
    out["assignments"] = nlohmann::ordered_json::array();
    for (const auto& a : allocation.assignments) {
      nlohmann::ordered_json robots = nlohmann::ordered_json::array();
      for (const int r : a.robots) robots.push_back(problem.robots[r].id);
      out["assignments"].push_back(
          {{"task", problem.tasks[a.task].id}, {"robots", robots}, {"utility", a.utility}});
    }
    out["seconds"] = seconds;
    if (method_name == "opt") {
      out["proven_optimal"] = proven;
      out["bound"] = bound;
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("method %s%s: total utility %.6f, %zu assignments, %.6f s\n", method_name.c_str(),
                td ? " (ST-MR-IA-TD)" : "", allocation.total_utility, allocation.assignments.size(),
                seconds);
    if (method_name == "opt") std::printf("proven optimal: %s, bound %.6f\n", proven ? "yes" : "no", bound);
    for (const auto& a : allocation.assignments) {
      std::printf("  %-12s <- {", problem.tasks[a.task].id.c_str());
      for (std::size_t i = 0; i < a.robots.size(); ++i) {
        std::printf("%s%s", i ? ", " : "", problem.robots[a.robots[i]].id.c_str());
      }
      std::printf("}  utility %.6f\n", a.utility);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Task allocation for ST-MR-IA / ST-MR-IA-TD (Zhang 2012, Ch. 5) on one instance file"};
  std::string method;
  std::string instance;
  bool td = false;
  bool as_json = false;
  bool fleet = false;
  double time_limit = 0.0;
  app.add_option("--method", method,
                 "au (AverageUtility), mu (MaxUtility), rc (ResourceCentric), rca "
                 "(ResourceCentricApprox), opt (exact optimum, CBC); rc-oracle is the slow Alg. 8")
      ->required()
      ->check(CLI::IsMember({"au", "mu", "rc", "rca", "opt", "rc-oracle"}));
  app.add_flag("--td", td, "ST-MR-IA-TD: use the dependencies (Algorithm 10 for the heuristics)");
  app.add_option("--instance", instance, "instance JSON file")->required();
  app.add_flag("--json", as_json, "print one JSON object");
  app.add_flag("--fleet", fleet,
               "au, mu, rca on the fleet-size path (fleet.hpp: any number of robots, same choices); "
               "without it more than 64 robots is an error");
  app.add_option("--time-limit", time_limit, "time limit of opt in seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (fleet && (td || (method != "au" && method != "mu" && method != "rca"))) {
      std::cerr << "iq_alloc: --fleet runs au, mu and rca without --td\n";
      return 2;
    }
    return Run(method, td, fleet, instance, as_json, time_limit);
  } catch (const iq::alloc::InstanceError& e) {
    std::cerr << "iq_alloc: " << e.what() << "\n";
    return 2;
  } catch (const std::length_error& e) {
    std::cerr << "iq_alloc: " << instance << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "iq_alloc: " << e.what() << "\n";
    return 1;
  }
}
