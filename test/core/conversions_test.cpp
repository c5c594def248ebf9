// The one RPS evaluator (robot_agent/core/conversions): Table 3.1 on SE(2) poses with
// covariance, Table 7.6 on torques, contacts and geometry, canonical matching of rules however
// their variables are named or their inputs ordered, and the load-time error for a rule with
// no conversion.
#include <gtest/gtest.h>

#include <cmath>

#include "iq/core/config.hpp"
#include "iq/core/conversions.hpp"

namespace iq {
namespace {

TypeRegistry Types() {
  TypeRegistry t;
  for (const auto& [l, a] : std::vector<std::pair<std::string, int>>{
           {"F_G", 1}, {"F_R", 2}, {"F_B", 2}, {"F_T", 2}, {"F_I", 1}, {"F_O", 1}, {"F_A", 1}}) {
    t.Add({l, a});
  }
  return t;
}

Rps Rule(const std::string& s) { return ParseConversion(s, Types()).front(); }
InfoValue P(double x, double y, double th) { return InfoValue::Pose(Pose2{x, y, th}); }

std::optional<InfoValue> Apply(const std::string& rule, const std::vector<InfoValue>& in) {
  return ConversionRegistry::Default().Apply(Rule(rule), in);
}

void ExpectPose(const std::optional<InfoValue>& v, double x, double y, double th) {
  ASSERT_TRUE(v.has_value());
  ASSERT_EQ(v->kind, ValueKind::kPose);
  EXPECT_NEAR(v->pose.pose.x, x, 1e-9);
  EXPECT_NEAR(v->pose.pose.y, y, 1e-9);
  EXPECT_NEAR(std::remainder(v->pose.pose.theta - th, 2 * M_PI), 0.0, 1e-9);
}

// r1 at (3, 0, 0), r2 at (5, 0, pi) and r3 at (3, 2, pi/2) in the map.
TEST(Conversions, Table31OnPoses) {
  const auto g_r1 = P(3, 0, 0), g_r2 = P(5, 0, M_PI);
  const auto r2_in_r1 = P(2, 0, M_PI), r1_in_r2 = P(2, 0, -M_PI);
  ExpectPose(Apply("F_G(X) + F_R(Y, X) => F_G(Y)", {g_r2, r1_in_r2}), 3, 0, 0);
  ExpectPose(Apply("F_R(Y, X) => F_R(X, Y)", {r2_in_r1}), 2, 0, -M_PI);
  ExpectPose(Apply("F_G(X) + F_G(Y) => F_R(Y, X)", {g_r1, g_r2}), 2, 0, M_PI);
  const auto r1_in_r3 = P(-2, 0, -M_PI / 2), r2_in_r3 = P(-2, -2, M_PI / 2);
  ExpectPose(Apply("F_R(X, Z) + F_R(Y, Z) => F_R(X, Y)", {r1_in_r3, r2_in_r3}), 2, 0, -M_PI);
}

// The same conversion whatever the variables are called and in whichever order the inputs come.
TEST(Conversions, RulesMatchUnderRenamingAndReordering) {
  const auto g_r2 = P(5, 0, M_PI), r1_in_r2 = P(2, 0, -M_PI);
  ExpectPose(Apply("F_G(A) + F_R(B, A) => F_G(B)", {g_r2, r1_in_r2}), 3, 0, 0);
  ExpectPose(Apply("F_R(Q, P) + F_G(P) => F_G(Q)", {r1_in_r2, g_r2}), 3, 0, 0);
  // A rule with different structure is not the same conversion.
  EXPECT_FALSE(ConversionRegistry::Default().Find(Rule("F_G(X) + F_R(X, Y) => F_G(Y)")).has_value());
  EXPECT_FALSE(ConversionRegistry::Default().Find(Rule("F_G(X) => F_G(X)")).has_value());
  // Wrong value kinds give no value rather than garbage.
  EXPECT_FALSE(Apply("F_G(X) + F_R(Y, X) => F_G(Y)", {InfoValue::Torque(1), r1_in_r2}).has_value());
}

// Covariance through a composition: a heading uncertainty of the first pose moves the composed
// position sideways in proportion to the distance (first order), and an inverse keeps it.
TEST(Conversions, CovarianceIsPropagated) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(2, 2) = 0.01;  // 0.1 rad sd in heading
  const auto g = InfoValue::Pose(Pose2{0, 0, 0}, c);
  const auto rel = P(2, 0, 0);  // exact
  const auto out = Apply("F_G(X) + F_R(Y, X) => F_G(Y)", {g, rel});
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->pose.cov(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(out->pose.cov(1, 1), 4 * 0.01, 1e-12);  // (2 m)^2 * var(theta)
  EXPECT_NEAR(out->pose.cov(2, 2), 0.01, 1e-12);
  const auto inv = Apply("F_R(Y, X) => F_R(X, Y)", {InfoValue::Pose(Pose2{2, 0, 0}, c)});
  ASSERT_TRUE(inv);
  EXPECT_NEAR(inv->pose.cov(1, 1), 4 * 0.01, 1e-12);
  // The wire form carries it.
  const auto back = Decode(ValueKind::kPose, Encode(*out));
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->pose.cov(1, 1), out->pose.cov(1, 1), 1e-12);
}

TEST(Conversions, Table76TorqueContactGeometry) {
  const auto i = Apply("F_T(Z, X) + F_T(Z, Y) => F_I(Z)", {InfoValue::Torque(0.5), InfoValue::Torque(-0.2)});
  ASSERT_TRUE(i);
  EXPECT_NEAR(i->torque, 0.3, 1e-12);
  // Two pushers side by side pushing along +x: no torque; only the left one touching: it turns
  // the box clockwise (negative).
  const auto left = P(0, 0.3, 0), right = P(0, -0.3, 0);
  const auto on = InfoValue::Contact(true, {0, 0}), off = InfoValue::Contact(false, {0, 0});
  const std::string rule = "F_G(X) + F_G(Y) + F_B(Z, X) + F_B(Z, Y) => F_I(Z)";
  EXPECT_NEAR(Apply(rule, {left, right, on, on})->torque, 0.0, 1e-12);
  // The right one turned 0.3 rad to the left: about the midpoint (0, 0),
  // r_right x f_right = (0, -0.3) x (cos 0.3, sin 0.3) = 0.3 cos 0.3, and r_left x f_left = -0.3.
  EXPECT_NEAR(Apply(rule, {left, P(0, -0.3, 0.3), on, on})->torque, 0.3 * std::cos(0.3) - 0.3, 1e-12);
  EXPECT_NEAR(Apply(rule, {left, right, on, off})->torque, -0.3, 1e-12);  // the left one alone: clockwise
  // A 0.6 x 0.4 box (half 0.3 x 0.2) and a robot of radius 0.2: box 0.5 m ahead of the robot
  // (its near face 0.2 m away, the robot's front at 0.2): touching; 0.6 m ahead: not.
  const auto box = InfoValue::Box(0.3, 0.2), robot = InfoValue::Circle(0.2);
  const std::string contact = "F_R(X, Y) + F_O(X) + F_O(Y) => F_B(X, Y)";
  const auto near = Apply(contact, {P(0.5, 0, 0), box, robot});
  ASSERT_TRUE(near);
  EXPECT_TRUE(near->contact);
  EXPECT_NEAR(near->point.x(), 0.2, 1e-9);  // the box's near face, in the robot's frame
  EXPECT_FALSE(Apply(contact, {P(0.6, 0, 0), box, robot})->contact);
  // Turned by 90 degrees its long side faces the robot, 0.2 m from its centre: 0.5 m away
  // leaves a gap of 0.1 m, 0.4 m away touches.
  EXPECT_FALSE(Apply(contact, {P(0.5, 0, M_PI / 2), box, robot})->contact);
  EXPECT_TRUE(Apply(contact, {P(0.4, 0, M_PI / 2), box, robot})->contact);
}

// A rule in a robot's own form (`local` for one of the table's variables, as the LR constraint
// needs it: config/rules/table3_1_table7_6_all.rules) is the registered conversion for that
// binding; a rule whose general form is not registered stays unknown.
TEST(Conversions, AnOwnFormRuleIsTheRegisteredConversionForThatBinding) {
  const auto left = P(0, 0.3, 0), right = P(0, -0.3, 0);
  const auto on = InfoValue::Contact(true, {0, 0}), off = InfoValue::Contact(false, {0, 0});
  const auto alone = Apply("F_G(local) + F_G(Y) + F_B(Z, local) + F_B(Z, Y) => F_I(Z)", {left, right, on, off});
  ASSERT_TRUE(alone);
  EXPECT_NEAR(alone->torque, -0.3, 1e-12);
  const auto sum = Apply("F_T(Z, local) + F_T(Z, Y) => F_I(Z)", {InfoValue::Torque(0.5), InfoValue::Torque(-0.2)});
  ASSERT_TRUE(sum);
  EXPECT_NEAR(sum->torque, 0.3, 1e-12);
  EXPECT_FALSE(ConversionRegistry::Default().Find(Rule("F_A(local) => F_G(local)")));
}

TEST(Conversions, DecodeRejectsMalformedPayloads) {
  EXPECT_FALSE(Decode(ValueKind::kPose, {1.0}));
  EXPECT_FALSE(Decode(ValueKind::kPose, {1.0, NAN, 0.0}));
  EXPECT_FALSE(Decode(ValueKind::kPose, {1, 2, 3, -1, 0, 0, 1, 0, 1}));  // negative variance
  EXPECT_FALSE(Decode(ValueKind::kContact, {0.5, 0, 0}));
  EXPECT_FALSE(Decode(ValueKind::kGeometry, {-1.0}));
  EXPECT_TRUE(Decode(ValueKind::kPose, {1, 2}));
  EXPECT_TRUE(Decode(ValueKind::kNone, {}));
}

// A rule with no conversion is a load-time error that names the file and line.
TEST(Conversions, UnknownRuleIsALoadErrorWithFileAndLine) {
  const auto rules = ParseRules("F_G(X) + F_R(Y, X) => F_G(Y)\n\nF_G(X) + F_A(X) => F_G(X)\n", Types(), "my.rules");
  try {
    ConversionRegistry::Default().Validate(rules, "my.rules");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "my.rules");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("no conversion"), std::string::npos) << e.what();
  }
  // Every shipped rules file has a conversion for every rule.
  for (const char* f : {"table3_1.rules", "table3_1_no_rps4.rules"}) {
    const std::string path = std::string(IQ_SOURCE_DIR) + "/config/rules/" + f;
    EXPECT_NO_THROW(ConversionRegistry::Default().Validate(LoadRulesFile(path, Types()), path)) << f;
  }
}

}  // namespace
}  // namespace iq
