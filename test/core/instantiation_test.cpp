#include <gtest/gtest.h>

#include <set>

#include "iq/core/config.hpp"
#include "iq/core/instantiation.hpp"

namespace iq {
namespace {

Observation Sensed(const std::string& sensor, const std::string& info, double q = 1.0) {
  return Observation{ParseInstance(info), Observation::Source::kSensor, sensor, "", q};
}
Observation Heard(const std::string& robot, const std::string& info, double q = 1.0) {
  return Observation{ParseInstance(info), Observation::Source::kCommunicated, "", robot, q};
}

class Figure35 : public ::testing::Test {
 protected:
  void SetUp() override {
    experiment_ = LoadReasoningExperiment(std::string(IQ_SOURCE_DIR) +
                                          "/config/experiments/table7_2.yaml");
    experiment_.robot.sensors.erase(experiment_.robot.sensors.begin() + 2);  // no GPS: Fig. 3.3
    builder_ = std::make_unique<SolutionSpaceBuilder>(experiment_.robot, experiment_.costs,
                                                      experiment_.entities, experiment_.options);
    space_ = builder_->BuildForMs("goto", experiment_.require);
    pos_ = space_.PotentialSolutions();
  }
  ReasoningExperiment experiment_;
  std::unique_ptr<SolutionSpaceBuilder> builder_;
  SolutionSpace space_;
  std::vector<PotentialSolution> pos_;
};

// Fig. 3.5: r1 sees r2 with its camera and r2 sends F_G(r2): the cheapest PoS instantiates with
// X = r2 and a local coalition {r1, r2}.
TEST_F(Figure35, CheapestSolutionIsExecutableWhenTheHelperIsInView) {
  ASSERT_EQ(space_.LeafLabel(pos_[0].leaves[0]), "CS: F_G(X)");
  const std::vector<Observation> obs{Sensed("fiducial", "F_R(r2, local)", 0.8),
                                     Heard("r2", "F_G(r2)", 0.9), Heard("r3", "F_G(r3)", 0.9)};
  const auto lcs = Instantiate(space_, pos_[0], obs, "r1");
  ASSERT_EQ(lcs.size(), 1u);
  EXPECT_EQ(lcs[0].binding.at("X"), "r2");
  EXPECT_EQ(lcs[0].members, (std::set<std::string>{"r1", "r2"}));
  EXPECT_DOUBLE_EQ(lcs[0].cost, 8.0);
  EXPECT_DOUBLE_EQ(lcs[0].quality, 0.8 * 0.9);
}

// The referent instantiation constraint: r3's global position does not help with r2 in view.
TEST_F(Figure35, MismatchedReferentsAreNotFeasible) {
  const std::vector<Observation> obs{Sensed("fiducial", "F_R(r2, local)"), Heard("r3", "F_G(r3)")};
  EXPECT_TRUE(Instantiate(space_, pos_[0], obs, "r1").empty());
  // Nor does anything with no sensing at all.
  EXPECT_TRUE(Instantiate(space_, pos_[0], {Heard("r3", "F_G(r3)")}, "r1").empty());
}

TEST_F(Figure35, SecondSolutionUsesTwoCommunicatedInstances) {
  ASSERT_EQ(space_.LeafLabel(pos_[1].leaves[1]), "CS: F_R(local, X)");
  const std::vector<Observation> obs{Heard("r2", "F_G(r2)"), Heard("r2", "F_R(local, r2)", 0.5)};
  InstantiationOptions opt;
  opt.communication_scale = 0.9;
  const auto lcs = Instantiate(space_, pos_[1], obs, "r1", opt);
  ASSERT_EQ(lcs.size(), 1u);
  EXPECT_NEAR(lcs[0].quality, 0.9 * 0.5 * 0.9, 1e-12);
}

// Branch and bound (issue 18): with a cost bound, a solution whose PoS cost plus the cost of
// the coalitions behind its communicated observations exceeds it is left out; the cheaper one,
// and one of exactly the bound, stay. Without a bound both come back.
TEST_F(Figure35, ACostBoundLeavesOutOnlyWhatCostsMore) {
  Observation cheap = Heard("r2", "F_G(r2)", 0.9);
  cheap.cost = 3.0;
  Observation dear = Heard("r3", "F_G(r3)", 0.9);
  dear.cost = 10.0;
  const std::vector<Observation> obs{Sensed("fiducial", "F_R(r2, local)"), Sensed("fiducial", "F_R(r3, local)"), cheap,
                                     dear};
  EXPECT_EQ(Instantiate(space_, pos_[0], obs, "r1").size(), 2u);
  InstantiationOptions opt;
  opt.cost_bound = pos_[0].cost + 3.0;
  const auto bounded = Instantiate(space_, pos_[0], obs, "r1", opt);
  ASSERT_EQ(bounded.size(), 1u);
  EXPECT_EQ(bounded[0].binding.at("X"), "r2");
  opt.cost_bound = pos_[0].cost + 2.0;  // below every solution, and the same observation counted once
  EXPECT_TRUE(Instantiate(space_, pos_[0], obs, "r1", opt).empty());
  opt.cost_bound = pos_[0].cost - 1.0;  // below the PoS itself
  EXPECT_TRUE(Instantiate(space_, pos_[0], {Sensed("fiducial", "F_R(r2, local)"), Heard("r2", "F_G(r2)")}, "r1", opt)
                  .empty());
}

// The solutions come in the same order when observations that can never fit a leaf are
// interleaved with the ones that do (Instantiate filters candidates before binding; the
// agents break ties between equal solutions by that order).
TEST_F(Figure35, ObservationsThatFitNoLeafDoNotChangeTheSolutionsOrOrder) {
  const std::vector<Observation> obs{Sensed("fiducial", "F_R(r2, local)"), Sensed("fiducial", "F_R(r3, local)"),
                                     Heard("r3", "F_G(r3)"), Heard("r2", "F_G(r2)")};
  std::vector<Observation> noisy{Heard("r4", "F_R(r5, r6)"), obs[0], Heard("r4", "F_G(local)"), obs[1], obs[2],
                                 Sensed("fiducial", "F_R(r4, r5)"), obs[3]};
  const auto a = Instantiate(space_, pos_[0], obs, "r1");
  const auto b = Instantiate(space_, pos_[0], noisy, "r1");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].binding, b[i].binding);
}

