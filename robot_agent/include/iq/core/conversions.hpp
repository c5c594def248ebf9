#pragma once
/// @file
/// The one RPS evaluator: every information conversion of a rules file (Def. 3.2.5, IQ form)
/// maps to a registered conversion over typed values (info_value.hpp). A conversion is
/// registered under the rule's canonical form, its variables renamed A, B, C ... in order of
/// appearance (Table 3.1's "F_G(X) + F_R(Y, X) => F_G(Y)" is "F_G(A)+F_R(B,A)=>F_G(B)"), so a
/// rules file may name the variables as it likes and list the inputs in any order. The
/// defaults are Table 3.1 (SE(2) poses with covariance) and Table 7.6 (torque, contact,
/// geometry). A rule with no conversion is an error at load time (Validate).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "iq/core/info_value.hpp"
#include "iq/core/rule_parser.hpp"

namespace iq {

/// A conversion: the output value from the input values, in the canonical order of the rule it
/// is registered for; nullopt when the inputs do not allow one (e.g. the wrong value kinds).
using ConversionFn = std::function<std::optional<InfoValue>(const std::vector<InfoValue>&)>;

/// The canonical text of `rule` with its inputs taken in `order` (identity when empty).
std::string CanonicalRule(const Rps& rule, const std::vector<int>& order = {});

class ConversionRegistry {
 public:
  /// Table 3.1 and Table 7.6.
  static const ConversionRegistry& Default();

  /// Registers `fn` for the rule text `rule` (parsed against `types`; canonicalised).
  void Register(const std::string& rule, const TypeRegistry& types, ConversionFn fn,
                std::string description);

  /// A conversion found for a rule, with the order its inputs must be passed in.
  struct Bound {
    const ConversionFn* fn{nullptr};
    std::vector<int> order;  ///< canonical input i is the rule's input order[i]
    const std::string* description{nullptr};
  };
  /// The conversion of `rule` under some order of its inputs, or nullopt.
  std::optional<Bound> Find(const Rps& rule) const;
  /// Applies the conversion of `rule` to `inputs` (in the rule's own order).
  std::optional<InfoValue> Apply(const Rps& rule, const std::vector<InfoValue>& inputs) const;
  /// Throws ParseError(file, line) naming the first rule with no conversion.
  void Validate(const std::vector<Rps>& rules, const std::string& file) const;

 private:
  struct Entry {
    std::string canonical;
    ConversionFn fn;
    std::string description;
  };
  std::vector<Entry> entries_;
};

/// Table 7.6, second RPS: the quasi-static net torque on a box pushed by robots at global poses
/// `pushers` (`touching`: whether each is in contact): the box spans the pushers, so its centre is
/// taken as their midpoint, and each pusher in contact pushes with a unit force along its heading.
double QuasiStaticTorque(const std::vector<Pose2>& pushers, const std::vector<bool>& touching);

/// Table 7.6, third RPS: whether `a` (geometry ga) and `b` (geometry gb) touch, from a's pose in
/// b's frame; the contact point (on a's boundary, b's frame) when they do. Contact within `margin`.
InfoValue ContactFromGeometry(const Pose2& a_in_b, const InfoValue& ga, const InfoValue& gb,
                              double margin = 0.03);

}  // namespace iq
