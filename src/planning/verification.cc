#include "salient/planning/verification.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "salient/io/error.h"
#include "salient/sim/random.h"
#include "salient/world/plan_validation.h"

namespace salient {
namespace {

// Rng::Stream ids of the placement errors (cylinder i uses this + i); the
// simulator uses streams 1 and 2 of the same seed.
constexpr uint64_t kPlacementErrorStream = 1000;

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - i) * (v[j] - v[i]);
}

// Time average of a piecewise-constant signal over [t0, t1].
double TimeAverage(const std::vector<SlamStep>& steps, double t0, double t1) {
  double area = 0.0, span = 0.0;
  for (size_t i = 0; i + 1 < steps.size(); ++i) {
    const double a = std::max(steps[i].t, t0), b = std::min(steps[i + 1].t, t1);
    if (b <= a) continue;
    area += steps[i].det_Pvv * (b - a);
    span += b - a;
  }
  return span > 0.0 ? area / span : (steps.empty() ? 0.0 : steps.back().det_Pvv);
}

void Summarize(ArmResult* arm) {
  std::vector<double> det, det2, ate, mx, nees;
  size_t curve_len = 0;
  for (const RunMetrics& r : arm->runs) {
    det.push_back(r.mean_det);
    det2.push_back(r.mean_det_second_half);
    ate.push_back(r.ate_rmse_m);
    mx.push_back(r.max_error_m);
    nees.push_back(r.mean_nees);
    arm->num_diverged += r.diverged ? 1 : 0;
    curve_len = std::max(curve_len, r.det_curve.size());
  }
  arm->mean_det = MeanWithCi(det);
  arm->mean_det_second_half = MeanWithCi(det2);
  arm->ate_rmse_m = MeanWithCi(ate);
  arm->max_error_m = MeanWithCi(mx);
  arm->mean_nees = MeanWithCi(nees);
  for (size_t k = 0; k < curve_len; ++k) {
    std::vector<double> v;
    for (const RunMetrics& r : arm->runs) {
      if (k < r.det_curve.size()) v.push_back(r.det_curve[k]);
    }
    double sum = 0.0;
    for (double x : v) sum += x;
    arm->det_curve_mean.push_back(v.empty() ? 0.0 : sum / v.size());
    arm->det_curve_p10.push_back(Percentile(v, 0.1));
    arm->det_curve_p90.push_back(Percentile(v, 0.9));
  }
}

// exp of the mean log ratio with its CI, minus one.
void LogRatioChange(const std::vector<double>& a, const std::vector<double>& b, double* change,
                    double* lo, double* hi) {
  std::vector<double> lr;
  for (size_t i = 0; i < a.size(); ++i) {
    const double tiny = 1e-300;
    lr.push_back(std::log(std::max(a[i], tiny)) - std::log(std::max(b[i], tiny)));
  }
  const MeanCi m = MeanWithCi(lr);
  *change = std::exp(m.mean) - 1.0;
  *lo = std::exp(m.ci_low) - 1.0;
  *hi = std::exp(m.ci_high) - 1.0;
}

PairedComparison Compare(const ArmResult& arm, const ArmResult& base) {
  PairedComparison c;
  c.arm = arm.arm.name;
  c.baseline = base.arm.name;
  std::vector<double> d_a, d_b, d2_a, d2_b, ate, mx;
  for (size_t i = 0; i < arm.runs.size() && i < base.runs.size(); ++i) {
    assert(arm.runs[i].seed == base.runs[i].seed);
    d_a.push_back(arm.runs[i].mean_det);
    d_b.push_back(base.runs[i].mean_det);
    d2_a.push_back(arm.runs[i].mean_det_second_half);
    d2_b.push_back(base.runs[i].mean_det_second_half);
    ate.push_back(arm.runs[i].ate_rmse_m - base.runs[i].ate_rmse_m);
    mx.push_back(arm.runs[i].max_error_m - base.runs[i].max_error_m);
  }
  LogRatioChange(d_a, d_b, &c.det_change, &c.det_change_ci_low, &c.det_change_ci_high);
  LogRatioChange(d2_a, d2_b, &c.det2_change, &c.det2_change_ci_low, &c.det2_change_ci_high);
  c.ate_diff_m = MeanWithCi(ate);
  c.max_error_diff_m = MeanWithCi(mx);
  c.ate_change =
      base.ate_rmse_m.mean > 0.0 ? arm.ate_rmse_m.mean / base.ate_rmse_m.mean - 1.0 : 0.0;
  c.det_better = c.det_change_ci_high < 0.0 && d_a.size() >= 2;
  c.ate_better = c.ate_diff_m.n >= 2 && c.ate_diff_m.ci_high < 0.0;
  return c;
}

