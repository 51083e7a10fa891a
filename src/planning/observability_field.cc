#include "salient/planning/observability_field.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "salient/io/error.h"
#include "salient/world/plan_validation.h"

namespace salient {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kMinDet = 1e-12;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

double Det(const PoseInformation& J) {
  return J.xx * (J.yy * J.tt - J.yt * J.yt) - J.xy * (J.xy * J.tt - J.yt * J.xt) +
         J.xt * (J.xy * J.yt - J.yy * J.xt);
}

// Returns Hᵀ S⁻¹ H for a 2×3 H and a symmetric positive definite 2×2 S.
PoseInformation Information(const Mat23& H, const Mat2& S) {
  const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
  assert(det > 0.0);
  Mat2 S_inv;
  S_inv << S(1, 1), -0.5 * (S(0, 1) + S(1, 0)), -0.5 * (S(0, 1) + S(1, 0)), S(0, 0);
  S_inv /= det;
  const Mat3 J = H.transpose() * S_inv * H;
  return PoseInformation::FromMatrix(J);
}

// Returns the radius of a plan cylinder containing p (within tolerance), or 0.
double EnclosingCylinderRadius(const Scene& scene, const Vec2& p, double tolerance_m) {
  double radius = 0.0;
  for (const Circle& c : scene.cylinders()) {
    if ((p - c.center).norm() <= c.radius_m + tolerance_m) radius = std::max(radius, c.radius_m);
  }
  return radius;
}

// Returns the free range along one ray, skipping surfaces within
// ignore_within_m of the origin.
float FreeRange(const Scene& scene, const Vec2& origin, double angle, double max_range_m,
                double ignore_within_m) {
  const Vec2 dir(std::cos(angle), std::sin(angle));
  double start = 0.0;
  for (int iter = 0; iter < 64; ++iter) {
    const std::optional<RayHit> hit =
        scene.CastRay(origin + start * dir, angle, max_range_m - start);
    if (!hit) return static_cast<float>(max_range_m);
    const double range = start + hit->range_m;
    if (range > ignore_within_m) return static_cast<float>(range);
    start = range + 1e-6;
    if (start >= max_range_m) return static_cast<float>(max_range_m);
  }
  return static_cast<float>(start);
}

// The extent DriveabilityGrid covers: geometry, keep-out zones and route.
Box2 PlanExtent(const FloorPlan& plan) {
  Box2 box = plan.Bounds();
  for (const KeepOutZone& z : plan.keep_out) {
    for (const Vec2& p : z.polygon.vertices) box.Extend(p);
  }
  for (const Vec2& p : plan.route.waypoints) box.Extend(p);
  if (box.Empty()) box = {Vec2::Zero(), Vec2::Zero()};
  return box;
}

// Walks the polyline of `n` samples (position(i)) in steps of at most
// `step_m`, calling visit(point, i, f) at point = lerp(position(i),
// position(i + 1), f) for f in [0, 1) (the end point belongs to the next
// leg) and visit(position(n − 1), n − 1, 0) last.
template <typename Position, typename Visit>
void WalkPath(size_t n, const Position& position, double step_m, const Visit& visit) {
  for (size_t i = 0; i + 1 < n; ++i) {
    const Vec2 p0 = position(i), p1 = position(i + 1);
    const int steps = std::max(1, static_cast<int>(std::ceil((p1 - p0).norm() / step_m)));
    for (int s = 0; s < steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      visit(Vec2(p0 + f * (p1 - p0)), i, f);
    }
  }
  if (n > 0) visit(position(n - 1), n - 1, 0.0);
}

// Calls fn(row, col) for the cell containing p and, when radius_m > 0, every
// cell whose centre lies within radius_m of p (nothing when p is outside).
template <typename Fn>
void ForEachCellNear(const FieldGrid& grid, const Vec2& p, double radius_m, const Fn& fn) {
  int r, c;
  if (!grid.CellOf(p, &r, &c)) return;
  const int reach = static_cast<int>(std::ceil(std::max(0.0, radius_m) / grid.resolution_m));
  for (int rr = std::max(0, r - reach); rr <= std::min(grid.rows - 1, r + reach); ++rr) {
    for (int cc = std::max(0, c - reach); cc <= std::min(grid.cols - 1, c + reach); ++cc) {
      if (reach > 0 && (grid.CellCenter(rr, cc) - p).norm() > radius_m) continue;
      fn(rr, cc);
    }
  }
}

}  // namespace

