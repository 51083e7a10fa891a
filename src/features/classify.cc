#include "salient/features/classify.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "salient/geometry/angles.h"

namespace salient {

std::vector<SalientGroup> ClassifyCircles(const CircleCloud& cloud,
                                          const ClassifyOptions& options) {
  const auto& circles = cloud.circles;
  const int n = static_cast<int>(circles.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return circles[a].radius_m > circles[b].radius_m; });
  std::vector<bool> grouped(n, false);
  std::vector<SalientGroup> groups;
  for (int seed : order) {
    if (grouped[seed]) continue;
    const CircleHypothesis& s = circles[seed];
    SalientGroup g;
    g.seed_radius_m = s.radius_m;
    g.circle_ids.push_back(seed);
    grouped[seed] = true;
    const double r2 = s.radius_m * s.radius_m;
    for (int c = 0; c < n; ++c) {
      if (grouped[c]) continue;
      if ((circles[c].center - s.center).squaredNorm() <= r2) {
        grouped[c] = true;
        g.circle_ids.push_back(c);
      }
    }
    double weight = 0.0;
    Vec2 sum = Vec2::Zero();
    for (int c : g.circle_ids) {
      const CircleHypothesis& q = circles[c];
      weight += q.support;
      sum += q.support * q.center;
      g.readings.push_back(q.first);
      g.readings.push_back(q.second);
      for (int k = 0; k < q.support; ++k)
        g.readings.push_back(cloud.confirmers[q.confirm_begin + k]);
    }
    std::sort(g.readings.begin(), g.readings.end());
    g.readings.erase(std::unique(g.readings.begin(), g.readings.end()), g.readings.end());
    g.num_circles = static_cast<int>(weight);
    if (g.num_circles < options.min_circles ||
        static_cast<int>(g.readings.size()) < options.min_readings) {
      continue;
    }
    g.centroid = sum / weight;
    Mat2 scatter = Mat2::Zero();
    for (int c : g.circle_ids) {
      const Vec2 e = circles[c].center - g.centroid;
      scatter += circles[c].support * e * e.transpose();
    }
    scatter /= weight;
    g.covariance = scatter / static_cast<double>(g.readings.size()) +
                   options.sigma_floor_m * options.sigma_floor_m * Mat2::Identity();
    g.covariance = 0.5 * (g.covariance + g.covariance.transpose()).eval();
    groups.push_back(std::move(g));
  }
  return groups;
}

}  // namespace salient

namespace salient {
namespace {

// One Gauss–Newton solve of the refinement problem over `ids`; returns false
// when the normal equations are singular.
// `free_radius` false: ρ is held at 0 (a point reflector). Returns the χ²
// through `chi2`.
bool SolveCircle(const std::vector<Footprint>& fp, const std::vector<int>& ids,
                 const RefineOptions& o, bool free_radius, Vec2* c, double* rho,
                 Eigen::Matrix3d* info, double* chi2) {
  if (!free_radius) *rho = 0.0;
  for (int iter = 0; iter < 10; ++iter) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k : ids) {
      const Vec2 v = *c - fp[k].origin;
      const double dist = v.norm();
      if (dist < 1e-9) return false;
      const double sigma = o.range_sigma_base_m + o.range_sigma_per_m * fp[k].range_m;
      const double w = 1.0 / (sigma * sigma);
      const double e = dist - *rho - fp[k].range_m;
      const Eigen::Vector3d J(v.x() / dist, v.y() / dist, -1.0);
      H += w * J * J.transpose();
      g += w * J * e;
    }
    // Pin ρ (point model) or regularise it very weakly (free model).
    const double wp = free_radius ? 1e-6 : 1e12;
    H(2, 2) += wp;
    Eigen::LDLT<Eigen::Matrix3d> ldlt(H);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 1e-12).all()) return false;
    const Eigen::Vector3d step = -ldlt.solve(g);
    *c += step.head<2>();
    if (free_radius) *rho = std::clamp(*rho + step(2), 0.0, o.max_radius_m);
    *info = H;
    if (step.head<2>().norm() < 1e-6 && std::abs(step(2)) < 1e-6) break;
  }
  *chi2 = 0.0;
  for (int k : ids) {
    const double sigma = o.range_sigma_base_m + o.range_sigma_per_m * fp[k].range_m;
    const double e = (*c - fp[k].origin).norm() - *rho - fp[k].range_m;
    *chi2 += e * e / (sigma * sigma);
  }
  return true;
}

