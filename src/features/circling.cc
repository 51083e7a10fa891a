#include "salient/features/circling.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define SALIENT_CIRCLING_AVX 1  // AVX box pass, chosen at run time
#endif

#include "salient/geometry/angles.h"
#include "salient/geometry/shapes.h"

namespace salient {
namespace {

// Angular tolerance of the beam tests; CirclingFast uses cos(β/2 + this), the
// same acceptance region as InsideBeam's default.
constexpr double kBeamTolRad = 1e-9;
// Margins of CirclingFast's centre-region boxes (rounding of the centre).
constexpr double kAabbMarginRad = 1e-6;
constexpr double kAabbMarginM = 1e-6;

// Float conversions moved outwards by far more than the conversion's
// rounding (≤ 2^-24 |x|): the float boxes contain the double ones.
float FloatDown(double x) { return static_cast<float>(x - (1e-6 + 1e-6 * std::abs(x))); }
float FloatUp(double x) { return static_cast<float>(x + (1e-6 + 1e-6 * std::abs(x))); }

#if defined(SALIENT_CIRCLING_AVX)
// Bits b ≥ first (b < 64 words) of `adj`: the box [x0, x1] × [y0, y1]
// overlaps box b of the SoA arrays (padded to a multiple of 8). Same
// comparisons as the SSE pass, eight boxes at a time.
__attribute__((target("avx"))) void BoxRowAvx(const float* min_x, const float* max_x,
                                              const float* min_y, const float* max_y, float x0,
                                              float x1, float y0, float y1, int first, int words,
                                              uint64_t* adj) {
  const __m256 ax0 = _mm256_set1_ps(x0), ax1 = _mm256_set1_ps(x1);
  const __m256 ay0 = _mm256_set1_ps(y0), ay1 = _mm256_set1_ps(y1);
  for (int b0 = first & ~7; b0 < 64 * words; b0 += 8) {
    const __m256 hit =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(_mm256_loadu_ps(min_x + b0), ax1, _CMP_LE_OQ),
                                    _mm256_cmp_ps(ax0, _mm256_loadu_ps(max_x + b0), _CMP_LE_OQ)),
                      _mm256_and_ps(_mm256_cmp_ps(_mm256_loadu_ps(min_y + b0), ay1, _CMP_LE_OQ),
                                    _mm256_cmp_ps(ay0, _mm256_loadu_ps(max_y + b0), _CMP_LE_OQ)));
    unsigned m = static_cast<unsigned>(_mm256_movemask_ps(hit));
    if (b0 < first) m &= ~0u << (first - b0);
    adj[b0 >> 6] |= static_cast<uint64_t>(m) << (b0 & 63);
  }
}

bool HasAvx() {
  static const bool has = __builtin_cpu_supports("avx");
  return has;
}
#endif

bool InRange(const Footprint& f, const CirclingOptions& o) {
  return f.range_m > o.r_min_m && f.range_m < o.r_max_m;
}

}  // namespace

int CircleCloud::TotalSupport() const {
  int total = 0;
  for (const CircleHypothesis& c : circles) total += c.support;
  return total;
}

int NumSegments(double beam_width_rad, double delta_rad) {
  assert(delta_rad > 0.0);
  return static_cast<int>(std::floor(beam_width_rad / delta_rad + 1e-9)) + 1;
}

