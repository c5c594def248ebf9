#include "iq/core/config.hpp"
#include "iq/core/conversions.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

namespace iq {

namespace fs = std::filesystem;

std::string Where(const YAML::Node& node, const std::string& file) {
  const auto m = node.Mark();
  return file + ":" + (m.line >= 0 ? std::to_string(m.line + 1) : std::string("?"));
}

YAML::Node ReadYamlFile(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path + ": file not found");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " +
                      e.msg);
  }
}

void CheckKeys(const YAML::Node& node, const std::vector<std::string>& allowed,
               const std::string& file, const std::string& where) {
  if (!node.IsMap()) throw ConfigError(Where(node, file) + ": " + where + " must be a map");
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(Where(kv.first, file) + ": unknown key '" + key + "' in " + where +
                        " (expected one of: " + list + ")");
    }
  }
}

namespace {

template <typename T>
T As(const YAML::Node& node, const std::string& file, const std::string& what) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(Where(node, file) + ": " + what + " has the wrong type");
  }
}

InformationInstance InstanceAt(const YAML::Node& node, const TypeRegistry& types,
                               const std::string& file) {
  const auto text = As<std::string>(node, file, "an information instance");
  try {
    return ParseInstance(text, &types);
  } catch (const ParseError& e) {
    throw ConfigError(Where(node, file) + ": " + e.message());
  }
}

Iis IisAt(const YAML::Node& node, const TypeRegistry& types, const std::string& file) {
  if (!node.IsSequence())
    throw ConfigError(Where(node, file) + ": expected a list of information instances");
  Iis out;
  for (const auto& x : node) out.push_back(InstanceAt(x, types, file));
  return out;
}

std::string Resolve(const std::string& base_dir, const std::string& p) {
  return fs::path(p).is_absolute() ? p : (fs::path(base_dir) / p).lexically_normal().string();
}

}  // namespace

TypeRegistry LoadTypes(const YAML::Node& node, const std::string& file) {
  if (!node.IsMap()) throw ConfigError(Where(node, file) + ": types must be a map label: arity");
  TypeRegistry reg;
  for (const auto& kv : node) {
    const int arity = As<int>(kv.second, file, "an arity");
    if (arity < 0 || arity > 8)
      throw ConfigError(Where(kv.second, file) + ": arity must be in [0, 8]");
    reg.Add(InformationType{kv.first.as<std::string>(), arity});
  }
  return reg;
}

SchemaCosts LoadCosts(const YAML::Node& node, const std::string& file) {
  SchemaCosts c;
  if (!node) return c;
  CheckKeys(node, {"rps", "es_eps", "cs", "ms", "a_priori"}, file, "costs");
  auto get = [&](const char* key, double& v) {
    if (node[key]) {
      v = As<double>(node[key], file, key);
      if (v < 0) throw ConfigError(Where(node[key], file) + ": cost " + key + " is negative");
    }
  };
  get("rps", c.rps);
  get("es_eps", c.es_eps);
  get("cs", c.cs);
  get("ms", c.ms);
  get("a_priori", c.a_priori);
  return c;
}

RobotCapabilities LoadRobot(const YAML::Node& node, const TypeRegistry& types,
                            const std::string& file, const std::string& base_dir) {
  CheckKeys(node, {"id", "sensors", "rules", "rules_file", "a_priori", "ms_classes",
                   "communication"},
            file, "robot");
  RobotCapabilities r;
  if (!node["id"]) throw ConfigError(Where(node, file) + ": robot has no id");
  r.id = As<std::string>(node["id"], file, "id");
  if (node["sensors"]) {
    for (const auto& s : node["sensors"]) {
      CheckKeys(s, {"name", "yields", "cost"}, file, "sensor");
      SensorSpec spec;
      if (!s["name"]) throw ConfigError(Where(s, file) + ": sensor has no name");
      spec.name = As<std::string>(s["name"], file, "name");
      if (!s["yields"]) throw ConfigError(Where(s, file) + ": sensor " + spec.name +
                                          " says nothing about what it yields");
      spec.yields = IisAt(s["yields"], types, file);
      if (s["cost"]) spec.cost = As<double>(s["cost"], file, "cost");
      r.sensors.push_back(std::move(spec));
    }
  }
  if (node["rules_file"]) {
    const auto path = Resolve(base_dir, As<std::string>(node["rules_file"], file, "rules_file"));
    r.rules = LoadRulesFile(path, types);
    // Every RPS must have a conversion to evaluate it with (the one RPS evaluator).
    ConversionRegistry::Default().Validate(r.rules, path);
  }
  if (node["rules"]) {
    for (const auto& line : node["rules"]) {
      const auto text = As<std::string>(line, file, "a rule");
      try {
        auto rules = ParseConversion(text, types, file, line.Mark().line + 1);
        ConversionRegistry::Default().Validate(rules, file);
        r.rules.insert(r.rules.end(), rules.begin(), rules.end());
      } catch (const ParseError& e) {
        throw ConfigError(Where(line, file) + ": " + e.message());
      }
    }
  }
  if (node["a_priori"]) r.a_priori = IisAt(node["a_priori"], types, file);
  if (node["communication"]) r.can_communicate = As<bool>(node["communication"], file, "communication");
  if (node["ms_classes"]) {
    for (const auto& c : node["ms_classes"]) {
      CheckKeys(c, {"name", "implementations"}, file, "ms class");
      MsClass cls;
      cls.name = As<std::string>(c["name"], file, "name");
      if (!c["implementations"] || !c["implementations"].IsSequence())
        throw ConfigError(Where(c, file) + ": ms class " + cls.name + " has no implementations");
      for (const auto& m : c["implementations"]) {
        CheckKeys(m, {"name", "requires"}, file, "motor schema");
        MotorSchema ms;
        ms.name = As<std::string>(m["name"], file, "name");
        if (!m["requires"]) throw ConfigError(Where(m, file) + ": MS " + ms.name + " requires nothing");
        ms.requires = IisAt(m["requires"], types, file);
        cls.implementations.push_back(std::move(ms));
      }
      r.ms_classes.push_back(std::move(cls));
    }
  }
  return r;
}

