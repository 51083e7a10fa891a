#include "salient/slam/data_association.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "salient/geometry/angles.h"

namespace salient {
namespace {

// Regularized lower incomplete gamma P(a, x) (series / continued fraction).
double GammaP(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double gln = std::lgamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 500; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(-x + a * std::log(x) - gln);
  }
  double b = x + 1.0 - a, c = 1.0 / 1e-300, d = 1.0 / b, h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return 1.0 - std::exp(-x + a * std::log(x) - gln) * h;
}

// Standard normal quantile (Acklam's rational approximation).
double NormalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -NormalQuantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

struct Candidate {
  int obs = 0;
  int landmark = 0;
  double d2 = 0.0;
  double cost = 0.0;
  Vec2 nu;
  Mat23 Hv;
  Eigen::Matrix<double, 2, 4> Hl;
};

// Joint compatibility search over the individually compatible pairs.
class Jcbb {
 public:
  Jcbb(const EkfSlam& ekf, const std::vector<std::vector<Candidate>>& cands,
       const std::vector<Mat2>& R, const AssociationOptions& o)
      : ekf_(ekf), cands_(cands), R_(R), o_(o) {
    const int m = static_cast<int>(cands.size());
    remaining_.assign(m + 1, 0);
    for (int i = m - 1; i >= 0; --i) remaining_[i] = remaining_[i + 1] + (cands[i].empty() ? 0 : 1);
    for (int k = 0; k <= m; ++k)
      threshold_.push_back(k == 0 ? 0.0 : ChiSquareQuantile(o.joint_confidence, 2 * k));
  }

  std::vector<const Candidate*> Run() {
    std::vector<const Candidate*> h;
    Recurse(0, &h, 0.0);
    return best_;
  }

 private:
  // Joint NIS of hypothesis h (pairs in order), or +inf when not PD.
  double JointNis(const std::vector<const Candidate*>& h) const {
    const int k = static_cast<int>(h.size());
    Eigen::MatrixXd S(2 * k, 2 * k);
    Eigen::VectorXd nu(2 * k);
    for (int a = 0; a < k; ++a) {
      nu.segment<2>(2 * a) = h[a]->nu;
      for (int b = 0; b <= a; ++b) {
        const Mat2 Sab = Cross(*h[a], *h[b]) + (a == b ? R_[h[a]->obs] : Mat2::Zero());
        S.block<2, 2>(2 * a, 2 * b) = Sab;
        S.block<2, 2>(2 * b, 2 * a) = Sab.transpose();
      }
    }
    Eigen::LLT<Eigen::MatrixXd> llt(S);
    if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
    return llt.matrixL().solve(nu).squaredNorm();
  }

  // H_a P H_bᵀ over the robot and the two landmark blocks.
  Mat2 Cross(const Candidate& a, const Candidate& b) const {
    const LandmarkInfo& la = ekf_.landmark(a.landmark);
    const LandmarkInfo& lb = ekf_.landmark(b.landmark);
    const int wa = la.kind == LandmarkKind::kPoint ? 2 : 4;
    const int wb = lb.kind == LandmarkKind::kPoint ? 2 : 4;
    int ia[7], ib[7];
    Eigen::Matrix<double, 2, 7> Ha, Hb;
    Ha << a.Hv, a.Hl;
    Hb << b.Hv, b.Hl;
    for (int i = 0; i < 3; ++i) ia[i] = ib[i] = i;
    for (int i = 0; i < 4; ++i) {
      ia[3 + i] = la.offset + i;
      ib[3 + i] = lb.offset + i;
    }
    Eigen::Matrix<double, 7, 7> B = Eigen::Matrix<double, 7, 7>::Zero();
    for (int i = 0; i < 3 + wa; ++i)
      for (int j = 0; j < 3 + wb; ++j) B(i, j) = ekf_.P(ia[i], ib[j]);
    return Ha * B * Hb.transpose();
  }

