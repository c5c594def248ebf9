// iq_feasible: the feasible coalitions of Table 7.17 (Zhang 2012, Sec. 7.5.2), from the robots'
// capabilities alone, with the reasoning core (Alg. 1 solution spaces, instantiation, Table 3.1
// conversions). Optionally, the same computation restricted to who sees whom (--sightings: given
// detections; --world: by range and field of view from the poses).
//
// The distributed search of CoalitionAgent is emulated centrally, to a fixed point:
//  - every follower (a robot with a task) reasons on the kernel of the approximated MinIIS of its
//    MS class (Alg. 5/6, as IqExecutor does), split into independent sets; the CS leaves of its
//    potential solutions are requests (network naming, `local` -> the robot's id);
//  - every other robot answers a request as HandleRequest does (LocalizeRequest, Localness), with a
//    CS-root solution space; its own CS leaves are requests in turn;
//  - a robot's observations are: for each sensor, every instance of what it yields with its
//    variables bound to any other robot (capabilities: "any fiducial could see any robot"; with
//    --sightings / --world only the robots it detects), its a-priori information,
//    and every answer any other robot can give (all alternatives, not only the cheapest);
//  - an answer carries every member set it can be built from: the provider plus the member sets
//    of the answers it uses, none of which may contain the provider (the acyclicity check of
//    CoalitionAgent::CoalitionOf).
// A follower's coalitions are the unions of one member set per independent part, of size >= 2.
// Output: JSON with per follower and over the team (union of the followers' sets) the counts of
// any size, of at most 3 robots, and of exactly 2; with --list the sets themselves.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "iq/core/config.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/solution_space.hpp"
#include "iq/yaml/reader.hpp"

namespace fs = std::filesystem;
using namespace iq;

namespace {

int Popcount(uint64_t x) { return __builtin_popcountll(x); }

/// A set of member sets (bit i = robot i), as a bitmap over all 2^n subsets.
class MaskSet {
 public:
  explicit MaskSet(int n = 0) : words_(std::max<size_t>(1, (size_t{1} << n) / 64), 0) {}
  bool Insert(uint32_t m) {
    uint64_t& w = words_[m >> 6];
    const uint64_t bit = uint64_t{1} << (m & 63);
    if (w & bit) return false;
    w |= bit;
    return true;
  }
  bool Contains(uint32_t m) const { return words_[m >> 6] >> (m & 63) & 1; }
  template <typename F>
  void ForEach(F f) const {
    for (size_t i = 0; i < words_.size(); ++i)
      for (uint64_t w = words_[i]; w; w &= w - 1)
        f(static_cast<uint32_t>(i * 64 + static_cast<size_t>(__builtin_ctzll(w))));
  }
  bool Merge(const MaskSet& o) {
    bool changed = false;
    for (size_t i = 0; i < words_.size(); ++i) {
      const uint64_t nw = words_[i] | o.words_[i];
      changed |= nw != words_[i];
      words_[i] = nw;
    }
    return changed;
  }
  size_t Count() const {
    size_t c = 0;
    for (uint64_t w : words_) c += static_cast<size_t>(Popcount(w));
    return c;
  }
  bool Empty() const {
    for (uint64_t w : words_)
      if (w) return false;
    return true;
  }

