// Google Benchmark timings of the allocation methods on instances drawn as in Sec. 7.3.2
// (7 capabilities, values U[0, 8], W U[0, 1], rewards U[100, 200], Cost = 4n). Each iteration
// builds the assignment space and runs the method, as iq_alloc does; the *Solve benchmarks build
// the space once, outside the timed loop, and time the method alone (BM_EnumerateSpace times the
// enumeration alone).

#include <benchmark/benchmark.h>

#include <random>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/generators.hpp"
#include "iq/alloc/optimum.hpp"

namespace {

using namespace iq::alloc;

Problem Instance(int robots, int tasks, int k, bool deps) {
  std::mt19937_64 rng(20120 + robots * 100 + tasks * 10 + k);
  RandomInstanceSpec s;
  s.robots = robots;
  s.tasks = tasks;
  s.max_coalition_size = k;
  s.dependencies = deps;
  return GenerateRandomInstance(s, rng);
}

void Greedy(benchmark::State& state, Method m) {
  const Problem pb = Instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), false);
  long assignments = 0;
  for (auto _ : state) {
    const AssignmentSpace space(pb);
    assignments = space.size();
    benchmark::DoNotOptimize(SolveGreedy(space, m).total_utility);
  }
  state.counters["assignments"] = static_cast<double>(assignments);
}

void Solve(benchmark::State& state, Method m) {
  const Problem pb = Instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), false);
  const AssignmentSpace space(pb);
  for (auto _ : state) benchmark::DoNotOptimize(SolveGreedy(space, m).total_utility);
  state.counters["assignments"] = static_cast<double>(space.size());
}

void BM_EnumerateSpace(benchmark::State& state) {
  const Problem pb = Instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), false);
  for (auto _ : state) {
    const AssignmentSpace space(pb);
    benchmark::DoNotOptimize(space.size());
  }
}

void WithDependencies(benchmark::State& state, Method m) {
  const Problem pb = Instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), true);
  for (auto _ : state) {
    const AssignmentSpace space(pb);
    benchmark::DoNotOptimize(SolveWithDependencies(space, m).total_utility);
  }
}

void Optimum(benchmark::State& state) {
  const Problem pb = Instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), false);
  for (auto _ : state) {
    const AssignmentSpace space(pb);
    benchmark::DoNotOptimize(SolveOptimum(space, false).allocation.total_utility);
  }
}

void BM_AverageUtility(benchmark::State& s) { Greedy(s, Method::kAverageUtility); }
void BM_MaxUtility(benchmark::State& s) { Greedy(s, Method::kMaxUtility); }
void BM_ResourceCentricApprox(benchmark::State& s) { Greedy(s, Method::kResourceCentricApprox); }
void BM_ResourceCentric(benchmark::State& s) { Greedy(s, Method::kResourceCentric); }
void BM_ResourceCentricOracle(benchmark::State& s) { Greedy(s, Method::kResourceCentricOracle); }
void BM_ResourceCentricSolve(benchmark::State& s) { Solve(s, Method::kResourceCentric); }
void BM_ResourceCentricOracleSolve(benchmark::State& s) { Solve(s, Method::kResourceCentricOracle); }
void BM_Alg10_ResourceCentric(benchmark::State& s) { WithDependencies(s, Method::kResourceCentric); }
void BM_Alg10_ResourceCentricApprox(benchmark::State& s) { WithDependencies(s, Method::kResourceCentricApprox); }
void BM_OptimumCbc(benchmark::State& s) { Optimum(s); }

}  // namespace

BENCHMARK(BM_AverageUtility)->Args({20, 20, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MaxUtility)->Args({20, 20, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResourceCentricApprox)->Args({20, 20, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResourceCentric)->Args({20, 20, 5})->Args({12, 12, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResourceCentricOracle)->Args({12, 12, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnumerateSpace)->Args({12, 12, 4})->Args({20, 20, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResourceCentricSolve)->Args({12, 12, 4})->Args({20, 20, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResourceCentricOracleSolve)->Args({12, 12, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Alg10_ResourceCentric)->Args({12, 10, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Alg10_ResourceCentricApprox)->Args({12, 10, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimumCbc)->Args({12, 10, 5})->Args({20, 10, 5})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