  void Recurse(size_t i, std::vector<const Candidate*>* h, double d2) {
    if (++nodes_ > o_.jcbb_max_nodes) return;
    const int pairs = static_cast<int>(h->size());
    if (i == cands_.size()) {
      const int best_pairs = static_cast<int>(best_.size());
      if (pairs > best_pairs || (pairs == best_pairs && d2 < best_d2_)) {
        best_ = *h;
        best_d2_ = d2;
      }
      return;
    }
    for (const Candidate& c : cands_[i]) {
      bool used = false;
      for (const Candidate* p : *h) used = used || p->landmark == c.landmark;
      if (used) continue;
      h->push_back(&c);
      const double j2 = JointNis(*h);
      if (j2 < threshold_[h->size()]) Recurse(i + 1, h, j2);
      h->pop_back();
    }
    // Star node (observation i left unpaired) only if it can still win.
    if (pairs + remaining_[i + 1] >= static_cast<int>(best_.size()) &&
        nodes_ <= o_.jcbb_max_nodes) {
      if (pairs + remaining_[i + 1] > static_cast<int>(best_.size()) || d2 < best_d2_)
        Recurse(i + 1, h, d2);
    }
  }

  const EkfSlam& ekf_;
  const std::vector<std::vector<Candidate>>& cands_;
  const std::vector<Mat2>& R_;
  const AssociationOptions& o_;
  std::vector<int> remaining_;
  std::vector<double> threshold_;
  std::vector<const Candidate*> best_;
  double best_d2_ = std::numeric_limits<double>::infinity();
  int nodes_ = 0;
};

}  // namespace

double ChiSquareQuantile(double p, int k) {
  assert(p > 0.0 && p < 1.0 && k > 0);
  const double z = NormalQuantile(p);
  const double h = 2.0 / (9.0 * k);
  double x = k * std::pow(std::max(1e-6, 1.0 - h + z * std::sqrt(h)), 3);
  // Newton on F(x) = P(k/2, x/2) − p with the χ² density.
  for (int it = 0; it < 50; ++it) {
    const double F = GammaP(0.5 * k, 0.5 * x) - p;
    const double logf =
        (0.5 * k - 1.0) * std::log(x) - 0.5 * x - 0.5 * k * std::log(2.0) - std::lgamma(0.5 * k);
    const double step = F / std::exp(logf);
    x = std::max(0.5 * x, x - step);
    if (std::abs(step) < 1e-12 * std::max(1.0, x)) break;
  }
  return x;
}

double MinPointDistanceChi2(const EkfSlam& ekf, const Vec2& z, const Mat2& R) {
  Mat23 Yv;
  Mat2 Yz;
  const Vec2 y = InverseRangeBearing(ekf.pose(), z, &Yv, &Yz);
  Mat3 Pvv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Pvv(i, j) = ekf.P(i, j);
  // Pose and observation part of S, common to all landmarks.
  const Mat2 S0 = Yv * Pvv * Yv.transpose() + Yz * R * Yz.transpose();
  double best = std::numeric_limits<double>::infinity();
  for (int l = 0; l < ekf.num_landmarks(); ++l) {
    const LandmarkInfo& info = ekf.landmark(l);
    if (info.kind != LandmarkKind::kPoint) continue;
    Mat23 Plv;  // P(m_l, x_v)
    Mat2 Pll;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 3; ++j) Plv(i, j) = ekf.P(info.offset + i, j);
      for (int j = 0; j < 2; ++j) Pll(i, j) = ekf.P(info.offset + i, info.offset + j);
    }
    const Mat2 YvPvl = Yv * Plv.transpose();
    const Mat2 S = S0 + Pll - YvPvl - YvPvl.transpose();
    const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
    if (!(det > 0.0) || !(S(0, 0) > 0.0)) continue;
    const Vec2 e = y - ekf.point(l);
    const double d2 =
        (S(1, 1) * e.x() * e.x() - (S(0, 1) + S(1, 0)) * e.x() * e.y() + S(0, 0) * e.y() * e.y()) /
        det;
    best = std::min(best, d2);
  }
  return best;
}