ReasoningExperiment LoadReasoningExperiment(const std::string& path) {
  const YAML::Node root = ReadYamlFile(path);
  ReasoningExperiment e;
  e.file = path;
  const std::string base = fs::path(path).parent_path().string();
  CheckKeys(root, {"description", "types", "costs", "objects", "reasoning", "robot", "require",
                   "ms_class", "use_min_iis"},
            path, "experiment");
  if (!root["types"]) throw ConfigError(path + ": missing 'types'");
  if (root["types"].IsScalar()) {
    const auto tpath = Resolve(base, root["types"].as<std::string>());
    e.types = LoadTypes(ReadYamlFile(tpath), tpath);
  } else {
    e.types = LoadTypes(root["types"], path);
  }
  e.costs = LoadCosts(root["costs"], path);
  if (root["objects"]) {
    e.entities.objects.clear();
    for (const auto& o : root["objects"]) e.entities.objects.insert(As<std::string>(o, path, "object"));
  }
  if (root["reasoning"]) {
    const auto& r = root["reasoning"];
    CheckKeys(r, {"generality", "gi_scope", "gi_target", "localness", "a_priori_exclusive"}, path, "reasoning");
    if (r["gi_scope"]) {
      const auto g = As<std::string>(r["gi_scope"], path, "gi_scope");
      if (g == "same_rps") e.options.gi_scope = GiScope::kSameRps;
      else if (g == "any_rps") e.options.gi_scope = GiScope::kAnyRps;
      else throw ConfigError(Where(r["gi_scope"], path) + ": gi_scope must be 'same_rps' or 'any_rps'");
    }
    if (r["generality"]) {
      const auto g = As<std::string>(r["generality"], path, "generality");
      if (g == "positional") e.options.gi = GiReading::kPositional;
      else if (g == "instantiated_count") e.options.gi = GiReading::kInstantiatedCount;
      else throw ConfigError(Where(r["generality"], path) +
                             ": generality must be 'positional' or 'instantiated_count'");
    }
    if (r["gi_target"]) {
      const auto g = As<std::string>(r["gi_target"], path, "gi_target");
      if (g == "output") e.options.gi_target = GiTarget::kOutput;
      else if (g == "inputs") e.options.gi_target = GiTarget::kInputs;
      else throw ConfigError(Where(r["gi_target"], path) + ": gi_target must be 'output' or 'inputs'");
    }
    if (r["localness"]) {
      const auto l = As<std::string>(r["localness"], path, "localness");
      if (l == "all_referents") e.options.lr = LrReading::kAllReferents;
      else if (l == "instantiated_referents") e.options.lr = LrReading::kInstantiatedReferents;
      else throw ConfigError(Where(r["localness"], path) +
                             ": localness must be 'all_referents' or 'instantiated_referents'");
    }
    if (r["a_priori_exclusive"])
      e.options.a_priori_exclusive = As<bool>(r["a_priori_exclusive"], path, "a_priori_exclusive");
  }
  if (!root["robot"]) throw ConfigError(path + ": missing 'robot'");
  e.robot = LoadRobot(root["robot"], e.types, path, base);
  if (root["require"]) e.require = IisAt(root["require"], e.types, path);
  if (root["ms_class"]) {
    const auto name = As<std::string>(root["ms_class"], path, "ms_class");
    for (const auto& c : e.robot.ms_classes)
      if (c.name == name) e.ms_class = c;
    if (!e.ms_class)
      throw ConfigError(Where(root["ms_class"], path) + ": the robot has no ms class '" + name + "'");
  }
  if (root["use_min_iis"]) e.use_min_iis = As<bool>(root["use_min_iis"], path, "use_min_iis");
  if (e.require.empty() && !e.ms_class)
    throw ConfigError(path + ": give 'require' (an IIS) or 'ms_class'");
  if (e.use_min_iis && !e.ms_class)
    throw ConfigError(path + ": use_min_iis needs 'ms_class'");
  return e;
}

}  // namespace iq
