#include <gtest/gtest.h>

#include "iq/core/information.hpp"
#include "iq/core/rule_parser.hpp"

namespace iq {
namespace {

InformationInstance I(const std::string& s) { return ParseInstance(s); }

TEST(Referent, VariablesAreSingleCapitalLetters) {
  EXPECT_FALSE(ParseReferent("X").instantiated);
  EXPECT_FALSE(ParseReferent("Z1").instantiated);
  EXPECT_TRUE(ParseReferent("local").instantiated);
  EXPECT_TRUE(ParseReferent("goal").instantiated);
  EXPECT_TRUE(ParseReferent("r3").instantiated);
  EXPECT_TRUE(ParseReferent("Robot").instantiated);
}

// Def. 3.2.3 and the examples around it.
TEST(Generality, VariableIsMoreGeneralThanEntity) {
  EXPECT_EQ(CompareGenerality(I("F_G(X)"), I("F_G(local)")), Generality::kMoreGeneral);
  EXPECT_EQ(CompareGenerality(I("F_G(local)"), I("F_G(X)")), Generality::kLessGeneral);
  EXPECT_EQ(CompareGenerality(I("F_G(r1)"), I("F_G(r2)")), Generality::kSame);
  EXPECT_EQ(CompareGenerality(I("F_R(X, Y)"), I("F_R(r1, r2)")), Generality::kMoreGeneral);
  EXPECT_EQ(CompareGenerality(I("F_R(X, r2)"), I("F_R(r1, r2)")), Generality::kMoreGeneral);
}

TEST(Generality, IsOnlyAPartialOrder) {
  // Neither F_R(local, X) ≻ F_R(X, local) nor the converse, nor the same generality.
  EXPECT_EQ(CompareGenerality(I("F_R(local, X)"), I("F_R(X, local)")), Generality::kIncomparable);
  EXPECT_EQ(CompareGenerality(I("F_G(X)"), I("F_R(X, Y)")), Generality::kIncomparable);
}

TEST(Instance, TextRoundTrip) {
  EXPECT_EQ(I("F_R( X ,local )").ToString(), "F_R(X, local)");
  EXPECT_EQ(I("F_M").ToString(), "F_M");
  EXPECT_TRUE(I("F_R(r1, local)").FullyInstantiated());
  EXPECT_FALSE(I("F_R(X, local)").FullyInstantiated());
  EXPECT_TRUE(I("F_R(X, local)").MentionsLocal());
}

TEST(Instance, RejectsUnknownTypeAndWrongArity) {
  TypeRegistry t;
  t.Add({"F_G", 1});
  EXPECT_THROW(ParseInstance("F_Q(X)", &t), ParseError);
  EXPECT_THROW(ParseInstance("F_G(X, Y)", &t), ParseError);
  EXPECT_THROW(ParseInstance("F_G(X", &t), ParseError);
  EXPECT_NO_THROW(ParseInstance("F_G(X)", &t));
}

}  // namespace
}  // namespace iq
