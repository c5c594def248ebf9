// The instance file format: valid files load, malformed ones are rejected with the file name,
// the JSON path (or line) and the problem.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "iq/alloc/generators.hpp"
#include "iq/alloc/instance_io.hpp"

namespace iq::alloc {
namespace {

using ::testing::HasSubstr;

const char* kValid = R"({
  "robots": [{"id": "r0", "capabilities": [0.0, 3.5, 0.0]},
             {"id": "r1", "capabilities": [1.0, 0.0, 2.0]}],
  "tasks": [{"id": "t0", "requires": [1.0, 2.0, 0.0], "reward": 150.0},
            {"id": "t1", "requires": [0.0, 1.0, 1.0], "reward": 120.0}],
  "capability_costs": [0.2, 0.7, 0.1],
  "max_coalition_size": 3,
  "coordination_cost_per_robot": 4.0,
  "coordination_costs": [{"task": "t0", "robots": ["r0", "r1"], "cost": 1.5}],
  "dependencies": [{"task": "t0", "tasks": ["t1"], "reward": 300.0}]
})";

std::string ErrorOf(const std::string& text) {
  try {
    ParseProblem(text, "inst.json");
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "no error";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? s : s.replace(pos, from.size(), to);
}

TEST(InstanceIo, LoadsTheIssueExample) {
  const Problem pb = ParseProblem(kValid, "inst.json");
  ASSERT_EQ(pb.num_robots(), 2);
  ASSERT_EQ(pb.num_tasks(), 2);
  EXPECT_EQ(pb.max_coalition_size, 3);
  EXPECT_DOUBLE_EQ(pb.tasks[0].requirements[1], 2.0);
  ASSERT_EQ(pb.dependencies.size(), 1u);
  EXPECT_EQ(pb.dependencies[0].task, 0);
  EXPECT_EQ(pb.dependencies[0].tasks, std::vector<int>{1});
  // Cost(c, t): the named pair, else 4 per robot.
  EXPECT_DOUBLE_EQ(pb.CoordinationCost(0b11, 2, 0), 1.5);
  EXPECT_DOUBLE_EQ(pb.CoordinationCost(0b11, 2, 1), 8.0);
  EXPECT_DOUBLE_EQ(pb.CoordinationCost(0b01, 1, 0), 4.0);
}

TEST(InstanceIo, DefaultsAndOptionalFields) {
  const Problem pb = ParseProblem(R"({"robots": [{"id": "a", "capabilities": [1]}],
     "tasks": [{"id": "t", "requires": [1], "reward": 10}], "capability_costs": [0.5],
     "max_coalition_size": 1})", "x.json");
  EXPECT_DOUBLE_EQ(pb.coordination_cost_per_robot, 4.0);
  EXPECT_TRUE(pb.dependencies.empty());
  EXPECT_TRUE(pb.coordination_costs.empty());
}

TEST(InstanceIo, RoundTripThroughJson) {
  std::mt19937_64 rng(7);
  RandomInstanceSpec spec;
  spec.robots = 5;
  spec.tasks = 4;
  spec.dependencies = true;
  spec.random_cost = true;
  const Problem a = GenerateRandomInstance(spec, rng);
  const Problem b = ParseProblem(ProblemToJson(a).dump(), "roundtrip");
  ASSERT_EQ(a.num_robots(), b.num_robots());
  for (int i = 0; i < a.num_robots(); ++i) EXPECT_EQ(a.robots[i].capabilities, b.robots[i].capabilities);
  for (int l = 0; l < a.num_tasks(); ++l) {
    EXPECT_EQ(a.tasks[l].requirements, b.tasks[l].requirements);
    EXPECT_EQ(a.tasks[l].reward, b.tasks[l].reward);
  }
  ASSERT_EQ(a.dependencies.size(), b.dependencies.size());
  for (std::size_t d = 0; d < a.dependencies.size(); ++d) {
    EXPECT_EQ(a.dependencies[d].tasks, b.dependencies[d].tasks);
  }
  EXPECT_EQ(a.CoordinationCost(0b10110, 3, 2), b.CoordinationCost(0b10110, 3, 2));
}

struct BadCase {
  const char* name;
  std::string from, to;
  std::string expect_path, expect_problem;
};

