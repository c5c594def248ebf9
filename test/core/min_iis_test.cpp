#include <gtest/gtest.h>

#include "iq/core/min_iis.hpp"

namespace iq {
namespace {

TypeRegistry Types() {
  TypeRegistry t;
  for (auto [l, n] : std::vector<std::pair<const char*, int>>{
           {"F_G", 1}, {"F_R", 2}, {"F_T", 2}, {"F_I", 1}, {"F_B", 2}, {"F_O", 1}})
    t.Add({l, n});
  return t;
}

const char* kTable31 =
    "F_G(X) + F_R(Y, X) => F_G(Y)\nF_R(Y, X) => F_R(X, Y)\nF_R(X, Z) + F_R(Y, Z) => F_R(X, Y)\n"
    "F_G(X) + F_G(Y) => F_R(Y, X)\n";

Iis S(std::initializer_list<const char*> xs) {
  Iis out;
  for (auto x : xs) out.push_back(ParseInstance(x));
  std::sort(out.begin(), out.end());
  return out;
}

// Def. 4.1.6 examples.
TEST(PowerSet, GotoRelativeExamples) {
  const auto rules = ParseRules(kTable31, Types());
  EXPECT_EQ(PowerSet(S({"F_G(local)", "F_G(goal)"}), rules),
            S({"F_G(local)", "F_G(goal)", "F_R(local, goal)", "F_R(goal, local)"}));
  EXPECT_EQ(PowerSet(S({"F_R(X, local)", "F_R(X, goal)"}), rules),
            S({"F_R(X, local)", "F_R(local, X)", "F_R(X, goal)", "F_R(goal, X)", "F_R(local, goal)",
               "F_R(goal, local)"}));
  EXPECT_TRUE(IsMaxIis(PowerSet(S({"F_G(local)", "F_G(goal)"}), rules), rules));
  EXPECT_FALSE(IsMaxIis(S({"F_G(local)", "F_G(goal)"}), rules));
}

// Def. 4.1.5 example: {F_G(rA), F_R(rB, rA)} is semantically equivalent to {F_G(rA), F_G(rB)}.
TEST(Reduction, SemanticEquivalenceExample) {
  const auto rules = ParseRules(kTable31, Types());
  EXPECT_TRUE(SemanticallyEquivalent(S({"F_G(ra)", "F_R(rb, ra)"}), S({"F_G(ra)", "F_G(rb)"}), rules));
  EXPECT_TRUE(Reducible(S({"F_G(ra)", "F_G(rb)"}), S({"F_R(ra, rb)"}), rules));
  EXPECT_FALSE(Reducible(S({"F_R(ra, rb)"}), S({"F_G(ra)"}), rules));
}

// Def. 4.1.7 example: one kernel of {F_G(robot), F_G(goal), F_R(goal, robot), F_R(robot, goal)}
// is {F_G(robot), F_G(goal)}.
TEST(Kernel, ExampleAndProperties) {
  const auto rules = ParseRules(kTable31, Types());
  const Iis s = S({"F_G(robot)", "F_G(goal)", "F_R(goal, robot)", "F_R(robot, goal)"});
  EXPECT_EQ(KernelIis(s, rules, S({"F_G(robot)", "F_G(goal)"})), S({"F_G(robot)", "F_G(goal)"}));
  const Iis k = KernelIis(s, rules);
  EXPECT_TRUE(Reducible(k, s, rules));
  for (const auto& x : k) {
    Iis rest;
    for (const auto& y : k)
      if (y != x) rest.push_back(y);
    EXPECT_FALSE(Reducible(rest, {x}, rules)) << x.ToString() << " converts from the others";
  }
}

// Alg. 5 on the two goto-relative MSs of Sec. 4.1.5.
TEST(MinIis, GotoRelative) {
  const auto rules = ParseRules(kTable31, Types());
  MsClass c{"goto-relative",
            {MotorSchema{"global", S({"F_G(local)", "F_G(goal)"})},
             MotorSchema{"overhead", S({"F_R(X, local)", "F_R(X, goal)"})}}};
  EXPECT_EQ(ApproximateMinIis(c, rules), S({"F_R(goal, local)", "F_R(local, goal)"}));
}

// Alg. 5 on push-box-in-line with the first two RPSs of Table 7.6 (Sec. 7.2.1). The position
// protocol needs both robots' positions to estimate the torque, hence F_G(X) beside the text's
// {F_G(box), F_G(local), F_B(box, local), F_B(box, X)}.
TEST(MinIis, PushBoxInLine) {
  const auto rules = ParseRules(
      "F_T(Z, X) + F_T(Z, Y) => F_I(Z)\nF_G(X) + F_G(Y) + F_B(Z, X) + F_B(Z, Y) => F_I(Z)\n", Types());
  MsClass c{"push-box-in-line",
            {MotorSchema{"torque", S({"F_T(box, local)", "F_T(box, X)", "F_B(box, local)", "F_B(box, X)"})},
             MotorSchema{"position", S({"F_G(box)", "F_G(local)", "F_G(X)", "F_B(box, local)",
                                        "F_B(box, X)"})}}};
  EXPECT_EQ(ApproximateMinIis(c, rules), S({"F_I(box)", "F_B(box, local)", "F_B(box, X)"}));
}

// A rule's variables stand for entities other than those the rule names: the own-form position
// RPS (F_G(local) + F_G(Y) + F_B(Z, local) + F_B(Z, Y) => F_I(Z)) needs a teammate's position and
// contact, not this robot's twice.
TEST(MinIis, ARulesVariablesDoNotStandForTheEntitiesItNames) {
  const auto rules = ParseRules("F_G(local) + F_G(Y) + F_B(Z, local) + F_B(Z, Y) => F_I(Z)\n", Types());
  const Iis own = PowerSet(S({"F_G(local)", "F_B(box, local)"}), rules);
  EXPECT_FALSE(std::binary_search(own.begin(), own.end(), ParseInstance("F_I(box)"))) << ToString(own);
  const Iis both = PowerSet(S({"F_G(local)", "F_B(box, local)", "F_G(X)", "F_B(box, X)"}), rules);
  EXPECT_TRUE(std::binary_search(both.begin(), both.end(), ParseInstance("F_I(box)"))) << ToString(both);
}

// Def. 4.1.9 example.
TEST(Independence, SplitsOnSharedVariables) {
  const Iis s{ParseInstance("F_R(r1, X)"), ParseInstance("F_R(r2, X)"), ParseInstance("F_G(local)")};
  const auto parts = SplitIndependent(s);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(ToString(parts[0]), "{F_R(r1, X), F_R(r2, X)}");
  EXPECT_EQ(ToString(parts[1]), "{F_G(local)}");
  // Fully instantiated instances are trivially independent.
  EXPECT_EQ(SplitIndependent({ParseInstance("F_R(r1, local)"), ParseInstance("F_R(r2, local)")}).size(), 2u);
  // Chains join transitively.
  EXPECT_EQ(SplitIndependent({ParseInstance("F_R(X, Y)"), ParseInstance("F_R(Y, Z)"),
                              ParseInstance("F_G(Z)")}).size(), 1u);
}

}  // namespace
}  // namespace iq