Vec2 FieldGrid::CellCenter(int row, int col) const {
  return {origin.x() + (col + 0.5) * resolution_m, origin.y() + (rows - row - 0.5) * resolution_m};
}

bool FieldGrid::CellOf(const Vec2& p, int* row, int* col) const {
  const double fc = std::floor((p.x() - origin.x()) / resolution_m);
  const double fr = std::floor((p.y() - origin.y()) / resolution_m);
  if (!(fc >= 0 && fr >= 0 && fc < cols && fr < rows)) return false;
  *col = static_cast<int>(fc);
  *row = rows - 1 - static_cast<int>(fr);
  return true;
}

PoseInformation PoseInformation::FromMatrix(const Mat3& J) {
  PoseInformation p;
  p.xx = J(0, 0);
  p.xy = 0.5 * (J(0, 1) + J(1, 0));
  p.xt = 0.5 * (J(0, 2) + J(2, 0));
  p.yy = J(1, 1);
  p.yt = 0.5 * (J(1, 2) + J(2, 1));
  p.tt = J(2, 2);
  return p;
}

Mat3 PoseInformation::Matrix() const {
  Mat3 J;
  J << xx, xy, xt, xy, yy, yt, xt, yt, tt;
  return J;
}

PoseInformation ObservabilityCriterion::Normalize(const PoseInformation& J) const {
  const double s = reference_sigma_xy_m;
  const double t = reference_sigma_theta_rad;
  PoseInformation n;
  n.xx = J.xx * s * s;
  n.xy = J.xy * s * s;
  n.yy = J.yy * s * s;
  n.xt = J.xt * s * t;
  n.yt = J.yt * s * t;
  n.tt = J.tt * t * t;
  return n;
}

double ObservabilityCriterion::NormalizedMinEigenvalue(const PoseInformation& J) const {
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(Normalize(J).Matrix(), Eigen::EigenvaluesOnly);
  return solver.eigenvalues()(0);
}

bool ObservabilityCriterion::SlamAble(const PoseInformation& J) const {
  PoseInformation a = Normalize(J);
  const double tau = min_normalized_eigenvalue;
  a.xx -= tau;
  a.yy -= tau;
  a.tt -= tau;
  // Sylvester: D J D − τ I is positive definite iff its leading minors are.
  if (!(a.xx > 0.0)) return false;
  if (!(a.xx * a.yy - a.xy * a.xy > 0.0)) return false;
  return Det(a) > 0.0;
}

double ObservabilityCriterion::InformationGain(const PoseInformation& J) const {
  PoseInformation a = Normalize(J);
  a.xx += 1.0;
  a.yy += 1.0;
  a.tt += 1.0;
  return std::log(Det(a));
}

Vec2 PointRangeBearing(const Pose2& pose, const Vec2& landmark, Mat23* J_z_pose,
                       Mat2* J_z_landmark) {
  const Vec2 d = landmark - pose.translation();
  const double r2 = d.squaredNorm();
  const double r = std::sqrt(r2);
  assert(r > 0.0);
  if (J_z_pose) {
    *J_z_pose << -d.x() / r, -d.y() / r, 0.0, d.y() / r2, -d.x() / r2, -1.0;
  }
  if (J_z_landmark) {
    *J_z_landmark << d.x() / r, d.y() / r, -d.y() / r2, d.x() / r2;
  }
  return {r, WrapAngle(std::atan2(d.y(), d.x()) - pose.theta)};
}

