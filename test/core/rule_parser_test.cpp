#include <gtest/gtest.h>

#include "iq/core/rule_parser.hpp"

namespace iq {
namespace {

TypeRegistry AbcTypes() {
  TypeRegistry t;
  for (const char* l : {"A", "B", "C", "D", "E"}) t.Add({l, 0});
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

std::vector<std::string> Texts(const std::vector<Rps>& rules) {
  std::vector<std::string> out;
  for (const auto& r : rules) out.push_back(r.ToString());
  return out;
}

// Lemma 3.2.1: (A iOR B) iAND C => D iAND E becomes four IQ-form conversions.
TEST(RuleParser, LemmaExampleSplitsIntoFourIqFormRules) {
  const auto rules = ParseConversion("(A iOR B) iAND C => D iAND E", AbcTypes());
  EXPECT_EQ(Texts(rules), (std::vector<std::string>{"A + C => D", "B + C => D", "A + C => E",
                                                     "B + C => E"}));
}

TEST(RuleParser, SymbolsAndPrecedence) {
  // iAND binds tighter than iOR: A + B | C => D is (A + B) | C => D.
  EXPECT_EQ(Texts(ParseConversion("A + B | C => D", AbcTypes())),
            (std::vector<std::string>{"A + B => D", "C => D"}));
  EXPECT_EQ(Texts(ParseConversion("A iAND (B iOR (C iAND D)) => E", AbcTypes())),
            (std::vector<std::string>{"A + B => E", "A + C + D => E"}));
}

TEST(RuleParser, Table31Rules) {
  const auto rules = ParseRules(
      "# Table 3.1\nF_G(X) + F_R(Y, X) => F_G(Y)\n\nF_R(Y, X) => F_R(X, Y)  # swap\n",
      AbcTypes(), "t.rules");
  ASSERT_EQ(rules.size(), 2u);
  EXPECT_EQ(rules[0].ToString(), "F_G(X) + F_R(Y, X) => F_G(Y)");
  EXPECT_EQ(rules[1].source_line, 4);
}

void ExpectError(const std::string& text, int column, const std::string& fragment) {
  try {
    ParseRules("A => B\n" + text + "\n", AbcTypes(), "bad.rules");
    FAIL() << "no error for " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.rules");
    EXPECT_EQ(e.line(), 2);
    if (column > 0) {
      EXPECT_EQ(e.column(), column) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RuleParser, ErrorsNameFileLineColumnAndProblem) {
  ExpectError("A => B iOR C", 8, "iOR is not allowed on the right-hand side");
  ExpectError("A + Q => B", 5, "unknown information type 'Q'");
  ExpectError("F_G(X, Y) => A", 1, "takes 1 referent(s), got 2");
  ExpectError("A + => B", 5, "expected an information instance");
  ExpectError("A B", 3, "expected '=>'");
  ExpectError("(A + B => C", 8, "expected ')'");
  ExpectError("F_G(X) => F_R(X, Y)", 1, "variable Y of the output");
  ExpectError("A => B $", 8, "unexpected character");
}

}  // namespace
}  // namespace iq
