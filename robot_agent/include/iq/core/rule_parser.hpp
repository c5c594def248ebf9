#pragma once
/// @file
/// The information-conversion (RPS) language of Def. 3.2.4 and its IQ form (Def. 3.2.5).
///
/// Grammar accepted (iAND binds tighter than iOR; `+` is a synonym of iAND, `|` of iOR):
///   rule   := lhs '=>' rhs
///   lhs    := lterm ( ('iOR' | '|') lterm )*
///   lterm  := lfactor ( ('iAND' | '+') lfactor )*
///   lfactor:= instance | '(' lhs ')'
///   rhs    := rfactor ( ('iAND' | '+') rfactor )*
///   rfactor:= instance | '(' rhs ')'           -- iOR on the right is rejected
///   instance := LABEL [ '(' referent (',' referent)* ')' ]
/// Lines starting with '#' and blank lines are ignored in rule files.

#include <stdexcept>
#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/yaml/error.hpp"

namespace iq {

/// A located input error of the rule language: "FILE:LINE:COL: message". It is a yaml::Error
/// (the one input-error type of the loaders) with a column.
class ParseError : public yaml::Error {
 public:
  ParseError(std::string file, int line, int column, const std::string& message);
  int column() const { return column_; }

 private:
  int column_{0};
};

/// An information conversion in IQ form (Def. 3.2.5): inputs joined by iAND => one output.
struct Rps {
  std::vector<InformationInstance> inputs;
  InformationInstance output;
  std::string source;  ///< the rule text it came from, for display
  int source_line{0};  ///< line in its file (0 when parsed from a string)
  std::string ToString() const;
};

/// Parses one conversion of the full BNF and splits it into IQ form (Lemma 3.2.1): one rule per
/// right-hand instance and per conjunctive clause of the left-hand DNF. Checks every type and
/// arity against `types`, and that every variable of an output appears among its inputs.
/// Throws ParseError naming `file`, `line` and the column. O(2^|iOR|) clauses in the worst case.
std::vector<Rps> ParseConversion(const std::string& text, const TypeRegistry& types,
                                 const std::string& file = "<string>", int line = 0);

/// Parses a rules text (one conversion per line) into IQ-form rules.
std::vector<Rps> ParseRules(const std::string& text, const TypeRegistry& types,
                            const std::string& file = "<string>");

/// Reads and parses a rules file. Throws ParseError (also when the file cannot be read).
std::vector<Rps> LoadRulesFile(const std::string& path, const TypeRegistry& types);

}  // namespace iq
