// Observability field (DESIGN §5): for every cell of the robot's operating
// area, the landmarks usable there and the pose information they give,
//   J(c) = Σ_l H_pᵀ (R + H_l P_l H_lᵀ)⁻¹ H_p,
// with H_p, H_l the Jacobians of the landmark's measurement wrt the robot
// pose and the landmark, R the measurement noise and P_l the landmark's EKF
// covariance (first paper eqs. (8)–(10): range–bearing z = (ρ^r, ρ^θ) of a
// salient feature; second paper: lines kept by their end points).
//
// Heading: J(c) does not depend on the robot's heading. For a point landmark
// the range and bearing Jacobians wrt (x, y) are functions of p_l − t only and
// ∂bearing/∂θ = −1; for a line, ∂ρ/∂(x, y) is minus the line's world normal
// and ∂α/∂θ = −1. The sonar ring sees all around (the robot turns along the
// route), so the only visibility limits are [min_range, max_range] and the
// line of sight in the CAD plan. Measurements are modelled from the robot
// centre (the ring's 0.07–0.26 m sensor offsets are neglected).
//
// Raster frame (FieldGrid): row 0 is the top row (largest y) and `origin` is
// the plan point at the raster's bottom-left corner, as in viz/canvas.h and
// the mapping rasters, so a field raster can be drawn or written as is.
#ifndef SALIENT_PLANNING_OBSERVABILITY_FIELD_H_
#define SALIENT_PLANNING_OBSERVABILITY_FIELD_H_

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "salient/geometry/angles.h"
#include "salient/geometry/pose2.h"
#include "salient/io/trajectory_io.h"
#include "salient/mapping/grid_frame.h"
#include "salient/slam/landmark_map.h"
#include "salient/world/floor_plan.h"
#include "salient/world/scene.h"

namespace salient {

using Mat24 = Eigen::Matrix<double, 2, 4>;

// A raster over the plan: cell (row, col) covers
//   x ∈ [origin.x + col·res, origin.x + (col+1)·res),
//   y ∈ [origin.y + (rows−1−row)·res, origin.y + (rows−row)·res).
struct FieldGrid {
  Vec2 origin = Vec2::Zero();  // plan point at the bottom-left corner
  double resolution_m = 0.05;
  int rows = 0;
  int cols = 0;

  int size() const { return rows * cols; }
  int Index(int row, int col) const { return row * cols + col; }
  // Returns the plan-frame centre of a cell.
  Vec2 CellCenter(int row, int col) const;
  // Returns true and the cell containing p when p lies inside the raster.
  bool CellOf(const Vec2& p, int* row, int* col) const;
};

// Conversions to and from the mapping rasters' frame (same convention).
inline GridFrame ToGridFrame(const FieldGrid& g) {
  GridFrame f;
  f.origin = g.origin;
  f.resolution_m = g.resolution_m;
  f.rows = g.rows;
  f.cols = g.cols;
  return f;
}
inline FieldGrid FromGridFrame(const GridFrame& f) {
  FieldGrid g;
  g.origin = f.origin;
  g.resolution_m = f.resolution_m;
  g.rows = f.rows;
  g.cols = f.cols;
  return g;
}

// The 6 unique entries of a symmetric 3×3 pose information matrix, in the
// order (x, y, θ).
struct PoseInformation {
  double xx = 0.0, xy = 0.0, xt = 0.0, yy = 0.0, yt = 0.0, tt = 0.0;

  static PoseInformation FromMatrix(const Mat3& J);
  Mat3 Matrix() const;
  PoseInformation& operator+=(const PoseInformation& o) {
    xx += o.xx, xy += o.xy, xt += o.xt, yy += o.yy, yt += o.yt, tt += o.tt;
    return *this;
  }
  PoseInformation operator+(const PoseInformation& o) const {
    PoseInformation r = *this;
    r += o;
    return r;
  }
};

// When a cell counts as SLAM-able: the pose is observable with margin when
// one update with the cell's landmarks would give a pose covariance inside
// the reference ellipsoid diag(σ_xy², σ_xy², σ_θ²). With D = diag(σ_xy, σ_xy,
// σ_θ) and the dimensionless J̃ = D J D, the covariance J⁻¹ exceeds the
// reference in some direction exactly when λ_min(J̃) < 1, so a cell is weak
// when λ_min(J̃) < min_normalized_eigenvalue (default 1: a one-step σ above
// 0.1 m or 5° in some direction of the pose space).
struct ObservabilityCriterion {
  double reference_sigma_xy_m = 0.1;
  double reference_sigma_theta_rad = DegToRad(5.0);
  double min_normalized_eigenvalue = 1.0;