CircleCloud CirclingReference(const std::vector<Footprint>& fp, const CirclingOptions& o) {
  CircleCloud out;
  const int n = static_cast<int>(fp.size());
  for (int i = 0; i < n; ++i) {          // (a)
    if (!InRange(fp[i], o)) continue;    // (b)
    for (int j = i + 1; j < n; ++j) {    // (c)
      if (!InRange(fp[j], o)) continue;  // (d)
      const int segments = NumSegments(fp[i].beam_width_rad, o.delta_rad);
      for (int s = 0; s < segments; ++s) {  // (e)
        const double phi = fp[i].axis_rad - 0.5 * fp[i].beam_width_rad + s * o.delta_rad;
        const std::optional<HypotheticalCircle> q =
            FpaCircle(fp[i], fp[j], phi, o.min_baseline_m);  // (f)
        if (!q) continue;
        if (!(q->radius_m > o.p_min_m && q->radius_m < o.p_max_m)) continue;  // (g)
        CircleHypothesis c;
        c.center = q->center;
        c.radius_m = q->radius_m;
        c.first = i;
        c.second = j;
        c.segment = s;
        c.confirm_begin = static_cast<int>(out.confirmers.size());
        for (int k = j + 1; k < n; ++k) {  // (h)
          const Footprint& f3 = fp[k];
          if (!InRange(f3, o)) continue;
          if ((f3.origin - fp[i].origin).norm() < o.min_baseline_m) continue;
          if ((f3.origin - fp[j].origin).norm() < o.min_baseline_m) continue;
          const Vec2 w = q->center - f3.origin;
          const double dist = w.norm();
          if (!(std::abs(dist - q->radius_m - f3.range_m) < o.sigma_m)) continue;  // (i)
          if (!InsideBeam(f3, std::atan2(w.y(), w.x()), kBeamTolRad)) continue;
          out.confirmers.push_back(k);  // (j)
          ++c.support;
        }
        if (c.support > 0) out.circles.push_back(c);
      }
    }
  }
  return out;
}

CirclingFast::CirclingFast(const CirclingOptions& options) : options_(options) {
  assert(options_.p_min_m > 0.0 && options_.p_max_m > options_.p_min_m);
}