 private:
  std::vector<uint64_t> words_;
};

/// {a | b : a in A, b in B, b without bit `skip`, |a | b| <= max_size}. Pairwise for small sets,
/// otherwise by the OR convolution (zeta transform, pointwise product, Moebius), O(n 2^n).
MaskSet OrProduct(const MaskSet& a, const MaskSet& b, int n, int skip, int max_size) {
  MaskSet out(n);
  const uint32_t skip_bit = skip >= 0 ? uint32_t{1} << skip : 0;
  if (a.Count() * b.Count() <= (size_t{1} << 14) || n > 16) {
    a.ForEach([&](uint32_t x) {
      b.ForEach([&](uint32_t y) {
        if (y & skip_bit) return;
        const uint32_t m = x | y;
        if (Popcount(m) <= max_size) out.Insert(m);
      });
    });
    return out;
  }
  const size_t N = size_t{1} << n;
  std::vector<int64_t> fa(N, 0), fb(N, 0);
  a.ForEach([&](uint32_t x) { fa[x] = 1; });
  b.ForEach([&](uint32_t y) {
    if (!(y & skip_bit)) fb[y] = 1;
  });
  for (int i = 0; i < n; ++i)
    for (size_t S = 0; S < N; ++S)
      if (S >> i & 1) {
        fa[S] += fa[S ^ (size_t{1} << i)];
        fb[S] += fb[S ^ (size_t{1} << i)];
      }
  for (size_t S = 0; S < N; ++S) fa[S] *= fb[S];
  for (int i = 0; i < n; ++i)
    for (size_t S = 0; S < N; ++S)
      if (S >> i & 1) fa[S] -= fa[S ^ (size_t{1} << i)];
  for (size_t S = 0; S < N; ++S)
    if (fa[S] > 0 && Popcount(S) <= max_size) out.Insert(static_cast<uint32_t>(S));
  return out;
}

struct Pose {
  double x{0}, y{0}, yaw{0};
};

struct Robot {
  std::string id;
  std::string config;
  std::string ms_class;  // empty: no task
  TypeRegistry types;
  SchemaCosts costs;
  EntityCatalog entities;
  RobotCapabilities caps;
  double cam_range{4.0}, cam_fov{M_PI / 3}, cam_mount_x{0.2};
  std::optional<Pose> pose;
  std::unique_ptr<SolutionSpaceBuilder> builder;
};


/// Canonical text of a pattern under renaming of variables (X, Y in order of appearance).
std::string Canonical(const InformationInstance& x) {
  InformationInstance c = x;
  std::map<std::string, std::string> names;
  for (auto& r : c.referents)
    if (!r.instantiated) {
      auto it = names.find(r.name);
      if (it == names.end()) it = names.emplace(r.name, "V" + std::to_string(names.size())).first;
      r.name = it->second;
    }
  return c.ToString();
}

Robot LoadRobotEntry(const yaml::Node& r, const fs::path& base) {
  r.CheckKeys({"id", "config", "start_yaw_deg", "task", "v_max"}, "robot");
  Robot out;
  out.id = r.Get<std::string>("id");
  out.config = (base / r.Get<std::string>("config")).lexically_normal().string();
  if (!fs::exists(out.config)) r["config"].Fail("no such robot config " + out.config);
  if (const auto t = r["task"]) out.ms_class = t.Get<std::string>("ms_class");
  const std::string& path = out.config;
  const std::string cbase = fs::path(path).parent_path().string();
  const yaml::Node root = yaml::LoadFile(path);
  if (!root.IsMap()) root.Fail("a robot config must be a map");
  if (root.Has("reasoning")) root["reasoning"].Fail("'reasoning' options are not supported by iq_feasible");
  for (const char* k : {"types", "robot"}) root.Required(k);
  out.types = LoadTypes(yaml::LoadFile(ResolvePath(cbase, root.Get<std::string>("types"))));
  out.costs = LoadCosts(root["costs"]);
  LoadObjects(root["objects"], &out.entities);
  out.caps = LoadRobot(root["robot"], out.types, cbase);
  out.caps.id = out.id;
  // The camera model only; robot_agent --check validates the whole hardware block.
  if (const auto cam = root["hardware"]["camera"]) {
    cam.Read("range", &out.cam_range, yaml::Range::Positive());
    if (const auto fov = cam.Opt<double>("fov_deg", yaml::Range::LeftOpen(0, 360))) out.cam_fov = *fov * M_PI / 180.0;
    if (cam.Has("mount")) out.cam_mount_x = cam["mount"].Numbers<3>("[x, y, z]")[0];
  }
  if (!out.ms_class.empty()) {
    bool found = false;
    for (const auto& c : out.caps.ms_classes) found |= c.name == out.ms_class;
    if (!found) r["task"].Fail("robot " + out.id + " (" + path + ") has no MS class " + out.ms_class);
  }
  return out;
}

/// The required information of an MS class as IqExecutor computes it (kernel of Alg. 5's MinIIS).
Iis Required(const Robot& r) {
  const MsClass* cls = nullptr;
  for (const auto& c : r.caps.ms_classes)
    if (c.name == r.ms_class) cls = &c;
  const Iis min_iis = ApproximateMinIis(*cls, r.caps.rules);
  if (min_iis.empty()) throw ConfigError(r.config + ": MS class " + r.ms_class + " has an empty MinIIS");
  Iis prefer = r.caps.a_priori;
  for (const auto& s : r.caps.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
  return KernelIis(min_iis, r.caps.rules, prefer);
}

struct Problem {
  int robot{-1};
  InformationInstance asked;  // local naming of `robot`; for an MS part: unused
  SolutionSpace space;
  std::vector<PotentialSolution> pos;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "iq_feasible: the feasible coalitions of Table 7.17 (Zhang 2012, Sec. 7.5.2) from the robots'\n"
      "capabilities alone. Reads a scenario (config/scenarios/*.yaml: robot ids, robot configs, tasks;\n"
      "positions are not used unless --world is given) and, for every robot with a task, finds all member\n"
      "sets of coalitions whose schemas can supply its required information (the kernel of its MS\n"
      "class's MinIIS, as the executor uses), emulating the distributed search (requests, CS-root\n"
      "answers, recursion) to a fixed point with every robot able to sense every other robot.\n"
      "With --world, a robot's fiducial sensor yields only the robots whose centre lies within its\n"
      "camera's range and field of view (no occlusion): coalitions executable by geometry; with\n"
      "--sightings, exactly the given detections (e.g. from perception_probe).\n"
      "Prints JSON."};
  std::string scenario, world, sightings_file, out_file;
  std::vector<std::string> observable;
  int max_size = 0;
  bool list = false;
  app.add_option("SCENARIO", scenario, "scenario YAML (robots: id, config, task)")->required();
  app.add_option("--observable", observable,
                 "objects a sensor may see besides robots (default none: the Table 7.17 worlds have no "
                 "fiducials on goals)");
  app.add_option("--world", world, "world YAML with the robots' poses: restrict the fiducial to who sees whom");
  app.add_option("--sightings", sightings_file,
                 "JSON {observer: [entities its fiducial EPS detects]} (e.g. from perception_probe): restrict "
                 "the fiducial to these sightings")
      ->excludes(app.get_option("--world"));
  app.add_option("--max-size", max_size, "ignore coalitions larger than this (0: no limit)");
  app.add_flag("--list", list, "also list the member sets");
  app.add_option("--out", out_file, "write the JSON here instead of stdout");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto t0 = std::chrono::steady_clock::now();
    const yaml::Node s = yaml::LoadFile(scenario);
    if (!s.IsMap() || !s["robots"].IsSequence()) s.Fail("expected a scenario with a 'robots' list");
    const fs::path base = fs::absolute(scenario).parent_path();
    std::vector<Robot> robots;
    std::map<std::string, int> index;
    for (const auto& r : s["robots"].Items()) {
      robots.push_back(LoadRobotEntry(r, base));
      if (!index.emplace(robots.back().id, static_cast<int>(robots.size()) - 1).second)
        r["id"].Fail("robot id " + robots.back().id + " used twice");
    }
    const int n = static_cast<int>(robots.size());
    if (n < 1 || n > 16) s["robots"].Fail("need 1..16 robots (member sets are bitmaps)");
    if (max_size <= 0) max_size = n;

    if (!world.empty()) {
      // The robots' poses only; sim_ode --check validates the whole world.
      const yaml::Node w = yaml::LoadFile(world);
      if (!w["robots"].IsSequence()) w.Fail("no 'robots' list");
      for (const auto& wr : w["robots"].Items()) {
        auto it = index.find(wr.Get<std::string>("id"));
        const auto pose = wr.Required("pose");
        if (it == index.end()) continue;
        Pose p;
        p.x = pose.Get<double>("x");
        p.y = pose.Get<double>("y");
        p.yaw = pose.Get<double>("yaw_deg", 0.0) * M_PI / 180.0;
        robots[it->second].pose = p;
      }
      for (const auto& r : robots)
        if (!r.pose) throw ConfigError(world + ": no pose for robot " + r.id + " of " + scenario);
    }
    std::map<std::string, std::set<std::string>> sighted;
    if (!sightings_file.empty()) {
      std::ifstream f(sightings_file);
      if (!f) throw ConfigError(sightings_file + ": cannot open");
      const auto sj = nlohmann::json::parse(f, nullptr, false);
      if (sj.is_discarded() || !sj.is_object())
        throw ConfigError(sightings_file + ": expected a JSON object {observer: [entities]}");
      for (const auto& [obs_id, seen] : sj.items()) {
        if (!index.count(obs_id)) throw ConfigError(sightings_file + ": observer " + obs_id + " is not in " + scenario);
        if (!seen.is_array()) throw ConfigError(sightings_file + ": " + obs_id + ": expected a list of entities");
        for (const auto& e : seen) {
          if (!e.is_string()) throw ConfigError(sightings_file + ": " + obs_id + ": entities must be strings");
          sighted[obs_id].insert(e.get<std::string>());
        }
      }
    }
    auto sees = [&](int a, int b) {
      if (!sightings_file.empty()) {
        const auto it = sighted.find(robots[a].id);
        return it != sighted.end() && it->second.count(robots[b].id) > 0;
      }
      if (world.empty()) return true;
      const Pose& p = *robots[a].pose;
      const Pose& q = *robots[b].pose;
      const double cx = p.x + robots[a].cam_mount_x * std::cos(p.yaw);
      const double cy = p.y + robots[a].cam_mount_x * std::sin(p.yaw);
      const double d = std::hypot(q.x - cx, q.y - cy);
      const double bearing = std::remainder(std::atan2(q.y - cy, q.x - cx) - p.yaw, 2 * M_PI);
      return d <= robots[a].cam_range && std::abs(bearing) <= robots[a].cam_fov / 2;
    };

    for (auto& r : robots)
      r.builder = std::make_unique<SolutionSpaceBuilder>(r.caps, r.costs, r.entities, ReasoningOptions{});

    // Sensed and a-priori observations per robot.
    std::vector<std::vector<Observation>> own(n);
    for (int h = 0; h < n; ++h) {
      const Robot& r = robots[h];
      std::vector<std::string> candidates;
      for (const auto& o : observable) candidates.push_back(o);
      for (const auto& sensor : r.caps.sensors) {
        for (const auto& pattern : sensor.yields) {
          std::vector<std::string> vars;
          for (const auto& ref : pattern.referents)
            if (!ref.instantiated && std::find(vars.begin(), vars.end(), ref.name) == vars.end())
              vars.push_back(ref.name);
          // Bindings of the pattern's variables to robots (and observable objects).
          std::vector<std::string> ents = candidates;
          std::vector<int> ent_robot(candidates.size(), -1);
          for (int k = 0; k < n; ++k)
            if (k != h) {
              ents.push_back(robots[k].id);
              ent_robot.push_back(k);
            }
          std::vector<size_t> choice(vars.size(), 0);
          while (true) {
            std::map<std::string, std::string> b;
            bool visible = true;
            for (size_t v = 0; v < vars.size() && !ents.empty(); ++v) {
              b[vars[v]] = ents[choice[v]];
              // Only a fiducial sensor is limited by the camera's view (with --world).
              if (sensor.name == "fiducial" && ent_robot[choice[v]] >= 0 && !sees(h, ent_robot[choice[v]]))
                visible = false;
            }
            if (vars.empty() || !ents.empty()) {
              const InformationInstance inst = BindVariables(pattern, b);
              if (visible && inst.FullyInstantiated() && IsInformative(inst))
                own[h].push_back(Observation{inst, Observation::Source::kSensor, sensor.name, "", 1.0});
            }
            size_t v = 0;
            while (v < vars.size() && ++choice[v] == ents.size()) choice[v++] = 0;
            if (v == vars.size() || ents.empty()) break;
          }
        }
      }
      for (const auto& a : r.caps.a_priori)
        if (a.FullyInstantiated()) own[h].push_back(Observation{a, Observation::Source::kAPriori, "", "", 1.0});
    }

    // Problems: the followers' MS parts and the CS roots of every request, found breadth first.
    std::vector<Problem> problems;
    std::map<std::string, int> problem_of;            // robot|asked -> problem
    std::vector<std::vector<int>> follower_parts(n);  // problems of each follower's MS
    std::set<std::string> requests_seen;
    std::vector<std::pair<int, InformationInstance>> queue;  // (requester, network pattern)
    auto add_requests = [&](int h, const Problem& p) {
      for (const auto& ps : p.pos)
        for (int leaf : ps.leaves) {
          const SchemaNode& node = p.space.nodes()[leaf];
          if (node.kind != SchemaKind::kCs) continue;
          const InformationInstance net = RenameEntity(node.output, kLocal, robots[h].id);
          if (requests_seen.insert(std::to_string(h) + "|" + Canonical(net)).second) queue.emplace_back(h, net);
        }
    };
    auto make_problem = [&](int h, const Iis& iis, bool cs_root) {
      Problem p;
      p.robot = h;
      if (cs_root) p.asked = iis.front();
      p.space = cs_root ? robots[h].builder->BuildForCs(iis.front())
                        : robots[h].builder->BuildForMs(robots[h].ms_class, iis);
      std::set<std::string> seen;
      for (auto& sol : p.space.PotentialSolutions(5000))  // AgentConfig::max_potential_solutions
        if (seen.insert(sol.leaf_key).second) p.pos.push_back(std::move(sol));
      return p;
    };
    nlohmann::json j;
    j["scenario"] = scenario;
    if (!world.empty()) j["world"] = world;
    if (!sightings_file.empty()) j["sightings"] = sightings_file;
    for (int f = 0; f < n; ++f) {
      if (robots[f].ms_class.empty()) continue;
      const Iis req = Required(robots[f]);
      j["required"][robots[f].id] = ToString(req);
      for (const auto& part : SplitIndependent(req)) {
        problems.push_back(make_problem(f, part, false));
        follower_parts[f].push_back(static_cast<int>(problems.size()) - 1);
        add_requests(f, problems.back());
      }
    }
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const auto [q, net] = queue[qi];
      for (int h = 0; h < n; ++h) {
        if (h == q) continue;
        for (const auto& asked : LocalizeRequest(net, robots[h].id)) {
          if (!asked.MentionsLocal()) continue;
          const std::string key = std::to_string(h) + "|" + Canonical(asked);
          if (problem_of.count(key)) continue;
          problems.push_back(make_problem(h, {asked}, true));
          problem_of[key] = static_cast<int>(problems.size()) - 1;
          add_requests(h, problems.back());
        }
      }
    }