// True when one line tangent to the readings (a plane echoing specularly:
// ρ_k = o_k·n(α) + z_k equal for all k, with α inside every used beam)
// explains all of `ids` but at most `allowed_missing` (readings whose beam
// excludes α or off the line by more than outlier_sigmas·σ) with χ² ≤
// `max_chi2` over the readings it explains.
bool ExplainedByLine(const std::vector<Footprint>& fp, const std::vector<int>& ids,
                     const RefineOptions& o, double max_chi2, int allowed_missing) {
  const int need = static_cast<int>(ids.size()) - allowed_missing;
  // Union of the beams, relative to the first reading's axis.
  const double ref = fp[ids.front()].axis_rad;
  double lo = kPi, hi = -kPi;
  for (int k : ids) {
    const double mid = AngleDiff(fp[k].axis_rad, ref);
    lo = std::min(lo, mid - 0.5 * fp[k].beam_width_rad);
    hi = std::max(hi, mid + 0.5 * fp[k].beam_width_rad);
  }
  std::vector<int> members;
  std::vector<double> rho(ids.size()), weight(ids.size());
  constexpr double kStep = 0.0025;  // rad
  for (double a = lo; a <= hi + 1e-12; a += kStep) {
    const Vec2 n(std::cos(ref + a), std::sin(ref + a));
    members.clear();
    for (size_t q = 0; q < ids.size(); ++q) {
      const Footprint& f = fp[ids[q]];
      if (std::abs(AngleDiff(f.axis_rad, ref + a)) > 0.5 * f.beam_width_rad) continue;
      const double sigma = o.range_sigma_base_m + o.range_sigma_per_m * f.range_m;
      rho[q] = f.origin.dot(n) + f.range_m;
      weight[q] = 1.0 / (sigma * sigma);
      members.push_back(static_cast<int>(q));
    }
    if (static_cast<int>(members.size()) < need) continue;
    // Weighted mean offset, one outlier round, refit.
    for (int round = 0; round < 2; ++round) {
      double sw = 0.0, swr = 0.0;
      for (int q : members) {
        sw += weight[q];
        swr += weight[q] * rho[q];
      }
      const double mean = swr / sw;
      if (round == 0) {
        std::vector<int> keep;
        for (int q : members) {
          const double e2 = (rho[q] - mean) * (rho[q] - mean) * weight[q];
          if (e2 <= o.outlier_sigmas * o.outlier_sigmas) keep.push_back(q);
        }
        members.swap(keep);
        if (static_cast<int>(members.size()) < need || members.empty()) break;
        continue;
      }
      double chi2 = 0.0;
      for (int q : members) chi2 += (rho[q] - mean) * (rho[q] - mean) * weight[q];
      if (chi2 <= max_chi2) return true;
    }
  }
  return false;
}

// Number of distinct sensor places among `ids`: a reading counts when its
// origin is at least `separation_m` from every place counted before it.
int DistinctPlaces(const std::vector<Footprint>& fp, const std::vector<int>& ids,
                   double separation_m) {
  std::vector<Vec2> places;
  for (int k : ids) {
    bool distinct = true;
    for (const Vec2& p : places) distinct = distinct && (fp[k].origin - p).norm() >= separation_m;
    if (distinct) places.push_back(fp[k].origin);
  }
  return static_cast<int>(places.size());
}

}  // namespace

