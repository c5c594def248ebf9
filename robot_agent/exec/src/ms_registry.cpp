#include "iq/exec/ms_registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "iq/exec/explore.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/push_box.hpp"
#include "iq/exec/track.hpp"

namespace iq::exec {

namespace {

InformationInstance Inst(const std::string& type, std::vector<std::string> names) {
  InformationInstance i;
  i.type = type;
  for (auto& n : names) i.referents.push_back(Referent::Entity(std::move(n)));
  return i;
}

/// The Table 3.1 rules as the RelativePose derivations name them, parsed once.
const Rps& RuleOf(const std::string& text) {
  static const TypeRegistry types = [] {
    TypeRegistry t;
    t.Add({"F_G", 1});
    t.Add({"F_R", 2});
    return t;
  }();
  static std::map<std::string, Rps> cache;
  auto it = cache.find(text);
  if (it == cache.end()) it = cache.emplace(text, ParseConversion(text, types).front()).first;
  return it->second;
}

std::optional<Pose2> PoseOf(const std::optional<agent::EvaluatedInfo>& e) {
  if (!e || e->value.kind != ValueKind::kPose) return std::nullopt;
  return e->value.pose.pose;
}

/// goto-global and goto-relative: to this robot's place at the goal (goal_offset in the goal's
/// frame), avoiding the obstacles of F_A; done within half the tolerance, or within the
/// tolerance once it stops getting closer, or is held still, for kStallS.
class GotoController : public MsController {
 public:
  GotoController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv)
      : task_(task), params_(params), conv_(conv) {}
  MsOutput Step(const MsInputs& in) override {
    MsOutput out;
    const auto goal = RelativePose("goal", kLocal, *in.values, conv_);
    if (!PoseOf(goal)) return out;
    out.has_inputs = true;
    const Pose2 place = ComposePose(*PoseOf(goal), Pose2{task_.goal_offset.x(), task_.goal_offset.y(), 0.0});
    const Eigen::Vector2d at(place.x, place.y);
    out.goal_distance = at.norm();
    // Arrived: well inside the tolerance (an estimate at its edge may be outside it in truth),
    // or inside it and no longer getting closer (a teammate holds the spot ahead).
    const double d = out.goal_distance;
    if (d < best_ - 0.02) {
      best_ = d;
      best_at_s_ = in.now_s;
    }
    // Held still inside the tolerance: the command the robot executed was (nearly) zero for
    // kStallS, e.g. a teammate's view or an obstacle keeps it there. A noisy estimate keeps
    // setting new minima and need not stop the first rule from ending it.
    const bool still = std::abs(in.last_command.v) < kStillV && std::abs(in.last_command.omega) < kStillOmega;
    if (d <= task_.tolerance && still) {
      if (held_since_s_ < 0) held_since_s_ = in.now_s;
    } else {
      held_since_s_ = -1.0;
    }
    if (d <= kArriveFraction * task_.tolerance ||
        (d <= task_.tolerance && in.now_s - best_at_s_ >= kStallS) ||
        (held_since_s_ >= 0 && in.now_s - held_since_s_ >= kStallS)) {
      out.done = true;
      return out;
    }
    out.command = GotoRelative(at, *in.laser_points, kArriveFraction * task_.tolerance, params_);
    return out;
  }

 private:
  static constexpr double kArriveFraction = 0.5;
  static constexpr double kStallS = 2.0;
  static constexpr double kStillV = 0.02;      ///< m/s
  static constexpr double kStillOmega = 0.05;  ///< rad/s
  MsTask task_;
  MotorSchemaParams params_;
  const ConversionRegistry& conv_;
  double best_{1e9}, best_at_s_{0.0};
  double held_since_s_{-1.0};
};

/// maintain-formation: hold `offset` in the reference robot's frame; the reference's heading is
/// filtered against AprilTag's mirrored pose flips (HeadingFilter).
class FormationController : public MsController {
 public:
  FormationController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv)
      : task_(task), params_(params), conv_(conv) {}
  MsOutput Step(const MsInputs& in) override {
    MsOutput out;
    auto ref = PoseOf(RelativePose(task_.reference, kLocal, *in.values, conv_));
    if (!ref) return out;
    out.has_inputs = true;
    ref->theta = heading_.Update(ref->theta, in.now_s, in.last_command.omega);
    out.command = MaintainFormation(*ref, task_.offset, *in.laser_points, params_);
    const Pose2 spot = ComposePose(*ref, Pose2{task_.offset.x(), task_.offset.y(), 0.0});
    out.goal_distance = std::hypot(spot.x, spot.y);
    return out;
  }