Vec2 LineRhoAlpha(const Pose2& pose, const Vec2& end_a, const Vec2& end_b, Mat23* J_z_pose,
                  Mat24* J_z_ends) {
  const Vec2 d = end_b - end_a;
  const double L2 = d.squaredNorm();
  const double L = std::sqrt(L2);
  assert(L > 0.0);
  const Vec2 w = end_a - pose.translation();
  const double cross = d.x() * w.y() - d.y() * w.x();
  const double s = cross >= 0.0 ? 1.0 : -1.0;
  const Vec2 perp(-d.y(), d.x());
  const Vec2 n = s * perp / L;  // unit normal from the robot towards the line
  const double rho = s * cross / L;
  if (J_z_pose) {
    *J_z_pose << -n.x(), -n.y(), 0.0, 0.0, 0.0, -1.0;
  }
  if (J_z_ends) {
    // ρ = s·cross(d, w)/L with d = b − a, w = a − t; α = atan2(n) − θ with
    // atan2(n) = atan2(d) + s·π/2.
    const Eigen::RowVector2d drho_dd =
        s * (Eigen::RowVector2d(w.y(), -w.x()) / L - cross * d.transpose() / (L2 * L));
    const Eigen::RowVector2d drho_dw = n.transpose();
    const Eigen::RowVector2d dalpha_dd = perp.transpose() / L2;
    J_z_ends->block<1, 2>(0, 0) = drho_dw - drho_dd;
    J_z_ends->block<1, 2>(0, 2) = drho_dd;
    J_z_ends->block<1, 2>(1, 0) = -dalpha_dd;
    J_z_ends->block<1, 2>(1, 2) = dalpha_dd;
  }
  return {rho, WrapAngle(std::atan2(n.y(), n.x()) - pose.theta)};
}

PoseInformation PointLandmarkInformation(const Vec2& position, const Vec2& landmark,
                                         const Mat2& landmark_covariance, const Mat2& R) {
  Mat23 H_p;
  Mat2 H_l;
  PointRangeBearing(Pose2{position.x(), position.y(), 0.0}, landmark, &H_p, &H_l);
  const Mat2 S = R + H_l * landmark_covariance * H_l.transpose();
  return Information(H_p, S);
}

PoseInformation LineLandmarkInformation(const Vec2& position, const Vec2& end_a, const Vec2& end_b,
                                        const Eigen::Matrix4d& ends_covariance, const Mat2& R) {
  Mat23 H_p;
  Mat24 H_l;
  LineRhoAlpha(Pose2{position.x(), position.y(), 0.0}, end_a, end_b, &H_p, &H_l);
  const Mat2 S = R + H_l * ends_covariance * H_l.transpose();
  return Information(H_p, S);
}

std::vector<float> VisibilityProfile(const Scene& scene, const Vec2& origin, double max_range_m,
                                     int rays, double ignore_within_m) {
  assert(rays > 0);
  std::vector<float> profile(rays);
  for (int k = 0; k < rays; ++k) {
    profile[k] = FreeRange(scene, origin, kTwoPi * k / rays, max_range_m, ignore_within_m);
  }
  return profile;
}

LandmarkMap PlanLandmarks(const Scene& scene, double sigma_m) {
  LandmarkMap map;
  const Mat2 cov = sigma_m * sigma_m * Mat2::Identity();
  for (const Corner& c : scene.corners()) {
    if (c.kind != SurfaceKind::kConvexCorner) continue;
    PointLandmark l;
    l.id = static_cast<int>(map.points.size());
    l.position = c.point;
    l.covariance = cov;
    map.points.push_back(l);
  }
  for (const Circle& c : scene.cylinders()) {
    PointLandmark l;
    l.id = static_cast<int>(map.points.size());
    l.position = c.center;
    l.covariance = cov;
    map.points.push_back(l);
  }
  return map;
}

FieldGrid PlanFieldGrid(const FloorPlan& plan, double resolution_m, double padding_m) {
  if (!(resolution_m > 0.0)) {
    throw InputError(plan.source_path, 0, "resolution", "expected a positive resolution (m)");
  }
  const Box2 box = PlanExtent(plan);
  FieldGrid grid;
  grid.resolution_m = resolution_m;
  grid.origin = box.min - Vec2::Constant(padding_m);
  const Vec2 extent = box.max - box.min + Vec2::Constant(2.0 * padding_m);
  grid.cols = std::max(1, static_cast<int>(std::ceil(extent.x() / resolution_m)));
  grid.rows = std::max(1, static_cast<int>(std::ceil(extent.y() / resolution_m)));
  return grid;
}

