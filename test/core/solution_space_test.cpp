#include <gtest/gtest.h>

#include <set>

#include "iq/core/config.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/solution_space.hpp"

namespace iq {
namespace {

std::string Config(const std::string& rel) { return std::string(IQ_SOURCE_DIR) + "/config/" + rel; }

TypeRegistry NavTypes() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  t.Add({"F_A", 1});
  t.Add({"F_M", 0});
  return t;
}

RobotCapabilities CameraRobot(const std::string& rules) {
  RobotCapabilities r;
  r.id = "r1";
  r.sensors.push_back(SensorSpec{"camera", {ParseInstance("F_R(X, local)")}, std::nullopt});
  r.rules = ParseRules(rules, NavTypes());
  return r;
}

std::vector<std::string> Leaves(const SolutionSpace& s, const PotentialSolution& p) {
  std::vector<std::string> out;
  for (int l : p.leaves) out.push_back(s.LeafLabel(l));
  return out;
}

// Table 7.2: 11 potential solutions for F_G(local) with costs 5, 8, 8.5, ..., 12.
TEST(SolutionSpace, Table72CountsAndCosts) {
  const ReasoningExperiment e = LoadReasoningExperiment(Config("experiments/table7_2.yaml"));
  const SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  const SolutionSpace space = b.BuildForMs("goto", e.require);
  EXPECT_EQ(space.CountPotentialSolutions(), 11u);
  const auto pos = space.PotentialSolutions();
  std::vector<double> costs;
  for (const auto& p : pos) costs.push_back(p.cost);
  EXPECT_EQ(costs, (std::vector<double>{5, 8, 8.5, 9, 9.5, 10.5, 11, 11.5, 11.5, 12, 12}));
  EXPECT_EQ(Leaves(space, pos[0]), (std::vector<std::string>{"EPS(gps): F_G(local)"}));
  EXPECT_EQ(Leaves(space, pos[1]),
            (std::vector<std::string>{"CS: F_G(X)", "EPS(fiducial): F_R(X, local)"}));
  EXPECT_EQ(Leaves(space, pos[2]), (std::vector<std::string>{"CS: F_G(X)", "CS: F_R(local, X)"}));
  // Solutions 3 and 5 of the table use the same leaves: one distinct potential solution.
  EXPECT_EQ(pos[2].leaf_key, pos[4].leaf_key);
  // Distinct: the same set of information instances (Sec. 7.1.1), whatever the sources.
  EXPECT_EQ(CountDistinct(space), 5u);
  EXPECT_EQ(pos[1].leaf_key, pos[3].leaf_key);  // EPS or CS F_R(X, local)
}

// Fig. 3.3: a robot with only a camera obtains F_G(local) either from a teammate's F_G(X) and
// its camera's F_R(X, local) converted by F_R(Y, X) => F_R(X, Y), or from two CSs.
TEST(SolutionSpace, Figure33TwoCheapestSolutions) {
  const auto robot = CameraRobot("F_G(X) + F_R(Y, X) => F_G(Y)\nF_R(Y, X) => F_R(X, Y)\n");
  const SolutionSpaceBuilder b(robot, SchemaCosts{}, EntityCatalog{});
  const SolutionSpace space = b.BuildForMs("goto", {ParseInstance("F_G(local)")});
  const auto pos = space.PotentialSolutions();
  ASSERT_GE(pos.size(), 2u);
  EXPECT_EQ(Leaves(space, pos[0]),
            (std::vector<std::string>{"CS: F_G(X)", "EPS(camera): F_R(X, local)"}));
  EXPECT_DOUBLE_EQ(pos[0].cost, 4 + 0.5 + 2 + 0.5 + 1);
  EXPECT_EQ(Leaves(space, pos[1]), (std::vector<std::string>{"CS: F_G(X)", "CS: F_R(local, X)"}));
  EXPECT_NE(space.ToDot().find("digraph"), std::string::npos);
  EXPECT_NE(space.ToTree().find("tOR"), std::string::npos);
}

TEST(SolutionSpace, ExternalCommunicationForbidsRequestingOwnInformation) {
  const auto robot = CameraRobot("F_G(X) + F_R(Y, X) => F_G(Y)\n");
  const SolutionSpaceBuilder b(robot, SchemaCosts{}, EntityCatalog{});
  const SolutionSpace space = b.BuildForMs("goto", {ParseInstance("F_G(local)")});
  int cs = 0;
  for (const auto& n : space.nodes()) {
    if (n.kind != SchemaKind::kCs) continue;
    ++cs;
    EXPECT_FALSE(n.output == ParseInstance("F_G(local)"));
  }
  EXPECT_GT(cs, 0);  // F_G(X) and F_R(local, X) are still requested
}

TEST(SolutionSpace, LocalnessLeavesOnlyCsForOthersInformation) {
  const auto robot = CameraRobot("F_G(X) + F_R(Y, X) => F_G(Y)\nF_R(Y, X) => F_R(X, Y)\n");
  const SolutionSpaceBuilder b(robot, SchemaCosts{}, EntityCatalog{});
  const SolutionSpace space = b.BuildForMs("m", {ParseInstance("F_G(X)")});
  ASSERT_EQ(space.needs().size(), 1u);
  ASSERT_EQ(space.needs()[0].options.size(), 1u);
  EXPECT_EQ(space.nodes()[space.needs()[0].options[0]].kind, SchemaKind::kCs);
  // An object's information may be reasoned about locally (the LR exception).
  const SolutionSpace goal = b.BuildForMs("m", {ParseInstance("F_G(goal)")});
  EXPECT_GT(goal.needs()[0].options.size(), 1u);
}

TEST(SolutionSpace, GeneralityImpositionKeepsSpacesFinite) {
  // With every rule of Table 3.1, under each reading, Algorithm 1 terminates.
  const auto robot = CameraRobot(
      "F_G(X) + F_R(Y, X) => F_G(Y)\nF_R(Y, X) => F_R(X, Y)\nF_R(X, Z) + F_R(Y, Z) => F_R(X, Y)\n"
      "F_G(X) + F_G(Y) => F_R(Y, X)\n");
  for (auto gi : {GiReading::kPositional, GiReading::kInstantiatedCount})
    for (auto target : {GiTarget::kOutput, GiTarget::kInputs}) {
      ReasoningOptions opt;
      opt.gi = gi;
      opt.gi_target = target;
      const SolutionSpaceBuilder b(robot, SchemaCosts{}, EntityCatalog{}, opt);
      const auto space = b.BuildForMs("m", {ParseInstance("F_R(goal, local)")});
      EXPECT_GT(space.CountPotentialSolutions(), 0u);
      EXPECT_LT(space.nodes().size(), 100000u);
    }
}

TEST(SolutionSpace, PotentialSolutionsAreOrderedAndCountMatches) {
  const ReasoningExperiment e =
      LoadReasoningExperiment(Config("experiments/table7_5_goto_relative_ms.yaml"));
  const SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  const SolutionSpace space = b.BuildForMs("m", e.require);
  const auto pos = space.PotentialSolutions();
  EXPECT_EQ(pos.size(), space.CountPotentialSolutions());
  for (size_t i = 1; i < pos.size(); ++i) EXPECT_LE(pos[i - 1].cost, pos[i].cost);
  EXPECT_EQ(space.PotentialSolutions(3).size(), 3u);
}

// The rows of Table 7.5. Under the default reading of the GI constraint every number of the
// table comes out: 18/10/7, 31/15/15, 36/20/9, 961/185/30. The literal reading, which gives Table
// 7.2, gives larger spaces; both are pinned (docs/solution_counts.md).
struct Row {
  const char* file;
  uint64_t potential, distinct, independent;
  bool literal_reading;  // GI compares the converted instances of the same RPS only
};
class Table75 : public ::testing::TestWithParam<Row> {};

TEST_P(Table75, PinnedCounts) {
  const Row row = GetParam();
  ReasoningExperiment e = LoadReasoningExperiment(Config(row.file));
  if (row.literal_reading) {
    e.options.gi_scope = GiScope::kSameRps;
    e.options.gi_target = GiTarget::kInputs;
  }
  Iis required = e.require;
  if (e.use_min_iis) {
    Iis prefer;
    for (const auto& s : e.robot.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
    required = KernelIis(ApproximateMinIis(*e.ms_class, e.robot.rules), e.robot.rules, prefer);
  }
  const SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  const SearchCounts c = CountSearch(b, "m", required);
  EXPECT_EQ(c.potential, row.potential);
  EXPECT_EQ(c.distinct, row.distinct);
  EXPECT_EQ(c.searched_with_independence, row.independent);
  // Independence never searches more than the joint distinct space.
  EXPECT_LE(c.searched_with_independence, c.distinct);
}

INSTANTIATE_TEST_SUITE_P(
    Rows, Table75,
    ::testing::Values(Row{"experiments/table7_5_goto_relative_ms.yaml", 18, 10, 7, false},
                      Row{"experiments/table7_5_goto_relative_miniis.yaml", 31, 15, 15, false},
                      Row{"experiments/table7_5_push_box_ms.yaml", 36, 20, 9, false},
                      Row{"experiments/table7_5_push_box_miniis.yaml", 961, 185, 30, false},
                      Row{"experiments/table7_5_goto_relative_ms.yaml", 38, 14, 9, true},
                      Row{"experiments/table7_5_goto_relative_miniis.yaml", 73, 14, 14, true},
                      Row{"experiments/table7_5_push_box_ms.yaml", 76, 28, 11, true},
                      Row{"experiments/table7_5_push_box_miniis.yaml", 5329, 156, 28, true}));

TEST(CanonicalLeafKey, IgnoresVariableNames) {
  const std::vector<std::string> pre{"CS:", "CS:"};
  EXPECT_EQ(CanonicalLeafKey({ParseInstance("F_R(local, Y)"), ParseInstance("F_R(X, Y)")}, pre),
            CanonicalLeafKey({ParseInstance("F_R(X, V)"), ParseInstance("F_R(local, V)")}, pre));
  EXPECT_NE(CanonicalLeafKey({ParseInstance("F_R(local, Y)"), ParseInstance("F_R(X, Y)")}, pre),
            CanonicalLeafKey({ParseInstance("F_R(local, Y)"), ParseInstance("F_R(Y, X)")}, pre));
  // Symmetric ties are resolved by trying the renamings.
  EXPECT_EQ(CanonicalLeafKey({ParseInstance("F_R(X, Y)"), ParseInstance("F_R(Y, Z)")}, pre),
            CanonicalLeafKey({ParseInstance("F_R(B, C)"), ParseInstance("F_R(A, B)")}, pre));
}

}  // namespace
}  // namespace iq
