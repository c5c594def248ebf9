#include "iq/alloc/optimum.hpp"

#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

#include "iq/alloc/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace iq::alloc {
namespace {

constexpr double kNoUtility = -std::numeric_limits<double>::infinity();

int NoCallback(CbcModel*, int) { return 0; }

}  // namespace

std::vector<int> NonDominatedAssignments(const AssignmentSpace& space) {
  const CoalitionTable& ct = space.coalitions();
  const int nc = ct.size();
  const int nt = space.problem().num_tasks();
  // Coalition ids by increasing size, and the ids of each coalition's immediate subsets.
  std::vector<int> by_size(nc);
  for (int c = 0; c < nc; ++c) by_size[c] = c;
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](int a, int b) { return ct.coalition_size(a) < ct.coalition_size(b); });
  std::vector<double> own(nc), best_sub(nc);
  std::vector<int> kept;
  for (int l = 0; l < nt; ++l) {
    std::fill(own.begin(), own.end(), kNoUtility);
    for (int m = space.task_begin(l); m < space.task_begin(l + 1); ++m) own[space[m].coalition] = space[m].utility;
    for (const int c : by_size) {
      double b = kNoUtility;
      if (ct.coalition_size(c) > 1) {
        for (const int* r = ct.members_begin(c); r != ct.members_end(c); ++r) {
          const int sub = ct.IdOf(ct.mask(c) & ~(std::uint64_t{1} << *r));
          b = std::max({b, own[sub], best_sub[sub]});
        }
      }
      best_sub[c] = b;
    }
    for (int m = space.task_begin(l); m < space.task_begin(l + 1); ++m) {
      if (!(best_sub[space[m].coalition] >= space[m].utility)) kept.push_back(m);
    }
  }
  return kept;
}