 private:
  MsTask task_;
  MotorSchemaParams params_;
  const ConversionRegistry& conv_;
  HeadingFilter heading_;
};

}  // namespace

MsOutput FindEntityController::Step(const MsInputs& in) {
  MsOutput out;
  out.has_inputs = true;  // it needs nothing but its own sensor
  if (!found_.empty()) {
    out.done = true;
    out.result = "F_R(" + found_ + ", local)";
    return out;
  }
  if (started_s_ < 0) started_s_ = in.now_s;
  if (task_.find_entities.empty()) {
    out.failed = true;
    out.failure = "find-entity: no entity to find";
    return out;
  }
  // The best sighting of one of the entities now.
  std::string seen;
  double best = -1.0;
  if (in.sensed) {
    for (const auto& v : *in.sensed) {
      if (v.info.type != "F_R" || v.info.referents.size() != 2 || v.info.referents[1].name != kLocal) continue;
      const std::string& e = v.info.referents[0].name;
      if (std::find(task_.find_entities.begin(), task_.find_entities.end(), e) == task_.find_entities.end()) continue;
      if (v.quality >= task_.find_quality && v.quality > best) {
        best = v.quality;
        seen = e;
      }
    }
  }
  if (seen.empty()) {
    candidate_.clear();
  } else if (seen != candidate_) {
    candidate_ = seen;
    candidate_since_s_ = in.now_s;
  }
  if (!candidate_.empty()) {
    // In view: stand still while it is confirmed (a single frame may be a false detection).
    if (in.now_s - candidate_since_s_ >= task_.confirm_s) {
      found_ = candidate_;
      out.done = true;
      out.result = "F_R(" + found_ + ", local)";
    }
    return out;
  }
  if (in.now_s - started_s_ >= task_.search_time_s) {
    std::string names;
    for (const auto& e : task_.find_entities) names += (names.empty() ? "" : ", ") + e;
    out.failed = true;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%g", task_.search_time_s);
    out.failure = "find-entity: none of {" + names + "} came into view in " + secs + " s";
    return out;
  }
  out.command = Command{0.0, task_.search_omega};
  return out;
}

std::optional<agent::EvaluatedInfo> RelativePose(const std::string& a, const std::string& b,
                                                 const EvaluatedInputs& values,
                                                 const ConversionRegistry& conversions) {
  const auto find = [&](const InformationInstance& i) -> const agent::EvaluatedInfo* {
    const auto it = values.find(i);
    return it == values.end() || it->second.value.kind != ValueKind::kPose ? nullptr : &it->second;
  };
  if (const auto* r = find(Inst("F_R", {a, b}))) return *r;
  if (const auto* r = find(Inst("F_R", {b, a}))) {
    if (auto v = conversions.Apply(RuleOf("F_R(Y, X) => F_R(X, Y)"), {r->value})) {
      return agent::EvaluatedInfo{*v, r->quality};
    }
  }
  const auto* ga = find(Inst("F_G", {a}));
  const auto* gb = find(Inst("F_G", {b}));
  if (ga && gb) {
    // F_G(X) + F_G(Y) => F_R(Y, X) with X = b, Y = a.
    if (auto v = conversions.Apply(RuleOf("F_G(X) + F_G(Y) => F_R(Y, X)"), {gb->value, ga->value})) {
      return agent::EvaluatedInfo{*v, ga->quality * gb->quality};
    }
  }
  return std::nullopt;
}