  // Returns J̃ = D J D.
  PoseInformation Normalize(const PoseInformation& J) const;
  // Returns λ_min(D J D).
  double NormalizedMinEigenvalue(const PoseInformation& J) const;
  // Returns true when λ_min(D J D) > min_normalized_eigenvalue (Sylvester
  // test: D J D − τ I positive definite; no eigen decomposition).
  bool SlamAble(const PoseInformation& J) const;
  // Returns log det(I + D J D) ≥ 0: the information gain (nats) of the cell's
  // landmarks over a reference prior; finite also where J is singular, and
  // monotone submodular in the set of landmarks (the optimizer's second term).
  double InformationGain(const PoseInformation& J) const;
};

struct ObservabilityOptions {
  // Raster cell side (metres).
  double resolution_m = 0.05;
  // Robot radius for the operating area (metres); <= 0: plan.RobotRadius().
  double robot_radius_m = 0.0;
  // Margin around the plan's bounds (metres).
  double padding_m = 0.5;
  // Usable range of a landmark (metres): the FPA window's r_min, and a
  // conservative planning range below the 4 m r_max.
  double min_range_m = 0.05;
  double max_range_m = 3.0;
  // Range–bearing noise R = diag(σ_r², σ_b²) of a point landmark.
  double range_sigma_m = 0.05;
  double bearing_sigma_rad = DegToRad(3.0);
  // Line landmarks (ρ, α): noise, and how far beyond its end points the foot
  // of the perpendicular may fall (metres).
  bool use_lines = true;
  double line_rho_sigma_m = 0.05;
  double line_alpha_sigma_rad = DegToRad(3.0);
  double line_foot_margin_m = 0.1;
  // Surfaces closer than this to a landmark do not hide it (the EKF's
  // estimate sits a few cm off the true corner, possibly inside a solid); a
  // point landmark inside a plan cylinder is seen past that cylinder.
  double occlusion_tolerance_m = 0.05;
  // Visibility is a polar sweep of this many rays from each point landmark
  // (and one ray per resolution/2 along each line's normal); a cell is
  // visible when it lies within both neighbouring rays' free range.
  int visibility_rays = 1440;
  ObservabilityCriterion criterion;
  // The run's own uncertainty (ObservabilityField's `run` argument): a cell
  // within this distance of the run's path takes the largest (by det) P_vv
  // the run had there.
  double run_radius_m = 0.25;
};

// One pose of a SLAM run with its filter covariance P_vv (plan frame).
struct RunPoseSample {
  Pose2 pose;
  Mat3 covariance = Mat3::Zero();
};

// Returns the range–bearing z = (|p − t|, atan2(p − t) − θ) of landmark p from
// `pose` (inverse of the first paper's eq. (8)); bearing wrapped. Jacobians
// (2×3 wrt (x, y, θ), 2×2 wrt p) when requested. Precondition: p ≠ t.
Vec2 PointRangeBearing(const Pose2& pose, const Vec2& landmark, Mat23* J_z_pose = nullptr,
                       Mat2* J_z_landmark = nullptr);

// Returns the infinite line through a–b in the robot frame: ρ ≥ 0 the
// distance from the robot centre and α the direction of the normal from the
// robot towards the line (robot frame, wrapped). Jacobians wrt (x, y, θ) and
// wrt (a.x, a.y, b.x, b.y). Precondition: a ≠ b and the robot is not on the
// line.
Vec2 LineRhoAlpha(const Pose2& pose, const Vec2& end_a, const Vec2& end_b,
                  Mat23* J_z_pose = nullptr, Mat24* J_z_ends = nullptr);

// Returns H_pᵀ (R + H_l P_l H_lᵀ)⁻¹ H_p of a point landmark seen from
// `position` (heading-free, see the file comment).
PoseInformation PointLandmarkInformation(const Vec2& position, const Vec2& landmark,
                                         const Mat2& landmark_covariance, const Mat2& R);
// The same for a line landmark with its 4×4 end-point covariance.
PoseInformation LineLandmarkInformation(const Vec2& position, const Vec2& end_a, const Vec2& end_b,
                                        const Eigen::Matrix4d& ends_covariance, const Mat2& R);

// Returns, for `rays` rays at angles 2πk/rays from `origin`, the free range
// (≤ max_range_m) before the first surface of `scene` farther than
// `ignore_within_m` from the origin.
std::vector<float> VisibilityProfile(const Scene& scene, const Vec2& origin, double max_range_m,
                                     int rays, double ignore_within_m);

// Returns the landmarks the CAD plan itself offers: a point landmark at every
// convex corner and plan cylinder centre, covariance σ² I — what SLAM maps
// when it sees every salient feature (a prediction without a run). Convex
// corners only seen from outside the building (a thin outline's outer
// corners) are included; the field never finds them usable.
LandmarkMap PlanLandmarks(const Scene& scene, double sigma_m);

// Returns the raster covering the plan's bounds and route plus `padding_m`.
FieldGrid PlanFieldGrid(const FloorPlan& plan, double resolution_m, double padding_m);

// Returns the operating area on `grid`: CV_8U (255 = inside) cells whose
// centre is drivable by a disc of `robot_radius_m` (DriveabilityGrid at the
// grid's resolution: clearance, outside keep-out zones) and 4-connected to
// the route's first waypoint. Throws InputError when the plan has no route or
// its start is not drivable.
cv::Mat OperatingArea(const FloorPlan& plan, const FieldGrid& grid, double robot_radius_m);

// A landmark usable somewhere, with the cells where it is usable.
struct LandmarkFootprint {
  bool is_line = false;
  int index = -1;                            // into LandmarkMap::points or ::lines
  std::vector<int> cells;                    // cell indices (FieldGrid::Index), increasing
  std::vector<PoseInformation> information;  // per cell, parallel to `cells`
};

// The prediction J(c) assumes every landmark of the map is known; during the
// first pass through an area the robot knows only what it has mapped so far,
// and the run's own P_vv shows it (a landmark first seen there gives no
// absolute information yet). When the run (`run`: its poses with P_vv) is
// given, a cell near its path is SLAM-able only when, in addition, one
// update of the run's covariance there with the *surveyed* landmarks usable
// at the cell (PointLandmark::surveyed, known before the run) would bring it
// inside the criterion's reference ellipsoid:
//   λ_min(D (P_run⁻¹ + J_surveyed) D) > τ,
// with P_run the largest (by det) P_vv within run_radius_m of the cell. A
// cylinder placed and measured by the integrator is such a landmark, so the
// optimizer can fix where the run was weak; an unknown cylinder could not
// help there on the first pass.
class ObservabilityField {
 public:
  // Computes the field of `landmarks` over the plan's operating area.
  ObservabilityField(const Scene& scene, const LandmarkMap& landmarks,
                     const ObservabilityOptions& options,
                     const std::vector<RunPoseSample>& run = {});
  // Same over a given raster and operating area (CV_8U, grid.rows × grid.cols,
  // non-zero = inside).
  ObservabilityField(const Scene& scene, const LandmarkMap& landmarks, const FieldGrid& grid,
                     const cv::Mat& operating_area, const ObservabilityOptions& options,
                     const std::vector<RunPoseSample>& run = {});