    // Offers: per robot, per answer (network naming), the member sets it can be built from.
    struct Offer {
      InformationInstance info;
      MaskSet masks;
      int version{0};
    };
    std::vector<std::map<std::string, Offer>> offers(n);
    // Member sets of one solution: the robot plus one member set per answer it uses.
    auto solution_masks = [&](int h, const LocalCoalitionSolution& sol) {
      MaskSet cur(n);
      cur.Insert(uint32_t{1} << h);
      std::set<std::string> used;
      for (const auto& o : sol.used) {
        if (o.source != Observation::Source::kCommunicated) continue;
        const int k = index.at(o.robot);
        const InformationInstance net = RenameEntity(o.info, kLocal, robots[h].id);
        if (!used.insert(net.ToString() + "@" + o.robot).second) continue;
        const auto it = offers[k].find(net.ToString());
        // A member set that contains this robot is built on its own information: a loop.
        if (it == offers[k].end()) return MaskSet(n);
        cur = OrProduct(cur, it->second.masks, n, h, max_size);
        if (cur.Empty()) break;
      }
      return cur;
    };
    auto observations_of = [&](int h) {
      std::vector<Observation> obs = own[h];
      for (int k = 0; k < n; ++k) {
        if (k == h) continue;
        for (const auto& [text, offer] : offers[k]) {
          bool usable = false;
          offer.masks.ForEach([&](uint32_t m) { usable |= !(m >> h & 1); });
          if (usable)
            obs.push_back(Observation{RenameEntity(offer.info, robots[h].id, kLocal),
                                      Observation::Source::kCommunicated, "", robots[k].id, 1.0});
        }
      }
      return obs;
    };
    InstantiationOptions io;
    io.max_solutions = 1'000'000;
    int rounds = 0;
    std::set<std::string> done;  // solutions evaluated with the current versions of their inputs
    for (bool changed = true; changed;) {
      changed = false;
      ++rounds;
      std::vector<std::vector<Observation>> obs(n);
      for (int h = 0; h < n; ++h) obs[h] = observations_of(h);
      for (const auto& entry : problem_of) {
      const int pi = entry.second;
        const Problem& p = problems[pi];
        const int h = p.robot;
        for (const auto& ps : p.pos)
          for (const auto& sol : Instantiate(p.space, ps, obs[h], robots[h].id, io)) {
            const InformationInstance answer = RenameEntity(BindVariables(p.asked, sol.binding), kLocal, robots[h].id);
            // Offers only grow: a solution whose inputs have not changed adds nothing new.
            std::string key = std::to_string(h) + "|" + answer.ToString();
            for (const auto& o : sol.used) {
              if (o.source != Observation::Source::kCommunicated) continue;
              const std::string net = RenameEntity(o.info, kLocal, robots[h].id).ToString();
              const auto it = offers[index.at(o.robot)].find(net);
              key += "|" + net + "@" + o.robot + "#" + std::to_string(it == offers[index.at(o.robot)].end() ? -1 : it->second.version);
            }
            if (!done.insert(key).second) continue;
            const MaskSet masks = solution_masks(h, sol);
            if (masks.Empty()) continue;
            auto [it, inserted] = offers[h].try_emplace(answer.ToString(), Offer{answer, MaskSet(n), 0});
            if (it->second.masks.Merge(masks) || inserted) {
              ++it->second.version;
              changed = true;
            }
          }
      }
    }