void CirclingFast::Prepare(const std::vector<Footprint>& fp) {
  const CirclingOptions& o = options_;
  prepared_.clear();
  dirs_.clear();
  // Rotations of the beam axis to the φ1 segments and to the sector edges,
  // recomputed only when the beam width changes (one sin/cos per footprint).
  double cached_beam = -1.0;
  std::vector<Vec2>& seg_rot = seg_rot_;
  seg_rot.clear();
  Vec2 edge_rot = Vec2::Zero();
  double cos_half = 1.0;
  const double inner_pad = o.p_min_m - o.sigma_m;
  const double outer_pad = o.p_max_m + o.sigma_m;
  for (int idx = 0; idx < static_cast<int>(fp.size()); ++idx) {
    const Footprint& f = fp[idx];
    if (!InRange(f, o)) continue;
    const double half = 0.5 * f.beam_width_rad;
    if (f.beam_width_rad != cached_beam) {
      cached_beam = f.beam_width_rad;
      seg_rot.clear();
      const int segments = NumSegments(f.beam_width_rad, o.delta_rad);
      for (int s = 0; s < segments; ++s) {
        const double off = -half + s * o.delta_rad;
        seg_rot.emplace_back(std::cos(off), std::sin(off));
      }
      const double edge = half + kAabbMarginRad;
      edge_rot = Vec2(std::cos(edge), std::sin(edge));
      cos_half = std::cos(half + kBeamTolRad);
    }
    Prepared p;
    p.origin = f.origin;
    p.range_m = f.range_m;
    p.axis = Vec2(std::cos(f.axis_rad), std::sin(f.axis_rad));
    p.cos_half = cos_half;
    p.cos_half2 = cos_half * cos_half;
    p.inv_2_pmin = 0.5 / (f.range_m + o.p_min_m);
    p.inv_2_pmax = 0.5 / (f.range_m + o.p_max_m);
    p.num_segments = static_cast<int>(seg_rot.size());
    p.dir_begin = static_cast<int>(dirs_.size());
    for (const Vec2& r : seg_rot) {
      dirs_.emplace_back(p.axis.x() * r.x() - p.axis.y() * r.y(),
                         p.axis.x() * r.y() + p.axis.y() * r.x());
    }
    // Bounding box of the region every circle centre involving this
    // footprint lies in: the annular sector o + ρ·dir(φ), ρ ∈ [z + p_min − σ,
    // z + p_max + σ], |φ − axis| ≤ β/2 (as first, second or third footprint).
    const double r_in = std::max(0.0, f.range_m + inner_pad);
    const double r_out = f.range_m + outer_pad;
    const Vec2 e1(p.axis.x() * edge_rot.x() - p.axis.y() * edge_rot.y(),
                  p.axis.x() * edge_rot.y() + p.axis.y() * edge_rot.x());
    const Vec2 e2(p.axis.x() * edge_rot.x() + p.axis.y() * edge_rot.y(),
                  -p.axis.x() * edge_rot.y() + p.axis.y() * edge_rot.x());
    Vec2 lo = (f.origin + r_in * e1).cwiseMin(f.origin + r_out * e1);
    Vec2 hi = (f.origin + r_in * e1).cwiseMax(f.origin + r_out * e1);
    for (const Vec2& q : {Vec2(f.origin + r_in * e2), Vec2(f.origin + r_out * e2)}) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    // Extreme points of the outer arc in the ±x, ±y directions it contains.
    const double cos_edge = edge_rot.x();
    if (p.axis.x() >= cos_edge) hi.x() = std::max(hi.x(), f.origin.x() + r_out);
    if (-p.axis.x() >= cos_edge) lo.x() = std::min(lo.x(), f.origin.x() - r_out);
    if (p.axis.y() >= cos_edge) hi.y() = std::max(hi.y(), f.origin.y() + r_out);
    if (-p.axis.y() >= cos_edge) lo.y() = std::min(lo.y(), f.origin.y() - r_out);
    p.box_min = lo - Vec2::Constant(kAabbMarginM);
    p.box_max = hi + Vec2::Constant(kAabbMarginM);
    p.index = idx;
    prepared_.push_back(p);
  }
  // Float SoA copies, padded to whole 64-bit words with boxes that overlap
  // nothing.
  const int np = static_cast<int>(prepared_.size());
  const size_t padded = static_cast<size_t>(std::max(64 * ((np + 63) / 64), 8));
  const float inf = std::numeric_limits<float>::infinity();
  for (std::vector<float>* v : {&box_min_x_, &box_min_y_}) v->assign(padded, inf);
  for (std::vector<float>* v : {&box_max_x_, &box_max_y_}) v->assign(padded, -inf);
  for (std::vector<float>* v : {&ox_, &oy_, &z_, &zz_}) v->assign(padded, 0.0f);
  const Vec2 ref = np > 0 ? prepared_[0].origin : Vec2::Zero();
  for (int a = 0; a < np; ++a) {
    const Prepared& p = prepared_[a];
    box_min_x_[a] = FloatDown(p.box_min.x() - ref.x());
    box_min_y_[a] = FloatDown(p.box_min.y() - ref.y());
    box_max_x_[a] = FloatUp(p.box_max.x() - ref.x());
    box_max_y_[a] = FloatUp(p.box_max.y() - ref.y());
    ox_[a] = static_cast<float>(p.origin.x() - ref.x());
    oy_[a] = static_cast<float>(p.origin.y() - ref.y());
    z_[a] = static_cast<float>(p.range_m);
    zz_[a] = static_cast<float>(p.range_m * p.range_m);
  }
  dir_x_.resize(dirs_.size());
  dir_y_.resize(dirs_.size());
  for (size_t d = 0; d < dirs_.size(); ++d) {
    dir_x_[d] = static_cast<float>(dirs_[d].x());
    dir_y_[d] = static_cast<float>(dirs_[d].y());
  }
}

