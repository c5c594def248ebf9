#include "iq/alloc/instance_io.hpp"

#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace iq::alloc {
namespace {

using nlohmann::json;

struct Reader {
  std::string source;

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw InstanceError(source + ": " + (path.empty() ? "/" : path) + ": " + what);
  }

  const json& Field(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) Fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(path, std::string("missing field \"") + key + "\"");
    return *it;
  }

  // Unknown keys are rejected (a misspelt optional field would otherwise be silently ignored);
  // keys starting with '_' are comments.
  void CheckKeys(const json& obj, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!obj.is_object()) Fail(path, "expected an object");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string& key = it.key();
      if (!key.empty() && key[0] == '_') continue;
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) Fail(path + "/" + key, "unknown field");
    }
  }

  const json* Optional(const json& obj, const char* key) const {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  double Number(const json& v, const std::string& path) const {
    if (!v.is_number()) Fail(path, "expected a number, got " + std::string(v.type_name()));
    return v.get<double>();
  }

  std::string String(const json& v, const std::string& path) const {
    if (!v.is_string()) Fail(path, "expected a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
  }

  const json& Array(const json& v, const std::string& path) const {
    if (!v.is_array()) Fail(path, "expected an array, got " + std::string(v.type_name()));
    return v;
  }

  std::vector<double> Numbers(const json& v, const std::string& path) const {
    std::vector<double> out;
    const json& a = Array(v, path);
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(Number(a[i], path + "/" + std::to_string(i)));
    return out;
  }

  int Index(const std::unordered_map<std::string, int>& ids, const json& v, const std::string& path,
            const char* kind) const {
    const std::string id = String(v, path);
    const auto it = ids.find(id);
    if (it == ids.end()) Fail(path, std::string("unknown ") + kind + " id '" + id + "'");
    return it->second;
  }
};

std::string LineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace

Problem ParseProblem(const std::string& text, const std::string& source) {
  const Reader rd{source};
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const std::size_t pos = what.find("syntax error");
    throw InstanceError(source + ": " + LineColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": " +
                        (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::exception& e) {  // e.g. out_of_range 406: a number like 6e666
    throw InstanceError(source + ": " + e.what());
  }
  if (!doc.is_object()) rd.Fail("", "the instance must be a JSON object");
  rd.CheckKeys(doc, "", {"robots", "tasks", "capability_costs", "max_coalition_size",
                         "coordination_cost_per_robot", "coordination_costs",
                         "random_coordination_costs", "dependencies"});

  Problem pb;
  std::unordered_map<std::string, int> robot_ids, task_ids;
  const json& robots = rd.Array(rd.Field(doc, "", "robots"), "/robots");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string p = "/robots/" + std::to_string(i);
    rd.CheckKeys(robots[i], p, {"id", "capabilities"});
    Robot r;
    r.id = rd.String(rd.Field(robots[i], p, "id"), p + "/id");
    r.capabilities = rd.Numbers(rd.Field(robots[i], p, "capabilities"), p + "/capabilities");
    if (!robot_ids.emplace(r.id, static_cast<int>(i)).second) rd.Fail(p + "/id", "duplicate robot id '" + r.id + "'");
    pb.robots.push_back(std::move(r));
  }
  const json& tasks = rd.Array(rd.Field(doc, "", "tasks"), "/tasks");
  for (std::size_t l = 0; l < tasks.size(); ++l) {
    const std::string p = "/tasks/" + std::to_string(l);
    rd.CheckKeys(tasks[l], p, {"id", "requires", "reward"});
    Task t;
    t.id = rd.String(rd.Field(tasks[l], p, "id"), p + "/id");
    t.requirements = rd.Numbers(rd.Field(tasks[l], p, "requires"), p + "/requires");
    t.reward = rd.Number(rd.Field(tasks[l], p, "reward"), p + "/reward");
    if (!task_ids.emplace(t.id, static_cast<int>(l)).second) rd.Fail(p + "/id", "duplicate task id '" + t.id + "'");
    pb.tasks.push_back(std::move(t));
  }
  pb.capability_costs = rd.Numbers(rd.Field(doc, "", "capability_costs"), "/capability_costs");
  {
    const json& k = rd.Field(doc, "", "max_coalition_size");
    if (!k.is_number_integer()) rd.Fail("/max_coalition_size", "expected an integer");
    const long long kv = k.get<long long>();
    pb.max_coalition_size = static_cast<int>(std::max<long long>(
        std::numeric_limits<int>::min(), std::min<long long>(kv, std::numeric_limits<int>::max())));
  }
  if (const json* c = rd.Optional(doc, "coordination_cost_per_robot")) {
    pb.coordination_cost_per_robot = rd.Number(*c, "/coordination_cost_per_robot");
  }
  if (const json* cc = rd.Optional(doc, "coordination_costs")) {
    const json& a = rd.Array(*cc, "/coordination_costs");
    for (std::size_t e = 0; e < a.size(); ++e) {
      const std::string p = "/coordination_costs/" + std::to_string(e);
      rd.CheckKeys(a[e], p, {"task", "robots", "cost"});
      CoordinationCostEntry entry;
      entry.task = rd.Index(task_ids, rd.Field(a[e], p, "task"), p + "/task", "task");
      const json& rs = rd.Array(rd.Field(a[e], p, "robots"), p + "/robots");
      for (std::size_t r = 0; r < rs.size(); ++r) {
        entry.robots.push_back(rd.Index(robot_ids, rs[r], p + "/robots/" + std::to_string(r), "robot"));
      }
      entry.cost = rd.Number(rd.Field(a[e], p, "cost"), p + "/cost");
      pb.coordination_costs.push_back(std::move(entry));
    }
  }
  if (const json* rc = rd.Optional(doc, "random_coordination_costs")) {
    const std::string p = "/random_coordination_costs";
    const json& seed = rd.Field(*rc, p, "seed");
    if (!seed.is_number_unsigned()) rd.Fail(p + "/seed", "expected a non-negative integer");
    rd.CheckKeys(*rc, p, {"seed", "max_per_robot"});
    RandomCoordinationCost r;
    r.seed = seed.get<std::uint64_t>();
    r.max_per_robot = rd.Number(rd.Field(*rc, p, "max_per_robot"), p + "/max_per_robot");
    pb.random_cost = r;
  }
  if (const json* deps = rd.Optional(doc, "dependencies")) {
    const json& a = rd.Array(*deps, "/dependencies");
    for (std::size_t d = 0; d < a.size(); ++d) {
      const std::string p = "/dependencies/" + std::to_string(d);
      rd.CheckKeys(a[d], p, {"task", "tasks", "reward"});
      Dependency dep;
      dep.task = rd.Index(task_ids, rd.Field(a[d], p, "task"), p + "/task", "task");
      const json& ts = rd.Array(rd.Field(a[d], p, "tasks"), p + "/tasks");
      for (std::size_t s = 0; s < ts.size(); ++s) {
        dep.tasks.push_back(rd.Index(task_ids, ts[s], p + "/tasks/" + std::to_string(s), "task"));
      }
      dep.reward = rd.Number(rd.Field(a[d], p, "reward"), p + "/reward");
      pb.dependencies.push_back(std::move(dep));
    }
  }
  try {
    pb.Validate();
  } catch (const std::invalid_argument& e) {
    throw InstanceError(source + ": " + e.what());
  }
  return pb;
}

Problem LoadProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InstanceError(path + ": cannot open the file");
  std::ostringstream os;
  os << in.rdbuf();
  return ParseProblem(os.str(), path);
}