MsRegistry& MsRegistry::Default() {
  static MsRegistry r = [] {
    MsRegistry m;
    const auto go = [](const MsTask& t, const MotorSchemaParams& p, const ConversionRegistry& c) {
      return std::unique_ptr<MsController>(new GotoController(t, p, c));
    };
    m.Register("goto-global", go, "move to the goal: F_R(goal, local), or F_G(local) + F_G(goal)");
    m.Register("goto-relative", go, "move to the goal: F_R(goal, local), or F_G(local) + F_G(goal)");
    m.Register("maintain-formation",
               [](const MsTask& t, const MotorSchemaParams& p, const ConversionRegistry& c) {
                 return std::unique_ptr<MsController>(new FormationController(t, p, c));
               },
               "hold a place in the reference robot's frame: F_R(reference, local), or the F_G pair");
    m.Register("push-box-to-goal",
               [](const MsTask& t, const MotorSchemaParams& p, const ConversionRegistry& c) {
                 return std::unique_ptr<MsController>(new PushBoxController(t, p, c));
               },
               "push the box to the goal from its far side: F_R(box, local) and F_R(goal, local), or the F_G "
               "triple; F_B(box, local) when required");
    m.Register("push-box-in-line",
               [](const MsTask& t, const MotorSchemaParams& p, const ConversionRegistry& c) {
                 return std::unique_ptr<MsController>(new PushInLineController(t, p, c));
               },
               "one of two robots pushing the box in a direction (Fig. 7.14): F_I(box) and the contacts F_B(box, "
               "local), F_B(box, X), with F_G(local) for the lane; the box's pose when available");
    m.Register("find-entity",
               [](const MsTask& t, const MotorSchemaParams&, const ConversionRegistry&) {
                 return std::unique_ptr<MsController>(new FindEntityController(t));
               },
               "IMS (Sec. 6.1.2): turn on the spot until one of the task's entities is in view of the own "
               "sensor; its output is F_R(entity, local), or FAILED after the search time");
    m.Register("track",
               [](const MsTask& t, const MotorSchemaParams& p, const ConversionRegistry& c) {
                 return std::unique_ptr<MsController>(new TrackController(t, p, c));
               },
               "keep the target in the camera's view (Table 7.7): F_R(target, local) and F_A(local); the task's "
               "tracker: iq (Algorithm 4) or vfh (the baseline)",
               true);
    m.Register("explore",
               [](const MsTask& t, const MotorSchemaParams&, const ConversionRegistry&) {
                 return std::unique_ptr<MsController>(new ExploreController(t));
               },
               "search the space while keeping a teammate in the own sensor's view (Fig. 7.2): F_A(local) and "
               "the own fiducial sightings",
               true);
    m.Register("monitor",
               [](const MsTask& t, const MotorSchemaParams&, const ConversionRegistry& c) {
                 return std::unique_ptr<MsController>(new MonitorController(t, c));
               },
               "explore, and provide the target's global position F_G(target) through the coalition (Fig. 7.2)",
               true);
    return m;
  }();
  return r;
}

void MsRegistry::Register(const std::string& name, MsFactory factory, std::string description, bool continuous) {
  entries_[name] = Entry{std::move(factory), std::move(description), continuous};
}

bool MsRegistry::Continuous(const std::string& name) const {
  const auto it = entries_.find(name);
  return it != entries_.end() && it->second.continuous;
}

const MsFactory* MsRegistry::Find(const std::string& name) const {
  const auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second.factory;
}

std::vector<std::string> MsRegistry::Names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

std::unique_ptr<MsController> MsRegistry::Make(const MsTask& task, const MotorSchemaParams& params,
                                               const ConversionRegistry& conversions) const {
  const MsFactory* f = Find(task.ms_class);
  if (!f) {
    std::string names;
    for (const auto& n : Names()) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("no controller is registered for the MS class '" + task.ms_class +
                                "' (registered: " + names + ")");
  }
  return (*f)(task, params, conversions);
}

}  // namespace iq::exec