OptimumResult SolveOptimum(const AssignmentSpace& space, bool td, const OptimumOptions& options) {
  const Problem& pb = space.problem();
  const int nr = pb.num_robots();
  const int nt = pb.num_tasks();
  OptimumResult result;
  std::vector<int> columns;
  if (options.dominance_pruning) {
    columns = NonDominatedAssignments(space);
  } else {
    columns.resize(space.size());
    for (int m = 0; m < space.size(); ++m) columns[m] = m;
  }
  result.columns = static_cast<int>(columns.size());
  if (columns.empty()) {
    result.proven_optimal = true;
    result.bound = 0.0;
    return result;
  }

  // CBC minimises: the objective is -(utility).
  CoinPackedMatrix matrix(false, 0, 0);  // row-ordered
  std::vector<double> obj, col_lb, col_ub, row_lb, row_ub;
  const int nx = static_cast<int>(columns.size());
  for (const int m : columns) {
    obj.push_back(-space[m].utility);
    col_lb.push_back(0.0);
    col_ub.push_back(1.0);
  }
  std::vector<std::vector<int>> task_cols(nt);
  std::vector<std::vector<int>> robot_cols(nr);
  const CoalitionTable& ct = space.coalitions();
  for (int j = 0; j < nx; ++j) {
    const Assignment& a = space[columns[j]];
    task_cols[a.task].push_back(j);
    for (const int* r = ct.members_begin(a.coalition); r != ct.members_end(a.coalition); ++r) {
      robot_cols[*r].push_back(j);
    }
  }
  matrix.setDimensions(0, nx);
  auto add_row = [&](const std::vector<int>& idx, const std::vector<double>& val, double lo, double hi) {
    matrix.appendRow(static_cast<int>(idx.size()), idx.data(), val.data());
    row_lb.push_back(lo);
    row_ub.push_back(hi);
  };
  const double inf = COIN_DBL_MAX;
  for (int i = 0; i < nr; ++i) {
    if (robot_cols[i].size() > 1) add_row(robot_cols[i], std::vector<double>(robot_cols[i].size(), 1.0), -inf, 1.0);
  }
  for (int l = 0; l < nt; ++l) {
    if (task_cols[l].size() > 1) add_row(task_cols[l], std::vector<double>(task_cols[l].size(), 1.0), -inf, 1.0);
  }

  int ncols = nx;
  if (td) {
    const DependencyModel deps(pb);
    auto new_col = [&](double cost) {
      obj.push_back(cost);
      col_lb.push_back(0.0);
      col_ub.push_back(1.0);
      return ncols++;
    };
    // y_s appended to a row as its x columns with coefficient `coef`.
    auto append_y = [&](int s, double coef, std::vector<int>& idx, std::vector<double>& val) {
      for (const int j : task_cols[s]) {
        const auto it = std::find(idx.begin(), idx.end(), j);
        if (it == idx.end()) {
          idx.push_back(j);
          val.push_back(coef);
        } else {
          val[it - idx.begin()] += coef;
        }
      }
    };
    for (int t = 0; t < nt; ++t) {
      if (task_cols[t].empty()) continue;
      const TaskDependencies& d = deps.of(t);
      const double v = pb.tasks[t].reward;
      int q = -1;
      if (!d.alternative.empty()) {
        q = new_col(v - d.vr);  // minimising: +penalty
        for (const int dep : d.alternative) {
          // y_t + sum y_s - q <= |d|
          std::vector<int> idx{q};
          std::vector<double> val{-1.0};
          append_y(t, 1.0, idx, val);
          for (const int s : pb.dependencies[dep].tasks) append_y(s, 1.0, idx, val);
          matrix.setDimensions(matrix.getNumRows(), ncols);
          add_row(idx, val, -inf, static_cast<double>(pb.dependencies[dep].tasks.size()));
        }
      }
      if (!d.precedence.empty() && d.vp > v) {
        const int p = new_col(-(d.vp - v));
        std::vector<int> zs;
        for (const int dep : d.precedence) {
          const int z = new_col(0.0);
          zs.push_back(z);
          matrix.setDimensions(matrix.getNumRows(), ncols);
          for (const int s : pb.dependencies[dep].tasks) {
            std::vector<int> idx{z};
            std::vector<double> val{1.0};
            append_y(s, -1.0, idx, val);  // z - y_s <= 0
            add_row(idx, val, -inf, 0.0);
          }
        }
        matrix.setDimensions(matrix.getNumRows(), ncols);
        {  // p - sum z <= 0
          std::vector<int> idx{p};
          std::vector<double> val{1.0};
          for (const int z : zs) {
            idx.push_back(z);
            val.push_back(-1.0);
          }
          add_row(idx, val, -inf, 0.0);
        }
        {  // p - y_t <= 0
          std::vector<int> idx{p};
          std::vector<double> val{1.0};
          append_y(t, -1.0, idx, val);
          add_row(idx, val, -inf, 0.0);
        }
        if (q >= 0) add_row({p, q}, {1.0, 1.0}, -inf, 1.0);
      }
    }
  }
  matrix.setDimensions(matrix.getNumRows(), ncols);

  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(matrix, col_lb.data(), col_ub.data(), obj.data(), row_lb.data(), row_ub.data());
  for (int j = 0; j < nx; ++j) solver.setInteger(j);

  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  CbcSolverUsefulData data;
  data.noPrinting_ = true;
  CbcMain0(model, data);
  model.setLogLevel(0);
  std::vector<std::string> args{"iq_alloc", "-log", "0", "-slog", "0"};
  if (options.time_limit_seconds > 0.0) {
    args.push_back("-sec");
    args.push_back(std::to_string(options.time_limit_seconds));
  }
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model, NoCallback, data);

  std::vector<int> chosen;
  const double* x = model.bestSolution();
  if (x != nullptr) {
    for (int j = 0; j < nx; ++j) {
      if (x[j] > 0.5) chosen.push_back(columns[j]);
    }
  }
  std::sort(chosen.begin(), chosen.end());
  result.allocation = MakeAllocation(space, chosen, td);
  result.proven_optimal = model.isProvenOptimal();
  result.bound = -model.getBestPossibleObjValue();
  if (result.proven_optimal) result.bound = std::max(result.bound, result.allocation.total_utility);
  return result;
}