void CirclingFast::FillRow(int a) {
  const int np = static_cast<int>(prepared_.size());
  uint64_t* adj = adjacency_.data() + static_cast<size_t>(a) * words_;
  uint64_t* cand = candidates_.data() + static_cast<size_t>(a) * words_;
#if defined(__SSE2__)
  // Four footprints b at a time: box overlap, then (where some box overlaps)
  // PairMayHaveCircle's tests in float, each widened by a margin far above
  // the float rounding (relative 1e-7 of values ≤ (2 r_max + 2 p_max)²), so
  // that a pair the exact tests accept is never dropped. ProcessPair repeats
  // the exact tests.
  const CirclingOptions& o = options_;
  const Prepared& pa = prepared_[a];
  const double span = 2.0 * (o.r_max_m + o.p_max_m) + 1.0;
  const double inv_max = 0.5 / (std::max(o.r_min_m, 0.0) + o.p_min_m);
  const float tol_t = static_cast<float>(1e-4 + 4e-6 * span * span * (1.0 + inv_max));
  const float tol_m = static_cast<float>(1e-4 + 4e-6 * span);
  const __m128 min_x = _mm_set1_ps(box_min_x_[a]), max_x = _mm_set1_ps(box_max_x_[a]);
  const __m128 min_y = _mm_set1_ps(box_min_y_[a]), max_y = _mm_set1_ps(box_max_y_[a]);
  const __m128 ox = _mm_set1_ps(ox_[a]), oy = _mm_set1_ps(oy_[a]);
  const __m128 zi = _mm_set1_ps(z_[a]), zzi = _mm_set1_ps(zz_[a]);
  const __m128 inv_pmin = _mm_set1_ps(static_cast<float>(pa.inv_2_pmin));
  const __m128 inv_pmax = _mm_set1_ps(static_cast<float>(pa.inv_2_pmax));
  const __m128 two_pmin = _mm_set1_ps(static_cast<float>(2.0 * o.p_min_m));
  const __m128 two_pmax = _mm_set1_ps(static_cast<float>(2.0 * o.p_max_m));
  const __m128 minb2 = _mm_set1_ps(static_cast<float>(std::max(0.0, o.min_baseline_m - tol_m) *
                                                      std::max(0.0, o.min_baseline_m - tol_m)));
  const __m128 reach0 = _mm_set1_ps(static_cast<float>(2.0 * o.p_max_m + tol_m));
  const __m128 tol_m4 = _mm_set1_ps(tol_m), tol_t4 = _mm_set1_ps(tol_t);
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  const __m128 zero = _mm_setzero_ps();
  // The first four segment directions in registers (fewer segments repeat
  // segment 0, which changes nothing in the OR below).
  __m128 ux[4], uy[4];
  for (int s = 0; s < 4; ++s) {
    const int d = pa.dir_begin + (s < pa.num_segments ? s : 0);
    const float nan = std::numeric_limits<float>::quiet_NaN();  // no segment: no pair
    ux[s] = _mm_set1_ps(pa.num_segments > 0 ? dir_x_[d] : nan);
    uy[s] = _mm_set1_ps(pa.num_segments > 0 ? dir_y_[d] : nan);
  }
#if defined(SALIENT_CIRCLING_AVX)
  if (HasAvx()) {
    BoxRowAvx(box_min_x_.data(), box_max_x_.data(), box_min_y_.data(), box_max_y_.data(),
              box_min_x_[a], box_max_x_[a], box_min_y_[a], box_max_y_[a], a + 1, words_, adj);
  } else
#endif
    for (int b0 = (a + 1) & ~3; b0 < np; b0 += 4) {
      const __m128 hit = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(&box_min_x_[b0]), max_x),
                                               _mm_cmple_ps(min_x, _mm_loadu_ps(&box_max_x_[b0]))),
                                    _mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(&box_min_y_[b0]), max_y),
                                               _mm_cmple_ps(min_y, _mm_loadu_ps(&box_max_y_[b0]))));
      int m = _mm_movemask_ps(hit);
      if (b0 <= a) m &= ~0u << (a + 1 - b0);
      adj[b0 >> 6] |= static_cast<uint64_t>(m) << (b0 & 63);
    }
  // Then the pre-test on the blocks of four with some overlap (nonzero
  // nibbles of the row).
  for (int word = (a + 1) >> 6; word < words_; ++word) {
    const uint64_t w = adj[word];
    uint64_t nz = (w | (w >> 1) | (w >> 2) | (w >> 3)) & 0x1111111111111111ull;
    while (nz != 0) {
      const int shift = __builtin_ctzll(nz);
      nz &= nz - 1;
      const int b0 = (word << 6) + shift;
      const int m = static_cast<int>((w >> shift) & 15);
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&ox_[b0]), ox);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(&oy_[b0]), oy);
      const __m128 zj = _mm_loadu_ps(&z_[b0]);
      const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
      const __m128 A = _mm_add_ps(_mm_sub_ps(zzi, _mm_loadu_ps(&zz_[b0])), d2);
      const __m128 B = _mm_sub_ps(zj, zi);
      const __m128 t_hi =
          _mm_add_ps(_mm_mul_ps(_mm_sub_ps(A, _mm_mul_ps(two_pmin, B)), inv_pmin), tol_t4);
      const __m128 t_lo =
          _mm_sub_ps(_mm_max_ps(_mm_sub_ps(zero, B),
                                _mm_mul_ps(_mm_sub_ps(A, _mm_mul_ps(two_pmax, B)), inv_pmax)),
                     tol_t4);
      __m128 any = zero;
      for (int s = 0; s < 4; ++s) {
        const __m128 t = _mm_add_ps(_mm_mul_ps(dx, ux[s]), _mm_mul_ps(dy, uy[s]));
        any = _mm_or_ps(any, _mm_and_ps(_mm_cmpgt_ps(t, t_lo), _mm_cmplt_ps(t, t_hi)));
      }
      for (int s = 4; s < pa.num_segments; ++s) {
        const __m128 t = _mm_add_ps(_mm_mul_ps(dx, _mm_set1_ps(dir_x_[pa.dir_begin + s])),
                                    _mm_mul_ps(dy, _mm_set1_ps(dir_y_[pa.dir_begin + s])));
        any = _mm_or_ps(any, _mm_and_ps(_mm_cmpgt_ps(t, t_lo), _mm_cmplt_ps(t, t_hi)));
      }
      // |z_i − z_j| ≤ d ≤ z_i + z_j + 2 p_max, d ≥ min_baseline.
      const __m128 dz = _mm_sub_ps(_mm_and_ps(B, abs_mask), tol_m4);
      const __m128 bad_dz =
          _mm_and_ps(_mm_cmpgt_ps(dz, zero), _mm_cmpgt_ps(_mm_mul_ps(dz, dz), d2));
      const __m128 reach = _mm_add_ps(_mm_add_ps(zi, zj), reach0);
      const __m128 ok = _mm_andnot_ps(
          _mm_or_ps(bad_dz,
                    _mm_or_ps(_mm_cmplt_ps(d2, minb2), _mm_cmpgt_ps(d2, _mm_mul_ps(reach, reach)))),
          any);
      cand[word] |= static_cast<uint64_t>(m & _mm_movemask_ps(ok)) << shift;
    }
  }
