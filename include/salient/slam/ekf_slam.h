// The EKF-SLAM core of the first paper §III: state and covariance of eq. (6),
// prediction with the differential-drive increment (eq. 7), augmentation by
// eqs. (8)–(10), range–bearing updates of sonar salient features and the
// end-point line model of the second paper (see salient/slam/models.h for
// the line model and why it has no "local effect").
//
// State X = (x_v, y_v, θ_v, landmark blocks...) in the plan frame: a point
// landmark has 2 states (x, y), a line landmark 4 (a.x, a.y, b.x, b.y).
// The filter knows nothing about where observations come from: callers pair
// observations with landmark indices (data_association.h) and hand them in.
//
// Numerics: only the lower triangle of P is stored and updated (it is the
// authoritative copy; Covariance() returns the full symmetric matrix), so
// symmetry holds by construction. Updates are partitioned: H is sparse
// (robot + one landmark block per measurement), W = P·Hᵀ is formed from the
// few columns H touches, and the covariance change is a symmetric rank-2m
// update of the lower triangle — O(n²·m) for m measurements of dimension 2,
// O(n²) per measurement; the full covariance is never inverted. The default
// update is the Joseph form P⁺ = (I − KH)P(I − KH)ᵀ + KRKᵀ, evaluated in its
// expanded O(n²) form P − KWᵀ − WKᵀ + KSKᵀ (exact for any gain K), as the
// symmetric rank update P − K·Vᵀ − V·Kᵀ with V = W − ½KS. The alternative
// kCholesky form P − (W L⁻ᵀ)(W L⁻ᵀ)ᵀ (S = LLᵀ) is the optimal-gain special
// case at half the cost. Angles are wrapped in the state and in innovations.
#ifndef SALIENT_SLAM_EKF_SLAM_H_
#define SALIENT_SLAM_EKF_SLAM_H_

#include <Eigen/Core>
#include <vector>

#include "salient/geometry/pose2.h"
#include "salient/slam/models.h"

namespace salient {

enum class LandmarkKind { kPoint, kLine };
enum class CovarianceUpdate { kJoseph, kCholesky };

struct EkfSlamOptions {
  CovarianceUpdate covariance_update = CovarianceUpdate::kJoseph;
  // Landmark slots allocated up front (grows by doubling).
  int initial_capacity_landmarks = 64;
  // Measurements of point landmarks predicted closer than this (range–
  // bearing is singular at 0) and of degenerate lines are skipped.
  double min_point_range_m = 1e-3;
  // Reset() keeps the robot covariance at least this on its diagonal
  // (σ = 1 µm / 1 µrad for the paper's P0 = 0) so that P_vv stays strictly
  // positive definite and the NEES is defined from the first step.
  double min_pose_variance = 1e-12;
};

struct LandmarkInfo {
  LandmarkKind kind = LandmarkKind::kPoint;
  int offset = 0;  // index of the first state
  int id = -1;     // external id (known-id sources) or -1
  int num_observations = 0;
  double first_t = 0.0;
  double last_t = 0.0;
  // False while the landmark is tentative (SlamRunner: fewer sightings than
  // TentativeOptions::confirm_hits); tentative landmarks are in the state
  // but are removed when not confirmed in time.
  bool confirmed = true;
  // Line landmarks: the side of the line a–b the robot stood on when the
  // face was first seen (+1: left of a→b, −1: right; 0: not recorded).
  int side = 0;
};

// One observation paired with landmark `landmark` (index into landmarks()).
// Points: z = (range, bearing); lines: z = (rho, alpha), robot frame.
struct PairedMeasurement {
  int landmark = -1;
  Vec2 z = Vec2::Zero();
  Mat2 R = Mat2::Identity();
};

struct UpdateResult {
  bool applied = false;          // false when S was not positive definite or nothing usable
  std::vector<bool> used;        // per measurement: false = degenerate, skipped
  double nis = 0.0;              // νᵀ S⁻¹ ν of the stacked innovation
  int dof = 0;                   // 2·(number of measurements)
  std::vector<double> nis_each;  // per measurement (its own 2×2 S block; 0 if skipped)
};

class EkfSlam {
 public:
  explicit EkfSlam(const EkfSlamOptions& options);

  // Empties the map; the robot starts at `pose` with covariance `P0`
  // (the paper: X_E0 = start, P_E0E0 = 0).
  void Reset(const Pose2& pose, const Mat3& P0 = Mat3::Zero());

