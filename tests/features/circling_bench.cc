// Reference vs fast convex saliency circling on the same windows: n = 25
// scans × m = 12 sonars of a simulated home run (maps/home.yaml, seed 1), 16
// windows spread over the run, all echoes of the window (up to 300 readings).
//   bench_features --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "salient/features/circling.h"
#include "salient/features/line_extractor.h"
#include "salient/features/log_replay.h"
#include "salient/sim/simulator.h"
#include "salient/world/plan_io.h"

namespace salient {
namespace {

const std::vector<std::vector<Footprint>>& Windows() {
  static const std::vector<std::vector<Footprint>> windows = [] {
    const FloorPlan plan = LoadPlanYaml(std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml");
    Simulator::Options so;
    so.seed = 1;
    const ExplorationLog log = Simulator(so).Run(plan);
    const std::vector<ScanWithPose> scans = SonarScansWithPoses(log);
    const SonarRing& ring = log.header.ring;
    constexpr int kN = 25, kWindows = 16;
    std::vector<std::vector<Footprint>> out;
    for (int w = 0; w < kWindows; ++w) {
      const size_t last = kN + (scans.size() - kN - 1) * w / (kWindows - 1);
      std::vector<Footprint> fp;
      for (size_t k = last + 1 - kN; k <= last; ++k) {
        const Pose2 rel = Between(scans[last].odom, scans[k].odom);
        for (int a : ring.ActiveIndices()) {
          if (!IsEcho(scans[k].scan.ranges_m[a])) continue;
          const Pose2 sensor = Compose(rel, ring.mounts[a]);
          fp.push_back(
              {sensor.translation(), scans[k].scan.ranges_m[a], sensor.theta, ring.beam_width_rad});
        }
      }
      out.push_back(std::move(fp));
    }
    return out;
  }();
  return windows;
}

// Time per window (the benchmark iterates over the windows).
void BM_CirclingReference(benchmark::State& state) {
  const auto& windows = Windows();
  const CirclingOptions o;
  size_t w = 0, readings = 0, circles = 0;
  for (auto _ : state) {
    const CircleCloud c = CirclingReference(windows[w], o);
    readings += windows[w].size();
    circles += c.circles.size();
    benchmark::DoNotOptimize(c.circles.data());
    w = (w + 1) % windows.size();
  }
  state.counters["readings"] = benchmark::Counter(readings, benchmark::Counter::kAvgIterations);
  state.counters["circles"] = benchmark::Counter(circles, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_CirclingReference)->Unit(benchmark::kMicrosecond)->Iterations(32);

// Arg: the instruction-set cap (0 SSE2, 1 AVX, 2 AVX-512; the output is the
// same at every level).
void BM_CirclingFast(benchmark::State& state) {
  const auto& windows = Windows();
  CirclingFast fast(CirclingOptions{}, static_cast<CirclingSimd>(state.range(0)));
  if (static_cast<int>(fast.simd()) != state.range(0)) {
    state.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  size_t w = 0, readings = 0, circles = 0;
  for (auto _ : state) {
    const CircleCloud c = fast.Run(windows[w]);
    readings += windows[w].size();
    circles += c.circles.size();
    benchmark::DoNotOptimize(c.circles.data());
    w = (w + 1) % windows.size();
  }
  state.counters["readings"] = benchmark::Counter(readings, benchmark::Counter::kAvgIterations);
  state.counters["circles"] = benchmark::Counter(circles, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_CirclingFast)
    ->ArgName("simd")
    ->Arg(static_cast<int>(CirclingSimd::kAvx512))
    ->Arg(static_cast<int>(CirclingSimd::kAvx))
    ->Arg(static_cast<int>(CirclingSimd::kSse2))
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(1600);

// Arc-Hough line extraction on the same windows, all readings usable.
// Arg 1: one LineExtractor for all windows, as the front end keeps it (its
// buffers are reused); Arg 0: ExtractLines, fresh buffers per window.
void BM_ExtractLines(benchmark::State& state) {
  const auto& windows = Windows();
  const LineExtractorOptions o;
  LineExtractor extractor(o);
  const bool reuse = state.range(0) != 0;
  size_t w = 0, lines = 0;
  for (auto _ : state) {
    const std::vector<bool> usable(windows[w].size(), true);
    const std::vector<LineFit> l =
        reuse ? extractor.Extract(windows[w], usable) : ExtractLines(windows[w], usable, o);
    lines += l.size();
    benchmark::DoNotOptimize(l.data());
    w = (w + 1) % windows.size();
  }
  state.counters["lines"] = benchmark::Counter(lines, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ExtractLines)
    ->ArgName("reuse")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(320);

}  // namespace
}  // namespace salient
