// Statistics of the simulation study: summaries and the paired t-test.

#include <gtest/gtest.h>

#include "iq/alloc/stats.hpp"

namespace iq::alloc {
namespace {

TEST(Stats, SummaryOfASample) {
  const Summary s = Summarize({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.stddev, 1.2909944487358056, 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_EQ(s.n, 4);
}

TEST(Stats, StudentTCdfMatchesTables) {
  // Two-sided 95 % critical values: df 10 -> 2.228139, df 99 -> 1.984217; df 1 is Cauchy.
  EXPECT_NEAR(StudentTCdf(2.228139, 10), 0.975, 1e-6);
  EXPECT_NEAR(StudentTCdf(1.984217, 99), 0.975, 1e-6);
  EXPECT_NEAR(StudentTCdf(1.0, 1), 0.75, 1e-12);
  EXPECT_NEAR(StudentTCdf(-1.0, 1), 0.25, 1e-12);
  EXPECT_NEAR(StudentTCdf(0.0, 7), 0.5, 1e-12);
}

TEST(Stats, PairedTTest) {
  // d = {1, 2, 3, 4, 5, 1}: mean 8/3, sd 1.6330, t = 4.0, df 5, p = 0.0103234 (numerical integration).
  const std::vector<double> a{2, 4, 6, 8, 10, 2};
  const std::vector<double> b{1, 2, 3, 4, 5, 1};
  const TTest t = PairedTTest(a, b);
  EXPECT_NEAR(t.t, 4.0, 1e-9);
  EXPECT_EQ(t.df, 5);
  EXPECT_NEAR(t.p, 0.0103234, 1e-6);
  EXPECT_TRUE(t.significant);
  const TTest same = PairedTTest(a, a);
  EXPECT_FALSE(same.significant);
  EXPECT_DOUBLE_EQ(same.p, 1.0);
  const TTest noisy = PairedTTest({1.0, 2.0, 3.0}, {1.1, 1.8, 3.05});
  EXPECT_FALSE(noisy.significant);
}

}  // namespace
}  // namespace iq::alloc
