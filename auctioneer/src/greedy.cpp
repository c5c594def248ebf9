#include "iq/alloc/greedy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace iq::alloc {

namespace {

/// sum over the odd-size subsets minus sum over the even-size ones (the inclusion-exclusion of
/// one coalition), with independent accumulators so that the additions can overlap.
template <typename T, typename Acc>
inline Acc AlternatingSum(const T* values, const int* p, const int* split, const int* end) {
  Acc odd0 = 0, odd1 = 0, even0 = 0, even1 = 0;
  for (; p + 1 < split; p += 2) {
    odd0 += values[p[0]];
    odd1 += values[p[1]];
  }
  if (p < split) odd0 += values[*p++];
  for (; p + 1 < end; p += 2) {
    even0 += values[p[0]];
    even1 += values[p[1]];
  }
  if (p < end) even0 += values[*p];
  return (odd0 + odd1) - (even0 + even1);
}

}  // namespace

std::string MethodName(Method method) {
  switch (method) {
    case Method::kAverageUtility: return "au";
    case Method::kMaxUtility: return "mu";
    case Method::kResourceCentric: return "rc";
    case Method::kResourceCentricOracle: return "rc-oracle";
    case Method::kResourceCentricApprox: return "rca";
  }
  return "?";
}

std::optional<Method> ParseMethod(const std::string& name) {
  for (const Method m : {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentric,
                         Method::kResourceCentricOracle, Method::kResourceCentricApprox}) {
    if (MethodName(m) == name) return m;
  }
  return std::nullopt;
}

GreedySolver::GreedySolver(const AssignmentSpace& space) : space_(&space) {}

void GreedySolver::EnsureScratch() {
  if (scratch_ready_) return;
  const std::size_t nc = static_cast<std::size_t>(space_->coalitions().size());
  space_->coalitions().BuildSubsets();
  count_all_.assign(nc, 0);
  sum_all_.assign(nc, 0.0);
  count_task_.assign(nc, 0);
  sum_task_.assign(nc, 0.0);
  coalition_w_.assign(nc, 0.0);
  coalition_q_.assign(nc, 0.0);
  coalition_n_.assign(nc, 0);
  scratch_ready_ = true;
}

