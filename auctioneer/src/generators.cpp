#include "iq/alloc/generators.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "iq/alloc/memory.hpp"

namespace iq::alloc {
namespace {

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

bool Chance(std::mt19937_64& rng, double p) { return std::bernoulli_distribution(p)(rng); }

}  // namespace

double EstimateInstanceBytes(const RandomInstanceSpec& spec) {
  const double h = std::max(0, spec.capabilities);
  const double robots = std::max(0, spec.robots);
  const double tasks = std::max(0, spec.tasks);
  // An id of up to 15 characters lives in the std::string itself.
  double bytes = robots * (sizeof(Robot) + 8.0 * h) + tasks * (sizeof(Task) + 8.0 * h) + 8.0 * h;
  if (spec.dependencies) {
    // Two dependencies per task on average, each naming each other task with probability p.
    bytes += tasks * 2.0 * (sizeof(Dependency) + 4.0 * std::max(1.0, spec.dependency_task_probability * tasks));
  }
  return bytes;
}

Problem GenerateRandomInstance(const RandomInstanceSpec& spec, std::mt19937_64& rng) {
  if (spec.robots < 0 || spec.tasks < 0 || spec.capabilities < 0) {
    throw std::invalid_argument("GenerateRandomInstance: negative number of robots, tasks or capabilities");
  }
  if (spec.max_coalition_size < 1) {
    throw std::invalid_argument("GenerateRandomInstance: max_coalition_size must be at least 1, got " +
                                std::to_string(spec.max_coalition_size));
  }
  const double bytes = EstimateInstanceBytes(spec);
  if (spec.memory_budget != 0 || bytes > 64.0 * 1024 * 1024) {  // /proc only for large ones
    CheckMemory(bytes, spec.memory_budget,
                "GenerateRandomInstance: an instance of " + std::to_string(spec.robots) + " robots, " +
                    std::to_string(spec.tasks) + " tasks and " + std::to_string(spec.capabilities) +
                    " capabilities" + (spec.dependencies ? " with dependencies" : ""));
  }
  Problem pb;
  const int h = spec.capabilities;
  pb.max_coalition_size = spec.max_coalition_size;
  pb.coordination_cost_per_robot = spec.cost_per_robot;
  for (int j = 0; j < h; ++j) pb.capability_costs.push_back(Uniform(rng, 0.0, spec.capability_cost_max));
  for (int i = 0; i < spec.robots; ++i) {
    Robot r{"r" + std::to_string(i), std::vector<double>(h, 0.0)};
    for (int j = 0; j < h; ++j) {
      if (Chance(rng, spec.presence_probability)) r.capabilities[j] = Uniform(rng, 0.0, spec.robot_capability_max);
    }
    pb.robots.push_back(std::move(r));
  }
  for (int l = 0; l < spec.tasks; ++l) {
    Task t{"t" + std::to_string(l), std::vector<double>(h, 0.0), 0.0};
    for (int j = 0; j < h; ++j) {
      if (Chance(rng, spec.presence_probability)) t.requirements[j] = Uniform(rng, 0.0, spec.task_requirement_max);
    }
    t.reward = Uniform(rng, spec.reward_min, spec.reward_max);
    pb.tasks.push_back(std::move(t));
  }
  if (spec.random_cost) {
    pb.random_cost = RandomCoordinationCost{rng(), spec.cost_per_robot};
  }
  if (spec.dependencies && spec.tasks > 1) {
    std::uniform_int_distribution<int> count(0, 2);
    for (int l = 0; l < spec.tasks; ++l) {
      const int np = count(rng);
      const int nr = count(rng);
      const double vp = Uniform(rng, spec.vp_min, spec.vp_max);
      const double vr = Uniform(rng, spec.vr_min, spec.vr_max);
      for (int d = 0; d < np + nr; ++d) {
        Dependency dep{l, {}, d < np ? vp : vr};
        while (dep.tasks.empty()) {
          for (int s = 0; s < spec.tasks; ++s) {
            if (s != l && Chance(rng, spec.dependency_task_probability)) dep.tasks.push_back(s);
          }
        }
        pb.dependencies.push_back(std::move(dep));
      }
    }
  }
  pb.Validate();
  return pb;
}

Problem GenerateLimitedCapabilityInstance(int common_robots, int tasks_per_type, std::mt19937_64& rng) {
  // capabilities: 0, 1 limited; 2, 3 common
  Problem pb;
  pb.capability_costs = {0.0, 0.0, 0.0, 0.0};
  pb.max_coalition_size = 3;
  pb.coordination_cost_per_robot = 4.0;
  int id = 0;
  auto add_robot = [&](int capability) {
    Robot r{"r" + std::to_string(id++), std::vector<double>(4, 0.0)};
    r.capabilities[capability] = 1.0;
    pb.robots.push_back(std::move(r));
  };
  for (int c = 0; c < 2; ++c) {
    add_robot(c);
    add_robot(c);
  }
  for (int i = 0; i < common_robots; ++i) add_robot(2 + i % 2);
  for (int i = 0; i < tasks_per_type; ++i) {
    Task a{"a" + std::to_string(i), {1.0, 1.0, 0.0, 0.0}, Uniform(rng, 110.0, 120.0)};
    a.requirements[2 + i % 2] = 1.0;
    pb.tasks.push_back(std::move(a));
  }
  for (int i = 0; i < tasks_per_type; ++i) {
    Task b{"b" + std::to_string(i), {0.0, 0.0, 1.0, 1.0}, Uniform(rng, 100.0, 110.0)};
    b.requirements[i % 2] = 1.0;
    pb.tasks.push_back(std::move(b));
  }
  pb.Validate();
  return pb;
}

Problem MotivatingExample() {
  Problem pb;
  pb.capability_costs = {1.0, 1.0, 1.0, 1.0, 1.0};
  pb.max_coalition_size = 3;
  pb.coordination_cost_per_robot = 0.0;
  auto robot = [&](const std::string& id, int capability) {
    Robot r{id, std::vector<double>(5, 0.0)};
    r.capabilities[capability] = 1.0;
    pb.robots.push_back(std::move(r));
  };
  robot("r1", 0);
  robot("r2", 1);
  robot("r3", 2);
  for (int i = 0; i < 3; ++i) robot("d" + std::to_string(i + 1), 3);
  for (int i = 0; i < 3; ++i) robot("e" + std::to_string(i + 1), 4);
  pb.tasks.push_back(Task{"t1", {1, 1, 1, 0, 0}, 101.0});
  pb.tasks.push_back(Task{"t2", {1, 0, 0, 1, 1}, 100.0});
  pb.tasks.push_back(Task{"t3", {0, 1, 0, 1, 1}, 100.0});
  pb.tasks.push_back(Task{"t4", {0, 0, 1, 1, 1}, 100.0});
  pb.Validate();
  return pb;
}

Problem ThreePartitionInstance(const std::vector<int>& elements, int num_sets, double theta) {
  if (num_sets < 1 || static_cast<int>(elements.size()) != 3 * num_sets) {
    throw std::invalid_argument("3-Partition needs 3M elements");
  }
  const long total = std::accumulate(elements.begin(), elements.end(), 0L);
  if (total % num_sets != 0) throw std::invalid_argument("3-Partition: the sum is not a multiple of M");
  const double b = static_cast<double>(total / num_sets);
  Problem pb;
  pb.capability_costs = {0.0};
  pb.max_coalition_size = 3;
  pb.coordination_cost_per_robot = 0.0;
  for (std::size_t j = 0; j < elements.size(); ++j) {
    pb.robots.push_back(Robot{"e" + std::to_string(j), {static_cast<double>(elements[j])}});
  }
  for (int l = 0; l < num_sets; ++l) pb.tasks.push_back(Task{"t" + std::to_string(l + 1), {b}, 1.0});
  Dependency dep{num_sets - 1, {}, num_sets * theta - (num_sets - 1)};
  for (int l = 0; l + 1 < num_sets; ++l) dep.tasks.push_back(l);
  if (!dep.tasks.empty()) pb.dependencies.push_back(std::move(dep));
  pb.Validate();
  return pb;
}

}  // namespace iq::alloc
