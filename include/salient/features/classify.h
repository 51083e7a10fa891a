// Classification of the circle cloud into sonar salient features, first
// paper §II.C and Fig. 5: the largest circles are taken first; each gathers
// the not yet grouped circles whose centres lie inside it; a group with fewer
// than N_min members is dropped; the centroid of the members' centres is the
// salient feature.
//
// Members are counted as in Table I's storage C, i.e. a circle confirmed by s
// third footprints counts s times (CircleHypothesis::support), and the
// centroid is weighted the same way. Covariance of the centroid: the weighted
// scatter of the centres divided by the number of distinct readings that
// produced the group (circles sharing readings are not independent), plus an
// isotropic floor σ_floor² (the paper's repeatability, 0.03–0.04 m).
#ifndef SALIENT_FEATURES_CLASSIFY_H_
#define SALIENT_FEATURES_CLASSIFY_H_

#include <optional>
#include <vector>

#include "salient/features/circling.h"

namespace salient {

struct ClassifyOptions {
  // N_min: a group survives with at least this many members (Σ support).
  int min_circles = 8;
  // A group must also draw on at least this many distinct readings.
  int min_readings = 5;
  // Isotropic floor of the centroid's standard deviation (metres).
  double sigma_floor_m = 0.03;
};

struct SalientGroup {
  Vec2 centroid = Vec2::Zero();        // the salient feature (frame of the cloud)
  Mat2 covariance = Mat2::Identity();  // of the centroid
  int num_circles = 0;                 // Σ support of the members
  double seed_radius_m = 0.0;          // radius of the grouping (largest) circle
  std::vector<int> circle_ids;         // into CircleCloud::circles, seed first
  std::vector<int> readings;           // distinct footprint ids (i, j, k), ascending
};

// Least-squares refinement of a group (our addition; the paper stops at the
// centroid). The centroid of the circle centres lies behind a sharp corner by
// about the mean circle radius, along the viewing direction (each accepted
// circle of radius R passes near the true reflector on its sensor side), so
// it moves with the path. The refinement fits one circle (centre c, radius
// ρ ∈ [0, p_max]) to the group's readings, minimising
//   χ² = Σ_k ((|c − o_k| − ρ − z_k)/σ_k)²,  σ_k = σ_a + σ_b·z_k,
// i.e. the FPA tangency condition over all the group's footprints at once,
// started from the centroid (Gauss–Newton, readings off by more than
// `outlier_sigmas` σ or not seeing c inside their beam are dropped and the fit
// redone). With narrow view angles c and ρ are nearly unobservable apart
// (the circle family of the FPA model), so the model is chosen by evidence:
// the point model (ρ = 0: a corner's vertex) is kept unless the free radius
// lowers χ² by more than `cylinder_chi2_gain` (then c is the cylinder's
// centre). The covariance is the marginal of c of the fit's inverse
// information plus the isotropic floor.
struct RefineOptions {
  double range_sigma_base_m = 0.01;  // σ_k = base + per_m·z_k
  double range_sigma_per_m = 0.01;
  // Drop the group when one wall line tangent to all its inliers (specular
  // plane: equal o·n(α) + z for an α inside every beam) fits about as well
  // as the point (see planar_chi2_margin).
  bool reject_planar = true;
  // The wall line "fits as well" when its χ² is at most the point's plus
  // this margin: the point has one parameter more (2-D position against the
  // line's offset at a scanned angle), and with the narrow view angles of a
  // wall seen by parallel beams both fit within the noise.
  double planar_chi2_margin = 4.0;
  // The line may leave this many of the point's inliers unexplained (a
  // stray echo from elsewhere inside the group).
  int planar_allowed_missing = 1;
  // χ² drop needed to prefer ρ > 0. Large: a box corner's echoes come from
  // the nearest points of its faces inside the beam, slightly short of the
  // vertex, which a small free radius absorbs (gains of ~10–30 seen on
  // simulated corners) and then moves the "centre" 0.1–0.15 m behind the
  // corner; a real cylinder of radius ≥ 5 cm gains hundreds.
  double cylinder_chi2_gain = 40.0;
  double max_radius_m = 0.3;  // p_max
  double outlier_sigmas = 3.0;
  int min_inliers = 6;
  // ... taken from at least this many distinct sensor places (origins at
  // least min_place_separation_m apart): readings repeated at one place (two
  // scans of a robot standing still, or two sonars of the ring passing the
  // same spot) carry no parallax and are one piece of evidence, not two.
  int min_inlier_places = 6;
  double min_place_separation_m = 0.03;  // circling's min_baseline_m
  double sigma_floor_m = 0.03;
};

struct RefinedPoint {
  Vec2 point = Vec2::Zero();
  Mat2 covariance = Mat2::Identity();
  double radius_m = 0.0;
  std::vector<int> inliers;  // footprint ids
};

// Returns the refined point of `group`, or nothing when fewer than
// min_inliers readings (from fewer than min_inlier_places places) agree.
std::optional<RefinedPoint> RefineGroup(const SalientGroup& group,
                                        const std::vector<Footprint>& footprints,
                                        const RefineOptions& options);

// Returns the surviving groups, in the order their seeds were taken
// (decreasing seed radius; ties by circle index).
std::vector<SalientGroup> ClassifyCircles(const CircleCloud& cloud, const ClassifyOptions& options);

}  // namespace salient

#endif  // SALIENT_FEATURES_CLASSIFY_H_