cv::Mat OperatingArea(const FloorPlan& plan, const FieldGrid& grid, double robot_radius_m) {
  if (plan.route.waypoints.empty()) {
    throw InputError(plan.source_path, 0, "route",
                     "the operating area needs a route (its first waypoint is the start)");
  }
  DriveabilityGrid::Options dopt;
  dopt.resolution_m = grid.resolution_m;
  dopt.robot_radius_m = robot_radius_m;
  // Align the driveability cells with the grid's (exact for PlanFieldGrid).
  const double pad = PlanExtent(plan).min.x() - grid.origin.x();
  if (pad > 0.0) dopt.padding_m = pad;
  const DriveabilityGrid drive(plan, dopt);
  const int start = drive.ComponentNear(plan.route.waypoints.front());
  if (start <= 0) {
    throw InputError(plan.source_path, 0, "route.waypoints[0]",
                     "the route start is not drivable by the robot radius");
  }
  cv::Mat area(grid.rows, grid.cols, CV_8U, cv::Scalar(0));
  for (int r = 0; r < grid.rows; ++r) {
    uint8_t* row = area.ptr<uint8_t>(r);
    for (int c = 0; c < grid.cols; ++c) {
      if (drive.ComponentAt(grid.CellCenter(r, c)) == start) row[c] = 255;
    }
  }
  return area;
}

ObservabilityField::ObservabilityField(const Scene& scene, const LandmarkMap& landmarks,
                                       const ObservabilityOptions& options,
                                       const std::vector<RunPoseSample>& run)
    : options_(options), landmarks_(landmarks) {
  const FloorPlan& plan = scene.plan();
  grid_ = PlanFieldGrid(plan, options.resolution_m, options.padding_m);
  const double radius = options.robot_radius_m > 0.0 ? options.robot_radius_m : plan.RobotRadius();
  operating_area_ = OperatingArea(plan, grid_, radius);
  Compute(scene);
  RasterizeRun(run);
}

ObservabilityField::ObservabilityField(const Scene& scene, const LandmarkMap& landmarks,
                                       const FieldGrid& grid, const cv::Mat& operating_area,
                                       const ObservabilityOptions& options,
                                       const std::vector<RunPoseSample>& run)
    : grid_(grid), options_(options), landmarks_(landmarks) {
  if (operating_area.rows != grid.rows || operating_area.cols != grid.cols ||
      operating_area.type() != CV_8U) {
    throw InputError("operating area: expected a CV_8U raster of the grid's size");
  }
  operating_area_ = cv::Mat(grid.rows, grid.cols, CV_8U);
  cv::compare(operating_area, 0, operating_area_, cv::CMP_NE);
  Compute(scene);
  RasterizeRun(run);
}

void ObservabilityField::RasterizeRun(const std::vector<RunPoseSample>& run) {
  const int n = grid_.size();
  run_near_.assign(n, 0);
  run_information_.assign(n, PoseInformation{});
  has_run_ = !run.empty();
  if (run.empty()) return;
  if (!(options_.run_radius_m >= 0.0)) throw InputError("observability: expected run_radius >= 0");
  // Per cell the largest-det covariance of the path within run_radius_m,
  // walked in steps of resolution/2 with the covariance interpolated.
  std::vector<double> best_det(n, -1.0);
  std::vector<Mat3> best(n, Mat3::Zero());
  WalkPath(
      run.size(), [&](size_t i) { return run[i].pose.translation(); }, 0.5 * grid_.resolution_m,
      [&](const Vec2& p, size_t i, double f) {
        const Mat3 P =
            i + 1 < run.size()
                ? Mat3(run[i].covariance + f * (run[i + 1].covariance - run[i].covariance))
                : run[i].covariance;
        const double det = P.determinant();
        if (!std::isfinite(det) || !(det > 0.0)) return;
        ForEachCellNear(grid_, p, options_.run_radius_m, [&](int r, int c) {
          const int idx = grid_.Index(r, c);
          if (area_[idx] && det > best_det[idx]) best_det[idx] = det, best[idx] = P;
        });
      });
  for (int i = 0; i < n; ++i) {
    if (best_det[i] <= 0.0) continue;
    const Mat3 S = 0.5 * (best[i] + best[i].transpose());
    run_near_[i] = 1;
    run_information_[i] = PoseInformation::FromMatrix(S.ldlt().solve(Mat3::Identity()));
  }
}

