#include <gtest/gtest.h>

#include <cmath>

#include "iq/agent/coalition_agent.hpp"

namespace iq::agent {
namespace {

TypeRegistry Types() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

Rps Rule(const std::string& s) { return ParseConversion(s, Types()).front(); }

void ExpectPose(const std::optional<std::vector<double>>& v, double x, double y, double th) {
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR((*v)[0], x, 1e-9);
  EXPECT_NEAR((*v)[1], y, 1e-9);
  EXPECT_NEAR(std::remainder((*v)[2] - th, 2 * M_PI), 0.0, 1e-9);
}

// r1 at (3, 0, 0) and r2 at (5, 0, pi) in the map.
TEST(ComputeRps, Table31Conversions) {
  const std::vector<double> g_r1{3, 0, 0}, g_r2{5, 0, M_PI};
  const std::vector<double> r2_in_r1{2, 0, M_PI};  // F_R(r2, r1)
  const std::vector<double> r1_in_r2{2, 0, -M_PI}; // F_R(r1, r2)
  ExpectPose(ComputeRps(Rule("F_G(X) + F_R(Y, X) => F_G(Y)"), {g_r2, r1_in_r2}), 3, 0, 0);
  ExpectPose(ComputeRps(Rule("F_R(Y, X) => F_R(X, Y)"), {r2_in_r1}), 2, 0, -M_PI);
  ExpectPose(ComputeRps(Rule("F_G(X) + F_G(Y) => F_R(Y, X)"), {g_r1, g_r2}), 2, 0, M_PI);
  // r3 at (3, 2, pi/2): F_R(r1, r3) + F_R(r2, r3) => F_R(r1, r2).
  const std::vector<double> r1_in_r3{-2, 0, -M_PI / 2}, r2_in_r3{-2, -2, M_PI / 2};
  ExpectPose(ComputeRps(Rule("F_R(X, Z) + F_R(Y, Z) => F_R(X, Y)"), {r1_in_r3, r2_in_r3}), 2, 0, -M_PI);
  EXPECT_FALSE(ComputeRps(Rule("F_G(X) => F_G(X)"), {g_r1}).has_value());
}

}  // namespace
}  // namespace iq::agent