FleetOptimumResult SolveFleetOptimum(const FleetSpace& space, double time_limit_seconds) {
  const Problem& pb = space.problem();
  const int nr = pb.num_robots();
  const int nt = pb.num_tasks();
  const int nc = space.num_coalitions();
  FleetOptimumResult result;
  // Dominance pruning as NonDominatedAssignments: coalitions by increasing size (ids of one size
  // are not ordered by size, so sort), best utility of any proper subset through the immediate ones.
  std::vector<int> by_size(nc);
  for (int c = 0; c < nc; ++c) by_size[c] = c;
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](int a, int b) { return space.coalition_size(a) < space.coalition_size(b); });
  std::vector<double> own(nc), best_sub(nc);
  struct Column {
    int task, coalition;
    double utility;
  };
  std::vector<Column> columns;
  std::vector<std::uint16_t> sub(static_cast<std::size_t>(std::max(1, space.k())));
  for (int l = 0; l < nt; ++l) {
    std::fill(own.begin(), own.end(), kNoUtility);
    const std::vector<std::uint32_t>& cl = space.task_coalitions(l);
    const std::vector<double>& ul = space.task_utilities(l);
    for (std::size_t i = 0; i < cl.size(); ++i) own[cl[i]] = ul[i];
    for (const int c : by_size) {
      double b = kNoUtility;
      const int size = space.coalition_size(c);
      if (size > 1) {
        for (int drop = 0; drop < size; ++drop) {
          int w = 0;
          for (int j = 0; j < size; ++j) {
            if (j != drop) sub[w++] = space.members(c)[j];
          }
          const int s = space.IdOf(sub.data(), size - 1);
          b = std::max({b, own[s], best_sub[s]});
        }
      }
      best_sub[c] = b;
    }
    for (std::size_t i = 0; i < cl.size(); ++i) {
      if (!(best_sub[cl[i]] >= ul[i])) columns.push_back(Column{l, static_cast<int>(cl[i]), ul[i]});
    }
  }
  result.columns = static_cast<int>(columns.size());
  if (columns.empty()) {
    result.proven_optimal = true;
    return result;
  }
  const int nx = static_cast<int>(columns.size());
  std::vector<double> obj(nx), col_lb(nx, 0.0), col_ub(nx, 1.0), row_lb, row_ub;
  std::vector<std::vector<int>> task_cols(nt), robot_cols(nr);
  for (int j = 0; j < nx; ++j) {
    obj[j] = -columns[j].utility;
    task_cols[columns[j].task].push_back(j);
    const int c = columns[j].coalition;
    for (int q = 0; q < space.coalition_size(c); ++q) robot_cols[space.members(c)[q]].push_back(j);
  }
  CoinPackedMatrix matrix(false, 0, 0);
  matrix.setDimensions(0, nx);
  auto add_row = [&](const std::vector<int>& idx) {
    const std::vector<double> ones(idx.size(), 1.0);
    matrix.appendRow(static_cast<int>(idx.size()), idx.data(), ones.data());
    row_lb.push_back(-COIN_DBL_MAX);
    row_ub.push_back(1.0);
  };
  for (int i = 0; i < nr; ++i) {
    if (robot_cols[i].size() > 1) add_row(robot_cols[i]);
  }
  for (int l = 0; l < nt; ++l) {
    if (task_cols[l].size() > 1) add_row(task_cols[l]);
  }
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(matrix, col_lb.data(), col_ub.data(), obj.data(), row_lb.data(), row_ub.data());
  for (int j = 0; j < nx; ++j) solver.setInteger(j);
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  CbcSolverUsefulData data;
  data.noPrinting_ = true;
  CbcMain0(model, data);
  model.setLogLevel(0);
  std::vector<std::string> args{"iq_alloc", "-log", "0", "-slog", "0"};
  if (time_limit_seconds > 0.0) {
    args.push_back("-sec");
    args.push_back(std::to_string(time_limit_seconds));
  }
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model, NoCallback, data);
  const double* x = model.bestSolution();
  std::vector<int> chosen;
  if (x != nullptr) {
    for (int j = 0; j < nx; ++j) {
      if (x[j] > 0.5) chosen.push_back(j);
    }
  }
  for (const int j : chosen) {  // by task, as MakeAllocation of sorted assignment indices
    ChosenAssignment a;
    a.task = columns[j].task;
    const int c = columns[j].coalition;
    a.robots.assign(space.members(c), space.members(c) + space.coalition_size(c));
    a.utility = columns[j].utility;
    result.allocation.total_utility += a.utility;
    result.allocation.assignments.push_back(std::move(a));
  }
  result.proven_optimal = model.isProvenOptimal();
  result.bound = -model.getBestPossibleObjValue();
  if (result.proven_optimal) result.bound = std::max(result.bound, result.allocation.total_utility);
  return result;
}

namespace {

struct Exhaustive {
  const AssignmentSpace* space;
  const DependencyModel* deps;
  bool td;
  std::vector<int> current, best;
  double best_value{-std::numeric_limits<double>::infinity()};

  double Value() const {
    const Problem& pb = space->problem();
    std::vector<char> assigned(pb.tasks.size(), 0);
    for (const int m : current) assigned[(*space)[m].task] = 1;
    double v = 0.0;
    for (const int m : current) {
      const Assignment& a = (*space)[m];
      v += a.utility;
      if (td) v += deps->EffectiveReward(a.task, assigned) - pb.tasks[a.task].reward;
    }
    return v;
  }

  void Search(int task, std::uint64_t used) {
    if (task == space->problem().num_tasks()) {
      const double v = Value();
      if (v > best_value + 1e-9) {
        best_value = v;
        best = current;
      }
      return;
    }
    Search(task + 1, used);
    for (int m = space->task_begin(task); m < space->task_begin(task + 1); ++m) {
      if ((*space)[m].mask & used) continue;
      current.push_back(m);
      Search(task + 1, used | (*space)[m].mask);
      current.pop_back();
    }
  }
};

}  // namespace

Allocation ExhaustiveOptimum(const AssignmentSpace& space, bool td) {
  const DependencyModel deps(space.problem());
  Exhaustive e{&space, &deps, td, {}, {}};
  e.Search(0, 0);
  return MakeAllocation(space, e.best, td);
}

}  // namespace iq::alloc
