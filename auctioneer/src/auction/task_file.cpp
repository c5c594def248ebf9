#include "iq/auction/task_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace iq::auction {

namespace {

[[noreturn]] void Fail(const std::string& path, const YAML::Mark& mark, const std::string& what) {
  if (mark.line < 0) throw std::runtime_error(path + ": " + what);
  throw std::runtime_error(path + ":" + std::to_string(mark.line + 1) + ":" +
                           std::to_string(mark.column + 1) + ": " + what);
}

bool GoodTaskId(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

std::string String(const std::string& path, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) Fail(path, n.Mark(), "'" + key + "' must be a string");
  const std::string s = n.as<std::string>();
  if (s.empty()) Fail(path, n.Mark(), "'" + key + "' is empty");
  for (const char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) Fail(path, n.Mark(), "'" + key + "' holds whitespace");
  }
  return s;
}

double Number(const std::string& path, const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    Fail(path, n.Mark(), "'" + key + "' must be a number");
  }
  if (!std::isfinite(v)) Fail(path, n.Mark(), "'" + key + "' must be finite");
  return v;
}

std::vector<TaskSpec> LoadTasksChecked(const std::string& path);

}  // namespace

std::vector<TaskSpec> LoadTasks(const std::string& path) {
  try {
    return LoadTasksChecked(path);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a scalar
    Fail(path, e.mark, e.msg);
  }
}

namespace {

std::vector<TaskSpec> LoadTasksChecked(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    Fail(path, e.mark, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) Fail(path, root.Mark(), "the file must be a map with a 'tasks' list");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "tasks" && key.rfind('_', 0) != 0) Fail(path, kv.first.Mark(), "unknown key '" + key + "'");
  }
  const YAML::Node list = root["tasks"];
  if (!list) Fail(path, root.Mark(), "missing 'tasks'");
  if (!list.IsSequence() || list.size() == 0) Fail(path, list.Mark(), "'tasks' must be a non-empty list");

  static const std::set<std::string> kKeys = {"id",     "type",   "ms_class",     "reward",
                                              "goal",   "target", "dependencies", "ims_reward"};
  std::vector<TaskSpec> tasks;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<YAML::Mark>> dep_marks;
  for (const auto& t : list) {
    if (!t.IsMap()) Fail(path, t.Mark(), "a task must be a map");
    for (const auto& kv : t) {
      const std::string key = kv.first.as<std::string>();
      if (!kKeys.count(key) && key.rfind('_', 0) != 0) {
        Fail(path, kv.first.Mark(), "unknown task key '" + key + "'");
      }
    }
    TaskSpec s;
    s.line = t.Mark().line + 1;
    for (const char* key : {"id", "type", "ms_class", "reward"}) {
      if (!t[key]) Fail(path, t.Mark(), std::string("task without '") + key + "'");
    }
    s.id = String(path, t["id"], "id");
    if (!GoodTaskId(s.id)) {
      Fail(path, t["id"].Mark(), "task id '" + s.id + "' must be 1-64 letters, digits, '_', '-' or '.'");
    }
    if (!index.emplace(s.id, tasks.size()).second) {
      Fail(path, t["id"].Mark(), "duplicate task id '" + s.id + "' (first at line " +
                                     std::to_string(tasks[index[s.id]].line) + ")");
    }
    s.type = String(path, t["type"], "type");
    s.ms_class = String(path, t["ms_class"], "ms_class");
    s.reward = Number(path, t["reward"], "reward");
    if (s.reward <= 0.0) Fail(path, t["reward"].Mark(), "'reward' must be positive");
    s.ims_reward = s.reward / 2.0;
    if (t["ims_reward"]) {
      s.ims_reward = Number(path, t["ims_reward"], "ims_reward");
      if (s.ims_reward <= 0.0) Fail(path, t["ims_reward"].Mark(), "'ims_reward' must be positive");
    }
    if (const YAML::Node g = t["goal"]) {
      if (!g.IsSequence() || g.size() != 2) Fail(path, g.Mark(), "'goal' must be [x, y]");
      s.goal_x = Number(path, g[0], "goal");
      s.goal_y = Number(path, g[1], "goal");
    }
    if (t["target"]) s.target = String(path, t["target"], "target");
    std::vector<YAML::Mark> marks;
    if (const YAML::Node d = t["dependencies"]) {
      if (!d.IsSequence()) Fail(path, d.Mark(), "'dependencies' must be a list of task ids");
      for (const auto& x : d) {
        s.dependencies.push_back(String(path, x, "dependencies"));
        marks.push_back(x.Mark());
      }
    }
    dep_marks.push_back(std::move(marks));
    tasks.push_back(std::move(s));
  }

  // Dependencies: known, not self, not twice, and acyclic (depth-first colouring).
  std::vector<std::vector<std::size_t>> deps(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::set<std::string> seen;
    for (std::size_t j = 0; j < tasks[i].dependencies.size(); ++j) {
      const std::string& d = tasks[i].dependencies[j];
      const auto it = index.find(d);
      if (it == index.end()) Fail(path, dep_marks[i][j], "unknown task '" + d + "' in dependencies");
      if (it->second == i) Fail(path, dep_marks[i][j], "task '" + d + "' depends on itself");
      if (!seen.insert(d).second) Fail(path, dep_marks[i][j], "task '" + d + "' listed twice");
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
        Fail(path, dep_marks[task][j], "dependency cycle through tasks '" + tasks[task].id +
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

}  // namespace
}  // namespace iq::auction
