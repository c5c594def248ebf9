#include "iq/auction/task_file.hpp"

#include "iq/yaml/reader.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace iq::auction {

namespace {

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw yaml::Error(path, line, what);
}

bool GoodTaskId(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

/// A non-empty string without whitespace.
std::string Word(const yaml::Node& n) {
  const std::string s = n.As<std::string>();
  if (s.empty()) n.FailKey("is empty");
  for (const char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) n.FailKey("holds whitespace");
  }
  return s;
}

}  // namespace

std::vector<TaskSpec> LoadTasks(const std::string& path) {
  const yaml::Node root = yaml::LoadFile(path);
  if (!root.IsMap()) root.Fail("the file must be a map with a 'tasks' list");
  root.CheckKeys({"tasks"}, "the tasks file", /*allow_underscore=*/true);
  const yaml::Node list = root.Required("tasks");
  list.ExpectList(1);

  std::vector<TaskSpec> tasks;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<int>> dep_lines;
  for (const yaml::Node& t : list.Items()) {
    if (!t.IsMap()) t.Fail("a task must be a map");
    t.CheckKeys({"id", "type", "ms_class", "reward", "goal", "target", "dependencies", "ims_reward"}, "task",
                /*allow_underscore=*/true);
    TaskSpec s;
    s.line = t.line();
    s.id = Word(t.Required("id"));
    if (!GoodTaskId(s.id)) {
      t["id"].Fail("task id '" + s.id + "' must be 1-64 letters, digits, '_', '-' or '.'");
    }
    if (!index.emplace(s.id, tasks.size()).second) {
      t["id"].Fail("duplicate task id '" + s.id + "' (first at line " + std::to_string(tasks[index[s.id]].line) + ")");
    }
    s.type = Word(t.Required("type"));
    s.ms_class = Word(t.Required("ms_class"));
    s.reward = t.Get<double>("reward", yaml::Range::Positive());
    s.ims_reward = t.Get<double>("ims_reward", s.reward / 2.0, yaml::Range::Positive());
    if (const yaml::Node g = t["goal"]) {
      const auto goal = g.Numbers<2>("[x, y]");
      s.goal_x = goal[0];
      s.goal_y = goal[1];
    }
    if (const yaml::Node target = t["target"]) s.target = Word(target);
    std::vector<int> lines;
    for (const yaml::Node& x : t["dependencies"].Items()) {
      s.dependencies.push_back(Word(x));
      lines.push_back(x.line());
    }
    dep_lines.push_back(std::move(lines));
    tasks.push_back(std::move(s));
  }

  // Dependencies: known, not self, not twice, and acyclic (depth-first colouring).
  std::vector<std::vector<std::size_t>> deps(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::set<std::string> seen;
    for (std::size_t j = 0; j < tasks[i].dependencies.size(); ++j) {
      const std::string& d = tasks[i].dependencies[j];
      const auto it = index.find(d);
      if (it == index.end()) Fail(path, dep_lines[i][j], "unknown task '" + d + "' in dependencies");
      if (it->second == i) Fail(path, dep_lines[i][j], "task '" + d + "' depends on itself");
      if (!seen.insert(d).second) Fail(path, dep_lines[i][j], "task '" + d + "' listed twice");
      deps[i].push_back(it->second);
    }
  }
  std::vector<int> colour(tasks.size(), 0);  // 0 new, 1 on the stack, 2 finished
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t root_task = 0; root_task < tasks.size(); ++root_task) {
    if (colour[root_task]) continue;
    stack.push_back({root_task, 0});
    colour[root_task] = 1;
    while (!stack.empty()) {
      auto& [task, next] = stack.back();
      if (next == deps[task].size()) {
        colour[task] = 2;
        stack.pop_back();
        continue;
      }
      const std::size_t j = next++;
      const std::size_t d = deps[task][j];
      if (colour[d] == 1) {
        Fail(path, dep_lines[task][j], "dependency cycle through tasks '" + tasks[task].id +
                                           "' and '" + tasks[d].id + "'");
      }
      if (colour[d] == 0) {
        colour[d] = 1;
        stack.push_back({d, 0});
      }
    }
  }
  return tasks;
}

}  // namespace iq::auction
