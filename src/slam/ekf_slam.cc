#include "salient/slam/ekf_slam.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "salient/geometry/angles.h"

namespace salient {

EkfSlam::EkfSlam(const EkfSlamOptions& options) : options_(options) { Reset(Pose2{}); }

void EkfSlam::Reset(const Pose2& pose, const Mat3& P0) {
  landmarks_.clear();
  n_ = 3;
  const int cap = 3 + 2 * std::max(1, options_.initial_capacity_landmarks);
  x_.setZero(cap);
  P_.setZero(cap, cap);
  x_.head<3>() = pose.vector();
  x_(2) = WrapAngle(x_(2));
  Mat3 S = 0.5 * (P0 + P0.transpose());
  for (int i = 0; i < 3; ++i) S(i, i) = std::max(S(i, i), options_.min_pose_variance);
  P_.topLeftCorner<3, 3>() = S;
}

void EkfSlam::Reserve(int n) {
  if (n <= x_.size()) return;
  int cap = static_cast<int>(x_.size());
  while (cap < n) cap *= 2;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(cap);
  x.head(n_) = x_.head(n_);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(cap, cap);
  P.topLeftCorner(n_, n_) = P_.topLeftCorner(n_, n_);
  x_.swap(x);
  P_.swap(P);
}

void EkfSlam::FullColumn(int c, double* out) const {
  Eigen::Map<Eigen::VectorXd> o(out, n_);
  o.head(c) = P_.row(c).head(c).transpose();
  o.tail(n_ - c) = P_.col(c).segment(c, n_ - c);
}

Pose2 EkfSlam::pose() const { return {x_(0), x_(1), x_(2)}; }

Mat3 EkfSlam::pose_covariance() const {
  Mat3 S = P_.topLeftCorner<3, 3>().selfadjointView<Eigen::Lower>();
  return S;
}

Vec2 EkfSlam::point(int l) const {
  assert(landmarks_[l].kind == LandmarkKind::kPoint);
  return x_.segment<2>(landmarks_[l].offset);
}

Mat2 EkfSlam::point_covariance(int l) const {
  const int o = landmarks_[l].offset;
  Mat2 S;
  S << P_(o, o), P_(o + 1, o), P_(o + 1, o), P_(o + 1, o + 1);
  return S;
}

void EkfSlam::line(int l, Vec2* a, Vec2* b) const {
  assert(landmarks_[l].kind == LandmarkKind::kLine);
  const int o = landmarks_[l].offset;
  *a = x_.segment<2>(o);
  *b = x_.segment<2>(o + 2);
}

Mat4 EkfSlam::line_covariance(int l) const {
  const int o = landmarks_[l].offset;
  Mat4 S = P_.block<4, 4>(o, o).selfadjointView<Eigen::Lower>();
  return S;
}

Eigen::MatrixXd EkfSlam::Covariance() const {
  Eigen::MatrixXd S = P_.topLeftCorner(n_, n_).selfadjointView<Eigen::Lower>();
  return S;
}

void EkfSlam::Predict(const Pose2& delta, const Mat3& Q) {
  Mat3 F, G;
  const Pose2 next = Compose(pose(), delta, &F, &G);
  x_.head<3>() = next.vector();
  const Mat3 Pvv = P_.topLeftCorner<3, 3>().selfadjointView<Eigen::Lower>();
  Mat3 Pn = F * Pvv * F.transpose() + G * (0.5 * (Q + Q.transpose())) * G.transpose();
  Pn = 0.5 * (Pn + Pn.transpose()).eval();
  P_.topLeftCorner<3, 3>().triangularView<Eigen::Lower>() = Pn;
  const int m = n_ - 3;
  if (m > 0) {
    // Lower storage holds P_mv (rows 3.., cols 0..2): P_mv ← P_mv Fᵀ.
    P_.block(3, 0, m, 3) = (P_.block(3, 0, m, 3) * F.transpose()).eval();
  }
}

bool EkfSlam::Predicted(int l, const Mat2& R, Vec2* z_pred, Mat2* S, Mat23* H_pose,
                        Eigen::Matrix<double, 2, 4>* H_landmark) const {
  const LandmarkInfo& info = landmarks_[l];
  const int o = info.offset;
  const int w = LandmarkWidth(l);
  Mat23 Hv;
  Eigen::Matrix<double, 2, 4> Hl = Eigen::Matrix<double, 2, 4>::Zero();
  const Pose2 x = pose();
  if (info.kind == LandmarkKind::kPoint) {
    const Vec2 p = x_.segment<2>(o);
    if ((p - x.translation()).squaredNorm() < 1e-18) return false;
    Mat2 Hp;
    *z_pred = RangeBearing(x, p, &Hv, &Hp);
    Hl.leftCols<2>() = Hp;
  } else {
    const Vec2 a = x_.segment<2>(o), b = x_.segment<2>(o + 2);
    if ((b - a).squaredNorm() < 1e-18) return false;
    Mat24 H4;
    *z_pred = LineObservationModel(x, a, b, &Hv, &H4);
    Hl = H4;
  }
  // S = [Hv Hl] [Pvv Pvl; Plv Pll] [Hv Hl]ᵀ + R over the (3 + w) touched states.
  Eigen::Matrix<double, 7, 7> B;
  const int k = 3 + w;
  int idx[7] = {0, 1, 2, o, o + 1, o + 2, o + 3};
  for (int i = 0; i < k; ++i)
    for (int j = 0; j <= i; ++j) B(i, j) = B(j, i) = P(idx[i], idx[j]);
  Eigen::Matrix<double, 2, 7> H;
  H.leftCols<3>() = Hv;
  H.rightCols<4>() = Hl;
  const Mat2 Sm = H.leftCols(k) * B.topLeftCorner(k, k) * H.leftCols(k).transpose() + R;
  *S = 0.5 * (Sm + Sm.transpose());
  if (H_pose) *H_pose = Hv;
  if (H_landmark) *H_landmark = Hl;
  return true;
}

Vec2 EkfSlam::Innovation(int l, const Vec2& z) const {
  const LandmarkInfo& info = landmarks_[l];
  const int o = info.offset;
  Vec2 h;
  if (info.kind == LandmarkKind::kPoint) {
    h = RangeBearing(pose(), x_.segment<2>(o));
  } else {
    h = LineObservationModel(pose(), x_.segment<2>(o), x_.segment<2>(o + 2));
  }
  return {z.x() - h.x(), AngleDiff(z.y(), h.y())};
}

UpdateResult EkfSlam::Update(const std::vector<PairedMeasurement>& all) {
  UpdateResult res;
  res.used.assign(all.size(), false);
  res.nis_each.assign(all.size(), 0.0);
  std::vector<PairedMeasurement> meas;
  std::vector<int> index;
  for (size_t k = 0; k < all.size(); ++k) {
    const PairedMeasurement& pm = all[k];
    assert(pm.landmark >= 0 && pm.landmark < num_landmarks());
    const LandmarkInfo& info = landmarks_[pm.landmark];
    bool ok = pm.z.allFinite() && pm.R.allFinite();
    if (info.kind == LandmarkKind::kPoint) {
      ok = ok && (x_.segment<2>(info.offset) - x_.head<2>()).norm() >= options_.min_point_range_m;
    } else {
      const Vec2 a = x_.segment<2>(info.offset), b = x_.segment<2>(info.offset + 2);
      const double L = (b - a).norm();
      // The line must not pass through the robot (alpha undefined there).
      const Vec2 d = x_.head<2>() - a;
      ok = ok && L > 1e-6 &&
           std::abs(d.x() * (b - a).y() - d.y() * (b - a).x()) / L >= options_.min_point_range_m;
    }
    if (!ok) continue;
    meas.push_back(pm);
    index.push_back(static_cast<int>(k));
  }
  const int m = static_cast<int>(meas.size());
  if (m == 0) return res;
  const int d = 2 * m;
  const int n = n_;
  // Full columns of P for the robot (n×3) — reused by every measurement.
  Eigen::Matrix<double, Eigen::Dynamic, 3> Pr(n, 3);
  for (int c = 0; c < 3; ++c) FullColumn(c, Pr.col(c).data());
  Eigen::MatrixXd W(n, d);
  Eigen::VectorXd nu(d);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(d, d);
  std::vector<Mat23> Hv(m);
  std::vector<Eigen::Matrix<double, 2, 4>> Hl(m);
  std::vector<int> off(m), width(m);
  Eigen::Matrix<double, Eigen::Dynamic, 4> Pl(n, 4);
  const Pose2 x = pose();
  for (int k = 0; k < m; ++k) {
    const PairedMeasurement& pm = meas[k];
    assert(pm.landmark >= 0 && pm.landmark < num_landmarks());
    const LandmarkInfo& info = landmarks_[pm.landmark];
    off[k] = info.offset;
    width[k] = LandmarkWidth(pm.landmark);
    Vec2 h;
    Hl[k].setZero();
    if (info.kind == LandmarkKind::kPoint) {
      Mat2 Hp;
      h = RangeBearing(x, x_.segment<2>(info.offset), &Hv[k], &Hp);
      Hl[k].leftCols<2>() = Hp;
    } else {
      Mat24 H4;
      h = LineObservationModel(x, x_.segment<2>(info.offset), x_.segment<2>(info.offset + 2),
                               &Hv[k], &H4);
      Hl[k] = H4;
    }
    nu(2 * k) = pm.z.x() - h.x();
    nu(2 * k + 1) = AngleDiff(pm.z.y(), h.y());
    R.block<2, 2>(2 * k, 2 * k) = 0.5 * (pm.R + pm.R.transpose());
    for (int c = 0; c < width[k]; ++c) FullColumn(info.offset + c, Pl.col(c).data());
    W.middleCols<2>(2 * k).noalias() = Pr * Hv[k].transpose();
    W.middleCols<2>(2 * k).noalias() +=
        Pl.leftCols(width[k]) * Hl[k].leftCols(width[k]).transpose();
  }
  // S = H W + R, with H's rows picking the robot and landmark rows of W.
  Eigen::MatrixXd S(d, d);
  for (int k = 0; k < m; ++k) {
    S.middleRows<2>(2 * k).noalias() = Hv[k] * W.topRows<3>();
    S.middleRows<2>(2 * k).noalias() += Hl[k].leftCols(width[k]) * W.middleRows(off[k], width[k]);
  }
  S = (0.5 * (S + S.transpose()) + R).eval();
  Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) return res;
  res.applied = true;
  res.dof = d;
  // Per-measurement NIS from its own block; joint NIS from L⁻¹ν.
  for (int k = 0; k < m; ++k) {
    const Mat2 Sk = S.block<2, 2>(2 * k, 2 * k);
    res.used[index[k]] = true;
    res.nis_each[index[k]] = nu.segment<2>(2 * k).dot(Sk.ldlt().solve(nu.segment<2>(2 * k)));
  }
  const Eigen::VectorXd Linv_nu = llt.matrixL().solve(nu);
  res.nis = Linv_nu.squaredNorm();
  auto Plow = P_.topLeftCorner(n, n);
  // Both forms first solve X Lᵀ = W in place on the right (column-major, no
  // transposed temporaries): X = W L⁻ᵀ, n·d² flops.
  Eigen::MatrixXd& KV = scratch_;
  KV.resize(n, 2 * d);
  auto K = KV.leftCols(d);
  K = W;
  llt.matrixU().solveInPlace<Eigen::OnTheRight>(K);
  if (options_.covariance_update == CovarianceUpdate::kJoseph) {
    // K = X L⁻¹ = W S⁻¹; V = W − ½ K S; P ← P − K Vᵀ − V Kᵀ (= Joseph form
    // (I − KH) P (I − KH)ᵀ + K R Kᵀ, expanded; exact for the K computed).
    llt.matrixL().solveInPlace<Eigen::OnTheRight>(K);
    x_.head(n).noalias() += K * nu;
    auto V = KV.rightCols(d);
    V = W;
    V.noalias() -= (0.5 * K) * S;
    // One triangular product of inner dimension 2d, [K V]·[V K]ᵀ (two of
    // inner d would sweep P twice: 1.6× slower for a single measurement).
    Eigen::MatrixXd& VK = scratch2_;
    VK.resize(n, 2 * d);
    VK.leftCols(d) = V;
    VK.rightCols(d) = K;
    Plow.triangularView<Eigen::Lower>() -= KV * VK.transpose();
  } else {
    // V = W L⁻ᵀ; x += V L⁻¹ν; P ← P − V Vᵀ.
    x_.head(n).noalias() += K * Linv_nu;
    Plow.selfadjointView<Eigen::Lower>().rankUpdate(K, -1.0);
  }
  x_(2) = WrapAngle(x_(2));
  return res;
}