void GreedySolver::RhoExact(const std::vector<int>& remaining, std::vector<double>& rho) {
  EnsureScratch();
  const CoalitionTable& ct = space_->coalitions();
  const std::size_t nc = static_cast<std::size_t>(ct.size());
  const std::size_t n = remaining.size();
  rho.resize(n);
  w_.resize(n);
  coal_.resize(n);
  util_.resize(n);
  // The remaining assignments as two flat arrays, and the coalitions present with their number of
  // remaining assignments.
  coalitions_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    coal_[i] = a.coalition;
    util_[i] = a.utility;
    if (coalition_n_[a.coalition]++ == 0) coalitions_.push_back(a.coalition);
  }
  // All-task conflict count of each coalition, sum_S sign N[S], with N[S] built from the
  // per-coalition counts (O(|C_lambda| 2^k), fewer coalitions than assignments).
  for (const int c : coalitions_) {
    const int count = coalition_n_[c];
    for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) count_all_[*p] += count;
  }
  for (const int c : coalitions_) {
    const long q = AlternatingSum<int, long>(count_all_.data(), ct.subsets_begin(c), ct.subsets_split(c),
                                             ct.subsets_end(c));
    coalition_q_[c] = static_cast<double>(q);
  }
  // One pass per task (the assignments of a task are contiguous), with the scratch arrays
  // N_t[S] and F_t[S] of that task:
  //   0: N_t[S] from the task's assignments;
  //   A: |M_jl(lambda)| = N_t + (all-task term) - (per-task term), w = U / |M_jl(lambda)|,
  //      scattered into F_t[S] and summed per coalition;
  //   B: rho = U - F_t + (per-task term of F), the all-task term of F still to subtract;
  // then both scratch arrays are reset, entry by entry when the task has few assignments, by a
  // memset when that is cheaper.
  std::size_t begin = 0;
  int* const nt = count_task_.data();
  double* const ft = sum_task_.data();
  while (begin < n) {
    const int task = (*space_)[remaining[begin]].task;
    std::size_t end = begin;
    long touched = 0;
    while (end < n && (*space_)[remaining[end]].task == task) {
      const int c = coal_[end];
      const int* const e = ct.subsets_end(c);
      const int* p = ct.subsets_begin(c);
      touched += e - p;
      for (; p != e; ++p) ++nt[*p];
      ++end;
    }
    const double n_task = static_cast<double>(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      const int c = coal_[i];
      const long own = AlternatingSum<int, long>(nt, ct.subsets_begin(c), ct.subsets_split(c), ct.subsets_end(c));
      w_[i] = util_[i] / (n_task + coalition_q_[c] - static_cast<double>(own));
    }
    double term = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const int c = coal_[i];
      const double w = w_[i];
      term += w;
      coalition_w_[c] += w;
      for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) ft[*p] += w;
    }
    for (std::size_t i = begin; i < end; ++i) {
      const int c = coal_[i];
      const double own = AlternatingSum<double, double>(ft, ct.subsets_begin(c), ct.subsets_split(c), ct.subsets_end(c));
      rho[i] = util_[i] - term + own;
    }
    if (static_cast<std::size_t>(touched) * 4 > nc) {
      std::fill(count_task_.begin(), count_task_.end(), 0);
      std::fill(sum_task_.begin(), sum_task_.end(), 0.0);
    } else {
      for (std::size_t i = begin; i < end; ++i) {
        const int c = coal_[i];
        for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) {
          nt[*p] = 0;
          ft[*p] = 0.0;
        }
      }
    }
    begin = end;
  }
  // F[S] from the coalition totals, then the all-task term of each coalition, subtracted.
  for (const int c : coalitions_) {
    const double w = coalition_w_[c];
    for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) sum_all_[*p] += w;
  }
  for (const int c : coalitions_) {
    coalition_q_[c] = AlternatingSum<double, double>(sum_all_.data(), ct.subsets_begin(c), ct.subsets_split(c),
                                                     ct.subsets_end(c));
  }
  for (std::size_t i = 0; i < n; ++i) rho[i] -= coalition_q_[coal_[i]];
  long touched = 0;
  for (const int c : coalitions_) {
    coalition_n_[c] = 0;
    coalition_w_[c] = 0.0;
    touched += ct.num_subsets(c);
  }
  if (static_cast<std::size_t>(touched) * 4 > nc) {
    std::fill(count_all_.begin(), count_all_.end(), 0);
    std::fill(sum_all_.begin(), sum_all_.end(), 0.0);
  } else {
    for (const int c : coalitions_) {
      for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) {
        count_all_[*p] = 0;
        sum_all_[*p] = 0.0;
      }
    }
  }
}

void GreedySolver::RhoOracle(const std::vector<int>& remaining, std::vector<double>& rho) const {
  // Alg. 8 without stored edges (footnote 8): conflicts are tested pairwise, O(|M|^2).
  const std::size_t n = remaining.size();
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    long count = 0;
    for (std::size_t j = 0; j < n; ++j) count += Conflicts(a, (*space_)[remaining[j]]) ? 1 : 0;
    w[i] = a.utility / static_cast<double>(count);
  }
  rho.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    double loss = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (Conflicts(a, (*space_)[remaining[j]])) loss += w[j];
    }
    rho[i] = a.utility - loss;
  }
}