  // Prediction: x_v ← x_v ∘ delta (delta in the robot frame, from eq. 7 or
  // an odometry difference), P_vv ← F P_vv Fᵀ + G Q Gᵀ, P_vm ← F P_vm with
  // F = ∂(x∘δ)/∂x, G = ∂(x∘δ)/∂δ. O(n).
  void Predict(const Pose2& delta, const Mat3& Q);

  // Predicted observation of landmark `l` with its innovation covariance
  // S = H P Hᵀ + R (from the robot and landmark blocks only, O(1)).
  // Returns false when the geometry is degenerate (robot on the landmark).
  bool Predicted(int l, const Mat2& R, Vec2* z_pred, Mat2* S, Mat23* H_pose = nullptr,
                 Eigen::Matrix<double, 2, 4>* H_landmark = nullptr) const;

  // Returns the innovation z − h (bearing / alpha wrapped).
  Vec2 Innovation(int l, const Vec2& z) const;

  // One batch EKF update with all `measurements` stacked (each pairs one
  // observation with one landmark). O(n²·m).
  UpdateResult Update(const std::vector<PairedMeasurement>& measurements);

  // Eqs. (8)–(10): appends a point landmark observed at z = (range, bearing)
  // with covariance R. Returns its landmark index.
  int AddPoint(const Vec2& z, const Mat2& R, int id, double t);
  // Appends a point landmark whose plan-frame position is known a priori
  // (surveyed): mean `position`, covariance `covariance`, uncorrelated with
  // the robot and the map (the survey does not depend on the run). Returns
  // its landmark index. The landmark counts 0 observations.
  int AddSurveyedPoint(const Vec2& position, const Mat2& covariance, int id, double t);
  // Appends a line landmark observed as z = (rho, alpha, t_a, t_b) (see
  // InverseLineObservation) with covariance R (4×4). Returns its index.
  int AddLine(const Vec4& z, const Mat4& R, int id, double t);

  // Extends line `l` so that it covers the observed robot-frame end points
  // ar, br (projected on the map line after the update): an end moves
  // outwards along the line by s = the overhang; the move is a function of
  // the end points, so P is propagated with its Jacobian (O(n)) and
  // along_sigma_m² is added along the line. Returns true when it moved.
  bool ExtendLine(int l, const Vec2& ar, const Vec2& br, double along_sigma_m);

  // Marks an observation of landmark l at time t (bookkeeping only).
  void MarkObserved(int l, double t);
  void SetConfirmed(int l, bool confirmed) { landmarks_[l].confirmed = confirmed; }
  void SetSide(int l, int side) { landmarks_[l].side = side; }

  // Removes landmark l from the state (marginalisation: its rows and
  // columns are dropped; exact for a Gaussian). Later landmarks' indices
  // shift down by one. O(n²) copy.
  void RemoveLandmark(int l);

  Pose2 pose() const;
  Mat3 pose_covariance() const;
  Vec2 point(int l) const;
  Mat2 point_covariance(int l) const;
  void line(int l, Vec2* a, Vec2* b) const;
  Mat4 line_covariance(int l) const;

  int state_size() const { return n_; }
  int num_landmarks() const { return static_cast<int>(landmarks_.size()); }
  const LandmarkInfo& landmark(int l) const { return landmarks_[l]; }
  const std::vector<LandmarkInfo>& landmarks() const { return landmarks_; }
  const Eigen::VectorXd state() const { return x_.head(n_); }
  // The full symmetric covariance (n×n copy).
  Eigen::MatrixXd Covariance() const;
  // Entry (i, j) of P.
  double P(int i, int j) const { return i >= j ? P_(i, j) : P_(j, i); }
  const EkfSlamOptions& options() const { return options_; }

 private:
  int LandmarkWidth(int l) const { return landmarks_[l].kind == LandmarkKind::kPoint ? 2 : 4; }
  void Reserve(int n);
  // Writes the full column c of P (length n_) into out.
  void FullColumn(int c, double* out) const;
  // Appends a block of `w` states y with Jacobian Y_v wrt the robot pose and
  // noise covariance M (already Y_z R Y_zᵀ).
  int Append(const Eigen::VectorXd& y, const Eigen::MatrixXd& Y_v, const Eigen::MatrixXd& M,
             LandmarkKind kind, int id, double t);

  EkfSlamOptions options_;
  int n_ = 3;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;  // lower triangle authoritative
  std::vector<LandmarkInfo> landmarks_;
  // Update() workspaces ([K V] and [V K], n × 4m), reused across calls.
  Eigen::MatrixXd scratch_, scratch2_;
};

}  // namespace salient

#endif  // SALIENT_SLAM_EKF_SLAM_H_
