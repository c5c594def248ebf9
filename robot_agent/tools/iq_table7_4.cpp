// iq_table7_4: Table 7.4 of Zhang 2012 (Sec. 7.1.1, Fig. 7.1): for every robot with a task, the
// possible and the executable coalitions of two robots, with their costs, from the robots'
// capabilities (the reasoning core: Alg. 1 solution spaces, instantiation, Table 3.1 rules) and
// the geometry of the world (who sees whom: a robot's centre within the fiducial sensor's range
// and field of view, measured from the sensor's mount; no occlusion).
//
// A coalition {f, h} of follower f and partner h:
//  - h answers each request of f's potential solutions (CS leaves; footnote 6 of Sec. 3.2.3 via
//    LocalizeRequest) with a CS-root solution space instantiated against h's own sensors and
//    a-priori information only (anything h received from a third robot would make the coalition
//    larger; anything from f would be a loop);
//  - f instantiates its potential solutions against its own information and h's answers; the
//    coalition is executable when every independent part of f's requirement has a solution whose
//    members lie in {f, h} and at least one uses h;
//  - possible: the same with every fiducial able to see every robot (capabilities alone).
//
// Two cost accountings (docs/results/execution/table7_4.md):
//  - dissertation (Fig. 3.5 / Fig. 7.6 and footnote 2 of Sec. 7.1.1): f's requirement is its MS
//    implementation's required information as listed (F_G(local), F_G(goal), F_A(local) for
//    goto: Table 7.1/7.2), the MS counted once, every ES-EPS, RPS and a-priori schema of f's and
//    h's trees once, each pair of CSs connected between the robots as one CS usage (h's CS root
//    is not counted again), plus F_A's retrieval (not drawn in Fig. 3.5); "tree" is that sum,
//    which leaves out the MS activated on the helper; "table" adds the footnote's cost of that
//    MS, "the same (i.e., 6) in this simulation" (--helper-ms-cost);
//  - project (what CoalitionAgent sets up and reports): f's requirement is the kernel of the
//    MinIIS (Alg. 5), each independent part's potential-solution cost (each includes the MS)
//    plus the cost h reports for each answer (its CS root included).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "iq/core/config.hpp"
#include "iq/yaml/reader.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/solution_space.hpp"

namespace fs = std::filesystem;
using namespace iq;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Robot {
  std::string id, config, ms_class;
  TypeRegistry types;
  SchemaCosts costs;
  EntityCatalog entities;
  RobotCapabilities caps;
  double range{4.0}, fov{M_PI / 3}, fov_centre{0.0}, mount_x{0.2};
  double x{0}, y{0}, yaw{0};
  bool has_pose{false};
  std::unique_ptr<SolutionSpaceBuilder> builder;
};

/// The fiducial sensor's view from the robot config (hardware.camera: one camera, or a rig whose
/// union is the view), as the agent's IQ measure takes it.
void LoadCamera(Robot& r, const yaml::Node& cam) {
  if (!cam) return;
  cam.Read("range", &r.range, yaml::Range::Positive());
  if (cam.Has("rig")) {
    const yaml::Node rig = cam["rig"];
    rig.ExpectList(1);
    double lo = kInf, hi = -kInf;
    for (const auto& c : rig.Items()) {
      const double yaw = c.Get<double>("yaw_deg", 0.0);
      const double half = c.Get<double>("fov_deg", yaml::Range::LeftOpen(0, 360)) / 2;
      lo = std::min(lo, yaw - half);
      hi = std::max(hi, yaw + half);
      if (c.Has("mount")) r.mount_x = c["mount"].Numbers<3>("[x, y, z]")[0];
    }
    r.fov = (hi - lo) * M_PI / 180.0;
    r.fov_centre = (hi + lo) / 2 * M_PI / 180.0;
    return;
  }
  if (const auto fov = cam.Opt<double>("fov_deg", yaml::Range::LeftOpen(0, 360))) r.fov = *fov * M_PI / 180.0;
  if (cam.Has("mount")) r.mount_x = cam["mount"].Numbers<3>("[x, y, z]")[0];
}