int EkfSlam::Append(const Eigen::VectorXd& y, const Eigen::MatrixXd& Y_v, const Eigen::MatrixXd& M,
                    LandmarkKind kind, int id, double t) {
  const int w = static_cast<int>(y.size());
  const int n = n_;
  Reserve(n + w);
  Eigen::Matrix<double, Eigen::Dynamic, 3> Pr(n, 3);
  for (int c = 0; c < 3; ++c) FullColumn(c, Pr.col(c).data());
  x_.segment(n, w) = y;
  // Eq. (9): P*_new,old = Y_v P_v,old; P*_new,new = Y_v P_vv Y_vᵀ + Y_z R Y_zᵀ.
  P_.block(n, 0, w, n).noalias() = Y_v * Pr.transpose();
  const Mat3 Pvv = Pr.topRows<3>();
  Eigen::MatrixXd Pnn = Y_v * Pvv * Y_v.transpose() + M;
  Pnn = (0.5 * (Pnn + Pnn.transpose())).eval();
  P_.block(n, n, w, w).triangularView<Eigen::Lower>() = Pnn;
  n_ = n + w;
  LandmarkInfo info;
  info.kind = kind;
  info.offset = n;
  info.id = id;
  info.num_observations = 1;
  info.first_t = info.last_t = t;
  landmarks_.push_back(info);
  return num_landmarks() - 1;
}