void ObservabilityField::Compute(const Scene& scene) {
  const ObservabilityOptions& o = options_;
  if (!(o.max_range_m > o.min_range_m) || !(o.min_range_m >= 0.0)) {
    throw InputError("observability: expected 0 <= min_range < max_range");
  }
  if (!(o.range_sigma_m > 0.0 && o.bearing_sigma_rad > 0.0 && o.line_rho_sigma_m > 0.0 &&
        o.line_alpha_sigma_rad > 0.0)) {
    throw InputError("observability: expected positive measurement sigmas");
  }
  if (o.visibility_rays < 8) throw InputError("observability: expected >= 8 visibility rays");
  const int n = grid_.size();
  const double res = grid_.resolution_m;
  area_.assign(n, 0);
  area_cells_ = 0;
  for (int r = 0; r < grid_.rows; ++r) {
    const uint8_t* row = operating_area_.ptr<uint8_t>(r);
    for (int c = 0; c < grid_.cols; ++c) {
      if (row[c]) {
        area_[grid_.Index(r, c)] = 1;
        ++area_cells_;
      }
    }
  }
  information_.assign(n, PoseInformation{});
  surveyed_information_.assign(n, PoseInformation{});
  usable_count_.assign(n, 0);
  footprints_.clear();

  auto cell_window = [&](const Vec2& lo, const Vec2& hi, int* r0, int* r1, int* c0, int* c1) {
    *c0 = std::max(0, static_cast<int>(std::floor((lo.x() - grid_.origin.x()) / res)));
    *c1 = std::min(grid_.cols - 1, static_cast<int>(std::floor((hi.x() - grid_.origin.x()) / res)));
    const int fr0 = static_cast<int>(std::floor((lo.y() - grid_.origin.y()) / res));
    const int fr1 = static_cast<int>(std::floor((hi.y() - grid_.origin.y()) / res));
    *r0 = std::max(0, grid_.rows - 1 - fr1);
    *r1 = std::min(grid_.rows - 1, grid_.rows - 1 - fr0);
  };

  const Mat2 R_point =
      Eigen::Vector2d(o.range_sigma_m * o.range_sigma_m, o.bearing_sigma_rad * o.bearing_sigma_rad)
          .asDiagonal();
  const int rays = o.visibility_rays;
  const double bin = kTwoPi / rays;
  for (size_t li = 0; li < landmarks_.points.size(); ++li) {
    const PointLandmark& lm = landmarks_.points[li];
    const Vec2 p = lm.position;
    const double ignore =
        o.occlusion_tolerance_m + EnclosingCylinderRadius(scene, p, o.occlusion_tolerance_m);
    const std::vector<float> profile = VisibilityProfile(scene, p, o.max_range_m, rays, ignore);
    LandmarkFootprint fp;
    fp.is_line = false;
    fp.index = static_cast<int>(li);
    int r0, r1, c0, c1;
    cell_window(p - Vec2::Constant(o.max_range_m), p + Vec2::Constant(o.max_range_m), &r0, &r1, &c0,
                &c1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int idx = grid_.Index(r, c);
        if (!area_[idx]) continue;
        const Vec2 q = grid_.CellCenter(r, c);
        const Vec2 d = q - p;
        const double dist = d.norm();
        if (dist < o.min_range_m || dist > o.max_range_m) continue;
        double angle = std::atan2(d.y(), d.x());
        if (angle < 0.0) angle += kTwoPi;
        const int b0 = std::min(rays - 1, static_cast<int>(angle / bin));
        const int b1 = (b0 + 1) % rays;
        if (dist > std::min(profile[b0], profile[b1])) continue;
        const PoseInformation J = PointLandmarkInformation(q, p, lm.covariance, R_point);
        information_[idx] += J;
        if (lm.surveyed) surveyed_information_[idx] += J;
        ++usable_count_[idx];
        fp.cells.push_back(idx);
        fp.information.push_back(J);
      }
    }
    if (!fp.cells.empty()) footprints_.push_back(std::move(fp));
  }

  if (o.use_lines) {
    const Mat2 R_line = Eigen::Vector2d(o.line_rho_sigma_m * o.line_rho_sigma_m,
                                        o.line_alpha_sigma_rad * o.line_alpha_sigma_rad)
                            .asDiagonal();
    const double step = 0.5 * res;
    for (size_t li = 0; li < landmarks_.lines.size(); ++li) {
      const LineLandmark& lm = landmarks_.lines[li];
      const Vec2 a = lm.end_a;
      const Vec2 b = lm.end_b;
      const double L = (b - a).norm();
      if (!(L > 1e-9)) continue;
      const Vec2 u = (b - a) / L;
      const Vec2 nrm(-u.y(), u.x());
      const double margin = o.line_foot_margin_m;
      const int stations = static_cast<int>(std::ceil((L + 2.0 * margin) / step)) + 1;
      // Free range along the normal on each side, per station.
      std::vector<float> side_profile[2];
      for (int side = 0; side < 2; ++side) {
        side_profile[side].resize(stations);
        const Vec2 dir = side == 0 ? nrm : Vec2(-nrm);
        const double angle = std::atan2(dir.y(), dir.x());
        for (int i = 0; i < stations; ++i) {
          const Vec2 foot = a + (i * step - margin) * u;
          side_profile[side][i] =
              FreeRange(scene, foot, angle, o.max_range_m, o.occlusion_tolerance_m);
        }
      }
      LandmarkFootprint fp;
      fp.is_line = true;
      fp.index = static_cast<int>(li);
      int r0, r1, c0, c1;
      cell_window(a.cwiseMin(b) - Vec2::Constant(o.max_range_m),
                  a.cwiseMax(b) + Vec2::Constant(o.max_range_m), &r0, &r1, &c0, &c1);
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const int idx = grid_.Index(r, c);
          if (!area_[idx]) continue;
          const Vec2 q = grid_.CellCenter(r, c);
          const Vec2 w = q - a;
          const double s = w.dot(u);
          if (s < -margin || s > L + margin) continue;
          const double signed_rho = w.dot(nrm);
          const double rho = std::abs(signed_rho);
          if (rho < o.min_range_m || rho > o.max_range_m) continue;
          const int side = signed_rho >= 0.0 ? 0 : 1;
          const int i0 = std::min(stations - 1, static_cast<int>((s + margin) / step));
          const int i1 = std::min(stations - 1, i0 + 1);
          if (rho > std::min(side_profile[side][i0], side_profile[side][i1])) continue;
          const PoseInformation J = LineLandmarkInformation(q, a, b, lm.covariance, R_line);
          information_[idx] += J;
          ++usable_count_[idx];
          fp.cells.push_back(idx);
          fp.information.push_back(J);
        }
      }
      if (!fp.cells.empty()) footprints_.push_back(std::move(fp));
    }
  }
}