std::string Percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%+.0f %%", 100.0 * x);
  return buf;
}

std::string Point(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

std::string Metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f m", v);
  return buf;
}

}  // namespace

FloorPlan WithCylinders(const FloorPlan& plan, const std::vector<Circle>& cylinders,
                        const std::string& prefix) {
  FloorPlan out = plan;
  for (size_t i = 0; i < cylinders.size(); ++i) {
    out.cylinders.push_back({prefix + "-" + std::to_string(i + 1), cylinders[i]});
  }
  return out;
}

CylinderRun PlaceCylinders(const FloorPlan& plan, const std::vector<Circle>& planned,
                           double surveyed_sigma_m, uint64_t seed,
                           const PipelineOptions& pipeline) {
  CylinderRun run;
  run.pipeline = pipeline;
  std::vector<Circle> placed = planned;
  if (surveyed_sigma_m > 0.0) {
    for (size_t i = 0; i < placed.size(); ++i) {
      SurveyedPoint p;
      p.position = planned[i].center;
      p.covariance = surveyed_sigma_m * surveyed_sigma_m * Mat2::Identity();
      p.radius_m = planned[i].radius_m;
      run.pipeline.slam.surveyed_points.push_back(p);
      Rng rng = Rng::Stream(seed, kPlacementErrorStream + i);
      placed[i].center += surveyed_sigma_m * Vec2(rng.Normal(), rng.Normal());
    }
  }
  run.world = WithCylinders(plan, placed);
  return run;
}

void ValidateCylinders(const FloorPlan& plan, const std::vector<Circle>& cylinders,
                       const std::string& source) {
  auto key = [](size_t i) { return "cylinders[" + std::to_string(i) + "]"; };
  for (size_t i = 0; i < cylinders.size(); ++i) {
    const Circle& c = cylinders[i];
    std::string what;
    const double clearance = LegClearance(plan, c.center, c.center, &what);
    if (clearance < c.radius_m) {
      throw InputError(source, 0, key(i),
                       "cylinder at " + Point(c.center) + " overlaps " + what + " (centre " +
                           Metres(clearance) + " from it, radius " + Metres(c.radius_m) + ")");
    }
    for (size_t j = 0; j < i; ++j) {
      if ((c.center - cylinders[j].center).norm() < c.radius_m + cylinders[j].radius_m) {
        throw InputError(source, 0, key(i),
                         "cylinder at " + Point(c.center) + " overlaps " + key(j));
      }
    }
  }
  FloorPlan world = plan;
  for (size_t i = 0; i < cylinders.size(); ++i) world.cylinders.push_back({key(i), cylinders[i]});
  PlanValidationOptions options;
  const std::vector<PlanProblem> problems = FindPlanProblems(world, options);
  if (!problems.empty()) {
    throw InputError(source, 0, "cylinders",
                     "the cylinders block the plan's route: " + problems.front().key + ": " +
                         problems.front().message);
  }
}