  const FieldGrid& grid() const { return grid_; }
  const ObservabilityOptions& options() const { return options_; }
  const LandmarkMap& landmarks() const { return landmarks_; }
  // CV_8U, 255 inside the operating area.
  const cv::Mat& operating_area() const { return operating_area_; }
  bool InArea(int index) const { return area_[index] != 0; }
  int AreaCells() const { return area_cells_; }
  double AreaM2() const;

  // Per cell (index = grid().Index(row, col)); zero outside the area.
  const PoseInformation& Information(int index) const { return information_[index]; }
  const std::vector<PoseInformation>& information() const { return information_; }
  // Number of usable landmarks (points + lines) at a cell.
  int UsableCount(int index) const { return usable_count_[index]; }
  // Returns the usable landmarks at a cell as (is_line, index) pairs.
  std::vector<std::pair<bool, int>> UsableLandmarks(int index) const;
  const std::vector<LandmarkFootprint>& footprints() const { return footprints_; }
  // Returns true when the cell passes the prediction and, near the run's
  // path, the run test (see the class comment).
  bool SlamAble(int index) const { return PredictedAble(index) && !RunWeak(index); }
  bool PredictedAble(int index) const { return options_.criterion.SlamAble(information_[index]); }
  // True when the run came near the cell and its covariance there, updated
  // with the cell's surveyed landmarks, stays outside the reference.
  bool RunWeak(int index) const {
    return run_near_[index] &&
           !options_.criterion.SlamAble(run_information_[index] + surveyed_information_[index]);
  }
  bool RunNear(int index) const { return run_near_[index] != 0; }
  // True when the field was given a run (some cell may be RunNear).
  bool HasRun() const { return has_run_; }
  // P_run⁻¹ at the cell (zero where the run never came near).
  const PoseInformation& RunInformation(int index) const { return run_information_[index]; }
  // The part of Information(index) from surveyed point landmarks.
  const PoseInformation& SurveyedInformation(int index) const {
    return surveyed_information_[index];
  }
  // Returns the SLAM-able fraction of the operating area.
  double SlamAbleFraction() const;