#else
  for (int b = a + 1; b < np; ++b) {
    const bool hit = !(box_min_x_[b] > box_max_x_[a]) & !(box_min_x_[a] > box_max_x_[b]) &
                     !(box_min_y_[b] > box_max_y_[a]) & !(box_min_y_[a] > box_max_y_[b]);
    if (!hit) continue;
    const uint64_t bit = uint64_t{1} << (b & 63);
    adj[b >> 6] |= bit;
    if (PairMayHaveCircle(a, b)) cand[b >> 6] |= bit;
  }
#endif
}

void CirclingFast::ProcessPair(int a, int b, CircleCloud* out) {
  const CirclingOptions& o = options_;
  const Prepared& pi = prepared_[a];
  const Prepared& pj = prepared_[b];
  const double zi = pi.range_m;
  const double zj = pj.range_m;
  const Vec2 delta = pj.origin - pi.origin;
  const double d2 = delta.squaredNorm();
  const double minb2 = o.min_baseline_m * o.min_baseline_m;
  if (d2 < minb2) return;
  // A centre at (z_i + R) from o_i and (z_j + R) from o_j needs
  // |z_i − z_j| ≤ d ≤ z_i + z_j + 2R (compared squared).
  const double dz = std::abs(zi - zj) - 1e-6;
  if (dz > 0.0 && dz * dz > d2) return;
  const double reach = zi + zj + 2.0 * o.p_max_m + 1e-6;
  if (d2 > reach * reach) return;
  // Eq. (3) is R = (A − 2 z_i t)/(2 (t + B)) with t = Δ·u = d cos φ1,
  // A = z_i² − z_j² + d², B = z_j − z_i. R > 0 needs t + B > 0 (otherwise
  // the numerator is ≥ d² − (z_i − z_j)² ≥ 0 and R < 0), and then
  // p_min < R < p_max ⇔ t_lo < t < t_hi (linear in t). This interval test on
  // the segments' t runs first (widened by 1e-9 m); the exact tests follow.
  const double A = zi * zi - zj * zj + d2;
  const double B = zj - zi;
  const double t_hi = (A - 2.0 * o.p_min_m * B) * pi.inv_2_pmin + 1e-9;
  const double t_lo = std::max(-B, (A - 2.0 * o.p_max_m * B) * pi.inv_2_pmax) - 1e-9;
  if (!(t_lo < t_hi)) return;
  const uint64_t* row_i = adjacency_.data() + static_cast<size_t>(a) * words_;
  const uint64_t* row_j = adjacency_.data() + static_cast<size_t>(b) * words_;
  // Segments by chunks of 64: first the interval test of every segment
  // into a mask (no branches), then the exact eq. (3) tests of the passing
  // segments in order.
  for (int s0 = 0; s0 < pi.num_segments; s0 += 64) {
    const int s1 = std::min(pi.num_segments, s0 + 64);
    uint64_t mask = 0;
    double ts[64];
    for (int s = s0; s < s1; ++s) {
      const double t = delta.dot(dirs_[pi.dir_begin + s]);
      ts[s - s0] = t;
      mask |= static_cast<uint64_t>((t > t_lo) & (t < t_hi)) << (s - s0);
    }
    while (mask != 0) {
      const int s = s0 + __builtin_ctzll(mask);
      mask &= mask - 1;
      const double t = ts[s - s0];
      const double den = 2.0 * (t + zj - zi);
      if (std::abs(den) < 2e-12) continue;
      const double num = zi * zi - zj * zj - 2.0 * zi * t + d2;
      const double radius = num / den;  // = (−num)/(−den) exactly
      if (!(radius > o.p_min_m && radius < o.p_max_m)) continue;
      const Vec2& u = dirs_[pi.dir_begin + s];
      const Vec2 center = pi.origin + (zi + radius) * u;
      const Vec2 w = center - pj.origin;  // eq. (5): φ2 inside beam j
      const double wa = w.dot(pj.axis);
      if (wa < 0.0 || wa * wa < w.squaredNorm() * pj.cos_half2) continue;
      // Third footprints k > j: the centre lies in the sector boxes of i, j
      // and k, so k overlaps both i and j (bit k of row_i & row_j). First the
      // squared form of (i), without branches, then the exact tests.
      int num_cand = 0;
      const int w0 = (b + 1) >> 6;
      for (int word = w0; word < words_; ++word) {
        uint64_t bits = row_i[word] & row_j[word];
        if (word == w0) bits &= ~uint64_t{0} << ((b + 1) & 63);
        while (bits != 0) {
          const int k = (word << 6) + __builtin_ctzll(bits);
          bits &= bits - 1;
          const Prepared& pk = prepared_[k];
          const Vec2 v = center - pk.origin;
          // (i): |D − R − z_k| < σ, on D² (D ≥ 0).
          const double dist2 = v.squaredNorm();
          const double lo = radius + pk.range_m - o.sigma_m;
          const double hi = radius + pk.range_m + o.sigma_m;
          third_[num_cand] = k;
          num_cand += (dist2 < hi * hi) & !((lo > 0.0) & !(dist2 > lo * lo));
        }
      }
      CircleHypothesis c;
      c.confirm_begin = static_cast<int>(out->confirmers.size());
      for (int q = 0; q < num_cand; ++q) {
        const Prepared& pk = prepared_[third_[q]];
        const Vec2 v = center - pk.origin;
        const double dist = std::sqrt(v.squaredNorm());
        if (!(std::abs(dist - radius - pk.range_m) < o.sigma_m)) continue;
        if (v.dot(pk.axis) < dist * pk.cos_half) continue;
        if ((pk.origin - pi.origin).squaredNorm() < minb2) continue;
        if ((pk.origin - pj.origin).squaredNorm() < minb2) continue;
        out->confirmers.push_back(pk.index);
        ++c.support;
      }
      if (c.support == 0) continue;
      c.center = center;
      c.radius_m = radius;
      c.first = pi.index;
      c.second = pj.index;
      c.segment = s;
      out->circles.push_back(c);
    }
  }
}

