// The command-line tools end to end: iq_alloc on instance files, alloc_bench on a tiny run.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

using ::testing::HasSubstr;

struct Output {
  int code{-1};
  std::string out;  // stdout and stderr together
};

Output RunCommand(const std::string& command) {
  Output o;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return o;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

std::string Example(const char* name) { return std::string(IQ_ALLOC_CONFIG_DIR) + "/" + name; }

std::filesystem::path TempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("iq_alloc_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(Cli, IqAllocHelp) {
  const Output o = RunCommand(std::string(IQ_ALLOC_CLI) + " --help");
  EXPECT_EQ(o.code, 0);
  EXPECT_THAT(o.out, HasSubstr("--method"));
}

TEST(Cli, IqAllocJsonOnTheMotivatingExample) {
  for (const char* m : {"au", "mu", "rc", "rca", "opt"}) {
    const Output o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method " + m + " --instance " +
                         Example("motivating_example.json") + " --json");
    ASSERT_EQ(o.code, 0) << o.out;
    const nlohmann::json j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["method"], m);
    const double expected = (std::string(m) == "au" || std::string(m) == "mu") ? 98.0 : 291.0;
    EXPECT_DOUBLE_EQ(j["total_utility"].get<double>(), expected) << m;
    double sum = 0.0;
    for (const auto& a : j["assignments"]) {
      EXPECT_TRUE(a["task"].is_string());
      EXPECT_TRUE(a["robots"].is_array());
      sum += a["utility"].get<double>();
    }
    EXPECT_DOUBLE_EQ(sum, expected);
    EXPECT_TRUE(j["seconds"].is_number());
    if (std::string(m) == "opt") {
      EXPECT_TRUE(j["proven_optimal"].get<bool>());
      EXPECT_DOUBLE_EQ(j["bound"].get<double>(), 291.0);
    } else {
      EXPECT_FALSE(j.contains("proven_optimal"));
    }
  }
}

TEST(Cli, IqAllocTdUsesTheDependencies) {
  const std::string base = std::string(IQ_ALLOC_CLI) + " --method opt --json --instance " + Example("dependencies_example.json");
  const nlohmann::json plain = nlohmann::json::parse(RunCommand(base).out);
  const nlohmann::json td = nlohmann::json::parse(RunCommand(base + " --td").out);
  EXPECT_GT(td["total_utility"].get<double>(), plain["total_utility"].get<double>());
}

TEST(Cli, IqAllocRejectsBadInputWithExitCode2) {
  const auto dir = TempDir("bad");
  const std::string file = (dir / "bad.json").string();
  std::ofstream(file) << R"({"robots": [{"id": "r0", "capabilities": [1, -2]}], "tasks": [],
                            "capability_costs": [0, 0], "max_coalition_size": 2})";
  Output o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method au --instance " + file);
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.out, HasSubstr(file + ": /robots/0/capabilities/1: negative capability"));
  o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method xx --instance " + file);
  EXPECT_EQ(o.code, 2);
  o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method au --instance " + (dir / "missing.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.out, HasSubstr("cannot open"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, IqAllocFleetTakesMoreThan64Robots) {
  const auto dir = TempDir("fleet");
  const std::string file = (dir / "wide.json").string();
  {
    std::ofstream f(file);
    f << R"({"robots": [)";
    for (int i = 0; i < 70; ++i) f << (i ? "," : "") << R"({"id": "r)" << i << R"(", "capabilities": [)" << (i % 3) << "]}";
    f << R"(], "tasks": [{"id": "a", "requires": [2], "reward": 50}, {"id": "b", "requires": [1], "reward": 40}],
          "capability_costs": [1], "max_coalition_size": 2})";
  }
  Output o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method rca --instance " + file);
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.out, HasSubstr("70 robots"));
  EXPECT_THAT(o.out, HasSubstr("FleetSpace"));
  o = RunCommand(std::string(IQ_ALLOC_CLI) + " --method rca --fleet --json --instance " + file);
  ASSERT_EQ(o.code, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["assignments"].size(), 2u);
  EXPECT_EQ(j["assignments"][0]["robots"].size(), 1u);  // r2 (capability 2) does a alone
  EXPECT_EQ(RunCommand(std::string(IQ_ALLOC_CLI) + " --method rc --fleet --instance " + file).code, 2);
  std::filesystem::remove_all(dir);
}

TEST(Cli, AllocBenchScaleStopsOnAnInstanceTooLargeToHold) {
  const Output o = RunCommand(std::string(IQ_ALLOC_BENCH) + " --experiment scale --robots 20,2000000000 --out " +
                              TempDir("huge").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.out, HasSubstr("2000000000 robots"));
  EXPECT_THAT(o.out, HasSubstr("needs an estimated"));
  EXPECT_THAT(o.out, HasSubstr("GiB, more than the memory budget"));
  // 5000 robots is a small instance but C(5000, 3) coalitions are not.
  const Output c = RunCommand(std::string(IQ_ALLOC_BENCH) + " --experiment scale --robots 5000 --out " +
                              TempDir("huge").string());
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.out, HasSubstr("coalition tables of"));
}

TEST(Cli, AllocBenchTinyScaleRun) {
  const auto dir = TempDir("scale");
  const Output o = RunCommand(std::string(IQ_ALLOC_BENCH) + " --experiment scale --robots 6,66 --tasks 4 --runs 2 "
                              "--time-limit 5 --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "scale.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "scale.csv"));
  EXPECT_THAT(o.out, HasSubstr("| 6 | 41 |"));  // 6 + 15 + 20 coalitions
  EXPECT_THAT(o.out, HasSubstr("yes (2 of 2)"));
  EXPECT_THAT(o.out, ::testing::Not(HasSubstr("NO")));
  EXPECT_THAT(o.out, HasSubstr("not run: more than 64 robots"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, AllocBenchTinyRunWritesCsvPlotAndReport) {
  const auto dir = TempDir("bench");
  for (const char* e : {"7.19", "7.24"}) {
    const Output o = RunCommand(std::string(IQ_ALLOC_BENCH) + " --experiment " + e + " --runs 2 --seed 3 --points 2 --out " + dir.string());
    ASSERT_EQ(o.code, 0) << o.out;
    const std::string stem = std::string("fig") + e;
    EXPECT_TRUE(std::filesystem::exists(dir / (stem + ".csv"))) << e;
    EXPECT_TRUE(std::filesystem::exists(dir / (stem + ".png"))) << e;
    EXPECT_TRUE(std::filesystem::exists(dir / (stem + ".md"))) << e;
    std::ifstream csv(dir / (stem + ".csv"));
    std::string header, line;
    std::getline(csv, header);
    EXPECT_THAT(header, HasSubstr("mean"));
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 2 * 4) << "2 points x 4 methods";
  }
  EXPECT_EQ(RunCommand(std::string(IQ_ALLOC_BENCH) + " --experiment nope").code, 2);
  EXPECT_EQ(RunCommand(std::string(IQ_ALLOC_BENCH) + " --help").code, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
