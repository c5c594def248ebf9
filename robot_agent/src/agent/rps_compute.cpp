#include <cmath>

#include "iq/agent/coalition_agent.hpp"

namespace iq::agent {

namespace {

struct Se2 {
  double x{0}, y{0}, th{0};
};

Se2 FromPayload(const std::vector<double>& p) { return Se2{p[0], p[1], p.size() > 2 ? p[2] : 0.0}; }
std::vector<double> ToPayload(const Se2& a) { return {a.x, a.y, std::atan2(std::sin(a.th), std::cos(a.th))}; }

/// a ⊕ b: b expressed in a's frame, composed into a's parent frame.
Se2 Compose(const Se2& a, const Se2& b) {
  const double c = std::cos(a.th), s = std::sin(a.th);
  return Se2{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.th + b.th};
}

Se2 Inverse(const Se2& a) {
  const double c = std::cos(a.th), s = std::sin(a.th);
  return Se2{-c * a.x - s * a.y, s * a.x - c * a.y, -a.th};
}

bool Var(const Referent& r) { return !r.instantiated; }

}  // namespace

std::optional<std::vector<double>> ComputeRps(const Rps& rule,
                                              const std::vector<std::vector<double>>& inputs) {
  if (inputs.size() != rule.inputs.size()) return std::nullopt;
  for (const auto& p : inputs)
    if (p.size() < 2) return std::nullopt;
  const auto& in = rule.inputs;
  const auto& out = rule.output;
  auto same = [](const Referent& a, const Referent& b) { return a == b; };
  // F_G(A) + F_R(B, A) => F_G(B): the pose of B in the map is G_A ⊕ R_BA.
  if (in.size() == 2 && out.type == "F_G" && in[0].type == "F_G" && in[1].type == "F_R" &&
      same(in[1].referents[1], in[0].referents[0]) && same(out.referents[0], in[1].referents[0]))
    return ToPayload(Compose(FromPayload(inputs[0]), FromPayload(inputs[1])));
  // F_R(A, B) => F_R(B, A): inversion.
  if (in.size() == 1 && out.type == "F_R" && in[0].type == "F_R" &&
      same(out.referents[0], in[0].referents[1]) && same(out.referents[1], in[0].referents[0]))
    return ToPayload(Inverse(FromPayload(inputs[0])));
  // F_R(A, C) + F_R(B, C) => F_R(A, B): A in B's frame is inv(R_BC) ⊕ R_AC.
  if (in.size() == 2 && out.type == "F_R" && in[0].type == "F_R" && in[1].type == "F_R" &&
      same(in[0].referents[1], in[1].referents[1]) && same(out.referents[0], in[0].referents[0]) &&
      same(out.referents[1], in[1].referents[0]))
    return ToPayload(Compose(Inverse(FromPayload(inputs[1])), FromPayload(inputs[0])));
  // F_G(A) + F_G(B) => F_R(B, A): B in A's frame is inv(G_A) ⊕ G_B.
  if (in.size() == 2 && out.type == "F_R" && in[0].type == "F_G" && in[1].type == "F_G" &&
      same(out.referents[1], in[0].referents[0]) && same(out.referents[0], in[1].referents[0]))
    return ToPayload(Compose(Inverse(FromPayload(inputs[0])), FromPayload(inputs[1])));
  (void)Var;
  return std::nullopt;
}

}  // namespace iq::agent
