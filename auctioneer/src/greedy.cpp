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
  const std::size_t nt = static_cast<std::size_t>(space_->problem().num_tasks());
  space_->coalitions().BuildSubsets();
  count_all_.assign(nc, 0);
  sum_all_.assign(nc, 0.0);
  count_task_.assign(nc * nt, 0);
  sum_task_.assign(nc, 0.0);
  count_of_task_.assign(nt, 0);
  sum_of_task_.assign(nt, 0.0);
  slot_of_task_.assign(nt, -1);
  coalition_w_.assign(nc, 0.0);
  coalition_q_.assign(nc, 0.0);
  coalition_seen_.assign(nc, 0);
  scratch_ready_ = true;
}

void GreedySolver::UpdateCounts(int m, int sign) {
  const Assignment& a = (*space_)[m];
  const CoalitionTable& ct = space_->coalitions();
  int* counts = count_task_.data() + static_cast<std::size_t>(slot_of_task_[a.task]) * ct.size();
  count_of_task_[a.task] += sign;
  for (const int* s = ct.subsets_begin(a.coalition); s != ct.subsets_end(a.coalition); ++s) counts[*s] += sign;
}

void GreedySolver::ClearCounts(int slots) {
  const std::size_t nc = static_cast<std::size_t>(space_->coalitions().size());
  std::fill(count_task_.begin(), count_task_.begin() + static_cast<std::ptrdiff_t>(nc * slots), 0);
  std::fill(count_of_task_.begin(), count_of_task_.end(), 0);
}

