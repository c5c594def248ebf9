#pragma once
/// @file
/// The statistics of the simulation study (Zhang 2012, Sec. 7.3 and 7.4): sample mean and
/// standard deviation, and the paired-sample t-test of Tables 7.8 to 7.16.

#include <vector>

namespace iq::alloc {

/// Mean, sample standard deviation (n - 1) and minimum of a sample. O(n).
struct Summary {
  double mean{0.0};
  double stddev{0.0};
  double min{0.0};
  int n{0};
};
Summary Summarize(const std::vector<double>& x);

/// Outcome of a two-sided paired-sample t-test.
struct TTest {
  double t{0.0};
  int df{0};
  double p{1.0};         ///< two-sided p-value
  bool significant{false};  ///< p < alpha
};

/// Paired t-test of H0: mean(a - b) = 0, t = mean(d) / (sd(d) / sqrt(n)), df = n - 1. When every
/// difference is equal the test is degenerate: p = 1 if they are all zero, else p = 0. O(n).
TTest PairedTTest(const std::vector<double>& a, const std::vector<double>& b, double alpha = 0.05);

/// The CDF of Student's t distribution with df degrees of freedom, through the regularized
/// incomplete beta function (Lentz continued fraction, relative accuracy ~1e-12).
double StudentTCdf(double t, double df);

}  // namespace iq::alloc
