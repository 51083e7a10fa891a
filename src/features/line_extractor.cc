#include "salient/features/line_extractor.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "salient/geometry/angles.h"

namespace salient {
namespace {

Vec2 Normal(double alpha) { return {std::cos(alpha), std::sin(alpha)}; }

}  // namespace

LineFit FitLine(const std::vector<Vec2>& points, double sigma_floor_m) {
  assert(points.size() >= 3);
  const double n = static_cast<double>(points.size());
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : points) c += p;
  c /= n;
  Mat2 scatter = Mat2::Zero();
  for (const Vec2& p : points) scatter += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Mat2> eig(scatter);
  // Smallest eigenvalue first: its eigenvector is the normal (Table 2 (a)).
  const Vec2 normal = eig.eigenvectors().col(0);
  LineFit fit;
  fit.alpha_rad = std::atan2(normal.y(), normal.x());
  fit.rho_m = c.dot(normal);
  if (fit.rho_m < 0.0) {
    fit.rho_m = -fit.rho_m;
    fit.alpha_rad = WrapAngle(fit.alpha_rad + kPi);
  }
  const Vec2 nrm = Normal(fit.alpha_rad);
  const Vec2 tangent(-nrm.y(), nrm.x());  // dn/dα
  double sum_r2 = 0.0, sum_t2 = 0.0, t_min = 0.0, t_max = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    const double r = points[i].dot(nrm) - fit.rho_m;
    const double t = (points[i] - c).dot(tangent);
    sum_r2 += r * r;
    sum_t2 += t * t;
    if (i == 0 || t < t_min) t_min = t;  // Table 2 (d)–(h): farthest projected pair
    if (i == 0 || t > t_max) t_max = t;
  }
  const Vec2 foot = c - (c.dot(nrm) - fit.rho_m) * nrm;  // projection of c (b, c)
  fit.end_a = foot + t_min * tangent;
  fit.end_b = foot + t_max * tangent;
  fit.rms_m = std::sqrt(sum_r2 / n);
  const double sigma2 = std::max(n > 2.0 ? sum_r2 / (n - 2.0) : 0.0, sigma_floor_m * sigma_floor_m);
  const double var_alpha = sigma2 / std::max(sum_t2, 1e-12);
  Mat2 J;
  J << 1.0, c.dot(tangent), 0.0, 1.0;
  Mat2 base = Mat2::Zero();
  base(0, 0) = sigma2 / n;
  base(1, 1) = var_alpha;
  fit.covariance = J * base * J.transpose();
  fit.covariance = 0.5 * (fit.covariance + fit.covariance.transpose()).eval();
  return fit;
}

LineExtractor::LineExtractor(const LineExtractorOptions& options)
    : options_(options),
      num_alpha_cells_(static_cast<int>(std::ceil(2.0 * kPi / options.alpha_bin_rad))) {
  assert(options_.alpha_bin_rad > 0.0 && options_.rho_bin_m > 0.0);
  cell_normal_.resize(num_alpha_cells_);
  for (int a = 0; a < num_alpha_cells_; ++a) {
    cell_normal_[a] = Normal(-kPi + (a + 0.5) * options_.alpha_bin_rad);
  }
}

std::vector<LineFit> ExtractLines(const std::vector<Footprint>& fp, const std::vector<bool>& usable,
                                  const LineExtractorOptions& o) {
  return LineExtractor(o).Extract(fp, usable);
}

