#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "iq/core/config.hpp"

namespace iq {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

void ExpectConfigError(const std::string& text, const std::string& where, const std::string& what) {
  const auto path = Write("exp.yaml", text);
  try {
    LoadReasoningExperiment(path);
    FAIL() << "accepted:\n" << text;
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":" + where), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

const char* kHead = "types: {F_G: 1, F_R: 2}\n";

TEST(Config, RejectsBadFilesWithFileLineAndProblem) {
  ExpectConfigError(std::string(kHead) + "robot: {id: r}\nrequire: [\"F_G(local)\"]\nbogus: 1\n",
                    "4", "unknown key 'bogus'");
  ExpectConfigError(std::string(kHead) + "robot:\n  id: r\n  sensors:\n    - {name: gps, yields: [\"F_Q(local)\"]}\nrequire: [\"F_G(local)\"]\n",
                    "5", "unknown information type 'F_Q'");
  ExpectConfigError(std::string(kHead) + "robot:\n  id: r\n  rules:\n    - \"F_G(X) => F_G(X) iOR F_R(X, Y)\"\nrequire: [\"F_G(local)\"]\n",
                    "5", "iOR is not allowed");
  ExpectConfigError(std::string(kHead) + "robot: {id: r}\n", "", "give 'require'");
  ExpectConfigError(std::string(kHead) + "robot: {id: r\n", "", "YAML syntax error");
  ExpectConfigError(std::string(kHead) + "costs: {cs: -1}\nrobot: {id: r}\nrequire: [\"F_G(local)\"]\n",
                    "2", "key 'costs.cs': must be >= 0 (got '-1')");
}

TEST(Config, LoadsCostsAndDefaults) {
  const auto path = Write("ok.yaml", std::string(kHead) +
                                         "costs: {ms: 3}\nrobot:\n  id: r7\n  a_priori: [\"F_G(goal)\"]\n"
                                         "require: [\"F_G(local)\"]\n");
  const auto e = LoadReasoningExperiment(path);
  EXPECT_EQ(e.robot.id, "r7");
  EXPECT_DOUBLE_EQ(e.costs.ms, 3.0);
  EXPECT_DOUBLE_EQ(e.costs.rps, 0.5);
  EXPECT_DOUBLE_EQ(e.costs.es_eps, 1.0);
  EXPECT_DOUBLE_EQ(e.costs.cs, 2.0);
  EXPECT_EQ(e.robot.a_priori.size(), 1u);
}

}  // namespace
}  // namespace iq