RunMetrics MetricsOf(const SlamResult& result, double curve_step_s, double divergence_ate_m) {
  RunMetrics m;
  const std::vector<SlamStep>& steps = result.steps;
  if (!steps.empty()) {
    const double t0 = steps.front().t, t1 = steps.back().t;
    m.mean_det = TimeAverage(steps, t0, t1);
    m.mean_det_second_half = TimeAverage(steps, 0.5 * (t0 + t1), t1);
    double nees_sum = 0.0;
    int nees_n = 0;
    for (const SlamStep& s : steps) {
      if (s.nees) {
        nees_sum += *s.nees;
        ++nees_n;
      }
    }
    m.mean_nees = nees_n > 0 ? nees_sum / nees_n : 0.0;
    size_t i = 0;
    for (double t = t0; t <= t1 + 1e-9; t += curve_step_s) {
      while (i + 1 < steps.size() && steps[i + 1].t <= t) ++i;
      m.det_curve.push_back(steps[i].det_Pvv);
    }
  }
  const ErrorStats ate = ComputeAte(result.truth, result.slam);
  m.ate_rmse_m = ate.rmse;
  m.max_error_m = ate.max;
  m.num_landmarks = static_cast<int>(result.map.points.size() + result.map.lines.size());
  m.diverged =
      !std::isfinite(ate.rmse) || ate.rmse > divergence_ate_m || !std::isfinite(m.mean_det);
  return m;
}

VerificationResult Verify(const FloorPlan& plan, const std::vector<VerificationArm>& arms,
                          const VerificationOptions& options) {
  assert(!arms.empty());
  const int seeds = std::max(1, options.num_seeds);
  for (const VerificationArm& a : arms) {
    if (!a.cylinders_per_seed.empty() && static_cast<int>(a.cylinders_per_seed.size()) < seeds) {
      throw InputError("verification arm '" + a.name +
                       "': " + std::to_string(a.cylinders_per_seed.size()) +
                       " per-seed placements for " + std::to_string(seeds) + " seeds");
    }
  }

  VerificationResult result;
  result.curve_step_s = options.curve_step_s;
  result.arms.resize(arms.size());
  for (size_t a = 0; a < arms.size(); ++a) {
    result.arms[a].arm = arms[a];
    result.arms[a].runs.resize(seeds);
  }
  const int total = static_cast<int>(arms.size()) * seeds;
  std::atomic<int> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    for (int task = next++; task < total; task = next++) {
      const int a = task / seeds, s = task % seeds;
      try {
        Simulator::Options sim = options.simulator;
        sim.seed = options.first_seed + s;
        const VerificationArm& arm = arms[a];
        const CylinderRun run = PlaceCylinders(
            plan, arm.cylinders_per_seed.empty() ? arm.cylinders : arm.cylinders_per_seed[s],
            options.surveyed_cylinder_sigma_m, sim.seed, options.pipeline);
        const ExplorationLog log = Simulator(sim).Run(run.world);
        const SlamResult slam = RunSonarSlam(log, run.pipeline);
        RunMetrics m = MetricsOf(slam, options.curve_step_s, options.divergence_ate_m);
        m.seed = sim.seed;
        result.arms[a].runs[s] = std::move(m);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
      const int d = ++done;
      if (options.progress) options.progress(d, total);
    }
  };
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, total);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  for (ArmResult& arm : result.arms) Summarize(&arm);
  for (size_t a = 1; a < result.arms.size(); ++a) {
    result.comparisons.push_back(Compare(result.arms[a], result.arms[0]));
  }
  if (result.comparisons.empty()) {
    result.verdict = "no placement to compare";
  } else {
    const PairedComparison& c = result.comparisons.front();
    const bool good = c.det_better && c.ate_better;
    result.verdict = c.arm + " vs " + c.baseline + ": time-averaged det P_vv " +
                     Percent(c.det_change) + " (95 % CI " + Percent(c.det_change_ci_low) + " to " +
                     Percent(c.det_change_ci_high) + "), ATE RMSE " + Percent(c.ate_change) +
                     (good ? " — significant improvement"
                           : (c.det_better || c.ate_better ? " — partial improvement"
                                                           : " — no significant improvement"));
  }
  return result;
}

}  // namespace salient