std::vector<LineFit> LineExtractor::Extract(const std::vector<Footprint>& fp,
                                            const std::vector<bool>& usable) {
  const LineExtractorOptions& o = options_;
  assert(usable.size() == fp.size());
  const int n = static_cast<int>(fp.size());
  std::vector<int> cand;
  double rho_extent = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!usable[i] || !(fp[i].range_m > o.r_min_m && fp[i].range_m < o.r_max_m)) continue;
    cand.push_back(i);
    rho_extent = std::max(rho_extent, fp[i].origin.norm() + fp[i].range_m);
  }
  std::vector<LineFit> lines;
  if (static_cast<int>(cand.size()) < o.min_points) return lines;

  const int na = num_alpha_cells_;
  const double rho_off = rho_extent + o.rho_bin_m;
  const int nr = static_cast<int>(std::ceil(2.0 * rho_off / o.rho_bin_m)) + 1;
  const std::vector<Vec2>& bin_normal = cell_normal_;
  if (votes_.size() < static_cast<size_t>(na) * nr) votes_.resize(static_cast<size_t>(na) * nr, 0);
  std::vector<int>& acc = votes_;
  std::vector<size_t>& touched = touched_;
  touched.clear();
  // Cell (α a, ρ r) is acc[r·na + a]; peaks are ranked by a·nr + r.
  auto rank = [&](size_t cell) { return (cell % na) * nr + cell / na; };
  auto bin_of_angle = [&](double ang) {
    int a = static_cast<int>(std::floor((WrapAngle(ang) + kPi) / o.alpha_bin_rad));
    return std::clamp(a, 0, na - 1);
  };
  // Each reading votes once per α cell of its beam.
  auto vote = [&](int i, int delta) {
    const Footprint& f = fp[i];
    const int a0 = bin_of_angle(f.axis_rad - 0.5 * f.beam_width_rad);
    const int count = static_cast<int>(std::round(f.beam_width_rad / o.alpha_bin_rad));
    for (int q = 0, a = a0; q <= count; ++q, a = a + 1 < na ? a + 1 : 0) {  // a = (a0 + q) mod na
      const double rho = f.origin.dot(bin_normal[a]) + f.range_m;
      const int r = static_cast<int>(std::floor((rho + rho_off) / o.rho_bin_m));
      if (r < 0 || r >= nr) continue;
      const size_t cell = static_cast<size_t>(r) * na + a;
      if (acc[cell] == 0 && delta > 0) touched.push_back(cell);
      acc[cell] += delta;
    }
  };
  for (int i : cand) vote(i, +1);

  std::vector<bool> taken(n, false);
  const int max_attempts = 4 * o.max_lines + 16;
  for (int attempt = 0; attempt < max_attempts && static_cast<int>(lines.size()) < o.max_lines;
       ++attempt) {
    size_t cell = 0, cell_rank = 0;
    int best = 0;
    for (size_t t : touched) {
      if (acc[t] > best || (acc[t] == best && rank(t) < cell_rank)) {
        best = acc[t];
        cell = t;
        cell_rank = rank(t);
      }
    }
    if (best < o.min_points) break;
    double alpha = -kPi + (static_cast<double>(cell % na) + 0.5) * o.alpha_bin_rad;
    double rho = -rho_off + (static_cast<double>(cell / na) + 0.5) * o.rho_bin_m;
    std::vector<int> support;
    LineFit fit;
    bool ok = false;
    for (int iter = 0; iter < 4; ++iter) {
      // Readings tangent to the line (α, ρ) inside their beams.
      support.clear();
      const Vec2 nrm = Normal(alpha);
      for (int i : cand) {
        if (taken[i]) continue;
        const Footprint& f = fp[i];
        if (!InsideBeam(f, alpha, 0.5 * o.alpha_bin_rad)) continue;
        const double tol =
            std::max(o.support_tol_m,
                     o.support_sigmas * (o.range_sigma_base_m + o.range_sigma_per_m * f.range_m));
        if (std::abs(f.origin.dot(nrm) + f.range_m - rho) < tol) support.push_back(i);
      }
      if (static_cast<int>(support.size()) < o.min_points) break;
      std::vector<Vec2> pts;
      for (int i : support) pts.push_back(fp[i].origin + fp[i].range_m * nrm);
      fit = FitLine(pts, o.sigma_floor_m);
      // Keep the orientation of the voting normal (sensor → wall).
      if (Normal(fit.alpha_rad).dot(nrm) < 0.0) {
        alpha = WrapAngle(fit.alpha_rad + kPi);
        rho = -fit.rho_m;
      } else {
        alpha = fit.alpha_rad;
        rho = fit.rho_m;
      }
      ok = true;
    }
    // Remove the peak's own votes either way, so the search moves on.
    if (!ok) {
      acc[cell] = 0;
      continue;
    }
    int origins = 0;
    for (size_t s = 0; s < support.size(); ++s) {
      bool distinct = true;
      for (size_t t = 0; t < s && distinct; ++t) {
        distinct =
            (fp[support[s]].origin - fp[support[t]].origin).norm() >= o.min_origin_separation_m;
      }
      origins += distinct ? 1 : 0;
    }
    const bool accept = origins >= o.min_origins && fit.rms_m <= o.max_rms_m &&
                        (fit.end_b - fit.end_a).norm() >= o.min_length_m;
    if (!accept) {
      acc[cell] = 0;
      continue;
    }
    for (int i : support) {
      taken[i] = true;
      vote(i, -1);
    }
    fit.support = support;
    lines.push_back(std::move(fit));
  }
  for (size_t t : touched) acc[t] = 0;  // the accumulator is all zero between calls
  std::stable_sort(lines.begin(), lines.end(), [](const LineFit& a, const LineFit& b) {
    return a.support.size() > b.support.size();
  });
  return lines;
}

}  // namespace salient
