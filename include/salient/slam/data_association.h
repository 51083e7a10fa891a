// Data association for the EKF-SLAM: maximum-likelihood nearest neighbour
// with Mahalanobis gating, and JCBB (Neira & Tardós, "Data association in
// stochastic mapping using the joint compatibility test", IEEE T-RA 17(6),
// 2001) for clutter; plus the tentative-landmark list that keeps a single
// spurious extraction out of the map.
#ifndef SALIENT_SLAM_DATA_ASSOCIATION_H_
#define SALIENT_SLAM_DATA_ASSOCIATION_H_

#include <functional>
#include <vector>

#include "salient/slam/ekf_slam.h"

namespace salient {

// Per-observation outcome besides a landmark index ≥ 0.
constexpr int kNewLandmark = -1;  // incompatible with every landmark: may start one
constexpr int kDiscarded = -2;    // ambiguous, or near a landmark without passing the gate

enum class AssociationMethod { kNearestNeighbour, kJcbb };

struct AssociationOptions {
  AssociationMethod method = AssociationMethod::kNearestNeighbour;
  // Individual compatibility: d² = νᵀS⁻¹ν < gate_chi2 (χ²(2) 0.999 = 13.82).
  double gate_chi2 = 13.82;
  // An observation starts a landmark only when d² ≥ new_landmark_chi2 for
  // every landmark (χ²(2) 0.99999 = 23.03); between the gates it is dropped.
  double new_landmark_chi2 = 23.03;
  // ML cost d² + ln det S (true) or plain d² (false) to rank candidates.
  bool maximum_likelihood = true;
  // Tentative landmarks (LandmarkInfo::confirmed false) are candidates only
  // for observations that no confirmed landmark gates. Otherwise a tentative
  // landmark started by an outlier next to a confirmed one collects that
  // landmark's sightings, is confirmed and both live on as a duplicate
  // (large.txt, own association: a 5σ range outlier of id 39 at t = 1978).
  bool confirmed_first = true;
  // Drop an observation when a second candidate is within this much d² of
  // the best (NN only; 0 disables).
  double ambiguity_margin_chi2 = 0.0;
  // JCBB: joint χ²(2k) quantile and the search budget (nodes); when the
  // budget runs out the best hypothesis found so far is used.
  double joint_confidence = 0.999;
  int jcbb_max_nodes = 20000;
};

// Returns one entry per observation: a landmark index, kNewLandmark or
// kDiscarded. Only landmarks of `kind` are candidates; `compatible(i, l)`
// (optional) vetoes pairs (e.g. line overlap) but a vetoed landmark near the
// observation still makes it ambiguous (kDiscarded); `relevant(i, l)`
// (optional) false removes the pair altogether, nearness included (e.g. a
// wall face seen from behind). Each landmark is used at
// most once. Cost: O(observations × landmarks) gating with O(1) each (the
// robot and landmark blocks of P only), then NN or JCBB on the compatible
// pairs.
std::vector<int> Associate(const EkfSlam& ekf, LandmarkKind kind, const std::vector<Vec2>& z,
                           const std::vector<Mat2>& R, const AssociationOptions& options,
                           const std::function<bool(int, int)>& compatible = nullptr,
                           const std::function<bool(int, int)>& relevant = nullptr);

// Returns the smallest squared Mahalanobis distance, in the plan frame,
// between the point that observation z = (range, bearing) with covariance R
// places by the inverse model (eq. 8) and each point landmark m_l:
//   d² = eᵀ S⁻¹ e,  e = y(x_v, z) − m_l,
//   S = [Y_v −I] P_{(v,l)} [Y_v −I]ᵀ + Y_z R Y_zᵀ   (eq. 10 Jacobians),
// or +inf when there is no point landmark. At short range this is the
// reliable "no known landmark here" test: y is nearly linear there (its
// errors scale with r·σ_θ), whereas the bearing prediction h(x, m) that
// Associate gates on is not (∂b/∂m grows as 1/r, so a close sighting of a
// known landmark can fail the polar gate). Cost O(landmarks), O(1) each.
double MinPointDistanceChi2(const EkfSlam& ekf, const Vec2& z, const Mat2& R);

// Returns the χ²(k) quantile for probability p (Wilson–Hilferty with a
// Newton refinement on the regularized gamma; |error| < 1e-6 for k ≤ 200).
double ChiSquareQuantile(double p, int k);

// New landmarks enter the state at once (eqs. 8–10) as TENTATIVE; one is
// confirmed after `confirm_hits` sightings in all (the first included).
// Only confirmed landmarks are reported in the map (and counted), so a
// single spurious extraction never becomes a landmark. With timeout_s > 0 a
// landmark still tentative timeout_s after its last sighting is removed from
// the state (marginalised, exact). Default 0 = keep it: on the sonar runs
// each corner is extracted only about twice per pass (the front end
// consumes its readings), and removing unconfirmed ones threw away real
// corners and broke loop closures (home run, seeds 1–5: ATE 0.11–0.21 m
// kept vs 0.09–1.5 m removed at 30 s).
struct TentativeOptions {
  int confirm_hits = 3;
  double timeout_s = 0.0;
};

}  // namespace salient

#endif  // SALIENT_SLAM_DATA_ASSOCIATION_H_