bool CirclingFast::PairMayHaveCircle(int a, int b) const {
  // The early tests of ProcessPair, branch-free: the same comparisons in the
  // same arithmetic, so a pair rejected here would return nothing there.
  const CirclingOptions& o = options_;
  const Prepared& pi = prepared_[a];
  const Prepared& pj = prepared_[b];
  const double zi = pi.range_m;
  const double zj = pj.range_m;
  const Vec2 delta = pj.origin - pi.origin;
  const double d2 = delta.squaredNorm();
  const double minb2 = o.min_baseline_m * o.min_baseline_m;
  const double dz = std::abs(zi - zj) - 1e-6;
  const double reach = zi + zj + 2.0 * o.p_max_m + 1e-6;
  const double A = zi * zi - zj * zj + d2;
  const double B = zj - zi;
  const double t_hi = (A - 2.0 * o.p_min_m * B) * pi.inv_2_pmin + 1e-9;
  const double t_lo = std::max(-B, (A - 2.0 * o.p_max_m * B) * pi.inv_2_pmax) - 1e-9;
  bool any = false;
  for (int s = 0; s < pi.num_segments; ++s) {
    const double t = delta.dot(dirs_[pi.dir_begin + s]);
    any |= (t > t_lo) & (t < t_hi);
  }
  return any & !(d2 < minb2) & !((dz > 0.0) & (dz * dz > d2)) & !(d2 > reach * reach);
}