double ObservabilityField::AreaM2() const {
  return area_cells_ * grid_.resolution_m * grid_.resolution_m;
}

std::vector<std::pair<bool, int>> ObservabilityField::UsableLandmarks(int index) const {
  std::vector<std::pair<bool, int>> out;
  for (const LandmarkFootprint& fp : footprints_) {
    if (std::binary_search(fp.cells.begin(), fp.cells.end(), index)) {
      out.emplace_back(fp.is_line, fp.index);
    }
  }
  return out;
}

double ObservabilityField::SlamAbleFraction() const {
  if (area_cells_ == 0) return 0.0;
  int able = 0;
  for (int i = 0; i < grid_.size(); ++i) {
    if (area_[i] && SlamAble(i)) ++able;
  }
  return static_cast<double>(able) / area_cells_;
}

cv::Mat ObservabilityField::LogDetRaster() const {
  cv::Mat out(grid_.rows, grid_.cols, CV_32F, cv::Scalar(kNaN));
  for (int r = 0; r < grid_.rows; ++r) {
    float* row = out.ptr<float>(r);
    for (int c = 0; c < grid_.cols; ++c) {
      const int idx = grid_.Index(r, c);
      if (area_[idx])
        row[c] = static_cast<float>(std::log(std::max(Det(information_[idx]), kMinDet)));
    }
  }
  return out;
}