int EkfSlam::AddPoint(const Vec2& z, const Mat2& R, int id, double t) {
  Mat23 Yv;
  Mat2 Yz;
  const Vec2 y = InverseRangeBearing(pose(), z, &Yv, &Yz);
  const Mat2 M = Yz * R * Yz.transpose();
  return Append(y, Yv, M, LandmarkKind::kPoint, id, t);
}

int EkfSlam::AddSurveyedPoint(const Vec2& position, const Mat2& covariance, int id, double t) {
  const int l =
      Append(position, Eigen::MatrixXd::Zero(2, 3), covariance, LandmarkKind::kPoint, id, t);
  landmarks_[l].num_observations = 0;
  return l;
}

int EkfSlam::AddLine(const Vec4& z, const Mat4& R, int id, double t) {
  Mat43 Yv;
  Mat4 Yz;
  const Vec4 y = InverseLineObservation(pose(), z, &Yv, &Yz);
  const Mat4 M = Yz * R * Yz.transpose();
  return Append(y, Yv, M, LandmarkKind::kLine, id, t);
}

void EkfSlam::RemoveLandmark(int l) {
  assert(l >= 0 && l < num_landmarks());
  const int o = landmarks_[l].offset, w = LandmarkWidth(l);
  const int tail = n_ - (o + w);
  if (tail > 0) {
    x_.segment(o, tail) = x_.segment(o + w, tail).eval();
    // Lower storage: rows below the block move up (columns left of it), and
    // the trailing lower block moves up-left.
    P_.block(o, 0, tail, o) = P_.block(o + w, 0, tail, o).eval();
    P_.block(o, o, tail, tail) = P_.block(o + w, o + w, tail, tail).eval();
  }
  n_ -= w;
  landmarks_.erase(landmarks_.begin() + l);
  for (int k = l; k < num_landmarks(); ++k) landmarks_[k].offset -= w;
}

