#include "iq/alloc/problem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace iq::alloc {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": " + what);
}

std::string At(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }

void CheckFiniteNonNegative(double v, const std::string& path, const char* what) {
  if (!std::isfinite(v)) Fail(path, std::string(what) + " is not a finite number");
  if (v < 0.0) {
    std::ostringstream os;
    os << "negative " << what << " " << v;
    Fail(path, os.str());
  }
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

template <typename Int>
std::string WideKey(int task, const Int* members, std::size_t size) {
  std::string key = std::to_string(task) + ":";
  for (std::size_t i = 0; i < size; ++i) key += std::to_string(members[i]) + ",";
  return key;
}

}  // namespace

int Problem::effective_k() const { return std::min(max_coalition_size, num_robots()); }

void Problem::Validate() {
  const std::size_t h = capability_costs.size();
  if (robots.size() > static_cast<std::size_t>(kMaxFleetRobots)) {
    Fail("/robots", "at most " + std::to_string(kMaxFleetRobots) + " robots are supported, got " +
                        std::to_string(robots.size()));
  }
  for (std::size_t j = 0; j < h; ++j) {
    CheckFiniteNonNegative(capability_costs[j], At("/capability_costs", j), "capability cost");
  }
  if (max_coalition_size < 1) {
    Fail("/max_coalition_size", "must be at least 1, got " + std::to_string(max_coalition_size));
  }
  CheckFiniteNonNegative(coordination_cost_per_robot, "/coordination_cost_per_robot",
                         "coordination cost");
  if (random_cost) {
    CheckFiniteNonNegative(random_cost->max_per_robot, "/random_coordination_costs/max_per_robot",
                           "coordination cost");
  }

  std::unordered_set<std::string> ids;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string p = At("/robots", i);
    if (robots[i].id.empty()) Fail(p + "/id", "empty id");
    if (!ids.insert(robots[i].id).second) Fail(p + "/id", "duplicate robot id '" + robots[i].id + "'");
    if (robots[i].capabilities.size() != h) {
      Fail(p + "/capabilities", "has " + std::to_string(robots[i].capabilities.size()) +
                                    " entries but capability_costs has " + std::to_string(h));
    }
    for (std::size_t j = 0; j < h; ++j) {
      CheckFiniteNonNegative(robots[i].capabilities[j], At(p + "/capabilities", j), "capability");
    }
  }
  ids.clear();
  for (std::size_t l = 0; l < tasks.size(); ++l) {
    const std::string p = At("/tasks", l);
    if (tasks[l].id.empty()) Fail(p + "/id", "empty id");
    if (!ids.insert(tasks[l].id).second) Fail(p + "/id", "duplicate task id '" + tasks[l].id + "'");
    if (tasks[l].requirements.size() != h) {
      Fail(p + "/requires", "has " + std::to_string(tasks[l].requirements.size()) +
                                " entries but capability_costs has " + std::to_string(h));
    }
    for (std::size_t j = 0; j < h; ++j) {
      CheckFiniteNonNegative(tasks[l].requirements[j], At(p + "/requires", j), "requirement");
    }
    if (!std::isfinite(tasks[l].reward) || tasks[l].reward <= 0.0) {
      Fail(p + "/reward", "task rewards must be positive (Sec. 5.1)");
    }
  }

  cost_lookup_.clear();
  wide_cost_lookup_.clear();
  for (std::size_t e = 0; e < coordination_costs.size(); ++e) {
    const std::string p = At("/coordination_costs", e);
    const CoordinationCostEntry& entry = coordination_costs[e];
    if (entry.task < 0 || entry.task >= num_tasks()) Fail(p + "/task", "unknown task");
    if (entry.robots.empty()) Fail(p + "/robots", "empty coalition");
    std::uint64_t mask = 0;
    std::vector<int> sorted;
    for (std::size_t r = 0; r < entry.robots.size(); ++r) {
      const int i = entry.robots[r];
      if (i < 0 || i >= num_robots()) Fail(At(p + "/robots", r), "unknown robot");
      if (std::find(sorted.begin(), sorted.end(), i) != sorted.end()) {
        Fail(At(p + "/robots", r), "robot listed twice");
      }
      sorted.push_back(i);
      if (i < 64) mask |= std::uint64_t{1} << i;
    }
    CheckFiniteNonNegative(entry.cost, p + "/cost", "coordination cost");
    std::sort(sorted.begin(), sorted.end());
    const bool inserted = sorted.back() < 64
                              ? cost_lookup_.emplace(std::make_pair(entry.task, mask), entry.cost).second
                              : wide_cost_lookup_.emplace(WideKey(entry.task, sorted.data(), sorted.size()), entry.cost).second;
    if (!inserted) Fail(p, "a second cost for the same task and coalition");
  }

  for (std::size_t d = 0; d < dependencies.size(); ++d) {
    const std::string p = At("/dependencies", d);
    const Dependency& dep = dependencies[d];
    if (dep.task < 0 || dep.task >= num_tasks()) Fail(p + "/task", "unknown task");
    if (dep.tasks.empty()) Fail(p + "/tasks", "a dependency needs at least one task (Sec. 5.4.1)");
    std::unordered_set<int> seen;
    for (std::size_t s = 0; s < dep.tasks.size(); ++s) {
      const int t = dep.tasks[s];
      if (t < 0 || t >= num_tasks()) Fail(At(p + "/tasks", s), "unknown task");
      if (t == dep.task) {
        Fail(At(p + "/tasks", s), "task '" + tasks[t].id + "' depends on itself");
      }
      if (!seen.insert(t).second) Fail(At(p + "/tasks", s), "task listed twice");
    }
    if (!std::isfinite(dep.reward) || dep.reward < 0.0) {
      Fail(p + "/reward", "dependency rewards must be non-negative");
    }
  }
  // Sec. 5.4.3: all of Gamma^p share v_D^p, all of Gamma^r share v_D^r.
  std::vector<int> first_p(tasks.size(), -1), first_r(tasks.size(), -1);
  for (std::size_t d = 0; d < dependencies.size(); ++d) {
    const Dependency& dep = dependencies[d];
    const bool precedence = dep.reward >= tasks[dep.task].reward;
    int& first = precedence ? first_p[dep.task] : first_r[dep.task];
    if (first < 0) {
      first = static_cast<int>(d);
    } else if (dependencies[first].reward != dep.reward) {
      Fail(At("/dependencies", d) + "/reward",
           std::string("task '") + tasks[dep.task].id + "' has " +
               (precedence ? "Gamma^p" : "Gamma^r") +
               " dependencies with different rewards; Sec. 5.4.3 requires one shared value (see "
               "/dependencies/" + std::to_string(first) + ")");
    }
  }
}