void GreedySolver::RhoApprox(const std::vector<int>& remaining, std::vector<double>& rho) {
  // Eq. 5.23/5.24. theta_il = |M_il| / |M_l|; E(r_i) = mean over m_jl in M_i of theta_il U(m_jl)
  //                                               = sum_l theta_il SU_il / sum_l |M_il|,
  // with SU_il the sum of U over M_il. One pass for the counts, one for rho-hat: O(|M| k).
  const Problem& pb = space_->problem();
  const int nr = pb.num_robots();
  const int nt = pb.num_tasks();
  std::vector<int> n_task(nt, 0);
  std::vector<int> n_rt(static_cast<std::size_t>(nr) * nt, 0);
  std::vector<double> su_rt(static_cast<std::size_t>(nr) * nt, 0.0);
  const CoalitionTable& ct = space_->coalitions();
  for (const int m : remaining) {
    const Assignment& a = (*space_)[m];
    ++n_task[a.task];
    for (const int* r = ct.members_begin(a.coalition); r != ct.members_end(a.coalition); ++r) {
      const std::size_t idx = static_cast<std::size_t>(*r) * nt + a.task;
      ++n_rt[idx];
      su_rt[idx] += a.utility;
    }
  }
  std::vector<double> expected(nr, 0.0);
  for (int i = 0; i < nr; ++i) {
    double num = 0.0;
    long den = 0;
    for (int l = 0; l < nt; ++l) {
      const std::size_t idx = static_cast<std::size_t>(i) * nt + l;
      if (n_rt[idx] == 0) continue;
      num += static_cast<double>(n_rt[idx]) / n_task[l] * su_rt[idx];
      den += n_rt[idx];
    }
    expected[i] = den > 0 ? num / static_cast<double>(den) : 0.0;
  }
  rho.resize(remaining.size());
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    double loss = 0.0;
    for (const int* r = ct.members_begin(a.coalition); r != ct.members_end(a.coalition); ++r) {
      loss += expected[*r];
    }
    rho[i] = a.utility - loss;
  }
}

std::vector<double> GreedySolver::Score(Method method, const std::vector<int>& remaining) {
  std::vector<double> scores(remaining.size());
  switch (method) {
    case Method::kAverageUtility:
      for (std::size_t i = 0; i < remaining.size(); ++i) {
        const Assignment& a = (*space_)[remaining[i]];
        scores[i] = a.utility / a.size;
      }
      break;
    case Method::kMaxUtility:
      for (std::size_t i = 0; i < remaining.size(); ++i) scores[i] = (*space_)[remaining[i]].utility;
      break;
    case Method::kResourceCentric: RhoExact(remaining, scores); break;
    case Method::kResourceCentricOracle: RhoOracle(remaining, scores); break;
    case Method::kResourceCentricApprox: RhoApprox(remaining, scores); break;
  }
  return scores;
}

GreedyResult GreedySolver::Run(Method method, const std::function<void(const GreedyStep&)>& on_step) {
  std::vector<int> all(static_cast<std::size_t>(space_->size()));
  std::iota(all.begin(), all.end(), 0);
  return Run(method, all, on_step);
}

GreedyResult GreedySolver::Run(Method method, const std::vector<int>& candidates,
                               const std::function<void(const GreedyStep&)>& on_step) {
  GreedyResult result;
  std::vector<int> remaining = candidates;
  std::vector<double> scores;
  // Static scores (AverageUtility, MaxUtility) are computed once.
  const bool static_scores = method == Method::kAverageUtility || method == Method::kMaxUtility;
  if (static_scores) scores = Score(method, remaining);

  while (!remaining.empty()) {
    if (method == Method::kResourceCentric) {
      RhoExact(remaining, scores);
    } else if (method == Method::kResourceCentricOracle) {
      RhoOracle(remaining, scores);
    } else if (method == Method::kResourceCentricApprox) {
      RhoApprox(remaining, scores);
    }
    double best = -std::numeric_limits<double>::infinity();
    for (const double s : scores) best = std::max(best, s);
    const double threshold = best - kTieTolerance * (1.0 + std::abs(best));
    std::size_t pick = 0;
    while (scores[pick] < threshold) ++pick;  // the first (smallest index) within tolerance
    const int chosen = remaining[pick];
    if (on_step) on_step(GreedyStep{&remaining, &scores, chosen});
    result.chosen.push_back(chosen);
    result.scores.push_back(scores[pick]);

    const Assignment& c = (*space_)[chosen];
    std::size_t keep = 0;
    for (std::size_t i = 0; i < remaining.size(); ++i) {
      const int m = remaining[i];
      if (Conflicts(c, (*space_)[m])) continue;
      remaining[keep] = m;
      if (static_scores) scores[keep] = scores[i];
      ++keep;
    }
    remaining.resize(keep);
    if (static_scores) scores.resize(keep);
  }
  return result;
}

}  // namespace iq::alloc
