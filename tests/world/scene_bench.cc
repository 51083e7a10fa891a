// Scene query throughput on a ~100-segment 12 m × 10 m home plan: CastRay
// (rays per second, 5 m rays), LineOfSight and Clearance.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "salient/geometry/angles.h"
#include "salient/world/scene.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

FloorPlan HomePlan() { return testing_support::SyntheticBenchHome(/*detailed=*/false); }

struct Ray {
  Vec2 o;
  double angle;
};

std::vector<Ray> RandomRays(const Scene& scene, int n) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Ray> rays;
  while (static_cast<int>(rays.size()) < n) {
    const Vec2 o(12 * u(gen), 10 * u(gen));
    if (scene.InsideSolid(o)) continue;
    rays.push_back({o, 2 * kPi * u(gen) - kPi});
  }
  return rays;
}

void BM_CastRay(benchmark::State& state) {
  const Scene scene(HomePlan());
  const std::vector<Ray> rays = RandomRays(scene, 4096);
  size_t i = 0;
  for (auto _ : state) {
    const Ray& r = rays[i++ & 4095];
    benchmark::DoNotOptimize(scene.CastRay(r.o, r.angle, 5.0));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["segments"] = static_cast<double>(scene.segments().size());
}
BENCHMARK(BM_CastRay);

void BM_LineOfSight(benchmark::State& state) {
  const Scene scene(HomePlan());
  const std::vector<Ray> rays = RandomRays(scene, 4096);
  size_t i = 0;
  for (auto _ : state) {
    const Ray& a = rays[i & 4095];
    const Ray& b = rays[(i * 7 + 1) & 4095];
    ++i;
    benchmark::DoNotOptimize(scene.LineOfSight(a.o, b.o));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LineOfSight);

void BM_Clearance(benchmark::State& state) {
  const Scene scene(HomePlan());
  const std::vector<Ray> rays = RandomRays(scene, 4096);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(scene.Clearance(rays[i++ & 4095].o));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Clearance);

void BM_BuildScene(benchmark::State& state) {
  const FloorPlan plan = HomePlan();
  for (auto _ : state) {
    const Scene scene(plan);
    benchmark::DoNotOptimize(scene.corners().data());
  }
}
BENCHMARK(BM_BuildScene);

}  // namespace
}  // namespace salient