double Problem::CapabilityCost(int task) const {
  double c = 0.0;
  const std::vector<double>& p = tasks[task].requirements;
  for (std::size_t h = 0; h < p.size(); ++h) c += p[h] * capability_costs[h];
  return c;
}

double Problem::CoordinationCost(std::uint64_t mask, int size, int task) const {
  if (!cost_lookup_.empty()) {
    const auto it = cost_lookup_.find({task, mask});
    if (it != cost_lookup_.end()) return it->second;
  }
  if (random_cost) {
    const std::uint64_t h =
        SplitMix64(SplitMix64(random_cost->seed ^ (static_cast<std::uint64_t>(task) << 1)) ^ mask);
    const double u = static_cast<double>(h >> 11) * 0x1.0p-53;  // [0, 1)
    return u * random_cost->max_per_robot * size;
  }
  return coordination_cost_per_robot * size;
}

double Problem::CoordinationCost(const std::uint16_t* members, int size, int task) const {
  std::uint64_t mask = 0;
  std::uint64_t wide = 0;  // the members above 63, hashed
  bool any_wide = false;
  for (int i = 0; i < size; ++i) {
    if (members[i] < 64) {
      mask |= std::uint64_t{1} << members[i];
    } else {
      any_wide = true;
      wide ^= SplitMix64(0x5851F42D4C957F2DULL * members[i]);
    }
  }
  if (!any_wide) return CoordinationCost(mask, size, task);
  if (!wide_cost_lookup_.empty()) {
    const auto it = wide_cost_lookup_.find(WideKey(task, members, static_cast<std::size_t>(size)));
    if (it != wide_cost_lookup_.end()) return it->second;
  }
  if (random_cost) {
    const std::uint64_t h = SplitMix64(SplitMix64(random_cost->seed ^ (static_cast<std::uint64_t>(task) << 1)) ^
                                       mask ^ wide);
    const double u = static_cast<double>(h >> 11) * 0x1.0p-53;  // [0, 1)
    return u * random_cost->max_per_robot * size;
  }
  return coordination_cost_per_robot * size;
}

DependencyModel::DependencyModel(const Problem& problem)
    : problem_(&problem), per_task_(problem.tasks.size()), dependents_(problem.tasks.size()) {
  for (std::size_t d = 0; d < problem.dependencies.size(); ++d) {
    const Dependency& dep = problem.dependencies[d];
    TaskDependencies& td = per_task_[dep.task];
    if (dep.reward >= problem.tasks[dep.task].reward) {
      td.precedence.push_back(static_cast<int>(d));
      td.vp = dep.reward;
    } else {
      td.alternative.push_back(static_cast<int>(d));
      td.vr = dep.reward;
    }
    for (const int t : dep.tasks) {
      std::vector<int>& v = dependents_[t];
      if (std::find(v.begin(), v.end(), dep.task) == v.end()) v.push_back(dep.task);
    }
    any_ = true;
  }
}

bool DependencyModel::Satisfied(int dependency, const std::vector<char>& assigned) const {
  for (const int t : problem_->dependencies[dependency].tasks) {
    if (!assigned[t]) return false;
  }
  return true;
}

double DependencyModel::EffectiveReward(int task, const std::vector<char>& assigned) const {
  const TaskDependencies& td = per_task_[task];
  for (const int d : td.alternative) {
    if (Satisfied(d, assigned)) return td.vr;
  }
  for (const int d : td.precedence) {
    if (Satisfied(d, assigned)) return td.vp;
  }
  return problem_->tasks[task].reward;
}

double DependencyModel::Influence(int task, std::vector<char>& assigned) const {
  double before = 0.0;
  for (const int s : dependents_[task]) {
    if (assigned[s]) before += EffectiveReward(s, assigned);
  }
  assigned[task] = 1;
  double after = EffectiveReward(task, assigned) - problem_->tasks[task].reward;
  for (const int s : dependents_[task]) {
    if (assigned[s]) after += EffectiveReward(s, assigned);
  }
  assigned[task] = 0;
  return after - before;
}

}  // namespace iq::alloc