void GreedySolver::RhoExact(const std::vector<int>& remaining, std::vector<double>& rho) {
  const CoalitionTable& ct = space_->coalitions();
  const std::size_t nc = static_cast<std::size_t>(ct.size());
  const std::size_t n = remaining.size();
  rho.resize(n);
  w_.resize(n);
  // The coalitions present, and their all-task conflict count sum_S sign N[S].
  // N[S] is rebuilt each step from the number of remaining assignments of each coalition
  // (O(|C_lambda| 2^k), fewer coalitions than assignments), then reset.
  coalitions_.clear();
  for (const int m : remaining) {
    const int c = (*space_)[m].coalition;
    if (!coalition_seen_[c]) {
      coalition_seen_[c] = 1;
      coalitions_.push_back(c);
    }
    coalition_w_[c] += 1.0;  // the assignment count of c, for now
  }
  for (const int c : coalitions_) {
    const int count = static_cast<int>(coalition_w_[c]);
    coalition_w_[c] = 0.0;
    for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) count_all_[*p] += count;
  }
  for (const int c : coalitions_) {
    const long q = AlternatingSum<int, long>(count_all_.data(), ct.subsets_begin(c), ct.subsets_split(c),
                                             ct.subsets_end(c));
    coalition_q_[c] = static_cast<double>(q);
  }
  std::fill(count_all_.begin(), count_all_.end(), 0);
  // One pass per task (the assignments of a task are contiguous), with one scratch array F_t[S]:
  //   A: w = U / |M_jl(lambda)| from the counts, scattered into F_t[S] and summed per coalition;
  //   B: rho = U - F_t + (per-task term), the all-task term still to subtract;
  // then the reset of F_t[S]: entry by entry when the task has few assignments, by one memset
  // of the array when that is cheaper.
  std::size_t begin = 0;
  double* const ft = sum_task_.data();
  while (begin < n) {
    const int task = (*space_)[remaining[begin]].task;
    const int* counts = count_task_.data() + static_cast<std::size_t>(slot_of_task_[task]) * nc;
    const double n_task = count_of_task_[task];
    std::size_t end = begin;
    long touched = 0;
    double term = 0.0;
    while (end < n && (*space_)[remaining[end]].task == task) {
      const Assignment& a = (*space_)[remaining[end]];
      const int* const b = ct.subsets_begin(a.coalition);
      const int* const e = ct.subsets_end(a.coalition);
      const long own = AlternatingSum<int, long>(counts, b, ct.subsets_split(a.coalition), e);
      const double w = a.utility / (n_task + coalition_q_[a.coalition] - static_cast<double>(own));
      w_[end] = w;
      term += w;
      coalition_w_[a.coalition] += w;
      touched += e - b;
      for (const int* p = b; p != e; ++p) ft[*p] += w;
      ++end;
    }
    for (std::size_t i = begin; i < end; ++i) {
      const Assignment& a = (*space_)[remaining[i]];
      const double own = AlternatingSum<double, double>(ft, ct.subsets_begin(a.coalition),
                                                        ct.subsets_split(a.coalition), ct.subsets_end(a.coalition));
      rho[i] = a.utility - term + own;
    }
    if (static_cast<std::size_t>(touched) * 4 > nc) {
      std::fill(sum_task_.begin(), sum_task_.end(), 0.0);
    } else {
      for (std::size_t i = begin; i < end; ++i) {
        const int c = (*space_)[remaining[i]].coalition;
        for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) ft[*p] = 0.0;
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
  for (std::size_t i = 0; i < n; ++i) rho[i] -= coalition_q_[(*space_)[remaining[i]].coalition];
  long touched = 0;
  for (const int c : coalitions_) {
    coalition_seen_[c] = 0;
    coalition_w_[c] = 0.0;
    touched += ct.num_subsets(c);
  }
  if (static_cast<std::size_t>(touched) * 4 > nc) {
    std::fill(sum_all_.begin(), sum_all_.end(), 0.0);
  } else {
    for (const int c : coalitions_) {
      for (const int* p = ct.subsets_begin(c); p != ct.subsets_end(c); ++p) sum_all_[*p] = 0.0;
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
    case Method::kResourceCentric: {
      EnsureScratch();
      int slots = 0;
      for (const int m : remaining) {
        int& s = slot_of_task_[(*space_)[m].task];
        if (s < 0) s = slots++;
      }
      for (const int m : remaining) UpdateCounts(m, +1);
      RhoExact(remaining, scores);
      for (const int m : remaining) UpdateCounts(m, -1);
      for (const int m : remaining) slot_of_task_[(*space_)[m].task] = -1;
      break;
    }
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
  const bool fast_rc = method == Method::kResourceCentric;
  const CoalitionTable& ct = space_->coalitions();
  std::vector<int> removed;
  int slots = 0;
  if (fast_rc) {
    EnsureScratch();
    for (const int m : remaining) {
      int& s = slot_of_task_[(*space_)[m].task];
      if (s < 0) s = slots++;
    }
    for (const int m : remaining) UpdateCounts(m, +1);  // O(|M| 2^k), once
  }
  // Static scores (AverageUtility, MaxUtility) are computed once.
  const bool static_scores = method == Method::kAverageUtility || method == Method::kMaxUtility;
  if (static_scores) scores = Score(method, remaining);

  while (!remaining.empty()) {
    if (fast_rc) {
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
    long removed_work = 0, kept_work = 0;
    for (std::size_t i = 0; i < remaining.size(); ++i) {
      const int m = remaining[i];
      if (Conflicts(c, (*space_)[m])) {
        removed.push_back(m);
        if (fast_rc) removed_work += ct.num_subsets((*space_)[m].coalition);
      } else {
        remaining[keep] = m;
        if (static_scores) scores[keep] = scores[i];
        if (fast_rc) kept_work += ct.num_subsets((*space_)[m].coalition);
        ++keep;
      }
    }
    if (fast_rc) {
      // Keep the counts exact: decrement the removed assignments, or, when the survivors are
      // fewer, clear and re-add them (same result, less work).
      const long clear_work = static_cast<long>(ct.size()) * (slots + 1) / 8;
      if (kept_work + clear_work < removed_work) {
        ClearCounts(slots);
        for (std::size_t i = 0; i < keep; ++i) UpdateCounts(remaining[i], +1);
      } else {
        for (const int m : removed) UpdateCounts(m, -1);
      }
    }
    removed.clear();
    remaining.resize(keep);
    if (static_scores) scores.resize(keep);
  }
  if (fast_rc) {
    for (const int m : candidates) slot_of_task_[(*space_)[m].task] = -1;
  }
  return result;
}

}  // namespace iq::alloc