cv::Mat ObservabilityField::MinEigenRaster() const {
  cv::Mat out(grid_.rows, grid_.cols, CV_32F, cv::Scalar(kNaN));
  for (int r = 0; r < grid_.rows; ++r) {
    float* row = out.ptr<float>(r);
    for (int c = 0; c < grid_.cols; ++c) {
      const int idx = grid_.Index(r, c);
      if (area_[idx]) {
        row[c] = static_cast<float>(options_.criterion.NormalizedMinEigenvalue(information_[idx]));
      }
    }
  }
  return out;
}

cv::Mat ObservabilityField::UsableCountRaster() const {
  cv::Mat out(grid_.rows, grid_.cols, CV_32S, cv::Scalar(0));
  for (int r = 0; r < grid_.rows; ++r) {
    int* row = out.ptr<int>(r);
    for (int c = 0; c < grid_.cols; ++c) row[c] = usable_count_[grid_.Index(r, c)];
  }
  return out;
}

cv::Mat RasterizeTrajectoryValues(const FieldGrid& grid,
                                  const std::vector<std::pair<Pose2, double>>& samples,
                                  const TrajectoryRasterOptions& options) {
  cv::Mat sum(grid.rows, grid.cols, CV_64F, cv::Scalar(0.0));
  cv::Mat count(grid.rows, grid.cols, CV_32S, cv::Scalar(0));
  cv::Mat maxv(grid.rows, grid.cols, CV_64F, cv::Scalar(-std::numeric_limits<double>::infinity()));
  WalkPath(
      samples.size(), [&](size_t i) { return samples[i].first.translation(); },
      0.5 * grid.resolution_m,
      [&](const Vec2& p, size_t i, double f) {
        const double v = i + 1 < samples.size()
                             ? samples[i].second + f * (samples[i + 1].second - samples[i].second)
                             : samples[i].second;
        if (!std::isfinite(v)) return;
        ForEachCellNear(grid, p, options.splat_radius_m, [&](int r, int c) {
          sum.at<double>(r, c) += v;
          ++count.at<int>(r, c);
          maxv.at<double>(r, c) = std::max(maxv.at<double>(r, c), v);
        });
      });
  cv::Mat out(grid.rows, grid.cols, CV_32F, cv::Scalar(kNaN));
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const int k = count.at<int>(r, c);
      if (k == 0) continue;
      out.at<float>(r, c) = static_cast<float>(
          options.reduce == TrajectoryRasterOptions::Reduce::kMax ? maxv.at<double>(r, c)
                                                                  : sum.at<double>(r, c) / k);
    }
  }
  return out;
}

cv::Mat RasterizeTrajectoryValues(const FieldGrid& grid, const Trajectory& trajectory,
                                  const std::vector<double>& values,
                                  const TrajectoryRasterOptions& options) {
  if (trajectory.size() != values.size()) {
    throw InputError("trajectory raster: " + std::to_string(values.size()) + " values for " +
                     std::to_string(trajectory.size()) + " poses");
  }
  std::vector<std::pair<Pose2, double>> samples;
  samples.reserve(values.size());
  for (size_t i = 0; i < values.size(); ++i) samples.emplace_back(trajectory[i].pose, values[i]);
  return RasterizeTrajectoryValues(grid, samples, options);
}

}  // namespace salient