Robot LoadRobotEntry(const yaml::Node& e, const fs::path& base) {
  e.CheckKeys({"id", "config", "start_yaw_deg", "task", "v_max"}, "robot");
  Robot r;
  r.id = e.Get<std::string>("id");
  r.config = (base / e.Get<std::string>("config")).lexically_normal().string();
  if (!fs::exists(r.config)) e["config"].Fail("no such robot config " + r.config);
  if (const auto t = e["task"]) r.ms_class = t.Get<std::string>("ms_class");
  const std::string cbase = fs::path(r.config).parent_path().string();
  const yaml::Node root = yaml::LoadFile(r.config);
  if (!root.IsMap()) root.Fail("a robot config must be a map");
  for (const char* k : {"types", "robot"}) root.Required(k);
  r.types = LoadTypes(yaml::LoadFile(ResolvePath(cbase, root.Get<std::string>("types"))));
  r.costs = LoadCosts(root["costs"]);
  LoadObjects(root["objects"], &r.entities);
  r.caps = LoadRobot(root["robot"], r.types, cbase);
  r.caps.id = r.id;
  LoadCamera(r, root["hardware"]["camera"]);
  if (!r.ms_class.empty()) {
    bool found = false;
    for (const auto& c : r.caps.ms_classes) found |= c.name == r.ms_class;
    if (!found) e["task"].Fail("robot " + r.id + " has no MS class " + r.ms_class);
  }
  return r;
}

const MsClass& ClassOf(const Robot& r) {
  for (const auto& c : r.caps.ms_classes)
    if (c.name == r.ms_class) return c;
  throw ConfigError(r.config + ": no MS class " + r.ms_class);
}

