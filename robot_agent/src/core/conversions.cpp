#include "iq/core/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace iq {

std::string CanonicalRule(const Rps& rule, const std::vector<int>& order) {
  std::map<std::string, std::string> names;
  const auto inst = [&names](const InformationInstance& x) {
    std::string s = x.type;
    if (x.referents.empty()) return s;
    s += "(";
    for (size_t i = 0; i < x.referents.size(); ++i) {
      const Referent& r = x.referents[i];
      if (i) s += ",";
      if (r.instantiated) {
        s += r.name;
      } else {
        auto it = names.find(r.name);
        if (it == names.end()) {
          it = names.emplace(r.name, std::string(1, static_cast<char>('A' + names.size()))).first;
        }
        s += it->second;
      }
    }
    return s + ")";
  };
  std::string out;
  for (size_t i = 0; i < rule.inputs.size(); ++i) {
    const size_t k = order.empty() ? i : static_cast<size_t>(order[i]);
    out += (i ? "+" : "") + inst(rule.inputs[k]);
  }
  return out + "=>" + inst(rule.output);
}

void ConversionRegistry::Register(const std::string& rule, const TypeRegistry& types,
                                  ConversionFn fn, std::string description) {
  const auto parsed = ParseConversion(rule, types, "<conversion registry>");
  entries_.push_back(Entry{CanonicalRule(parsed.front()), std::move(fn), std::move(description)});
}

std::optional<ConversionRegistry::Bound> ConversionRegistry::Find(const Rps& rule) const {
  std::vector<int> order(rule.inputs.size());
  std::iota(order.begin(), order.end(), 0);
  // At most a handful of inputs (Table 7.6 has four: 24 orders).
  do {
    const std::string key = CanonicalRule(rule, order);
    for (const auto& e : entries_) {
      if (e.canonical == key) return Bound{&e.fn, order, &e.description};
    }
  } while (std::next_permutation(order.begin(), order.end()));
  // A rule in a robot's own form (`local` where the registered conversion has a variable, e.g.
  // F_G(local) + F_G(Y) + F_B(Z, local) + F_B(Z, Y) => F_I(Z)) is that conversion for one binding:
  // look it up with `local` as a variable of its own.
  bool names_local = false;
  Rps general = rule;
  const auto generalise = [&](InformationInstance& x) {
    for (auto& r : x.referents)
      if (r.IsLocal()) {
        r = Referent::Variable("local_");
        names_local = true;
      }
  };
  for (auto& in : general.inputs) generalise(in);
  generalise(general.output);
  if (names_local) return Find(general);
  return std::nullopt;
}

std::optional<InfoValue> ConversionRegistry::Apply(const Rps& rule,
                                                   const std::vector<InfoValue>& inputs) const {
  if (inputs.size() != rule.inputs.size()) return std::nullopt;
  const auto b = Find(rule);
  if (!b) return std::nullopt;
  std::vector<InfoValue> ordered;
  ordered.reserve(inputs.size());
  for (int k : b->order) ordered.push_back(inputs[k]);
  return (*b->fn)(ordered);
}

void ConversionRegistry::Validate(const std::vector<Rps>& rules, const std::string& file) const {
  for (const auto& r : rules) {
    if (Find(r)) continue;
    std::string known;
    for (const auto& e : entries_) known += "\n  " + e.canonical;
    throw ParseError(file, r.source_line, 1,
                     "no conversion is registered for the RPS '" + r.ToString() +
                         "' (canonical form " + CanonicalRule(r) + "); registered:" + known);
  }
}

double QuasiStaticTorque(const std::vector<Pose2>& pushers, const std::vector<bool>& touching) {
  if (pushers.empty()) return 0.0;
  // The box spans the pushers: its centre is taken as their midpoint; only those in contact push.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : pushers) centre += Eigen::Vector2d(p.x, p.y);
  centre /= static_cast<double>(pushers.size());
  double tau = 0.0;
  for (size_t i = 0; i < pushers.size(); ++i) {
    if (!touching[i]) continue;
    const Eigen::Vector2d r = Eigen::Vector2d(pushers[i].x, pushers[i].y) - centre;
    const Eigen::Vector2d f(std::cos(pushers[i].theta), std::sin(pushers[i].theta));
    tau += r.x() * f.y() - r.y() * f.x();
  }
  return tau;
}

