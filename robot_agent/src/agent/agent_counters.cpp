#include "agent_counters.hpp"

namespace iq::agent {

std::string AgentCounters::Key(const std::set<std::string>& members) {
  std::string key;
  for (const auto& m : members) key += m + ",";
  return key;
}

void AgentCounters::CountFeasible(const std::set<std::string>& members) {
  const std::string key = Key(members);
  feasible_sets_.insert(key);
  if (members.size() == 2) feasible_two_.insert(key);
  if (members.size() <= 3) feasible_upto3_.insert(key);
}

void AgentCounters::CountExecutable(const std::set<std::string>& members) {
  const std::string key = Key(members);
  executable_sets_.insert(key);
  if (members.size() == 2) executable_two_.insert(key);
  if (members.size() <= 3) executable_upto3_.insert(key);
}

void AgentCounters::Publish() {
  stats_.feasible_coalitions = static_cast<int64_t>(feasible_sets_.size());
  stats_.executable_coalitions = static_cast<int64_t>(executable_sets_.size());
  stats_.feasible_two_robot = static_cast<int64_t>(feasible_two_.size());
  stats_.executable_two_robot = static_cast<int64_t>(executable_two_.size());
  stats_.feasible_upto3 = static_cast<int64_t>(feasible_upto3_.size());
  stats_.executable_upto3 = static_cast<int64_t>(executable_upto3_.size());
  if (stats_.executable_sets.size() != executable_sets_.size())
    stats_.executable_sets.assign(executable_sets_.begin(), executable_sets_.end());
}

}  // namespace iq::agent