CircleCloud CirclingFast::Run(const std::vector<Footprint>& fp) {
  Prepare(fp);
  const int np = static_cast<int>(prepared_.size());
  words_ = (np + 63) / 64;
  third_.resize(np);
  adjacency_.assign(static_cast<size_t>(np) * words_, 0);
  candidates_.assign(static_cast<size_t>(np) * words_, 0);
  // Two footprints can only share a circle centre where their boxes
  // overlap.
  for (int a = 0; a < np; ++a) FillRow(a);
  // Pairs (i < j) in input order, segments ascending: circles come out in
  // the reference order (first, second, segment) and confirmers ascending.
  CircleCloud out;
  out.circles.reserve(last_circles_);
  out.confirmers.reserve(last_confirmers_);
  for (int a = 0; a < np; ++a) {
    const uint64_t* row = candidates_.data() + static_cast<size_t>(a) * words_;
    for (int word = (a + 1) >> 6; word < words_; ++word) {
      uint64_t bits = row[word];
      while (bits != 0) {
        const int b = (word << 6) + __builtin_ctzll(bits);
        bits &= bits - 1;
        ProcessPair(a, b, &out);
      }
    }
  }
  last_circles_ = out.circles.size();
  last_confirmers_ = out.confirmers.size();
  return out;
}

}  // namespace salient
