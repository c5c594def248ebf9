#include "iq/alloc/greedy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace iq::alloc {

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
  sum_task_.assign(nc * nt, 0.0);
  count_of_task_.assign(nt, 0);
  sum_of_task_.assign(nt, 0.0);
  slot_of_task_.assign(nt, -1);
  scratch_ready_ = true;
}

void GreedySolver::UpdateCounts(int m, int sign) {
  const Assignment& a = (*space_)[m];
  const CoalitionTable& ct = space_->coalitions();
  const std::size_t base = static_cast<std::size_t>(slot_of_task_[a.task]) * ct.size();
  count_of_task_[a.task] += sign;
  for (const int* s = ct.subsets_begin(a.coalition); s != ct.subsets_end(a.coalition); ++s) {
    count_all_[*s] += sign;
    count_task_[base + *s] += sign;
  }
}

void GreedySolver::RhoExact(const std::vector<int>& remaining, std::vector<double>& rho) {
  const CoalitionTable& ct = space_->coalitions();
  const std::size_t nc = static_cast<std::size_t>(ct.size());
  rho.resize(remaining.size());
  // Pass 1: w = U / |M_jl(lambda)|, accumulated into the subset sums.
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    const std::size_t base = static_cast<std::size_t>(slot_of_task_[a.task]) * nc;
    const int* s = ct.subsets_begin(a.coalition);
    const int* e = ct.subsets_end(a.coalition);
    const std::int8_t* sg = ct.subset_signs_begin(a.coalition);
    long conflicts = count_of_task_[a.task];
    for (const int* p = s; p != e; ++p, ++sg) {
      conflicts += *sg * (count_all_[*p] - count_task_[base + *p]);
    }
    const double w = a.utility / static_cast<double>(conflicts);
    rho[i] = w;  // temporarily
    sum_of_task_[a.task] += w;
    for (const int* p = s; p != e; ++p) {
      sum_all_[*p] += w;
      sum_task_[base + *p] += w;
    }
  }
  // Pass 2: rho = U - sum over conflicting assignments of w.
  for (std::size_t i = 0; i < remaining.size(); ++i) {
    const Assignment& a = (*space_)[remaining[i]];
    const std::size_t base = static_cast<std::size_t>(slot_of_task_[a.task]) * nc;
    const int* s = ct.subsets_begin(a.coalition);
    const int* e = ct.subsets_end(a.coalition);
    const std::int8_t* sg = ct.subset_signs_begin(a.coalition);
    double loss = sum_of_task_[a.task];
    for (const int* p = s; p != e; ++p, ++sg) loss += *sg * (sum_all_[*p] - sum_task_[base + *p]);
    rho[i] = a.utility - loss;
  }
  // Reset the sums (only the touched entries) so the scratch stays zero.
  for (const int m : remaining) {
    const Assignment& a = (*space_)[m];
    const std::size_t base = static_cast<std::size_t>(slot_of_task_[a.task]) * nc;
    sum_of_task_[a.task] = 0.0;
    for (const int* p = ct.subsets_begin(a.coalition); p != ct.subsets_end(a.coalition); ++p) {
      sum_all_[*p] = 0.0;
      sum_task_[base + *p] = 0.0;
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
  if (fast_rc) {
    EnsureScratch();
    int slots = 0;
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
    for (std::size_t i = 0; i < remaining.size(); ++i) {
      const int m = remaining[i];
      if (Conflicts(c, (*space_)[m])) {
        if (fast_rc) UpdateCounts(m, -1);
      } else {
        remaining[keep] = m;
        if (static_scores) scores[keep] = scores[i];
        ++keep;
      }
    }
    remaining.resize(keep);
    if (static_scores) scores.resize(keep);
  }
  if (fast_rc) {
    for (const int m : candidates) slot_of_task_[(*space_)[m].task] = -1;
  }
  return result;
}

}  // namespace iq::alloc