InfoValue ContactFromGeometry(const Pose2& a_in_b, const InfoValue& ga, const InfoValue& gb,
                              double margin) {
  // b's origin in a's frame, and the nearest point of a's boundary to it.
  const Pose2 b_in_a = InversePose(a_in_b);
  const Eigen::Vector2d q(b_in_a.x, b_in_a.y);
  Eigen::Vector2d nearest;
  double gap;
  if (ga.half_extents.isZero()) {
    const double d = q.norm();
    nearest = d > 1e-9 ? Eigen::Vector2d(q * (ga.radius / d)) : Eigen::Vector2d(ga.radius, 0.0);
    gap = d - ga.radius;
  } else {
    const Eigen::Vector2d h = ga.half_extents;
    const Eigen::Vector2d clamped(std::clamp(q.x(), -h.x(), h.x()), std::clamp(q.y(), -h.y(), h.y()));
    if (clamped == q) {  // inside: the nearest face
      const double dx = h.x() - std::abs(q.x()), dy = h.y() - std::abs(q.y());
      nearest = dx < dy ? Eigen::Vector2d(std::copysign(h.x(), q.x()), q.y())
                        : Eigen::Vector2d(q.x(), std::copysign(h.y(), q.y()));
      gap = -std::min(dx, dy);
    } else {
      nearest = clamped;
      gap = (q - clamped).norm();
    }
  }
  const double clearance = gap - gb.BoundingRadius();
  const Pose2 at = ComposePose(a_in_b, Pose2{nearest.x(), nearest.y(), 0.0});
  return InfoValue::Contact(clearance <= margin, Eigen::Vector2d(at.x, at.y));
}

namespace {

bool Kinds(const std::vector<InfoValue>& in, std::initializer_list<ValueKind> kinds) {
  if (in.size() != kinds.size()) return false;
  size_t i = 0;
  for (ValueKind k : kinds) {
    if (in[i++].kind != k) return false;
  }
  return true;
}

ConversionRegistry MakeDefault() {
  TypeRegistry t;
  for (const auto& [label, arity] : std::vector<std::pair<std::string, int>>{
           {"F_G", 1}, {"F_R", 2}, {"F_B", 2}, {"F_T", 2}, {"F_I", 1}, {"F_O", 1}}) {
    t.Add({label, arity});
  }
  using K = ValueKind;
  ConversionRegistry r;
  // Table 3.1.
  r.Register("F_G(X) + F_R(Y, X) => F_G(Y)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose, K::kPose})) return std::nullopt;
               InfoValue v;
               v.kind = K::kPose;
               v.pose = Compose(in[0].pose, in[1].pose);  // G_X (+) R_YX
               return v;
             },
             "global + relative => global: G_Y = G_X (+) R_YX");
  r.Register("F_R(Y, X) => F_R(X, Y)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose})) return std::nullopt;
               InfoValue v;
               v.kind = K::kPose;
               v.pose = Inverse(in[0].pose);
               return v;
             },
             "relative => relative: R_XY = inv(R_YX)");
  r.Register("F_R(X, Z) + F_R(Y, Z) => F_R(X, Y)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose, K::kPose})) return std::nullopt;
               InfoValue v;
               v.kind = K::kPose;
               v.pose = Compose(Inverse(in[1].pose), in[0].pose);  // inv(R_YZ) (+) R_XZ
               return v;
             },
             "relative + relative => relative: R_XY = inv(R_YZ) (+) R_XZ");
  r.Register("F_G(X) + F_G(Y) => F_R(Y, X)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose, K::kPose})) return std::nullopt;
               InfoValue v;
               v.kind = K::kPose;
               v.pose = Compose(Inverse(in[0].pose), in[1].pose);  // inv(G_X) (+) G_Y
               return v;
             },
             "global + global => relative: R_YX = inv(G_X) (+) G_Y");
  // Table 7.6.
  r.Register("F_T(Z, X) + F_T(Z, Y) => F_I(Z)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kTorque, K::kTorque})) return std::nullopt;
               return InfoValue::Torque(in[0].torque + in[1].torque);
             },
             "torque + torque => net torque: I_Z = T_ZX + T_ZY");
  r.Register("F_G(X) + F_G(Y) + F_B(Z, X) + F_B(Z, Y) => F_I(Z)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose, K::kPose, K::kContact, K::kContact})) return std::nullopt;
               return InfoValue::Torque(QuasiStaticTorque({in[0].pose.pose, in[1].pose.pose},
                                                          {in[2].contact, in[3].contact}));
             },
             "positions + contacts => net torque (quasi-static, unit pushing forces)");
  r.Register("F_R(X, Y) + F_O(X) + F_O(Y) => F_B(X, Y)", t,
             [](const std::vector<InfoValue>& in) -> std::optional<InfoValue> {
               if (!Kinds(in, {K::kPose, K::kGeometry, K::kGeometry})) return std::nullopt;
               return ContactFromGeometry(in[0].pose.pose, in[1], in[2]);
             },
             "relative position + geometries => contact");
  return r;
}

}  // namespace

const ConversionRegistry& ConversionRegistry::Default() {
  static const ConversionRegistry r = MakeDefault();
  return r;
}

}  // namespace iq
