// Benchmarks of the issue: observability field for the home map at 0.05 m
// (goal < 100 ms) and a k = 5 placement (goal < 1 s). The landmarks stand in
// for an EKF map: every third of the plan's own salient features (convex
// corners and cylinders, σ 3 cm; SLAM maps only some of them), and in the
// field's Arg(1) variant also every wall piece longer than 1 m as a line.
#include <benchmark/benchmark.h>

#include <string>

#include "salient/planning/observability_field.h"
#include "salient/planning/pipeline.h"
#include "salient/planning/placement.h"
#include "salient/planning/weak_areas.h"
#include "salient/sim/simulator.h"
#include "salient/world/plan_io.h"
#include "salient/world/scene.h"

namespace salient {
namespace {

const FloorPlan& Home() {
  static const FloorPlan plan = LoadPlanYaml(std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml");
  return plan;
}

const Scene& HomeScene() {
  static const Scene scene(Home());
  return scene;
}

LandmarkMap HomeLandmarks(bool lines) {
  const LandmarkMap all = PlanLandmarks(HomeScene(), 0.03);
  LandmarkMap map;
  for (size_t i = 0; i < all.points.size(); i += 3) map.points.push_back(all.points[i]);
  if (lines) {
    for (const Segment& s : HomeScene().segments()) {
      if (s.Length() < 1.0) continue;
      LineLandmark l;
      l.end_a = s.a;
      l.end_b = s.b;
      l.covariance = 0.03 * 0.03 * Eigen::Matrix4d::Identity();
      map.lines.push_back(l);
    }
  }
  return map;
}

void BM_FieldHome005(benchmark::State& state) {
  const LandmarkMap map = HomeLandmarks(state.range(0) != 0);
  ObservabilityOptions o;
  o.resolution_m = 0.05;
  double fraction = 0.0;
  int cells = 0;
  for (auto _ : state) {
    const ObservabilityField field(HomeScene(), map, o);
    fraction = field.SlamAbleFraction();
    cells = field.AreaCells();
    benchmark::DoNotOptimize(fraction);
  }
  state.counters["area_cells"] = cells;
  state.counters["landmarks"] = static_cast<double>(map.points.size() + map.lines.size());
  state.counters["slam_able"] = fraction;
}
BENCHMARK(BM_FieldHome005)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WeakAreasHome005(benchmark::State& state) {
  ObservabilityOptions o;
  const ObservabilityField field(HomeScene(), HomeLandmarks(false), o);
  size_t n = 0;
  for (auto _ : state) {
    const WeakAreaMap weak = FindWeakAreas(field);
    n = weak.areas.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["areas"] = static_cast<double>(n);
}
BENCHMARK(BM_WeakAreasHome005)->Unit(benchmark::kMillisecond);

const ObservabilityField& HomeField() {
  static const ObservabilityField field(HomeScene(), HomeLandmarks(false), ObservabilityOptions{});
  return field;
}

// Candidate set construction (clearance, constraints, visibility sweeps).
void BM_PlacementSetupHome(benchmark::State& state) {
  size_t n = 0;
  for (auto _ : state) {
    const PlacementOptimizer opt(HomeScene(), HomeField(), PlacementOptions{});
    n = opt.candidates().size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_PlacementSetupHome)->Unit(benchmark::kMillisecond);

// Greedy + swaps for k = 5 on a built optimizer (arg 0) and end to end
// including the candidate set (arg 1).
void BM_PlanK5Home(benchmark::State& state) {
  static const PlacementOptimizer built(HomeScene(), HomeField(), PlacementOptions{});
  PlacementResult r;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      r = built.Optimize(5);
    } else {
      const PlacementOptimizer opt(HomeScene(), HomeField(), PlacementOptions{});
      r = opt.Optimize(5);
    }
    benchmark::DoNotOptimize(r.after.slam_able_cells);
  }
  state.counters["before"] = r.before.slam_able_fraction;
  state.counters["after"] = r.after.slam_able_fraction;
  state.counters["evaluations"] = r.gain_evaluations;
  state.counters["swaps"] = r.swaps;
}
BENCHMARK(BM_PlanK5Home)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The survey's own case: the simulated home run (seed 1) through the sonar
// SLAM gives the landmark map and the run's P_vv; the field with its run
// test (arg 0: field only, arg 1: field + candidate set + greedy/swaps k = 5).
void BM_SurveyFieldAndPlanHome(benchmark::State& state) {
  static const SlamResult slam = [] {
    Simulator::Options so;
    so.seed = 1;
    return RunSonarSlam(Simulator(so).Run(Home()), PipelineOptions{});
  }();
  std::vector<RunPoseSample> run;
  for (const SlamStep& s : slam.steps) run.push_back({s.pose, s.Pvv});
  double fraction = 0.0;
  for (auto _ : state) {
    const ObservabilityField field(HomeScene(), slam.map, ObservabilityOptions{}, run);
    if (state.range(0) == 0) {
      fraction = field.SlamAbleFraction();
    } else {
      const PlacementOptimizer opt(HomeScene(), field, PlacementOptions{});
      fraction = opt.Optimize(5).after.slam_able_fraction;
    }
    benchmark::DoNotOptimize(fraction);
  }
  state.counters["slam_able"] = fraction;
  state.counters["run_poses"] = static_cast<double>(run.size());
}
BENCHMARK(BM_SurveyFieldAndPlanHome)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_GreedyK5Home(benchmark::State& state) {
  static const PlacementOptimizer built(HomeScene(), HomeField(), PlacementOptions{});
  PlacementResult r;
  for (auto _ : state) {
    r = built.Greedy(5);
    benchmark::DoNotOptimize(r.after.slam_able_cells);
  }
  state.counters["after"] = r.after.slam_able_fraction;
}
BENCHMARK(BM_GreedyK5Home)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace salient
