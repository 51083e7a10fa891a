// SonarModel cost on a realistic ~200-segment 12 m × 10 m home plan: one
// Measure() per iteration from random free poses (the simulator makes 18000
// calls in a 25-minute run), plus the noise-free IdealEcho.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "salient/geometry/angles.h"
#include "salient/sim/sonar_model.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

FloorPlan HomePlan() { return testing_support::SyntheticBenchHome(/*detailed=*/true); }

std::vector<Pose2> RandomFreePoses(const Scene& scene, int n) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Pose2> poses;
  while (static_cast<int>(poses.size()) < n) {
    const Vec2 p(12 * u(gen), 10 * u(gen));
    if (scene.InsideSolid(p) || scene.Clearance(p) < 0.25) continue;
    poses.push_back({p.x(), p.y(), 2 * kPi * u(gen) - kPi});
  }
  return poses;
}

void BM_Measure(benchmark::State& state) {
  const Scene scene(HomePlan());
  const SonarModel model(&scene, SonarModel::Options{});
  const std::vector<Pose2> poses = RandomFreePoses(scene, 4096);
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.Measure(poses[i++ & 4095], rng));
  state.SetItemsProcessed(state.iterations());
  state.counters["segments"] = static_cast<double>(scene.segments().size());
}
BENCHMARK(BM_Measure);

void BM_IdealEcho(benchmark::State& state) {
  const Scene scene(HomePlan());
  const SonarModel model(&scene, SonarModel::Options{});
  const std::vector<Pose2> poses = RandomFreePoses(scene, 4096);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.IdealEcho(poses[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IdealEcho);

}  // namespace
}  // namespace salient
