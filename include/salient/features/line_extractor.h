// Line features from sonar returns, second paper §3 and Table 2.
//
// Grouping (our choice): a Hough transform over sonar *arcs*, as in Tardós et
// al. (the first paper's ref. [5]). A planar surface echoes specularly: the
// reading comes back only when the wall normal lies inside the beam, at the
// perpendicular range, so a reading (o, z, beam) is tangent to the wall line
// n(α)·p = ρ with ρ = o·n(α) + z for the one α (inside the beam) that is the
// wall normal. Each reading therefore votes along a curve ρ(α) over its beam;
// readings of one wall, taken from different places, cross in one (α, ρ)
// cell. This uses the sonar physics directly, needs no guess of where in the
// beam the echo came from (RANSAC or RCDs on beam-axis points would be off by
// up to z·tan(β/2)), and arcs of convex corners do not line up (their
// tangents at the corner differ with the view direction).
//
// For a peak, the supporting readings are those tangent to the line within
// `support_tol_m`; their tangent points o + z·n(α) are fitted by least squares
// (Table 2 (a): total least squares, refitted a few times as α moves), the
// points are projected on the line (b, c) and the farthest projected pair is
// kept as the end points (d–h; the farthest pair of collinear points is the
// pair with the smallest and largest coordinate along the line).
#ifndef SALIENT_FEATURES_LINE_EXTRACTOR_H_
#define SALIENT_FEATURES_LINE_EXTRACTOR_H_

#include <vector>

#include "salient/features/fpa.h"

namespace salient {

struct LineExtractorOptions {
  double r_min_m = 0.05;  // readings outside (r_min, r_max) are ignored
  double r_max_m = 4.0;
  double alpha_bin_rad = 0.017453292519943295;  // Hough α cell (1°)
  double rho_bin_m = 0.03;                      // Hough ρ cell
  // A reading supports a line when |o·n + z − ρ| < max(support_tol_m,
  // support_sigmas·σ(z)), σ(z) = range_sigma_base_m + range_sigma_per_m·z
  // (FeatureExtractor takes σ from the ring).
  double support_tol_m = 0.04;
  double support_sigmas = 3.0;
  double range_sigma_base_m = 0.01;
  double range_sigma_per_m = 0.01;
  int min_points = 8;   // supporting readings
  int min_origins = 4;  // ... from at least this many distinct places
  double min_origin_separation_m = 0.03;
  double min_length_m = 0.5;    // distance between the end points
  double max_rms_m = 0.03;      // residual RMS of the fit
  double sigma_floor_m = 0.01;  // floor of the residual σ in the covariance
  int max_lines = 16;
};

// A fitted line in the footprints' frame: points p with p·(cos α, sin α) = ρ,
// ρ ≥ 0; covariance of (ρ, α) from the fit residuals.
struct LineFit {
  double rho_m = 0.0;
  double alpha_rad = 0.0;
  Mat2 covariance = Mat2::Identity();
  Vec2 end_a = Vec2::Zero();
  Vec2 end_b = Vec2::Zero();
  double rms_m = 0.0;
  std::vector<int> support;  // footprint indices, ascending (empty for FitLine)
};

// Table 2 (a)–(h) on plain points: total least squares fit, projection of
// the points on the line, farthest projected pair as end points. Covariance
// of (ρ, α): σ² = max(Σr²/(N−2), σ_floor²) with var α = σ²/Σt² (t: coordinate
// along the line about the centroid c) and ρ = c·n(α), so
// Σ = J diag(σ²/N, var α) Jᵀ, J = [[1, c·n'(α)], [0, 1]]. Requires N ≥ 3.
LineFit FitLine(const std::vector<Vec2>& points, double sigma_floor_m);

// The Hough line extractor with its buffers kept between calls (the front
// end runs it on every scan): the α cells' normals are computed once, and the
// accumulator, stored ρ-major so that one reading's votes over consecutive α
// cells fall on neighbouring cells, is cleared cell by cell after each call
// instead of being allocated and zeroed. Not thread-safe; one per thread.
class LineExtractor {
 public:
  explicit LineExtractor(const LineExtractorOptions& options);

  // Returns the line features found among footprints[i] with usable[i] true
  // (usable.size() == footprints.size()); each reading supports at most one
  // line. Ordered by decreasing support; ties between equal peaks go to the
  // smaller (α cell, ρ cell) in that order.
  std::vector<LineFit> Extract(const std::vector<Footprint>& footprints,
                               const std::vector<bool>& usable);

  const LineExtractorOptions& options() const { return options_; }

 private:
  LineExtractorOptions options_;
  int num_alpha_cells_ = 0;
  std::vector<Vec2> cell_normal_;  // per α cell, at its centre
  std::vector<int> votes_;         // [ρ cell][α cell]; all zero between calls
  std::vector<size_t> touched_;    // indices into votes_ that received a vote
};

// LineExtractor(options).Extract(footprints, usable).
std::vector<LineFit> ExtractLines(const std::vector<Footprint>& footprints,
                                  const std::vector<bool>& usable,
                                  const LineExtractorOptions& options);

}  // namespace salient

#endif  // SALIENT_FEATURES_LINE_EXTRACTOR_H_
