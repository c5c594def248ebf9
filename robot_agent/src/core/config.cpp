#include "iq/core/config.hpp"
#include "iq/core/conversions.hpp"
#include "iq/yaml/reader.hpp"

#include <algorithm>
#include <filesystem>

namespace iq {

namespace fs = std::filesystem;

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  return fs::path(p).is_absolute() ? p : (fs::path(base_dir) / p).lexically_normal().string();
}

namespace {

InformationInstance InstanceAt(const yaml::Node& node, const TypeRegistry& types) {
  const auto text = node.As<std::string>();
  try {
    return ParseInstance(text, &types);
  } catch (const ParseError& e) {
    node.Fail(e.message());
  }
}

Iis IisAt(const yaml::Node& node, const TypeRegistry& types) {
  if (!node.IsSequence()) node.FailKey("must be a list of information instances");
  Iis out;
  for (const auto& x : node.Items()) out.push_back(InstanceAt(x, types));
  return out;
}

}  // namespace

TypeRegistry LoadTypes(const yaml::Node& node) {
  if (!node.IsMap()) node.FailKey("types must be a map label: arity");
  TypeRegistry reg;
  for (const auto& [label, arity] : node.Entries()) {
    reg.Add(InformationType{label, arity.As<int>(yaml::Range::Closed(0, 8))});
  }
  return reg;
}

TypeRegistry LoadTypesAt(const yaml::Node& node, const std::string& base_dir) {
  if (node.IsScalar()) return LoadTypes(yaml::LoadFile(ResolvePath(base_dir, node.As<std::string>())));
  return LoadTypes(node);
}

void LoadObjects(const yaml::Node& node, EntityCatalog* entities) {
  if (!node) return;
  entities->objects.clear();
  for (const auto& o : node.StringList()) entities->objects.insert(o);
}

SchemaCosts LoadCosts(const yaml::Node& node) {
  SchemaCosts c;
  if (!node) return c;
  node.CheckKeys({"rps", "es_eps", "cs", "ms", "a_priori"}, "costs");
  const auto cost = yaml::Range::NonNegative();
  node.Read("rps", &c.rps, cost);
  node.Read("es_eps", &c.es_eps, cost);
  node.Read("cs", &c.cs, cost);
  node.Read("ms", &c.ms, cost);
  node.Read("a_priori", &c.a_priori, cost);
  return c;
}

RobotCapabilities LoadRobot(const yaml::Node& node, const TypeRegistry& types, const std::string& base_dir) {
  node.CheckKeys({"id", "sensors", "rules", "rules_file", "a_priori", "ms_classes", "communication"}, "robot");
  RobotCapabilities r;
  r.id = node.Get<std::string>("id");
  for (const auto& s : node["sensors"].Items()) {
    s.CheckKeys({"name", "yields", "cost"}, "sensor");
    SensorSpec spec;
    spec.name = s.Get<std::string>("name");
    if (!s.Has("yields")) s.Fail("sensor " + spec.name + " says nothing about what it yields");
    spec.yields = IisAt(s["yields"], types);
    spec.cost = s.Opt<double>("cost", yaml::Range::NonNegative());
    r.sensors.push_back(std::move(spec));
  }
  if (const auto rf = node["rules_file"]) {
    const auto path = ResolvePath(base_dir, rf.As<std::string>());
    r.rules = LoadRulesFile(path, types);
    // Every RPS must have a conversion to evaluate it with (the one RPS evaluator).
    ConversionRegistry::Default().Validate(r.rules, path);
  }
  for (const auto& line : node["rules"].Items()) {
    const auto text = line.As<std::string>();
    try {
      auto rules = ParseConversion(text, types, line.file(), line.line());
      ConversionRegistry::Default().Validate(rules, line.file());
      r.rules.insert(r.rules.end(), rules.begin(), rules.end());
    } catch (const ParseError& e) {
      line.Fail(e.message());
    }
  }
  if (const auto a = node["a_priori"]) r.a_priori = IisAt(a, types);
  node.Read("communication", &r.can_communicate);
  for (const auto& c : node["ms_classes"].Items()) {
    c.CheckKeys({"name", "implementations"}, "ms class");
    MsClass cls;
    cls.name = c.Get<std::string>("name");
    if (!c["implementations"].IsSequence()) c.Fail("ms class " + cls.name + " has no implementations");
    for (const auto& m : c["implementations"].Items()) {
      m.CheckKeys({"name", "requires"}, "motor schema");
      MotorSchema ms;
      ms.name = m.Get<std::string>("name");
      if (!m.Has("requires")) m.Fail("MS " + ms.name + " requires nothing");
      ms.requires = IisAt(m["requires"], types);
      cls.implementations.push_back(std::move(ms));
    }
    r.ms_classes.push_back(std::move(cls));
  }
  return r;
}

ReasoningExperiment LoadReasoningExperiment(const std::string& path) {
  const yaml::Node root = yaml::LoadFile(path);
  ReasoningExperiment e;
  e.file = path;
  const std::string base = fs::path(path).parent_path().string();
  root.CheckKeys({"description", "types", "costs", "objects", "reasoning", "robot", "require", "ms_class",
                  "use_min_iis"},
                 "experiment");
  e.types = LoadTypesAt(root.Required("types"), base);
  e.costs = LoadCosts(root["costs"]);
  LoadObjects(root["objects"], &e.entities);
  if (const auto r = root["reasoning"]) {
    r.CheckKeys({"generality", "gi_scope", "gi_target", "localness", "a_priori_exclusive"}, "reasoning");
    if (const auto g = r["gi_scope"]) {
      e.options.gi_scope = g.OneOf({"same_rps", "any_rps"}) == "same_rps" ? GiScope::kSameRps : GiScope::kAnyRps;
    }
    if (const auto g = r["generality"]) {
      e.options.gi = g.OneOf({"positional", "instantiated_count"}) == "positional" ? GiReading::kPositional
                                                                                   : GiReading::kInstantiatedCount;
    }
    if (const auto g = r["gi_target"]) {
      e.options.gi_target = g.OneOf({"output", "inputs"}) == "output" ? GiTarget::kOutput : GiTarget::kInputs;
    }
    if (const auto l = r["localness"]) {
      e.options.lr = l.OneOf({"all_referents", "instantiated_referents"}) == "all_referents"
                         ? LrReading::kAllReferents
                         : LrReading::kInstantiatedReferents;
    }
    r.Read("a_priori_exclusive", &e.options.a_priori_exclusive);
  }
  e.robot = LoadRobot(root.Required("robot"), e.types, base);
  if (const auto req = root["require"]) e.require = IisAt(req, e.types);
  if (const auto mc = root["ms_class"]) {
    const auto name = mc.As<std::string>();
    for (const auto& c : e.robot.ms_classes)
      if (c.name == name) e.ms_class = c;
    if (!e.ms_class) mc.Fail("the robot has no ms class '" + name + "'");
  }
  root.Read("use_min_iis", &e.use_min_iis);
  if (e.require.empty() && !e.ms_class) root.Fail("give 'require' (an IIS) or 'ms_class'");
  if (e.use_min_iis && !e.ms_class) root["use_min_iis"].Fail("use_min_iis needs 'ms_class'");
  return e;
}

}  // namespace iq
