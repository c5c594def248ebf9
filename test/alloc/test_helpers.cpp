#include "test_helpers.hpp"

namespace iq::alloc::testing {

double RecomputeUtility(const Problem& problem, const Allocation& allocation, bool td) {
  std::vector<char> assigned(problem.tasks.size(), 0);
  for (const ChosenAssignment& a : allocation.assignments) assigned[a.task] = 1;
  double total = 0.0;
  for (const ChosenAssignment& a : allocation.assignments) {
    const Task& t = problem.tasks[a.task];
    double reward = t.reward;
    if (td) {
      // Sec. 5.4.3: any satisfied Gamma^r dependency gives v_D^r, else any satisfied Gamma^p v_D^p.
      bool p = false, r = false;
      double vp = 0.0, vr = 0.0;
      for (const Dependency& d : problem.dependencies) {
        if (d.task != a.task) continue;
        bool sat = true;
        for (const int s : d.tasks) sat = sat && assigned[s];
        if (!sat) continue;
        if (d.reward >= t.reward) {
          p = true;
          vp = d.reward;
        } else {
          r = true;
          vr = d.reward;
        }
      }
      if (r) {
        reward = vr;
      } else if (p) {
        reward = vp;
      }
    }
    double capability = 0.0;
    for (std::size_t h = 0; h < t.requirements.size(); ++h) capability += t.requirements[h] * problem.capability_costs[h];
    std::uint64_t mask = 0;
    for (const int r : a.robots) mask |= std::uint64_t{1} << r;
    const double cost = problem.CoordinationCost(mask, static_cast<int>(a.robots.size()), a.task);
    total += reward - capability - cost;
  }
  return total;
}

Problem SmallRandomInstance(std::mt19937_64& rng, int robots, int tasks, int k, bool deps, bool random_cost) {
  RandomInstanceSpec spec;
  spec.robots = robots;
  spec.tasks = tasks;
  spec.capabilities = 4;
  spec.max_coalition_size = k;
  spec.dependencies = deps;
  spec.random_cost = random_cost;
  return GenerateRandomInstance(spec, rng);
}

}  // namespace iq::alloc::testing