    // The followers' coalitions: unions of one member set per independent part, size >= 2.
    MaskSet team(n);
    size_t team_sum = 0, team_sum3 = 0;
    for (int f = 0; f < n; ++f) {
      if (follower_parts[f].empty()) continue;
      const auto obs = observations_of(f);
      MaskSet all(n);
      all.Insert(uint32_t{1} << f);
      for (int pi : follower_parts[f]) {
        const Problem& p = problems[pi];
        MaskSet part(n);
        for (const auto& ps : p.pos)
          for (const auto& sol : Instantiate(p.space, ps, obs, robots[f].id, io)) part.Merge(solution_masks(f, sol));
        all = OrProduct(all, part, n, -1, max_size);
      }
      nlohmann::json fj;
      size_t any = 0, upto3 = 0, two = 0;
      nlohmann::json sets = nlohmann::json::array();
      all.ForEach([&](uint32_t m) {
        const int size = Popcount(m);
        if (size < 2) return;
        ++any;
        upto3 += size <= 3;
        two += size == 2;
        team.Insert(m);
        if (list) {
          nlohmann::json members = nlohmann::json::array();
          for (int k = 0; k < n; ++k)
            if (m >> k & 1) members.push_back(robots[k].id);
          sets.push_back(members);
        }
      });
      fj["feasible_coalitions"] = any;
      fj["feasible_upto3_coalitions"] = upto3;
      fj["feasible_two_coalitions"] = two;
      if (list) fj["sets"] = sets;
      team_sum += any;
      team_sum3 += upto3;
      j["followers"][robots[f].id] = fj;
    }
    size_t any = 0, upto3 = 0, two = 0;
    team.ForEach([&](uint32_t m) {
      const int size = Popcount(m);
      ++any;
      upto3 += size <= 3;
      two += size == 2;
    });
    j["team"] = {{"feasible_coalitions", any},
                 {"feasible_upto3_coalitions", upto3},
                 {"feasible_two_coalitions", two},
                 {"sum_over_followers", team_sum},
                 {"sum_over_followers_upto3", team_sum3},
                 {"note", "team counts are the union of the followers' member sets; sum_over_followers "
                          "counts a set once per follower it serves"}};
    j["max_size"] = max_size;
    j["problems"] = problems.size();
    j["requests"] = queue.size();
    j["rounds"] = rounds;
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out_file.empty()) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::ofstream f(out_file);
      if (!f) throw std::runtime_error(out_file + ": cannot write");
      f << j.dump(2) << "\n";
    }
  } catch (const std::exception& ex) {
    std::cerr << "iq_feasible: " << ex.what() << "\n";
    return 2;
  }
  return 0;
}
