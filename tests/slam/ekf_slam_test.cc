#include "salient/slam/ekf_slam.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/sim/random.h"

namespace salient {
namespace {

// A textbook dense EKF on the same state, for reference: explicit H (full
// width), Joseph form with an explicit S⁻¹.
struct DenseEkf {
  Eigen::VectorXd x;
  Eigen::MatrixXd P;
  std::vector<LandmarkKind> kinds;
  std::vector<int> offsets;

  void Update(const std::vector<PairedMeasurement>& meas) {
    const int n = x.size(), d = 2 * meas.size();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(d, n), R = Eigen::MatrixXd::Zero(d, d);
    Eigen::VectorXd nu(d);
    const Pose2 pose{x(0), x(1), x(2)};
    for (size_t k = 0; k < meas.size(); ++k) {
      const int o = offsets[meas[k].landmark];
      Mat23 Hv;
      Vec2 h;
      if (kinds[meas[k].landmark] == LandmarkKind::kPoint) {
        Mat2 Hp;
        h = RangeBearing(pose, x.segment<2>(o), &Hv, &Hp);
        H.block<2, 2>(2 * k, o) = Hp;
      } else {
        Mat24 He;
        h = LineObservationModel(pose, x.segment<2>(o), x.segment<2>(o + 2), &Hv, &He);
        H.block<2, 4>(2 * k, o) = He;
      }
      H.block<2, 3>(2 * k, 0) = Hv;
      nu(2 * k) = meas[k].z.x() - h.x();
      nu(2 * k + 1) = AngleDiff(meas[k].z.y(), h.y());
      R.block<2, 2>(2 * k, 2 * k) = meas[k].R;
    }
    const Eigen::MatrixXd S = H * P * H.transpose() + R;
    const Eigen::MatrixXd K = P * H.transpose() * S.inverse();
    x += K * nu;
    x(2) = WrapAngle(x(2));
    const Eigen::MatrixXd I_KH = Eigen::MatrixXd::Identity(n, n) - K * H;
    P = I_KH * P * I_KH.transpose() + K * R * K.transpose();
  }
};

Mat2 Rrb() { return Eigen::Vector2d(0.05 * 0.05, 0.0175 * 0.0175).asDiagonal(); }

// Builds a filter with points and lines and a dense copy of it.
void BuildRandom(EkfSlam* ekf, DenseEkf* ref, Rng& rng) {
  ekf->Reset({1.0, 2.0, 0.4}, Eigen::Vector3d(0.01, 0.02, 0.003).asDiagonal());
  ekf->Predict({0.3, 0.02, 0.1}, Eigen::Vector3d(1e-4, 2e-4, 1e-4).asDiagonal());
  for (int i = 0; i < 6; ++i) {
    ekf->AddPoint({rng.Uniform(1.0, 4.0), rng.Uniform(-1.5, 1.5)}, Rrb(), i, 0.0);
    ekf->Predict({0.2, 0.0, 0.05}, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
  }
  Vec4 zl;
  zl << 2.0, 0.3, -1.0, 1.5;
  Mat4 Rl = Eigen::Vector4d(0.02 * 0.02, 0.02 * 0.02, 0.1 * 0.1, 0.1 * 0.1).asDiagonal();
  ekf->AddLine(zl, Rl, -1, 0.0);
  zl << 1.5, 2.0, -0.5, 0.5;
  ekf->AddLine(zl, Rl, -1, 0.0);
  ref->x = ekf->state();
  ref->P = ekf->Covariance();
  ref->kinds.clear();
  ref->offsets.clear();
  for (const LandmarkInfo& l : ekf->landmarks()) {
    ref->kinds.push_back(l.kind);
    ref->offsets.push_back(l.offset);
  }
}

std::vector<PairedMeasurement> NoisyMeasurements(const EkfSlam& ekf, Rng& rng) {
  std::vector<PairedMeasurement> m;
  for (int l = 0; l < ekf.num_landmarks(); l += 2) {
    Vec2 z;
    Mat2 S;
    EXPECT_TRUE(ekf.Predicted(l, Rrb(), &z, &S));
    m.push_back({l, z + Vec2(rng.Normal(0, 0.05), rng.Normal(0, 0.0175)), Rrb()});
  }
  return m;
}

TEST(EkfSlam, PredictFromZeroCovarianceIsGQGt) {
  EkfSlamOptions o;
  o.min_pose_variance = 0.0;  // exactly the paper's P0 = 0
  EkfSlam ekf(o);
  ekf.Reset({1.0, 2.0, kPi / 2});
  const Mat3 Q = Eigen::Vector3d(1e-4, 4e-4, 1e-6).asDiagonal();
  ekf.Predict({1.0, 0.0, 0.0}, Q);
  EXPECT_NEAR(ekf.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(ekf.pose().y, 3.0, 1e-12);
  // G = rotation by 90°: the robot's x variance becomes the world y variance.
  const Mat3 P = ekf.pose_covariance();
  EXPECT_NEAR(P(0, 0), 4e-4, 1e-15);
  EXPECT_NEAR(P(1, 1), 1e-4, 1e-15);
  EXPECT_NEAR(P(2, 2), 1e-6, 1e-18);
}

TEST(EkfSlam, AugmentationFollowsEq9) {
  EkfSlam ekf({});
  ekf.Reset({0.0, 0.0, 0.0}, Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal());
  const Vec2 z(2.0, kPi / 2);
  const int l = ekf.AddPoint(z, Rrb(), 7, 0.0);
  EXPECT_NEAR(ekf.point(l).x(), 0.0, 1e-12);
  EXPECT_NEAR(ekf.point(l).y(), 2.0, 1e-12);
  // Hand-solved: Y_v = [1 0 −2; 0 1 0], Y_z = [0 −2; 1 0].
  Mat2 expect;
  expect << 0.01 + 4 * 0.03 + 4 * Rrb()(1, 1), 0.0, 0.0, 0.02 + Rrb()(0, 0);
  EXPECT_LT((ekf.point_covariance(l) - expect).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::MatrixXd P = ekf.Covariance();
  EXPECT_NEAR(P(3, 2), -2 * 0.03, 1e-15);  // cov(landmark x, θ)
  EXPECT_EQ(ekf.landmark(l).id, 7);
}

// A surveyed landmark enters with its own covariance and no correlation with
// the robot; one range–bearing update with it is the textbook EKF update of
// the pose with the landmark's uncertainty in the innovation covariance.
TEST(EkfSlam, SurveyedPointIsUncorrelatedAndUpdatesThePoseHandChecked) {
  EkfSlam ekf({});
  const Mat3 P0 = Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal();
  ekf.Reset({0.0, 0.0, 0.0}, P0);
  const Mat2 Pl = Eigen::Vector2d(0.0004, 0.0001).asDiagonal();
  const int l = ekf.AddSurveyedPoint(Vec2(2.0, 0.0), Pl, -1, 0.0);
  EXPECT_EQ(ekf.landmark(l).num_observations, 0);
  const Eigen::MatrixXd P = ekf.Covariance();
  EXPECT_TRUE(P.block(3, 3, 2, 2).isApprox(Pl, 1e-15));
  EXPECT_EQ(P.block(3, 0, 2, 3).cwiseAbs().maxCoeff(), 0.0);
  // z = (2, 0) from (0, 0, 0): H_p = [−1 0 0; 0 −1/2 −1], H_l = [1 0; 0 1/2].
  Mat23 Hp;
  Hp << -1, 0, 0, 0, -0.5, -1;
  Mat2 Hl;
  Hl << 1, 0, 0, 0.5;
  const Mat2 S = Hp * P0 * Hp.transpose() + Hl * Pl * Hl.transpose() + Rrb();
  const Mat3 expect = P0 - P0 * Hp.transpose() * S.inverse() * Hp * P0;
  const UpdateResult u = ekf.Update({{l, Vec2(2.0, 0.0), Rrb()}});
  ASSERT_TRUE(u.applied);
  EXPECT_LT((ekf.pose_covariance() - expect).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(ekf.pose_covariance().determinant(), 0.5 * P0.determinant());
}

// The hand-checked small case: a straight drive past two known landmarks
// with noise-free observations keeps the exact state; the covariance equals
// a dense textbook EKF's to rounding.
TEST(EkfSlam, StraightDrivePastTwoLandmarksHandChecked) {
  EkfSlam ekf({});
  ekf.Reset({0.0, 0.0, 0.0});
  const Vec2 A(2.0, 1.0), B(4.0, -1.0);
  const Mat3 Q = Eigen::Vector3d(1e-4, 1e-5, 1e-5).asDiagonal();
  ekf.AddPoint(RangeBearing(ekf.pose(), A), Rrb(), 0, 0.0);
  ekf.AddPoint(RangeBearing(ekf.pose(), B), Rrb(), 1, 0.0);
  // P0 = 0: the landmarks' covariance is Y_z R Y_zᵀ only, no correlation.
  EXPECT_NEAR(ekf.Covariance().topRows<3>().cwiseAbs().maxCoeff(), 0.0, 1e-11);
  DenseEkf ref{ekf.state(), ekf.Covariance(), {LandmarkKind::kPoint, LandmarkKind::kPoint}, {3, 5}};
  for (int step = 1; step <= 5; ++step) {
    const Pose2 d{0.5, 0.0, 0.0};
    ekf.Predict(d, Q);
    Mat3 F, G;
    Compose({ref.x(0), ref.x(1), ref.x(2)}, d, &F, &G);
    ref.x.head<3>() = Vec3(ref.x(0) + 0.5, ref.x(1), ref.x(2));
    Eigen::MatrixXd Fb = Eigen::MatrixXd::Identity(7, 7);
    Fb.topLeftCorner<3, 3>() = F;
    Eigen::MatrixXd Gb = Eigen::MatrixXd::Zero(7, 3);
    Gb.topRows<3>() = G;
    ref.P = Fb * ref.P * Fb.transpose() + Gb * Q * Gb.transpose();
    const Pose2 truth{0.5 * step, 0.0, 0.0};
    std::vector<PairedMeasurement> m = {{0, RangeBearing(truth, A), Rrb()},
                                        {1, RangeBearing(truth, B), Rrb()}};
    const UpdateResult u = ekf.Update(m);
    ref.Update(m);
    ASSERT_TRUE(u.applied);
    EXPECT_NEAR(u.nis, 0.0, 1e-20);  // exact observations: zero innovation
    EXPECT_NEAR(ekf.pose().x, 0.5 * step, 1e-12);
    EXPECT_NEAR(ekf.pose().y, 0.0, 1e-12);
    EXPECT_NEAR(ekf.pose().theta, 0.0, 1e-12);
    EXPECT_LT((ekf.point(0) - A).norm(), 1e-12);
    EXPECT_LT((ekf.point(1) - B).norm(), 1e-12);
    EXPECT_LT((ekf.Covariance() - ref.P).cwiseAbs().maxCoeff(), 1e-14);
  }
  // The pose covariance shrinks below pure dead reckoning's 5·Q_xx.
  EXPECT_LT(ekf.pose_covariance()(0, 0), 5 * Q(0, 0));
}

TEST(EkfSlam, BatchUpdateMatchesDenseJosephWithPointsAndLines) {
  for (CovarianceUpdate form : {CovarianceUpdate::kJoseph, CovarianceUpdate::kCholesky}) {
    Rng rng(3);
    EkfSlamOptions o;
    o.covariance_update = form;
    o.initial_capacity_landmarks = 2;  // exercises Reserve()
    EkfSlam ekf(o);
    DenseEkf ref;
    BuildRandom(&ekf, &ref, rng);
    for (int it = 0; it < 3; ++it) {
      const std::vector<PairedMeasurement> m = NoisyMeasurements(ekf, rng);
      ASSERT_TRUE(ekf.Update(m).applied);
      ref.Update(m);
      EXPECT_LT((ekf.state() - ref.x).cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_LT((ekf.Covariance() - ref.P).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(EkfSlam, RemoveLandmarkMarginalises) {
  Rng rng(11);
  EkfSlam ekf({});
  DenseEkf ref;
  BuildRandom(&ekf, &ref, rng);
  ekf.Update(NoisyMeasurements(ekf, rng));
  const Eigen::VectorXd x = ekf.state();
  const Eigen::MatrixXd P = ekf.Covariance();
  const int l = 2, o = ekf.landmark(l).offset, n = ekf.state_size();
  ekf.RemoveLandmark(l);
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (i < o || i >= o + 2) keep.push_back(i);
  ASSERT_EQ(ekf.state_size(), n - 2);
  for (size_t i = 0; i < keep.size(); ++i) {
    EXPECT_EQ(ekf.state()(i), x(keep[i]));
    for (size_t j = 0; j < keep.size(); ++j) EXPECT_EQ(ekf.P(i, j), P(keep[i], keep[j]));
  }
  EXPECT_EQ(ekf.landmark(l).offset, o);  // the next landmark moved down
}

TEST(EkfSlam, ExtendLinePropagatesWithItsJacobian) {
  EkfSlam ekf({});
  ekf.Reset({0.0, 0.0, 0.0}, Eigen::Vector3d(1e-3, 1e-3, 1e-4).asDiagonal());
  ekf.AddPoint({2.0, 0.5}, Rrb(), 0, 0.0);
  Vec4 z;
  z << 2.0, 0.0, -0.5, 0.5;  // wall x = 2 from y = −0.5 to 0.5
  Mat4 R = Eigen::Vector4d(1e-4, 1e-4, 0.01, 0.01).asDiagonal();
  const int l = ekf.AddLine(z, R, -1, 0.0);
  ekf.AddPoint({3.0, -0.5}, Rrb(), 1, 0.0);
  const Eigen::MatrixXd P0 = ekf.Covariance();
  const Eigen::VectorXd x0 = ekf.state();
  // Observed segment from y = −0.2 to 1.3: end b must move to y = 1.3.
  ASSERT_TRUE(ekf.ExtendLine(l, {2.0, -0.2}, {2.0, 1.3}, 0.1));
  Vec2 a, b;
  ekf.line(l, &a, &b);
  EXPECT_LT((a - Vec2(2.0, -0.5)).norm(), 1e-12);
  EXPECT_LT((b - Vec2(2.0, 1.3)).norm(), 1e-12);
  // Numerical Jacobian of the extension map e_b' = e_b + s·u(a, b), s fixed.
  const int o = ekf.landmark(l).offset;
  auto f = [&](const Vec4& e) {
    const Vec2 u = (e.tail<2>() - e.head<2>()).normalized();
    Vec4 out = e;
    out.tail<2>() += 0.8 * u;
    return out;
  };
  Mat4 J;
  for (int i = 0; i < 4; ++i) {
    Vec4 ep = x0.segment<4>(o), em = ep;
    ep(i) += 1e-6;
    em(i) -= 1e-6;
    J.col(i) = (f(ep) - f(em)) / 2e-6;
  }
  Eigen::MatrixXd Jf = Eigen::MatrixXd::Identity(x0.size(), x0.size());
  Jf.block<4, 4>(o, o) = J;
  Eigen::MatrixXd expect = Jf * P0 * Jf.transpose();
  expect(o + 3, o + 3) += 0.01;  // along-line σ² at end b (u = +y)
  EXPECT_LT((ekf.Covariance() - expect).cwiseAbs().maxCoeff(), 1e-9);
  // Inside the segment: nothing moves.
  EXPECT_FALSE(ekf.ExtendLine(l, {2.0, 0.0}, {2.0, 1.0}, 0.1));
}

TEST(EkfSlam, LineUpdateCorrectsOnlyAcrossTheLine) {
  EkfSlam ekf({});
  ekf.Reset({0.0, 0.0, 0.0});
  Vec4 z;
  z << 2.0, 0.0, -1.0, 1.0;
  const Mat4 R = Eigen::Vector4d(0.01, 0.01, 0.04, 0.04).asDiagonal();
  const int l = ekf.AddLine(z, R, -1, 0.0);
  ekf.Predict({0.1, 0.0, 0.0}, Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal());
  // Observe the wall 0.1 m further than predicted, at the same angle.
  const UpdateResult u =
      ekf.Update({{l, Vec2(1.95, 0.0), Eigen::Vector2d(1e-4, 1e-4).asDiagonal()}});
  ASSERT_TRUE(u.applied);
  Vec2 a, b;
  ekf.line(l, &a, &b);
  // Perpendicular (x) positions move; along-line (y) ones do not.
  EXPECT_GT(a.x(), 2.0);
  EXPECT_NEAR(a.y(), -1.0, 1e-9);
  EXPECT_NEAR(b.y(), 1.0, 1e-9);
}

}  // namespace
}  // namespace salient
