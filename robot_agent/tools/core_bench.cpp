// core_bench: Google Benchmark cases for the reasoning core (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <random>

#include "iq/core/config.hpp"
#include "iq/core/min_iis.hpp"
#include "iq/core/motion.hpp"

#ifndef IQ_SOURCE_DIR
#define IQ_SOURCE_DIR "."
#endif

namespace {

iq::Iis Required(const iq::ReasoningExperiment& e) {
  if (!e.use_min_iis) return e.require;
  iq::Iis prefer;
  for (const auto& s : e.robot.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
  return iq::KernelIis(iq::ApproximateMinIis(*e.ms_class, e.robot.rules), e.robot.rules, prefer);
}

// Solution space plus ordered potential solutions, for one Table 7.5 row.
void BM_SpaceAndOrderedSolutions(benchmark::State& state, const char* file) {
  const auto e = iq::LoadReasoningExperiment(std::string(IQ_SOURCE_DIR) + "/config/experiments/" + file);
  const iq::Iis req = Required(e);
  const iq::SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  size_t n = 0;
  for (auto _ : state) {
    const auto space = b.BuildForMs("m", req);
    const auto pos = space.PotentialSolutions();
    n = pos.size();
    benchmark::DoNotOptimize(pos.data());
  }
  state.counters["potential_solutions"] = static_cast<double>(n);
}

// The full Table 7.5 count: joint space, distinct solutions and the independent split.
void BM_FullSearchCounts(benchmark::State& state, const char* file) {
  const auto e = iq::LoadReasoningExperiment(std::string(IQ_SOURCE_DIR) + "/config/experiments/" + file);
  const iq::Iis req = Required(e);
  const iq::SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  for (auto _ : state) benchmark::DoNotOptimize(iq::CountSearch(b, "m", req));
}

// Only the independent sets (what IQ-ASyMTRe+ searches, Def. 4.1.9).
void BM_IndependentSearch(benchmark::State& state, const char* file) {
  const auto e = iq::LoadReasoningExperiment(std::string(IQ_SOURCE_DIR) + "/config/experiments/" + file);
  const iq::Iis req = Required(e);
  const iq::SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  for (auto _ : state)
    for (const auto& part : iq::SplitIndependent(req))
      benchmark::DoNotOptimize(b.BuildForMs("m", part).PotentialSolutions());
}

#define IQ_ROWS(fn)                                                                  \
  BENCHMARK_CAPTURE(fn, goto_relative_ms, "table7_5_goto_relative_ms.yaml");         \
  BENCHMARK_CAPTURE(fn, goto_relative_miniis, "table7_5_goto_relative_miniis.yaml"); \
  BENCHMARK_CAPTURE(fn, push_box_ms, "table7_5_push_box_ms.yaml");                   \
  BENCHMARK_CAPTURE(fn, push_box_miniis, "table7_5_push_box_miniis.yaml")
IQ_ROWS(BM_SpaceAndOrderedSolutions)->Unit(benchmark::kMillisecond);

// As above without the canonical leaf keys (ordering by cost only).
void BM_SpaceAndCostOrder(benchmark::State& state, const char* file) {
  const auto e = iq::LoadReasoningExperiment(std::string(IQ_SOURCE_DIR) + "/config/experiments/" + file);
  const iq::Iis req = Required(e);
  const iq::SolutionSpaceBuilder b(e.robot, e.costs, e.entities, e.options);
  for (auto _ : state) benchmark::DoNotOptimize(b.BuildForMs("m", req).PotentialSolutions(SIZE_MAX, false));
}
IQ_ROWS(BM_SpaceAndCostOrder)->Unit(benchmark::kMillisecond);
IQ_ROWS(BM_FullSearchCounts)->Unit(benchmark::kMillisecond);
IQ_ROWS(BM_IndependentSearch)->Unit(benchmark::kMillisecond);

struct Scene {
  iq::SensorModel model;
  Eigen::Vector2d target{2.5, 0.0};
  std::vector<Eigen::Vector2d> env;
  std::vector<iq::Command> commands = iq::SampleCommands(0.4, 0.6, 5, 10);  // 50 commands
};

Scene MakeScene() {
  Scene s;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 100; ++i) s.env.emplace_back(std::abs(u(rng)) + 0.3, u(rng));  // 100 samples
  return s;
}

// The IQ measure of one configuration with 100 environment samples x 20 uncertainty samples.
void BM_IqMeasure(benchmark::State& state) {
  const Scene s = MakeScene();
  std::mt19937_64 rng(1);
  const auto prepared = iq::PrepareSamples(s.model, s.env, {s.target}, 20, rng);
  for (auto _ : state)
    benchmark::DoNotOptimize(iq::InformationQuality(s.model, s.target, prepared, iq::LineOfSightRisk{0.2}));
}
BENCHMARK(BM_IqMeasure)->Unit(benchmark::kMicrosecond);

// One Algorithm 4 call: 50 command vectors, 100 environment samples, 20 uncertainty samples each,
// including the likelihoods and the Metropolis-Hastings sampling.
void BM_Algorithm4(benchmark::State& state) {
  const Scene s = MakeScene();
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const auto prepared = iq::PrepareSamples(s.model, s.env, {s.target}, 20, rng);
    benchmark::DoNotOptimize(iq::ChooseCommand(s.model, s.target, prepared, s.commands, 1.0,
                                               iq::LineOfSightRisk{0.2}));
  }
}
BENCHMARK(BM_Algorithm4)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