std::vector<int> Associate(const EkfSlam& ekf, LandmarkKind kind, const std::vector<Vec2>& z,
                           const std::vector<Mat2>& R, const AssociationOptions& o,
                           const std::function<bool(int, int)>& compatible,
                           const std::function<bool(int, int)>& relevant) {
  assert(z.size() == R.size());
  const int m = static_cast<int>(z.size());
  std::vector<int> out(m, kNewLandmark);
  std::vector<std::vector<Candidate>> cands(m);
  std::vector<double> min_d2(m, std::numeric_limits<double>::infinity());
  std::vector<char> confirmed_gated(m, 0);
  const Mat2 kZero = Mat2::Zero();
  for (int l = 0; l < ekf.num_landmarks(); ++l) {
    if (ekf.landmark(l).kind != kind) continue;
    // Predicted observation and H P Hᵀ once per landmark (O(1): the robot
    // and landmark blocks of P), then a 2×2 test per observation.
    Candidate c;
    Vec2 zp;
    Mat2 S0;
    if (!ekf.Predicted(l, kZero, &zp, &S0, &c.Hv, &c.Hl)) continue;
    c.landmark = l;
    for (int i = 0; i < m; ++i) {
      const Mat2 S = S0 + 0.5 * (R[i] + R[i].transpose());
      const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
      if (!(det > 0.0) || !(S(0, 0) > 0.0)) continue;
      c.nu = Vec2(z[i].x() - zp.x(), AngleDiff(z[i].y(), zp.y()));
      // νᵀ S⁻¹ ν with the closed-form 2×2 inverse.
      c.d2 = (S(1, 1) * c.nu.x() * c.nu.x() - (S(0, 1) + S(1, 0)) * c.nu.x() * c.nu.y() +
              S(0, 0) * c.nu.y() * c.nu.y()) /
             det;
      if (relevant && !relevant(i, l)) continue;
      if (c.d2 < min_d2[i]) min_d2[i] = c.d2;
      if (c.d2 >= o.gate_chi2) continue;
      if (compatible && !compatible(i, l)) continue;
      c.obs = i;
      c.cost = c.d2 + (o.maximum_likelihood ? std::log(det) : 0.0);
      if (ekf.landmark(l).confirmed) confirmed_gated[i] = 1;
      cands[i].push_back(c);
    }
  }
  if (o.confirmed_first) {
    for (int i = 0; i < m; ++i) {
      if (!confirmed_gated[i]) continue;
      auto& ci = cands[i];
      ci.erase(
          std::remove_if(ci.begin(), ci.end(),
                         [&](const Candidate& c) { return !ekf.landmark(c.landmark).confirmed; }),
          ci.end());
    }
  }
  for (int i = 0; i < m; ++i) {
    std::sort(cands[i].begin(), cands[i].end(),
              [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
    out[i] = min_d2[i] >= o.new_landmark_chi2 ? kNewLandmark : kDiscarded;
  }
  if (o.method == AssociationMethod::kJcbb) {
    Jcbb jcbb(ekf, cands, R, o);
    for (const Candidate* c : jcbb.Run()) out[c->obs] = c->landmark;
    return out;
  }
  // Greedy ML nearest neighbour with exclusivity.
  std::vector<const Candidate*> all;
  for (int i = 0; i < m; ++i) {
    if (o.ambiguity_margin_chi2 > 0.0 && cands[i].size() >= 2 &&
        cands[i][1].d2 - cands[i][0].d2 < o.ambiguity_margin_chi2)
      continue;
    for (const Candidate& c : cands[i]) all.push_back(&c);
  }
  std::sort(all.begin(), all.end(),
            [](const Candidate* a, const Candidate* b) { return a->cost < b->cost; });
  std::vector<char> obs_done(m, 0);
  std::vector<char> lm_used(ekf.num_landmarks(), 0);
  for (const Candidate* c : all) {
    if (obs_done[c->obs] || lm_used[c->landmark]) continue;
    obs_done[c->obs] = 1;
    lm_used[c->landmark] = 1;
    out[c->obs] = c->landmark;
  }
  return out;
}

}  // namespace salient