void EkfSlam::MarkObserved(int l, double t) {
  landmarks_[l].num_observations++;
  landmarks_[l].last_t = t;
}

bool EkfSlam::ExtendLine(int l, const Vec2& ar, const Vec2& br, double along_sigma_m) {
  assert(landmarks_[l].kind == LandmarkKind::kLine);
  const int o = landmarks_[l].offset;
  const Pose2 x = pose();
  Vec4 e = x_.segment<4>(o);
  bool moved = false;
  Mat4 Jtot = Mat4::Identity();
  Mat4 Add = Mat4::Zero();
  for (const Vec2& pr : {ar, br}) {
    const Vec2 a = e.head<2>(), b = e.tail<2>();
    const Vec2 dvec = b - a;
    const double L = dvec.norm();
    if (L < 1e-9) break;
    const Vec2 u = dvec / L;
    const double tau = (TransformPoint(x, pr) - a).dot(u);
    // The move is e_end' = e_end ± s·u(a, b) with s the overhang, s held
    // fixed: ∂u/∂b = (I − u uᵀ)/L, ∂u/∂a = −(I − u uᵀ)/L.
    const Mat2 du_db = (Mat2::Identity() - u * u.transpose()) / L;
    Mat4 J = Mat4::Identity();
    int end = -1;
    double s = 0.0;
    if (tau > L) {
      end = 1;
      s = tau - L;
      e.tail<2>() += s * u;
      J.block<2, 2>(2, 0) += -s * du_db;
      J.block<2, 2>(2, 2) += s * du_db;
    } else if (tau < 0.0) {
      end = 0;
      s = -tau;
      e.head<2>() -= s * u;
      J.block<2, 2>(0, 0) += s * du_db;
      J.block<2, 2>(0, 2) += -s * du_db;
    }
    if (end < 0) continue;
    moved = true;
    Jtot = J * Jtot;
    Add = J * Add * J.transpose();
    Add.block<2, 2>(2 * end, 2 * end) += along_sigma_m * along_sigma_m * u * u.transpose();
  }
  if (!moved) return false;
  x_.segment<4>(o) = e;
  // P_LL ← J P_LL Jᵀ + Add; P_L,other ← J P_L,other (lower storage: rows
  // o..o+3 left of the block, columns o..o+3 below it).
  const Mat4 Pll = line_covariance(l);
  Mat4 Pn = Jtot * Pll * Jtot.transpose() + Add;
  Pn = (0.5 * (Pn + Pn.transpose())).eval();
  P_.block<4, 4>(o, o).triangularView<Eigen::Lower>() = Pn;
  if (o > 0) P_.block(o, 0, 4, o) = (Jtot * P_.block(o, 0, 4, o)).eval();
  const int below = n_ - (o + 4);
  if (below > 0)
    P_.block(o + 4, o, below, 4) = (P_.block(o + 4, o, below, 4) * Jtot.transpose()).eval();
  return true;
}

}  // namespace salient