nlohmann::json ProblemToJson(const Problem& problem) {
  json doc;
  doc["robots"] = json::array();
  for (const Robot& r : problem.robots) doc["robots"].push_back({{"id", r.id}, {"capabilities", r.capabilities}});
  doc["tasks"] = json::array();
  for (const Task& t : problem.tasks) {
    doc["tasks"].push_back({{"id", t.id}, {"requires", t.requirements}, {"reward", t.reward}});
  }
  doc["capability_costs"] = problem.capability_costs;
  doc["max_coalition_size"] = problem.max_coalition_size;
  doc["coordination_cost_per_robot"] = problem.coordination_cost_per_robot;
  if (!problem.coordination_costs.empty()) {
    json a = json::array();
    for (const CoordinationCostEntry& e : problem.coordination_costs) {
      json robots = json::array();
      for (const int r : e.robots) robots.push_back(problem.robots[r].id);
      a.push_back({{"task", problem.tasks[e.task].id}, {"robots", robots}, {"cost", e.cost}});
    }
    doc["coordination_costs"] = a;
  }
  if (problem.random_cost) {
    doc["random_coordination_costs"] = {{"seed", problem.random_cost->seed},
                                        {"max_per_robot", problem.random_cost->max_per_robot}};
  }
  if (!problem.dependencies.empty()) {
    json a = json::array();
    for (const Dependency& d : problem.dependencies) {
      json ts = json::array();
      for (const int t : d.tasks) ts.push_back(problem.tasks[t].id);
      a.push_back({{"task", problem.tasks[d.task].id}, {"tasks", ts}, {"reward", d.reward}});
    }
    doc["dependencies"] = a;
  }
  return doc;
}

}  // namespace iq::alloc