  // Rasters (rows × cols, CV_32F, NaN outside the operating area):
  // log det J (SI units: m⁻⁴ rad⁻²), floored at log(1e-12) where J is
  // singular (fewer than two landmarks);
  cv::Mat LogDetRaster() const;
  // λ_min(D J D) (dimensionless, see ObservabilityCriterion);
  cv::Mat MinEigenRaster() const;
  // CV_32S usable landmark count (0 outside the area).
  cv::Mat UsableCountRaster() const;

 private:
  void Compute(const Scene& scene);
  void RasterizeRun(const std::vector<RunPoseSample>& run);

  FieldGrid grid_;
  ObservabilityOptions options_;
  LandmarkMap landmarks_;
  cv::Mat operating_area_;
  std::vector<unsigned char> area_;
  int area_cells_ = 0;
  std::vector<PoseInformation> information_;
  std::vector<int> usable_count_;
  std::vector<LandmarkFootprint> footprints_;
  bool has_run_ = false;
  std::vector<unsigned char> run_near_;
  std::vector<PoseInformation> run_information_;
  std::vector<PoseInformation> surveyed_information_;
};

// The run's own det P_vv along its trajectory, rasterized onto a field grid
// for display next to the prediction.
struct TrajectoryRasterOptions {
  enum class Reduce { kMax, kMean };
  Reduce reduce = Reduce::kMax;
  // Cells within this distance of the path receive its value (0: only the
  // cells the path passes through).
  double splat_radius_m = 0.0;
};

// Returns a CV_32F raster (NaN where the path never passes): the path is
// walked between consecutive samples in steps of resolution/2 with the value
// interpolated linearly, each visited cell keeps the max (or mean) of the
// values it received.
cv::Mat RasterizeTrajectoryValues(const FieldGrid& grid,
                                  const std::vector<std::pair<Pose2, double>>& samples,
                                  const TrajectoryRasterOptions& options = {});
// Same, with values[i] belonging to trajectory[i]. Throws InputError when the
// sizes differ.
cv::Mat RasterizeTrajectoryValues(const FieldGrid& grid, const Trajectory& trajectory,
                                  const std::vector<double>& values,
                                  const TrajectoryRasterOptions& options = {});

}  // namespace salient

#endif  // SALIENT_PLANNING_OBSERVABILITY_FIELD_H_