// Distinct variables of one rule instance stand for distinct entities: the net torque of Table
// 7.6 from two robots' positions and contacts is no solution with X = Y (one robot counted twice,
// a torque of zero whatever it does).
TEST(Instantiate, DistinctRuleVariablesBindDistinctEntities) {
  TypeRegistry types;
  for (const auto& [l, a] : std::vector<std::pair<std::string, int>>{{"F_G", 1}, {"F_B", 2}, {"F_I", 1}}) types.Add({l, a});
  RobotCapabilities robot;
  robot.id = "r1";
  robot.rules = ParseRules("F_G(X) + F_G(Y) + F_B(Z, X) + F_B(Z, Y) => F_I(Z)\n", types);
  EntityCatalog entities;
  entities.objects = {"box"};
  const SolutionSpaceBuilder builder(robot, SchemaCosts{}, entities, ReasoningOptions{});
  const SolutionSpace space = builder.BuildForMs("push-box-in-line", {ParseInstance("F_I(box)")});
  const auto pos = space.PotentialSolutions();
  ASSERT_FALSE(pos.empty());
  std::vector<Observation> obs = {Heard("r2", "F_G(r2)"), Heard("r2", "F_B(box, r2)")};
  size_t found = 0;
  for (const auto& p : pos) found += Instantiate(space, p, obs, "r1").size();
  EXPECT_EQ(found, 0u);  // r2 alone cannot be both robots
  obs.push_back(Heard("r3", "F_G(r3)"));
  obs.push_back(Heard("r3", "F_B(box, r3)"));
  found = 0;
  for (const auto& p : pos)
    for (const auto& sol : Instantiate(space, p, obs, "r1")) {
      ++found;
      std::set<std::string> entities_bound;
      for (const auto& [label, entity] : sol.binding) entities_bound.insert(entity);
      EXPECT_EQ(entities_bound.size(), sol.binding.size());
      EXPECT_EQ(sol.members, (std::set<std::string>{"r1", "r2", "r3"}));
    }
  EXPECT_EQ(found, 2u);  // X = r2, Y = r3 and the other way round
}

TEST(LeafFits, NamedEntitiesMustMatchAndNoVariableStandsForLocal) {
  EXPECT_TRUE(LeafFits(ParseInstance("F_R(X, local)"), ParseInstance("F_R(r2, local)")));
  EXPECT_FALSE(LeafFits(ParseInstance("F_R(X, local)"), ParseInstance("F_R(r2, r3)")));
  EXPECT_FALSE(LeafFits(ParseInstance("F_R(X, r3)"), ParseInstance("F_R(local, r3)")));
  EXPECT_FALSE(LeafFits(ParseInstance("F_G(X)"), ParseInstance("F_R(r2, r3)")));
  EXPECT_FALSE(LeafFits(ParseInstance("F_G(X)"), ParseInstance("F_G(Y)")));  // not actual information
  // A repeated label is a matter of binding, not of fitting.
  EXPECT_TRUE(LeafFits(ParseInstance("F_R(X, X)"), ParseInstance("F_R(r2, r3)")));
}

TEST(DistinctRequests, GeneralRequestCoversSpecificOnes) {
  DistinctRequests dr;
  EXPECT_TRUE(dr.MaySend(ParseInstance("F_G(r1)"), 0.0));
  dr.Record(ParseInstance("F_G(X)"), 0.0, 5.0);
  EXPECT_FALSE(dr.MaySend(ParseInstance("F_G(r1)"), 1.0));
  EXPECT_FALSE(dr.MaySend(ParseInstance("F_G(Y)"), 1.0));
  EXPECT_TRUE(dr.MaySend(ParseInstance("F_R(r1, local)"), 1.0));
  EXPECT_FALSE(DistinctRequests::Covers(ParseInstance("F_R(X, X)"), ParseInstance("F_R(a, b)")));
  EXPECT_TRUE(dr.MaySend(ParseInstance("F_G(r1)"), 6.0));  // expired
  EXPECT_EQ(dr.Expire(6.0), 1u);
  EXPECT_EQ(dr.live(), 0u);
}

TEST(LocalizeRequest, Footnote6) {
  const auto v = LocalizeRequest(ParseInstance("F_R(X, Y)"), "r4");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].ToString(), "F_R(local, Y)");
  EXPECT_EQ(v[1].ToString(), "F_R(X, local)");
  EXPECT_EQ(LocalizeRequest(ParseInstance("F_G(r4)"), "r4")[0].ToString(), "F_G(local)");
}

TEST(CoalitionQuality, IsTheProduct) {
  EXPECT_DOUBLE_EQ(CoalitionQuality({0.5, 0.8, 1.0}), 0.4);
  EXPECT_DOUBLE_EQ(CoalitionQuality({}), 1.0);
}

}  // namespace
}  // namespace iq