std::optional<RefinedPoint> RefineGroup(const SalientGroup& group, const std::vector<Footprint>& fp,
                                        const RefineOptions& o) {
  struct Fit {
    Vec2 c;
    double rho = 0.0;
    std::vector<int> ids;
    Eigen::Matrix3d info;
    double chi2 = 0.0;
  };
  // Gauss–Newton with inlier rounds: keep the readings tangent to the fitted
  // circle within outlier_sigmas·σ and seeing its centre inside their beam.
  auto fit_with_rounds = [&](bool free_radius, const Vec2& c0, double rho0) -> std::optional<Fit> {
    Fit f;
    f.c = c0;
    f.rho = rho0;
    f.ids = group.readings;
    for (int round = 0; round < 4; ++round) {
      if (static_cast<int>(f.ids.size()) < o.min_inliers) return std::nullopt;
      if (!SolveCircle(fp, f.ids, o, free_radius, &f.c, &f.rho, &f.info, &f.chi2)) {
        return std::nullopt;
      }
      std::vector<int> keep;
      for (int k : group.readings) {
        const Vec2 v = f.c - fp[k].origin;
        const double sigma = o.range_sigma_base_m + o.range_sigma_per_m * fp[k].range_m;
        const double e = v.norm() - f.rho - fp[k].range_m;
        if (std::abs(e) > o.outlier_sigmas * sigma) continue;
        if (!InsideBeam(fp[k], std::atan2(v.y(), v.x()), 0.05)) continue;
        keep.push_back(k);
      }
      if (keep == f.ids) return f;
      f.ids = std::move(keep);
    }
    if (static_cast<int>(f.ids.size()) < o.min_inliers) return std::nullopt;
    if (!SolveCircle(fp, f.ids, o, free_radius, &f.c, &f.rho, &f.info, &f.chi2)) {
      return std::nullopt;
    }
    return f;
  };
  // The point model first (well conditioned even for narrow views).
  std::optional<Fit> best = fit_with_rounds(/*free_radius=*/false, group.centroid, 0.0);
  if (!best) return std::nullopt;
  // Model selection: a free radius wins when it keeps at least as many
  // readings and lowers χ² on them by more than cylinder_chi2_gain compared
  // with the point model on the same readings.
  const Vec2 away = (best->c - fp[best->ids.front()].origin).normalized();
  const double rho0 = 0.5 * o.max_radius_m;
  const std::optional<Fit> free =
      fit_with_rounds(/*free_radius=*/true, best->c + rho0 * away, rho0);
  if (free && free->ids.size() >= best->ids.size() && free->rho > 0.0) {
    Fit point_same;
    point_same.c = best->c;
    point_same.rho = 0.0;
    if (SolveCircle(fp, free->ids, o, /*free_radius=*/false, &point_same.c, &point_same.rho,
                    &point_same.info, &point_same.chi2) &&
        point_same.chi2 - free->chi2 > o.cylinder_chi2_gain) {
      best = free;
    }
  }
  if (o.reject_planar && ExplainedByLine(fp, best->ids, o, best->chi2 + o.planar_chi2_margin,
                                         o.planar_allowed_missing)) {
    return std::nullopt;
  }
  if (DistinctPlaces(fp, best->ids, o.min_place_separation_m) < o.min_inlier_places) {
    return std::nullopt;
  }
  const Vec2 c = best->c;
  const double rho = best->rho;
  const std::vector<int>& ids = best->ids;
  const Eigen::Matrix3d& info = best->info;
  RefinedPoint r;
  r.point = c;
  r.radius_m = rho;
  r.inliers = ids;
  const Eigen::Matrix3d cov = info.inverse();
  r.covariance = cov.topLeftCorner<2, 2>() + o.sigma_floor_m * o.sigma_floor_m * Mat2::Identity();
  r.covariance = 0.5 * (r.covariance + r.covariance.transpose()).eval();
  return r;
}

}  // namespace salient