TEST(InstanceIo, RejectsMalformedInstancesSayingWhereAndWhat) {
  const BadCase cases[] = {
      {"missing reward", R"(, "reward": 150.0)", "", "/tasks/0", "missing field \"reward\""},
      {"missing robots", R"("robots")", R"("robotz")", "/robotz", "unknown field"},
      {"short vector", "[1.0, 2.0, 0.0]", "[1.0, 2.0]", "/tasks/0/requires", "has 2 entries"},
      {"long capabilities", "[0.0, 3.5, 0.0]", "[0.0, 3.5, 0.0, 1.0]", "/robots/0/capabilities", "has 4 entries"},
      {"negative capability", "[0.0, 3.5, 0.0]", "[0.0, -3.5, 0.0]", "/robots/0/capabilities/1", "negative capability"},
      {"negative W", "[0.2, 0.7, 0.1]", "[0.2, -0.7, 0.1]", "/capability_costs/1", "negative capability cost"},
      {"negative Cost", R"("cost": 1.5)", R"("cost": -1.5)", "/coordination_costs/0/cost", "negative coordination cost"},
      {"negative per-robot cost", R"("coordination_cost_per_robot": 4.0)", R"("coordination_cost_per_robot": -4.0)",
       "/coordination_cost_per_robot", "negative"},
      {"k zero", R"("max_coalition_size": 3)", R"("max_coalition_size": 0)", "/max_coalition_size", "at least 1"},
      {"k not integer", R"("max_coalition_size": 3)", R"("max_coalition_size": 2.5)", "/max_coalition_size", "integer"},
      {"unknown robot", R"(["r0", "r1"])", R"(["r0", "r9"])", "/coordination_costs/0/robots/1", "unknown robot id 'r9'"},
      {"unknown task in dependency", R"("tasks": ["t1"])", R"("tasks": ["t7"])", "/dependencies/0/tasks/0", "unknown task id 't7'"},
      {"unknown dependent task", R"({"task": "t0", "tasks")", R"({"task": "tx", "tasks")", "/dependencies/0/task", "unknown task id 'tx'"},
      {"self dependency", R"("tasks": ["t1"])", R"("tasks": ["t0"])", "/dependencies/0/tasks/0", "depends on itself"},
      {"empty dependency", R"("tasks": ["t1"])", R"("tasks": [])", "/dependencies/0/tasks", "at least one task"},
      {"string capability", "[0.0, 3.5, 0.0]", R"([0.0, "x", 0.0])", "/robots/0/capabilities/1", "expected a number"},
      {"duplicate robot id", R"({"id": "r1", "capabilities")", R"({"id": "r0", "capabilities")", "/robots/1/id", "duplicate robot id"},
      {"zero reward", R"("reward": 120.0)", R"("reward": 0.0)", "/tasks/1/reward", "positive"},
      {"misspelt field", R"("coordination_costs")", R"("coordination_cost")", "/coordination_cost", "unknown field"},
  };
  for (const BadCase& c : cases) {
    const std::string err = ErrorOf(Replace(kValid, c.from, c.to));
    EXPECT_THAT(err, HasSubstr("inst.json: ")) << c.name;
    EXPECT_THAT(err, HasSubstr(c.expect_path + ":")) << c.name << ": " << err;
    EXPECT_THAT(err, HasSubstr(c.expect_problem)) << c.name << ": " << err;
  }
}

TEST(InstanceIo, SyntaxErrorsGiveLineAndColumn) {
  const std::string err = ErrorOf("{\n  \"robots\": [\n    {\"id\": \"r0\",, }\n  ]\n}");
  EXPECT_THAT(err, HasSubstr("inst.json: line 3, column"));
  EXPECT_THAT(err, HasSubstr("syntax error"));
}

TEST(InstanceIo, SharedPrecedenceRewardIsEnforced) {
  std::string text = Replace(kValid, R"("dependencies": [{"task": "t0", "tasks": ["t1"], "reward": 300.0}])",
                             R"("dependencies": [{"task": "t1", "tasks": ["t0"], "reward": 300.0},
                                                 {"task": "t1", "tasks": ["t0"], "reward": 310.0}])");
  EXPECT_THAT(ErrorOf(text), HasSubstr("/dependencies/1/reward: task 't1' has Gamma^p dependencies with different rewards"));
}

TEST(InstanceIo, MissingFileIsReported) {
  try {
    LoadProblem("/nonexistent/instance.json");
    FAIL() << "no error";
  } catch (const InstanceError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/instance.json: cannot open"));
  }
}

TEST(InstanceIo, ShippedExamplesLoad) {
  for (const char* f : {"motivating_example.json", "dependencies_example.json"}) {
    EXPECT_NO_THROW(LoadProblem(std::string(IQ_ALLOC_CONFIG_DIR) + "/" + f)) << f;
  }
}

}  // namespace
}  // namespace iq::alloc