/// What the executor asks for: the kernel of the approximated MinIIS (as iq_feasible, IqExecutor).
Iis KernelRequirement(const Robot& r) {
  const Iis min_iis = ApproximateMinIis(ClassOf(r), r.caps.rules);
  Iis prefer = r.caps.a_priori;
  for (const auto& s : r.caps.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
  return KernelIis(min_iis, r.caps.rules, prefer);
}

struct Problem {
  SolutionSpace space;
  std::vector<PotentialSolution> pos;  // distinct, in cost order (as CoalitionAgent keeps them)
};

Problem MakeProblem(const Robot& r, const Iis& iis, bool cs_root) {
  Problem p;
  p.space = cs_root ? r.builder->BuildForCs(iis.front()) : r.builder->BuildForMs(r.ms_class, iis);
  std::set<std::string> seen;
  for (auto& s : p.space.PotentialSolutions(5000))
    if (seen.insert(s.leaf_key).second) p.pos.push_back(std::move(s));
  return p;
}

/// Robot a's fiducial sees robot b: b's centre within range and view of a's sensor mount.
bool Sees(const Robot& a, const Robot& b) {
  const double cx = a.x + a.mount_x * std::cos(a.yaw), cy = a.y + a.mount_x * std::sin(a.yaw);
  const double d = std::hypot(b.x - cx, b.y - cy);
  const double bearing = std::remainder(std::atan2(b.y - cy, b.x - cx) - a.yaw - a.fov_centre, 2 * M_PI);
  return d <= a.range && std::abs(bearing) <= a.fov / 2 + 1e-9;
}

/// Robot h's own observations: its sensors' instances bound to other robots (a fiducial only to
/// those it sees when `geometry`), and its a-priori information.
std::vector<Observation> OwnObservations(const std::vector<Robot>& robots, int h, bool geometry) {
  std::vector<Observation> out;
  const Robot& r = robots[h];
  for (const auto& sensor : r.caps.sensors)
    for (const auto& pattern : sensor.yields) {
      std::vector<std::string> vars;
      for (const auto& ref : pattern.referents)
        if (!ref.instantiated && std::find(vars.begin(), vars.end(), ref.name) == vars.end()) vars.push_back(ref.name);
      if (vars.empty()) {
        if (pattern.FullyInstantiated() && IsInformative(pattern))
          out.push_back(Observation{pattern, Observation::Source::kSensor, sensor.name, "", 1.0});
        continue;
      }
      if (vars.size() > 1) continue;  // the navigation sensors bind one robot at a time
      for (size_t k = 0; k < robots.size(); ++k) {
        if (static_cast<int>(k) == h) continue;
        if (geometry && sensor.name == "fiducial" && !Sees(r, robots[k])) continue;
        const InformationInstance inst = BindVariables(pattern, {{vars[0], robots[k].id}});
        if (inst.FullyInstantiated() && IsInformative(inst))
          out.push_back(Observation{inst, Observation::Source::kSensor, sensor.name, "", 1.0});
      }
    }
  for (const auto& a : r.caps.a_priori)
    if (a.FullyInstantiated()) out.push_back(Observation{a, Observation::Source::kAPriori, "", "", 1.0});
  return out;
}

struct Answer {
  InformationInstance net;  // network naming
  double project{kInf};     // the cost h reports (its CS-root potential solution)
  double dissertation{kInf};  // the same without the CS root (one CS usage per pair)
  std::string leaves;
};

struct PartResult {
  double project{kInf}, dissertation{kInf};
  bool uses_partner{false};
  std::string leaves;  // of the dissertation accounting's cheapest solution
};

std::string LeafText(const LocalCoalitionSolution& s) {
  std::string t;
  for (const auto& o : s.used) {
    if (!t.empty()) t += ", ";
    t += o.source == Observation::Source::kSensor ? "EPS(" + o.sensor + "): "
         : o.source == Observation::Source::kCommunicated ? "CS@" + o.robot + ": "
                                                           : "a priori: ";
    t += o.info.ToString();
  }
  return t;
}

struct PairResult {
  bool executable{false};
  double project{kInf}, tree{kInf};
  std::string leaves;
};

/// The coalition {f, h} for one requirement (its independent parts), or nothing.
PairResult Evaluate(const std::vector<Robot>& robots, int f, int h, const std::vector<Problem>& parts,
                    const std::vector<Problem>& other_parts, const std::vector<std::vector<Observation>>& own) {
  const Robot& F = robots[f];
  const Robot& H = robots[h];
  // h's answers to every request f's potential solutions (of both requirements) make.
  std::map<std::string, Answer> answers;
  std::set<std::string> asked_seen;
  InstantiationOptions io;
  io.max_solutions = 100000;
  for (const auto* list : {&parts, &other_parts})
    for (const auto& p : *list)
      for (const auto& ps : p.pos)
        for (int leaf : ps.leaves) {
          const SchemaNode& node = p.space.nodes()[leaf];
          if (node.kind != SchemaKind::kCs) continue;
          const InformationInstance net = RenameEntity(node.output, kLocal, F.id);
          for (const auto& asked : LocalizeRequest(net, H.id)) {
            if (!asked.MentionsLocal() || !asked_seen.insert(asked.ToString()).second) continue;
            const Problem hp = MakeProblem(H, {asked}, true);
            for (const auto& hps : hp.pos)
              for (const auto& sol : Instantiate(hp.space, hps, own[h], H.id, io)) {
                const InformationInstance ans = RenameEntity(BindVariables(asked, sol.binding), kLocal, H.id);
                if (!ans.FullyInstantiated()) continue;
                Answer& a = answers[ans.ToString()];
                a.net = ans;
                if (sol.cost < a.project) {
                  a.project = sol.cost;
                  a.dissertation = sol.cost - H.costs.cs;
                  a.leaves = LeafText(sol);
                }
              }
          }
        }
  std::vector<Observation> obs = own[f];
  for (const auto& [text, a] : answers)
    obs.push_back(Observation{RenameEntity(a.net, F.id, kLocal), Observation::Source::kCommunicated, "", H.id, 1.0});
  PairResult out;
  bool any_partner = false;
  double project = 0, tree = F.costs.ms;
  std::string leaves;
  for (const auto& p : parts) {
    PartResult best;
    for (const auto& ps : p.pos)
      for (const auto& sol : Instantiate(p.space, ps, obs, F.id, io)) {
        bool inside = true;
        for (const auto& m : sol.members) inside &= m == F.id || m == H.id;
        if (!inside) continue;
        double pc = sol.cost, dc = sol.cost - F.costs.ms;
        std::set<std::string> counted;
        for (const auto& o : sol.used) {
          if (o.source != Observation::Source::kCommunicated) continue;
          const std::string net = RenameEntity(o.info, kLocal, F.id).ToString();
          if (!counted.insert(net).second) continue;
          pc += answers.at(net).project;
          dc += answers.at(net).dissertation;
        }
        const bool uses = sol.members.count(H.id) > 0;
        best.uses_partner |= uses;
        best.project = std::min(best.project, pc);
        if (dc < best.dissertation) {
          best.dissertation = dc;
          best.leaves = LeafText(sol);
          for (const auto& o : sol.used)
            if (o.source == Observation::Source::kCommunicated)
              best.leaves += " [" + H.id + ": " + answers.at(RenameEntity(o.info, kLocal, F.id).ToString()).leaves + "]";
        }
      }
    if (best.project == kInf) return out;
    any_partner |= best.uses_partner;
    project += best.project;
    tree += best.dissertation;
    if (!leaves.empty()) leaves += "; ";
    leaves += best.leaves;
  }
  out.executable = any_partner;
  out.project = project;
  out.tree = tree;
  out.leaves = leaves;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "iq_table7_4: Table 7.4 (Zhang 2012, Sec. 7.1.1, Fig. 7.1): per robot with a task, the possible\n"
      "(capabilities alone) and the executable (who sees whom in the scenario's world: range and field\n"
      "of view of the fiducial sensor of each robot config, no occlusion) coalitions of two robots, with\n"
      "their costs in the dissertation's accounting (Fig. 3.5 / Fig. 7.6 and footnote 2) and in the\n"
      "project's (what the agents set up). Prints a table, or JSON with --json."};
  std::string scenario, out_file;
  double helper_ms_cost = 6.0;
  std::string accounting = "table7_4";
  bool json_out = false;
  app.add_option("SCENARIO", scenario, "scenario YAML (world, robots: id, config, task)")->required();
  app.add_option("--helper-ms-cost", helper_ms_cost,
                 "cost of the MS activated on the helper, added for Table 7.4 (footnote 2: 'the same (i.e., 6)')");
  app.add_option("--accounting", accounting,
                 "cost the executable coalitions are ordered by: table7_4 (Fig. 3.5 tree + helper MS), tree (Fig. 3.5 / "
                 "7.6 tree alone), project (what CoalitionAgent sets up and reports); every JSON row has all three")
      ->check(CLI::IsMember({"table7_4", "tree", "project"}));
  app.add_flag("--json", json_out, "print JSON instead of the table");
  app.add_option("--out", out_file, "write the output here instead of stdout");
  CLI11_PARSE(app, argc, argv);
  try {
    const yaml::Node s = yaml::LoadFile(scenario);
    if (!s.IsMap()) s.Fail("expected a scenario with 'world' and a 'robots' list");
    const fs::path base = fs::absolute(scenario).parent_path();
    std::vector<Robot> robots;
    std::map<std::string, int> index;
    for (const auto& e : s.Required("robots").ExpectList(1).Items()) {
      robots.push_back(LoadRobotEntry(e, base));
      if (!index.emplace(robots.back().id, static_cast<int>(robots.size()) - 1).second)
        e["id"].Fail("robot id " + robots.back().id + " used twice");
    }
    const std::string world = (base / s.Get<std::string>("world")).lexically_normal().string();
    const yaml::Node w = yaml::LoadFile(world);
    for (const auto& wr : w.Required("robots").ExpectList().Items()) {
      auto it = index.find(wr.Get<std::string>("id"));
      if (it == index.end()) continue;
      Robot& r = robots[it->second];
      const yaml::Node pose = wr.Required("pose");
      r.x = pose.Get<double>("x");
      r.y = pose.Get<double>("y");
      r.yaw = pose.Get<double>("yaw_deg", 0.0) * M_PI / 180.0;
      r.has_pose = true;
    }
    for (const auto& r : robots)
      if (!r.has_pose) throw ConfigError(world + ": no pose for robot " + r.id + " of " + scenario);
    for (auto& r : robots)
      r.builder = std::make_unique<SolutionSpaceBuilder>(r.caps, r.costs, r.entities, ReasoningOptions{});
    const int n = static_cast<int>(robots.size());
    std::vector<std::vector<Observation>> seen(n), any(n);
    for (int h = 0; h < n; ++h) {
      seen[h] = OwnObservations(robots, h, true);
      any[h] = OwnObservations(robots, h, false);
    }

    nlohmann::json j;
    j["scenario"] = scenario;
    j["world"] = world;
    j["helper_ms_cost"] = helper_ms_cost;
    for (int h = 0; h < n; ++h) {
      nlohmann::json v = nlohmann::json::array();
      for (int k = 0; k < n; ++k)
        if (k != h && Sees(robots[h], robots[k])) v.push_back(robots[k].id);
      j["sees"][robots[h].id] = v;
    }
    std::ostringstream table;
    table << "follower  possible  executable  partner  cost(Table 7.4)  cost(tree, no helper MS)  cost(project)  "
             "solution (dissertation accounting)\n";
    for (int f = 0; f < n; ++f) {
      if (robots[f].ms_class.empty()) continue;
      const Robot& F = robots[f];
      // The dissertation's requirement: an implementation's required information as listed.
      std::vector<std::vector<Problem>> diss_reqs;
      for (const auto& impl : ClassOf(F).implementations) {
        std::vector<Problem> parts;
        for (const auto& part : SplitIndependent(impl.requires)) parts.push_back(MakeProblem(F, part, false));
        diss_reqs.push_back(std::move(parts));
      }
      std::vector<Problem> kernel;
      for (const auto& part : SplitIndependent(KernelRequirement(F))) kernel.push_back(MakeProblem(F, part, false));
      nlohmann::json fj;
      fj["required_kernel"] = ToString(KernelRequirement(F));
      int possible = 0;
      nlohmann::json exec = nlohmann::json::array();
      nlohmann::json poss = nlohmann::json::array();
      std::vector<Problem> none;
      for (int h = 0; h < n; ++h) {
        if (h == f) continue;
        auto best_of = [&](const std::vector<std::vector<Observation>>& own) {
          PairResult proj = Evaluate(robots, f, h, kernel, none, own);
          PairResult diss;
          for (const auto& parts : diss_reqs) {
            PairResult d = Evaluate(robots, f, h, parts, none, own);
            if (d.executable && (!diss.executable || d.tree < diss.tree)) diss = d;
          }
          return std::make_pair(proj, diss);
        };
        const auto [cp, cd] = best_of(any);
        if (cp.executable || cd.executable) {
          ++possible;
          poss.push_back(robots[h].id);
        }
        const auto [ep, ed] = best_of(seen);
        if (!ep.executable && !ed.executable) continue;
        nlohmann::json c;
        c["partner"] = robots[h].id;
        c["executable_project"] = ep.executable;
        c["executable_dissertation"] = ed.executable;
        if (ed.executable) {
          c["cost_tree"] = ed.tree;
          c["cost_table7_4"] = ed.tree + helper_ms_cost;
          c["solution"] = ed.leaves;
        }
        if (ep.executable) c["cost_project"] = ep.project;
        exec.push_back(c);
      }
      const std::string key = accounting == "project" ? "cost_project" : accounting == "tree" ? "cost_tree" : "cost_table7_4";
      std::stable_sort(exec.begin(), exec.end(), [&](const nlohmann::json& a, const nlohmann::json& b) {
        return a.value(key, kInf) < b.value(key, kInf);
      });
      fj["possible_two_robot"] = possible;
      fj["possible_partners"] = poss;
      fj["executable_two_robot"] = exec.size();
      fj["executable"] = exec;
      j["followers"][F.id] = fj;
      bool first = true;
      for (const auto& c : exec) {
        auto cost = [&](const char* k) {
          if (!c.contains(k)) return std::string("-");
          char b[32];
          std::snprintf(b, sizeof b, "%g", c[k].get<double>());
          return std::string(b);
        };
        char line[1024];
        std::snprintf(line, sizeof line, "%-8s  %8s  %10s  %-7s  %15s  %24s  %13s  %s\n",
                      first ? F.id.c_str() : "", first ? std::to_string(possible).c_str() : "",
                      first ? std::to_string(exec.size()).c_str() : "", c["partner"].get<std::string>().c_str(),
                      cost("cost_table7_4").c_str(), cost("cost_tree").c_str(), cost("cost_project").c_str(),
                      c.value("solution", std::string("-")).c_str());
        table << line;
        first = false;
      }
      if (exec.empty()) table << F.id << "  " << possible << "  0\n";
    }
    std::ostream* os = &std::cout;
    std::ofstream fout;
    if (!out_file.empty()) {
      fout.open(out_file);
      if (!fout) throw std::runtime_error(out_file + ": cannot write");
      os = &fout;
    }
    if (json_out) *os << j.dump(2) << "\n";
    else *os << table.str();
  } catch (const std::exception& ex) {
    std::cerr << "iq_table7_4: " << ex.what() << "\n";
    return 2;
  }
  return 0;
}
