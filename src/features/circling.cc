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
// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own
// _mm512_undefined_ps() (a self-initialised placeholder); not our code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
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
// FilterEq5's float form of eq. (5) tests the centre against beam j
// widened by this angle (far more than the float rounding of the normals).
constexpr double kBeamPretestRad = 1e-3;

// Float conversions moved outwards by far more than the conversion's
// rounding (≤ 2^-24 |x|): the float boxes contain the double ones.
// Floats per footprint in CirclingFast's pair_f_.
constexpr int kPairFloats = 12;
// Doubles per footprint in CirclingFast's pair_d_.
constexpr int kPairDoubles = 16;

float FloatDown(double x) { return static_cast<float>(x - (1e-6 + 1e-6 * std::abs(x))); }
float FloatUp(double x) { return static_cast<float>(x + (1e-6 + 1e-6 * std::abs(x))); }

#if defined(SALIENT_CIRCLING_AVX)
// Sets words first/64 … words − 1 of `adj`, bit b set for first ≤ b < n when
// the box [x0, x1] × [y0, y1] overlaps box b of the SoA arrays (padded to
// whole words). Same comparisons as the SSE pass, eight boxes at a time.
__attribute__((target("avx"))) void BoxRowAvx(const float* min_x, const float* max_x,
                                              const float* min_y, const float* max_y, float x0,
                                              float x1, float y0, float y1, int first, int n,
                                              int words, uint64_t* adj) {
  const __m256 ax0 = _mm256_set1_ps(x0), ax1 = _mm256_set1_ps(x1);
  const __m256 ay0 = _mm256_set1_ps(y0), ay1 = _mm256_set1_ps(y1);
  // Each 64-bit word is assembled in a register and stored once (an |= to
  // memory per block would chain every block through store forwarding).
  for (int word = first >> 6; word < words; ++word) {
    uint64_t bits = 0;
    // Blocks of eight from the one holding `first` (earlier ones: b < first)
    // to the one holding footprint n − 1 (later ones are padding).
    const int end = std::min((word + 1) << 6, n);
    for (int b0 = std::max(word << 6, first & ~7); b0 < end; b0 += 8) {
      const __m256 hit =
          _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(_mm256_loadu_ps(min_x + b0), ax1, _CMP_LE_OQ),
                                      _mm256_cmp_ps(ax0, _mm256_loadu_ps(max_x + b0), _CMP_LE_OQ)),
                        _mm256_and_ps(_mm256_cmp_ps(_mm256_loadu_ps(min_y + b0), ay1, _CMP_LE_OQ),
                                      _mm256_cmp_ps(ay0, _mm256_loadu_ps(max_y + b0), _CMP_LE_OQ)));
      bits |= static_cast<uint64_t>(static_cast<unsigned>(_mm256_movemask_ps(hit))) << (b0 & 63);
    }
    if (word == first >> 6) bits &= ~uint64_t{0} << (first & 63);
    adj[word] = bits;
  }
}

// The row-invariant float constants of PairStage1's tests (the values its
// SSE loop computes).
struct Stage1Row {
  float two_pmin, two_pmax;        // 2 p_min, 2 p_max
  float minb2, reach0, tol_m;      // distance bounds
  float tol_abs, tol_rel, tol_d2;  // window tolerance
};

// Returns them (coord_tol: CirclingFast::coord_tol_).
Stage1Row MakeStage1Row(const CirclingOptions& o, double coord_tol) {
  const double span = 2.0 * (o.r_max_m + o.p_max_m) + 1.0;
  const double inv_max = 0.5 / (std::max(o.r_min_m, 0.0) + o.p_min_m);
  const float tol_m = static_cast<float>(1e-4 + 4e-6 * span);
  Stage1Row r;
  r.two_pmin = static_cast<float>(2.0 * o.p_min_m);
  r.two_pmax = static_cast<float>(2.0 * o.p_max_m);
  r.minb2 = static_cast<float>(std::max(0.0, o.min_baseline_m - tol_m) *
                               std::max(0.0, o.min_baseline_m - tol_m));
  r.reach0 = static_cast<float>(2.0 * o.p_max_m + tol_m);
  r.tol_m = tol_m;
  r.tol_rel = 4e-6f * static_cast<float>(1.0 + inv_max);
  r.tol_abs = static_cast<float>((4e-6 + 4.0 * coord_tol) * (1.0 + inv_max) + 1e-6);
  r.tol_d2 = static_cast<float>(2.0 * coord_tol * (1.0 + inv_max));
  return r;
}

// Stage 1 of PairStage1 (see there) for all rows (footprints a < np, row
// a's overlapping b being overlap[overlap_begin[a], overlap_begin[a + 1])),
// eight footprints at a time, for beams of at most four segments
// (directions from dir4, NaN padding passes nothing): the same float
// operations as the SSE loop lane by lane, so the same pairs pass. Writes
// the passing pairs ordered by (a, b), positions in overlap (pairs) and a
// (rows); returns their count.
__attribute__((target("avx"))) int Stage1Avx(const Stage1Row& r, const float* pair_f, int floats,
                                             const float* dir4, const int* overlap,
                                             const int* overlap_begin, int np, int* pairs,
                                             int* rows) {
  const __m256 two_pmin = _mm256_set1_ps(r.two_pmin), two_pmax = _mm256_set1_ps(r.two_pmax);
  const __m256 minb2 = _mm256_set1_ps(r.minb2), reach0 = _mm256_set1_ps(r.reach0);
  const __m256 tol_m = _mm256_set1_ps(r.tol_m), tol_abs = _mm256_set1_ps(r.tol_abs);
  const __m256 tol_rel = _mm256_set1_ps(r.tol_rel), tol_d2 = _mm256_set1_ps(r.tol_d2);
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 zero = _mm256_setzero_ps();
  int num_pairs = 0;
  for (int a = 0; a < np; ++a) {
    const int first_pos = overlap_begin[a];
    const int num_overlap = overlap_begin[a + 1] - first_pos;
    const int* row_list = overlap + first_pos;
    const float* fa = pair_f + static_cast<size_t>(floats) * a;
    const float* ux = dir4 + 8 * static_cast<size_t>(a);
    const float* uy = ux + 4;
    const __m256 ox = _mm256_set1_ps(fa[0]), oy = _mm256_set1_ps(fa[1]);
    const __m256 zi = _mm256_set1_ps(fa[2]), zzi = _mm256_set1_ps(fa[3]);
    const __m256 inv_pmin = _mm256_set1_ps(fa[8]), inv_pmax = _mm256_set1_ps(fa[9]);
    for (int q0 = 0; q0 < num_overlap; q0 += 8) {
      // Rows (x, y, z, z²) of lanes l and l + 4 in the two halves, transposed.
      __m256 r0 =
          _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(pair_f + floats * row_list[q0])),
                               _mm_loadu_ps(pair_f + floats * row_list[q0 + 4]), 1);
      __m256 r1 = _mm256_insertf128_ps(
          _mm256_castps128_ps256(_mm_loadu_ps(pair_f + floats * row_list[q0 + 1])),
          _mm_loadu_ps(pair_f + floats * row_list[q0 + 5]), 1);
      __m256 r2 = _mm256_insertf128_ps(
          _mm256_castps128_ps256(_mm_loadu_ps(pair_f + floats * row_list[q0 + 2])),
          _mm_loadu_ps(pair_f + floats * row_list[q0 + 6]), 1);
      __m256 r3 = _mm256_insertf128_ps(
          _mm256_castps128_ps256(_mm_loadu_ps(pair_f + floats * row_list[q0 + 3])),
          _mm_loadu_ps(pair_f + floats * row_list[q0 + 7]), 1);
      const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
      const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
      const __m256 bx = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
      const __m256 by = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
      const __m256 zj = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
      const __m256 zzj = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
      const __m256 dx = _mm256_sub_ps(bx, ox);
      const __m256 dy = _mm256_sub_ps(by, oy);
      const __m256 d2 = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy));
      const __m256 A = _mm256_add_ps(_mm256_sub_ps(zzi, zzj), d2);
      const __m256 B = _mm256_sub_ps(zj, zi);
      const __m256 tol_t = _mm256_add_ps(
          _mm256_add_ps(tol_abs,
                        _mm256_mul_ps(tol_rel, _mm256_add_ps(_mm256_add_ps(zzi, zzj), d2))),
          _mm256_mul_ps(tol_d2, d2));
      const __m256 t_hi = _mm256_add_ps(
          _mm256_mul_ps(_mm256_sub_ps(A, _mm256_mul_ps(two_pmin, B)), inv_pmin), tol_t);
      const __m256 t_lo = _mm256_sub_ps(
          _mm256_max_ps(_mm256_sub_ps(zero, B),
                        _mm256_mul_ps(_mm256_sub_ps(A, _mm256_mul_ps(two_pmax, B)), inv_pmax)),
          tol_t);
      __m256 any = zero;
      for (int s = 0; s < 4; ++s) {
        const __m256 t = _mm256_add_ps(_mm256_mul_ps(dx, _mm256_set1_ps(ux[s])),
                                       _mm256_mul_ps(dy, _mm256_set1_ps(uy[s])));
        any = _mm256_or_ps(any, _mm256_and_ps(_mm256_cmp_ps(t, t_lo, _CMP_GT_OQ),
                                              _mm256_cmp_ps(t, t_hi, _CMP_LT_OQ)));
      }
      const __m256 dz = _mm256_sub_ps(_mm256_and_ps(B, abs_mask), tol_m);
      const __m256 bad_dz = _mm256_and_ps(_mm256_cmp_ps(dz, zero, _CMP_GT_OQ),
                                          _mm256_cmp_ps(_mm256_mul_ps(dz, dz), d2, _CMP_GT_OQ));
      const __m256 reach = _mm256_add_ps(_mm256_add_ps(zi, zj), reach0);
      const __m256 ok = _mm256_andnot_ps(
          _mm256_or_ps(bad_dz,
                       _mm256_or_ps(_mm256_cmp_ps(d2, minb2, _CMP_LT_OQ),
                                    _mm256_cmp_ps(d2, _mm256_mul_ps(reach, reach), _CMP_GT_OQ))),
          any);
      const int valid = num_overlap - q0 >= 8 ? 255 : (1 << (num_overlap - q0)) - 1;
      const int m = _mm256_movemask_ps(ok) & valid;
      for (int l = 0; l < 8; ++l) {
        pairs[num_pairs] = first_pos + q0 + l;
        rows[num_pairs] = a;
        num_pairs += (m >> l) & 1;
      }
    }
  }
  return num_pairs;
}

bool HasAvx() {
  static const bool has = __builtin_cpu_supports("avx");
  return has;
}

// BoxRowAvx sixteen boxes at a time, which also appends the overlapping b
// (ascending) to list[n…] with compress-stores; returns the new count.
// `list` needs room for n + (footprints after a) + 16.
__attribute__((target("avx512f,popcnt"))) int BoxRowAvx512(const float* min_x, const float* max_x,
                                                           const float* min_y, const float* max_y,
                                                           float x0, float x1, float y0, float y1,
                                                           int first, int n_boxes, int words,
                                                           uint64_t* adj, int* list, int n) {
  const __m512 ax0 = _mm512_set1_ps(x0), ax1 = _mm512_set1_ps(x1);
  const __m512 ay0 = _mm512_set1_ps(y0), ay1 = _mm512_set1_ps(y1);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int word = first >> 6; word < words; ++word) {
    uint64_t bits = 0;
    const int end = std::min((word + 1) << 6, n_boxes);
    for (int b0 = std::max(word << 6, first & ~15); b0 < end; b0 += 16) {
      __mmask16 m = _mm512_cmp_ps_mask(_mm512_loadu_ps(min_x + b0), ax1, _CMP_LE_OQ);
      m = _mm512_mask_cmp_ps_mask(m, ax0, _mm512_loadu_ps(max_x + b0), _CMP_LE_OQ);
      m = _mm512_mask_cmp_ps_mask(m, _mm512_loadu_ps(min_y + b0), ay1, _CMP_LE_OQ);
      m = _mm512_mask_cmp_ps_mask(m, ay0, _mm512_loadu_ps(max_y + b0), _CMP_LE_OQ);
      if (b0 < first) m &= static_cast<__mmask16>(0xffffu << (first - b0));
      bits |= static_cast<uint64_t>(m) << (b0 & 63);
      _mm512_mask_compressstoreu_epi32(list + n, m, _mm512_add_epi32(_mm512_set1_epi32(b0), lanes));
      n += __builtin_popcount(m);
    }
    adj[word] = bits;
  }
  return n;
}

// Records (x, y, z, z²) of footprints index[0], index[4], index[8],
// index[12] in the four 128-bit lanes.
__attribute__((target("avx512f"))) inline __m512 Rows4(const float* pair_f, int floats,
                                                       const int* index) {
  __m512 v = _mm512_castps128_ps512(_mm_loadu_ps(pair_f + floats * index[0]));
  v = _mm512_insertf32x4(v, _mm_loadu_ps(pair_f + floats * index[4]), 1);
  v = _mm512_insertf32x4(v, _mm_loadu_ps(pair_f + floats * index[8]), 2);
  return _mm512_insertf32x4(v, _mm_loadu_ps(pair_f + floats * index[12]), 3);
}

// Stage1Avx for all rows (footprints a < np, row a's overlapping b being
// overlap[overlap_begin[a], overlap_begin[a + 1])), sixteen pairs at a
// time, for beams of at most four segments (directions from dir4, NaN
// padding passes nothing): the same float operations lane by lane (this
// file is built with -ffp-contract=off), so the same pairs pass. Writes the
// passing pairs ordered by (a, b): positions in overlap (pairs), a (rows), b
// (cols) and the segments whose window test passed (segs, bit s); returns
// their count. The outputs need room for 16 entries past the count.
__attribute__((target("avx512f,popcnt"))) int Stage1Avx512(
    const Stage1Row& r, const float* pair_f, int floats, const float* dir4, const int* overlap,
    const int* overlap_begin, int np, int* pairs, int* rows, int* cols, int* segs) {
  const __m512 two_pmin = _mm512_set1_ps(r.two_pmin), two_pmax = _mm512_set1_ps(r.two_pmax);
  const __m512 minb2 = _mm512_set1_ps(r.minb2), reach0 = _mm512_set1_ps(r.reach0);
  const __m512 tol_m = _mm512_set1_ps(r.tol_m), tol_abs = _mm512_set1_ps(r.tol_abs);
  const __m512 tol_rel = _mm512_set1_ps(r.tol_rel), tol_d2 = _mm512_set1_ps(r.tol_d2);
  const __m512 zero = _mm512_setzero_ps();
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int num_pairs = 0;
  for (int a = 0; a < np; ++a) {
    const int first_pos = overlap_begin[a];
    const int num_overlap = overlap_begin[a + 1] - first_pos;
    if (num_overlap == 0) continue;
    const float* fa = pair_f + static_cast<size_t>(floats) * a;
    const float* ux = dir4 + 8 * static_cast<size_t>(a);
    const float* uy = ux + 4;
    const __m512 ox = _mm512_set1_ps(fa[0]), oy = _mm512_set1_ps(fa[1]);
    const __m512 zi = _mm512_set1_ps(fa[2]), zzi = _mm512_set1_ps(fa[3]);
    const __m512 inv_pmin = _mm512_set1_ps(fa[8]), inv_pmax = _mm512_set1_ps(fa[9]);
    const __m512i row = _mm512_set1_epi32(a);
    const int* row_list = overlap + first_pos;
    for (int q0 = 0; q0 < num_overlap; q0 += 16) {
      // Past the row's end: masked off (the entries there are valid indices;
      // `overlap` is readable 15 entries past the end).
      const __mmask16 valid =
          num_overlap - q0 >= 16 ? 0xffff : static_cast<__mmask16>((1u << (num_overlap - q0)) - 1);
      const __m512 r0 = Rows4(pair_f, floats, row_list + q0);
      const __m512 r1 = Rows4(pair_f, floats, row_list + q0 + 1);
      const __m512 r2 = Rows4(pair_f, floats, row_list + q0 + 2);
      const __m512 r3 = Rows4(pair_f, floats, row_list + q0 + 3);
      const __m512 t0 = _mm512_unpacklo_ps(r0, r1), t1 = _mm512_unpackhi_ps(r0, r1);
      const __m512 t2 = _mm512_unpacklo_ps(r2, r3), t3 = _mm512_unpackhi_ps(r2, r3);
      const __m512 bx = _mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
      const __m512 by = _mm512_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
      const __m512 zj = _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
      const __m512 zzj = _mm512_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
      const __m512 dx = _mm512_sub_ps(bx, ox);
      const __m512 dy = _mm512_sub_ps(by, oy);
      const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
      const __m512 A = _mm512_add_ps(_mm512_sub_ps(zzi, zzj), d2);
      const __m512 B = _mm512_sub_ps(zj, zi);
      const __m512 tol_t = _mm512_add_ps(
          _mm512_add_ps(tol_abs,
                        _mm512_mul_ps(tol_rel, _mm512_add_ps(_mm512_add_ps(zzi, zzj), d2))),
          _mm512_mul_ps(tol_d2, d2));
      const __m512 t_hi = _mm512_add_ps(
          _mm512_mul_ps(_mm512_sub_ps(A, _mm512_mul_ps(two_pmin, B)), inv_pmin), tol_t);
      const __m512 t_lo = _mm512_sub_ps(
          _mm512_max_ps(_mm512_sub_ps(zero, B),
                        _mm512_mul_ps(_mm512_sub_ps(A, _mm512_mul_ps(two_pmax, B)), inv_pmax)),
          tol_t);
      __mmask16 any = 0;
      __m512i seg = _mm512_setzero_si512();  // bit s: segment s < 4 may pass
      for (int s = 0; s < 4; ++s) {
        const __m512 t = _mm512_add_ps(_mm512_mul_ps(dx, _mm512_set1_ps(ux[s])),
                                       _mm512_mul_ps(dy, _mm512_set1_ps(uy[s])));
        const __mmask16 pass =
            _mm512_cmp_ps_mask(t, t_lo, _CMP_GT_OQ) & _mm512_cmp_ps_mask(t, t_hi, _CMP_LT_OQ);
        any |= pass;
        seg = _mm512_mask_or_epi32(seg, pass, seg, _mm512_set1_epi32(1 << s));
      }
      // |B| − tol_m as max(B, −B) − tol_m (the same value).
      const __m512 dz = _mm512_sub_ps(_mm512_max_ps(B, _mm512_sub_ps(zero, B)), tol_m);
      const __mmask16 bad_dz = _mm512_cmp_ps_mask(dz, zero, _CMP_GT_OQ) &
                               _mm512_cmp_ps_mask(_mm512_mul_ps(dz, dz), d2, _CMP_GT_OQ);
      const __m512 reach = _mm512_add_ps(_mm512_add_ps(zi, zj), reach0);
      const __mmask16 bad_d = _mm512_cmp_ps_mask(d2, minb2, _CMP_LT_OQ) |
                              _mm512_cmp_ps_mask(d2, _mm512_mul_ps(reach, reach), _CMP_GT_OQ);
      const __mmask16 ok = any & static_cast<__mmask16>(~(bad_dz | bad_d)) & valid;
      _mm512_mask_compressstoreu_epi32(pairs + num_pairs, ok,
                                       _mm512_add_epi32(_mm512_set1_epi32(first_pos + q0), lanes));
      _mm512_mask_compressstoreu_epi32(cols + num_pairs, ok, _mm512_loadu_si512(row_list + q0));
      _mm512_mask_compressstoreu_epi32(segs + num_pairs, ok, seg);
      _mm512_storeu_si512(rows + num_pairs, row);
      num_pairs += __builtin_popcount(ok);
    }
  }
  return num_pairs;
}

// The constants of ExactPairsAvx (ProcessPair's).
struct ExactConstants {
  double minb2, p_min, p_max;
};

// ProcessPair's exact tests (eq. (3), (g), eq. (5)) for the candidate pairs
// q < n, the four segments of a pair in the four lanes: the same double
// operations lane by lane as ProcessPair (no contraction, IEEE division),
// so the same circles with the same bits pass. Footprints are pair_d_
// records (NaN directions for missing segments pass nothing). Stores every
// lane's radius and centre at 4q + s of radius, cx, cy, appends the passing
// 4q + s to ids (ascending) and returns their count. ids needs room for
// 4n + 4.
__attribute__((target("avx"))) int ExactPairsAvx(const double* rec, const int* cand_row,
                                                 const int* cand_pos, const int* overlap, int n,
                                                 const ExactConstants& k, double* radius,
                                                 double* cx, double* cy, int* ids) {
  const __m256d minb2 = _mm256_set1_pd(k.minb2);
  const __m256d p_min = _mm256_set1_pd(k.p_min), p_max = _mm256_set1_pd(k.p_max);
  const __m256d two_pmin = _mm256_set1_pd(2.0 * k.p_min), two_pmax = _mm256_set1_pd(2.0 * k.p_max);
  const __m256d two = _mm256_set1_pd(2.0), eps = _mm256_set1_pd(1e-9);
  const __m256d min_den = _mm256_set1_pd(2e-12), zero = _mm256_setzero_pd();
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  int num_ids = 0;
  for (int q = 0; q < n; ++q) {
    const double* ri = rec + kPairDoubles * cand_row[q];
    const double* rj = rec + kPairDoubles * overlap[cand_pos[q]];
    const __m256d xi = _mm256_broadcast_sd(ri), yi = _mm256_broadcast_sd(ri + 1);
    const __m256d zi = _mm256_broadcast_sd(ri + 2);
    const __m256d zj = _mm256_broadcast_sd(rj + 2);
    const __m256d xj = _mm256_broadcast_sd(rj), yj = _mm256_broadcast_sd(rj + 1);
    const __m256d dx = _mm256_sub_pd(xj, xi), dy = _mm256_sub_pd(yj, yi);
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    // A = z_i² − z_j² + d², B = z_j − z_i; t_hi, t_lo as in ProcessPair
    // (max(−B, x) keeps −B on ties, as std::max does).
    const __m256d zz = _mm256_sub_pd(_mm256_mul_pd(zi, zi), _mm256_mul_pd(zj, zj));
    const __m256d A = _mm256_add_pd(zz, d2);
    const __m256d B = _mm256_sub_pd(zj, zi);
    const __m256d t_hi = _mm256_add_pd(
        _mm256_mul_pd(_mm256_sub_pd(A, _mm256_mul_pd(two_pmin, B)), _mm256_broadcast_sd(ri + 3)),
        eps);
    const __m256d t_lo =
        _mm256_sub_pd(_mm256_max_pd(_mm256_mul_pd(_mm256_sub_pd(A, _mm256_mul_pd(two_pmax, B)),
                                                  _mm256_broadcast_sd(ri + 4)),
                                    _mm256_xor_pd(B, sign)),
                      eps);
    const __m256d ux = _mm256_loadu_pd(ri + 8), uy = _mm256_loadu_pd(ri + 12);
    const __m256d t = _mm256_add_pd(_mm256_mul_pd(dx, ux), _mm256_mul_pd(dy, uy));
    const __m256d den = _mm256_mul_pd(two, _mm256_sub_pd(_mm256_add_pd(t, zj), zi));
    const __m256d num =
        _mm256_add_pd(_mm256_sub_pd(zz, _mm256_mul_pd(_mm256_mul_pd(two, zi), t)), d2);
    const __m256d r = _mm256_div_pd(num, den);
    const __m256d c_x = _mm256_add_pd(xi, _mm256_mul_pd(_mm256_add_pd(zi, r), ux));
    const __m256d c_y = _mm256_add_pd(yi, _mm256_mul_pd(_mm256_add_pd(zi, r), uy));
    const __m256d wx = _mm256_sub_pd(c_x, xj), wy = _mm256_sub_pd(c_y, yj);
    const __m256d wa = _mm256_add_pd(_mm256_mul_pd(wx, _mm256_broadcast_sd(rj + 5)),
                                     _mm256_mul_pd(wy, _mm256_broadcast_sd(rj + 6)));
    const __m256d w2 = _mm256_add_pd(_mm256_mul_pd(wx, wx), _mm256_mul_pd(wy, wy));
    // Rejections of ProcessPair, in any order (each lane is all of them):
    // d² < minb², t outside (t_lo, t_hi), |den| < 2e-12, R outside (p_min,
    // p_max), wa < 0, wa² < |w|² cos²(β/2 + tol).
    __m256d ok = _mm256_and_pd(
        _mm256_cmp_pd(d2, minb2, _CMP_NLT_UQ),
        _mm256_and_pd(_mm256_cmp_pd(t, t_lo, _CMP_GT_OQ), _mm256_cmp_pd(t, t_hi, _CMP_LT_OQ)));
    ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_and_pd(den, abs_mask), min_den, _CMP_NLT_UQ));
    ok = _mm256_and_pd(ok, _mm256_and_pd(_mm256_cmp_pd(r, p_min, _CMP_GT_OQ),
                                         _mm256_cmp_pd(r, p_max, _CMP_LT_OQ)));
    ok = _mm256_and_pd(ok, _mm256_cmp_pd(wa, zero, _CMP_NLT_UQ));
    ok = _mm256_and_pd(
        ok, _mm256_cmp_pd(_mm256_mul_pd(wa, wa), _mm256_mul_pd(w2, _mm256_broadcast_sd(rj + 7)),
                          _CMP_NLT_UQ));
    _mm256_storeu_pd(radius + 4 * q, r);
    _mm256_storeu_pd(cx + 4 * q, c_x);
    _mm256_storeu_pd(cy + 4 * q, c_y);
    const int m = _mm256_movemask_pd(ok);
    for (int l = 0; l < 4; ++l) {
      ids[num_ids] = 4 * q + l;
      num_ids += (m >> l) & 1;
    }
  }
  return num_ids;
}

// Arithmetic of ExactLanesAvx512 that the compiler may not contract into
// FMA (the opaque rounding-mode forms; a guard besides the file's
// -ffp-contract=off), so that each lane computes exactly the IEEE operations
// of ProcessPair.
__attribute__((target("avx512f"))) inline __m512d Mul(__m512d a, __m512d b) {
  return _mm512_mul_round_pd(a, b, _MM_FROUND_CUR_DIRECTION);
}
__attribute__((target("avx512f"))) inline __m512d Add(__m512d a, __m512d b) {
  return _mm512_add_round_pd(a, b, _MM_FROUND_CUR_DIRECTION);
}
__attribute__((target("avx512f"))) inline __m512d Sub(__m512d a, __m512d b) {
  return _mm512_sub_round_pd(a, b, _MM_FROUND_CUR_DIRECTION);
}

// ExactPairsAvx on (pair, segment) lanes, eight at a time: for candidate
// pair q (footprints cand_row[q], cand_col[q]), the segments s whose bit is
// set in segs[q] (a superset of those that pass: PairStage1's conservative
// window test per segment), lane 4q + s. The same double operations lane by
// lane as ProcessPair. Compress-stores the passing lanes' 4q + s (ids),
// radius and centre in order; returns their count. `lanes` is scratch of
// 4n + 16 entries, the outputs need room for 4n + 8.
__attribute__((target("avx512f,popcnt"))) int ExactLanesAvx512(
    const double* rec, const int* cand_row, const int* cand_col, const int* segs, int n,
    const ExactConstants& k, int* lanes, double* radius, double* cx, double* cy, int* ids) {
  if (n == 0) return 0;
  // Lanes 4q + s of the set bits, ascending: for each q the offsets of its
  // bits (table row segs[q]), four stored, popcount kept.
  alignas(16) static const int kOffsets[16][4] = {
      {0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0},
      {1, 2, 0, 0}, {0, 1, 2, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
      {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};
  int num_lanes = 0;
  for (int q = 0; q < n; ++q) {
    const int m = segs[q] & 15;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(lanes + num_lanes),
                     _mm_add_epi32(_mm_set1_epi32(4 * q),
                                   _mm_load_si128(reinterpret_cast<const __m128i*>(kOffsets[m]))));
    num_lanes += __builtin_popcount(m);
  }
  for (int l = 0; l < 8; ++l) lanes[num_lanes + l] = lanes[0];  // valid, masked off
  const __m512d minb2 = _mm512_set1_pd(k.minb2);
  const __m512d p_min = _mm512_set1_pd(k.p_min), p_max = _mm512_set1_pd(k.p_max);
  const __m512d two_pmin = _mm512_set1_pd(2.0 * k.p_min), two_pmax = _mm512_set1_pd(2.0 * k.p_max);
  const __m512d two = _mm512_set1_pd(2.0), eps = _mm512_set1_pd(1e-9);
  const __m512d min_den = _mm512_set1_pd(2e-12), zero = _mm512_setzero_pd();
  const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
  int num_ids = 0;
  for (int l0 = 0; l0 < num_lanes; l0 += 8) {
    const __mmask8 valid = num_lanes - l0 >= 8
                               ? static_cast<__mmask8>(0xff)
                               : static_cast<__mmask8>((1u << (num_lanes - l0)) - 1);
    const __m256i id = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lanes + l0));
    const __m256i q = _mm256_srli_epi32(id, 2);
    const __m256i s = _mm256_and_si256(id, _mm256_set1_epi32(3));
    const __m256i ra = _mm256_slli_epi32(_mm256_i32gather_epi32(cand_row, q, 4), 4);
    const __m256i rb = _mm256_slli_epi32(_mm256_i32gather_epi32(cand_col, q, 4), 4);
    const __m512d xi = _mm512_i32gather_pd(ra, rec, 8), yi = _mm512_i32gather_pd(ra, rec + 1, 8);
    const __m512d zi = _mm512_i32gather_pd(ra, rec + 2, 8);
    const __m512d xj = _mm512_i32gather_pd(rb, rec, 8), yj = _mm512_i32gather_pd(rb, rec + 1, 8);
    const __m512d zj = _mm512_i32gather_pd(rb, rec + 2, 8);
    const __m512d dx = Sub(xj, xi), dy = Sub(yj, yi);
    const __m512d d2 = Add(Mul(dx, dx), Mul(dy, dy));
    const __m512d zz = Sub(Mul(zi, zi), Mul(zj, zj));
    const __m512d A = Add(zz, d2);
    const __m512d B = Sub(zj, zi);
    const __m512d t_hi =
        Add(Mul(Sub(A, Mul(two_pmin, B)), _mm512_i32gather_pd(ra, rec + 3, 8)), eps);
    const __m512d neg_b = _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(B), sign));
    const __m512d t_lo = Sub(
        _mm512_max_pd(Mul(Sub(A, Mul(two_pmax, B)), _mm512_i32gather_pd(ra, rec + 4, 8)), neg_b),
        eps);
    const __m256i rs = _mm256_add_epi32(ra, s);
    const __m512d ux = _mm512_i32gather_pd(rs, rec + 8, 8);
    const __m512d uy = _mm512_i32gather_pd(rs, rec + 12, 8);
    const __m512d t = Add(Mul(dx, ux), Mul(dy, uy));
    const __m512d den = Mul(two, Sub(Add(t, zj), zi));
    const __m512d num = Add(Sub(zz, Mul(Mul(two, zi), t)), d2);
    const __m512d r = _mm512_div_round_pd(num, den, _MM_FROUND_CUR_DIRECTION);
    const __m512d reach = Add(zi, r);
    const __m512d c_x = Add(xi, Mul(reach, ux));
    const __m512d c_y = Add(yi, Mul(reach, uy));
    const __m512d wx = Sub(c_x, xj), wy = Sub(c_y, yj);
    const __m512d wa = Add(Mul(wx, _mm512_i32gather_pd(rb, rec + 5, 8)),
                           Mul(wy, _mm512_i32gather_pd(rb, rec + 6, 8)));
    const __m512d w2 = Add(Mul(wx, wx), Mul(wy, wy));
    // ProcessPair's rejections (as in ExactPairsAvx).
    __mmask8 ok = _mm512_mask_cmp_pd_mask(valid, d2, minb2, _CMP_NLT_UQ);
    ok = _mm512_mask_cmp_pd_mask(ok, t, t_lo, _CMP_GT_OQ);
    ok = _mm512_mask_cmp_pd_mask(ok, t, t_hi, _CMP_LT_OQ);
    ok = _mm512_mask_cmp_pd_mask(ok, _mm512_abs_pd(den), min_den, _CMP_NLT_UQ);
    ok = _mm512_mask_cmp_pd_mask(ok, r, p_min, _CMP_GT_OQ);
    ok = _mm512_mask_cmp_pd_mask(ok, r, p_max, _CMP_LT_OQ);
    ok = _mm512_mask_cmp_pd_mask(ok, wa, zero, _CMP_NLT_UQ);
    ok = _mm512_mask_cmp_pd_mask(ok, Mul(wa, wa), Mul(w2, _mm512_i32gather_pd(rb, rec + 7, 8)),
                                 _CMP_NLT_UQ);
    _mm512_mask_compressstoreu_pd(radius + num_ids, ok, r);
    _mm512_mask_compressstoreu_pd(cx + num_ids, ok, c_x);
    _mm512_mask_compressstoreu_pd(cy + num_ids, ok, c_y);
    _mm512_mask_compressstoreu_epi32(ids + num_ids, ok, _mm512_castsi256_si512(id));
    num_ids += __builtin_popcount(ok);
  }
  return num_ids;
}

bool HasAvx512() {
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt");
  return has;
}
#endif

// Writes base + the positions of the set bits of `bits`, ascending, to
// out[n], out[n + 1], … and returns the new count. Four bits per round with
// no branch per bit (the rounds' count is the only data-dependent branch):
// up to three entries past the new count are written (garbage, not
// counted), so `out` needs room for four more than the result.
int AppendBits(uint64_t bits, int base, int* out, int n) {
  do {
    for (int r = 0; r < 4; ++r) {
      out[n] = base + __builtin_ctzll(bits | (uint64_t{1} << 63));  // 63 once empty
      n += bits != 0;
      bits &= bits - 1;
    }
  } while (bits != 0);
  return n;
}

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

CirclingFast::CirclingFast(const CirclingOptions& options, CirclingSimd max_simd)
    : options_(options) {
  assert(options_.p_min_m > 0.0 && options_.p_max_m > options_.p_min_m);
#if defined(SALIENT_CIRCLING_AVX)
  avx_ = max_simd >= CirclingSimd::kAvx && HasAvx();
  avx512_ = avx_ && max_simd >= CirclingSimd::kAvx512 && HasAvx512();
#else
  (void)max_simd;
#endif
}

void CirclingFast::Prepare(const std::vector<Footprint>& fp) {
  const CirclingOptions& o = options_;
  prepared_.clear();
  dirs_.clear();
  dir_x_.clear();
  dir_y_.clear();
  // Float copies for the vectorised tests, sized for all footprints (the
  // prepared ones are a prefix) and filled in the same pass. Origins are
  // relative to the first prepared footprint. Boxes are padded to whole
  // 64-bit words with boxes that overlap nothing; pair_f_ and dir4_ entries
  // past the last prepared footprint (at least one) stay NaN.
  const int n = static_cast<int>(fp.size());
  Vec2 ref = Vec2::Zero();
  for (const Footprint& f : fp) {
    if (InRange(f, o)) {
      ref = f.origin;
      break;
    }
  }
  const size_t padded = static_cast<size_t>(std::max(64 * ((n + 63) / 64), 8));
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::vector<float>* v : {&box_min_x_, &box_min_y_}) v->assign(padded, inf);
  for (std::vector<float>* v : {&box_max_x_, &box_max_y_}) v->assign(padded, -inf);
  // (x, y, z, z², n+, n−, 1/(2(z + p)) ×2, 0, 0) per footprint for the float
  // pair tests.
  pair_f_.assign(kPairFloats * static_cast<size_t>(n + 1), nan);
  dir4_.assign(8 * static_cast<size_t>(n + 1), nan);  // ≤ 4 directions (x, then y)
  // Every prepared entry of pair_d_ is written whole below.
  pair_d_.resize(kPairDoubles * static_cast<size_t>(n + 1));
  int max_segments = 0;
  double max_coord = 0.0;
  // Rotations of the beam axis to the φ1 segments and to the sector edges,
  // recomputed only when the beam width changes (one sin/cos per footprint).
  double cached_beam = -1.0;
  std::vector<Vec2>& seg_rot = seg_rot_;
  seg_rot.clear();
  Vec2 edge_rot = Vec2::Zero();
  double cos_half = 1.0;
  double pretest_half = 0.0;
  Vec2 pretest_rot = Vec2::Zero();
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
      pretest_half = half + kBeamPretestRad;
      pretest_rot = Vec2(std::cos(pretest_half), std::sin(pretest_half));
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
    const int a = static_cast<int>(prepared_.size());
    for (const Vec2& r : seg_rot) {
      const Vec2 u(p.axis.x() * r.x() - p.axis.y() * r.y(),
                   p.axis.x() * r.y() + p.axis.y() * r.x());
      const int s = static_cast<int>(dirs_.size()) - p.dir_begin;
      if (s < 4) {
        dir4_[8 * static_cast<size_t>(a) + s] = static_cast<float>(u.x());
        dir4_[8 * static_cast<size_t>(a) + 4 + s] = static_cast<float>(u.y());
        pair_d_[kPairDoubles * static_cast<size_t>(a) + 8 + s] = u.x();
        pair_d_[kPairDoubles * static_cast<size_t>(a) + 12 + s] = u.y();
      }
      dirs_.push_back(u);
      dir_x_.push_back(static_cast<float>(u.x()));
      dir_y_.push_back(static_cast<float>(u.y()));
    }
    max_segments = std::max(max_segments, p.num_segments);
    // Bounding box of the region every circle centre involving this
    // footprint lies in: the annular sector o + ρ·dir(φ), ρ ∈ [z + p_min − σ,
    // z + p_max + σ], |φ − axis| ≤ β/2 (as first, second or third footprint).
    const double r_in = std::max(0.0, f.range_m + inner_pad);
    const double r_out = f.range_m + outer_pad;
    // (In scalars: Eigen 2-vectors built from two scalars here stalled on
    // store forwarding.)
    const double ax = p.axis.x(), ay = p.axis.y();
    const double ex = edge_rot.x(), ey = edge_rot.y();
    const double e1x = ax * ex - ay * ey, e1y = ax * ey + ay * ex;   // axis + edge
    const double e2x = ax * ex + ay * ey, e2y = -ax * ey + ay * ex;  // axis − edge
    const double ox = f.origin.x(), oy = f.origin.y();
    const double c1x = ox + r_in * e1x, c1y = oy + r_in * e1y;
    const double c2x = ox + r_out * e1x, c2y = oy + r_out * e1y;
    const double c3x = ox + r_in * e2x, c3y = oy + r_in * e2y;
    const double c4x = ox + r_out * e2x, c4y = oy + r_out * e2y;
    double lo_x = std::min({c1x, c2x, c3x, c4x}), hi_x = std::max({c1x, c2x, c3x, c4x});
    double lo_y = std::min({c1y, c2y, c3y, c4y}), hi_y = std::max({c1y, c2y, c3y, c4y});
    // Extreme points of the outer arc in the ±x, ±y directions it contains.
    const double cos_edge = ex;
    if (ax >= cos_edge) hi_x = std::max(hi_x, ox + r_out);
    if (-ax >= cos_edge) lo_x = std::min(lo_x, ox - r_out);
    if (ay >= cos_edge) hi_y = std::max(hi_y, oy + r_out);
    if (-ay >= cos_edge) lo_y = std::min(lo_y, oy - r_out);
    box_min_x_[a] = FloatDown(lo_x - kAabbMarginM - ref.x());
    box_min_y_[a] = FloatDown(lo_y - kAabbMarginM - ref.y());
    box_max_x_[a] = FloatUp(hi_x + kAabbMarginM - ref.x());
    box_max_y_[a] = FloatUp(hi_y + kAabbMarginM - ref.y());
    p.index = idx;
    // Inward normals of the edges of beam j widened to β/2 + kBeamPretestRad,
    // n+ = (sin(θ + h), −cos(θ + h)) and n− = (−sin(θ − h), cos(θ − h)):
    // a direction w is inside the widened beam iff n+·w ≥ 0 and n−·w ≥ 0
    // (h < 90°; wider beams get zero normals, which accept everything).
    double normals[4] = {0.0, 0.0, 0.0, 0.0};
    if (pretest_half < 0.5 * kPi - 1e-3) {
      const double ca = p.axis.x(), sa = p.axis.y();
      const double ch = pretest_rot.x(), sh = pretest_rot.y();
      normals[0] = sa * ch + ca * sh;
      normals[1] = -(ca * ch - sa * sh);
      normals[2] = -(sa * ch - ca * sh);
      normals[3] = ca * ch + sa * sh;
    }
    float* pf = &pair_f_[kPairFloats * static_cast<size_t>(a)];
    max_coord = std::max({max_coord, std::abs(ox - ref.x()), std::abs(oy - ref.y())});
    pf[0] = static_cast<float>(ox - ref.x());
    pf[1] = static_cast<float>(oy - ref.y());
    pf[2] = static_cast<float>(p.range_m);
    pf[3] = static_cast<float>(p.range_m * p.range_m);
    for (int c = 0; c < 4; ++c) pf[4 + c] = static_cast<float>(normals[c]);
    pf[8] = static_cast<float>(p.inv_2_pmin);
    pf[9] = static_cast<float>(p.inv_2_pmax);
    pf[10] = pf[11] = 0.0f;
    double* pd = &pair_d_[kPairDoubles * static_cast<size_t>(a)];
    pd[0] = ox;
    pd[1] = oy;
    pd[2] = p.range_m;
    pd[3] = p.inv_2_pmin;
    pd[4] = p.inv_2_pmax;
    pd[5] = p.axis.x();
    pd[6] = p.axis.y();
    pd[7] = p.cos_half2;
    for (int s = p.num_segments; s < 4; ++s) {
      pd[8 + s] = pd[12 + s] = std::numeric_limits<double>::quiet_NaN();
    }
    prepared_.push_back(p);
  }
  // Bound on the error of a float coordinate difference (≥ 16× the
  // rounding 2^-24 |x| of each coordinate).
  coord_tol_ = 1e-6 * (1.0 + max_coord);
  eq5_pretest_ = max_segments <= 4;
}

void CirclingFast::FillBoxRow(int a) {
  const int np = static_cast<int>(prepared_.size());
  uint64_t* adj = adjacency_.data() + static_cast<size_t>(a) * words_;
#if defined(SALIENT_CIRCLING_AVX)
  if (avx_) {
    BoxRowAvx(box_min_x_.data(), box_max_x_.data(), box_min_y_.data(), box_max_y_.data(),
              box_min_x_[a], box_max_x_[a], box_min_y_[a], box_max_y_[a], a + 1, np, words_, adj);
    return;
  }
#endif
#if defined(__SSE2__)
  const __m128 min_x = _mm_set1_ps(box_min_x_[a]), max_x = _mm_set1_ps(box_max_x_[a]);
  const __m128 min_y = _mm_set1_ps(box_min_y_[a]), max_y = _mm_set1_ps(box_max_y_[a]);
  for (int b0 = (a + 1) & ~3; b0 < np; b0 += 4) {
    const __m128 hit = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(&box_min_x_[b0]), max_x),
                                             _mm_cmple_ps(min_x, _mm_loadu_ps(&box_max_x_[b0]))),
                                  _mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(&box_min_y_[b0]), max_y),
                                             _mm_cmple_ps(min_y, _mm_loadu_ps(&box_max_y_[b0]))));
    int m = _mm_movemask_ps(hit);
    if (b0 <= a) m &= ~0u << (a + 1 - b0);
    adj[b0 >> 6] |= static_cast<uint64_t>(m) << (b0 & 63);
  }
#else
  for (int b = a + 1; b < np; ++b) {
    const bool hit = !(box_min_x_[b] > box_max_x_[a]) & !(box_min_x_[a] > box_max_x_[b]) &
                     !(box_min_y_[b] > box_max_y_[a]) & !(box_min_y_[a] > box_max_y_[b]);
    if (hit) adj[b >> 6] |= uint64_t{1} << (b & 63);
  }
#endif
}

void CirclingFast::PairStage1(int a) {
  int* pairs = cand_pos_.data();  // sized by Run; no calls in the loops
  const int first_pair = num_cand_;
  int num_pairs = num_cand_;
#if defined(__SSE2__)
  // The overlapping footprints b > a of row a (a few percent of the row):
  // overlap_[overlap_begin_[a], overlap_begin_[a + 1]), ascending; the flat
  // list ends with fifteen entries np (the all-NaN entry of pair_f_), so
  // that the last block of four, eight or sixteen can be read whole.
  const int* overlap = overlap_.data() + overlap_begin_[a];
  const int num_overlap = overlap_begin_[a + 1] - overlap_begin_[a];
  // Four (SSE) or eight (AVX) of them at a time, gathered from pair_f_ and
  // transposed: PairMayHaveCircle's tests in float, each widened by a margin
  // far above the float rounding, so that a pair the exact tests accept is
  // never dropped (FilterEq5 and ProcessPair follow).
  const CirclingOptions& o = options_;
  const Prepared& pa = prepared_[a];
  const double span = 2.0 * (o.r_max_m + o.p_max_m) + 1.0;
  const double inv_max = 0.5 / (std::max(o.r_min_m, 0.0) + o.p_min_m);
  // The window test t_lo < t < t_hi is widened per pair by
  //   (4e-6 (M + 1) + 2 δc (1 + d²) + 2 δc) (1 + 1/(2 (r_min + p_min))),
  // M = z_i² + z_j² + d² bounding the terms of A, δc = coord_tol_: the
  // relative part is ~60× the float rounding of the few operations on
  // values ≤ M, the absolute part covers the coordinates' rounding in d², t
  // (≤ 2 d δc + …, 2 d ≤ 1 + d²); the factor covers t itself and the
  // numerators of t_lo, t_hi scaled by 1/(2 (z_i + p)). Pairs with
  // |z_i − z_j| ≈ d have windows far narrower than a fixed tolerance.
  const float inv_factor = static_cast<float>(1.0 + inv_max);
  const float tol_rel_f = 4e-6f * inv_factor;
  const float tol_abs_f = static_cast<float>((4e-6 + 4.0 * coord_tol_) * (1.0 + inv_max) + 1e-6);
  const float tol_d2_f = static_cast<float>(2.0 * coord_tol_ * (1.0 + inv_max));
  const __m128 tol_rel = _mm_set1_ps(tol_rel_f);
  const __m128 tol_abs = _mm_set1_ps(tol_abs_f);
  const __m128 tol_d2 = _mm_set1_ps(tol_d2_f);
  const float tol_m = static_cast<float>(1e-4 + 4e-6 * span);
  const float* fa = &pair_f_[kPairFloats * static_cast<size_t>(a)];
  const __m128 ox = _mm_set1_ps(fa[0]), oy = _mm_set1_ps(fa[1]);
  const __m128 zi = _mm_set1_ps(fa[2]), zzi = _mm_set1_ps(fa[3]);
  const __m128 inv_pmin = _mm_set1_ps(static_cast<float>(pa.inv_2_pmin));
  const __m128 inv_pmax = _mm_set1_ps(static_cast<float>(pa.inv_2_pmax));
  const __m128 two_pmin = _mm_set1_ps(static_cast<float>(2.0 * o.p_min_m));
  const __m128 two_pmax = _mm_set1_ps(static_cast<float>(2.0 * o.p_max_m));
  const __m128 minb2 = _mm_set1_ps(static_cast<float>(std::max(0.0, o.min_baseline_m - tol_m) *
                                                      std::max(0.0, o.min_baseline_m - tol_m)));
  const __m128 reach0 = _mm_set1_ps(static_cast<float>(2.0 * o.p_max_m + tol_m));
  const __m128 tol_m4 = _mm_set1_ps(tol_m);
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
  // Stage 1, on all overlapping pairs: eq. (3)'s radius window and the
  // distance bounds.
  for (int q0 = 0; q0 < num_overlap; q0 += 4) {
    __m128 bx = _mm_loadu_ps(&pair_f_[kPairFloats * static_cast<size_t>(overlap[q0])]);
    __m128 by = _mm_loadu_ps(&pair_f_[kPairFloats * static_cast<size_t>(overlap[q0 + 1])]);
    __m128 zj = _mm_loadu_ps(&pair_f_[kPairFloats * static_cast<size_t>(overlap[q0 + 2])]);
    __m128 zzj = _mm_loadu_ps(&pair_f_[kPairFloats * static_cast<size_t>(overlap[q0 + 3])]);
    _MM_TRANSPOSE4_PS(bx, by, zj, zzj);  // rows (x, y, z, z²) -> columns
    const __m128 dx = _mm_sub_ps(bx, ox);
    const __m128 dy = _mm_sub_ps(by, oy);
    const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
    const __m128 A = _mm_add_ps(_mm_sub_ps(zzi, zzj), d2);
    const __m128 B = _mm_sub_ps(zj, zi);
    const __m128 tol_t4 =
        _mm_add_ps(_mm_add_ps(tol_abs, _mm_mul_ps(tol_rel, _mm_add_ps(_mm_add_ps(zzi, zzj), d2))),
                   _mm_mul_ps(tol_d2, d2));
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
    const __m128 bad_dz = _mm_and_ps(_mm_cmpgt_ps(dz, zero), _mm_cmpgt_ps(_mm_mul_ps(dz, dz), d2));
    const __m128 reach = _mm_add_ps(_mm_add_ps(zi, zj), reach0);
    const __m128 ok = _mm_andnot_ps(
        _mm_or_ps(bad_dz,
                  _mm_or_ps(_mm_cmplt_ps(d2, minb2), _mm_cmpgt_ps(d2, _mm_mul_ps(reach, reach)))),
        any);
    // Branch-free compaction of the passing lanes (positions in overlap_);
    // lanes past the row's end belong to the next row and are masked off.
    const int valid = num_overlap - q0 >= 4 ? 15 : (1 << (num_overlap - q0)) - 1;
    const int m = _mm_movemask_ps(ok) & valid;
    for (int l = 0; l < 4; ++l) {
      pairs[num_pairs] = overlap_begin_[a] + q0 + l;
      num_pairs += (m >> l) & 1;
    }
  }
#else
  for (int q = overlap_begin_[a]; q < overlap_begin_[a + 1]; ++q) {
    pairs[num_pairs] = q;
    num_pairs += PairMayHaveCircle(a, overlap_[q]);
  }
#endif
  for (int q = first_pair; q < num_pairs; ++q) cand_row_[q] = a;
  num_cand_ = num_pairs;
}

void CirclingFast::FilterEq5() {
  uint64_t* seg_out = cand_seg_.data();
#if defined(__SSE2__)
  if (eq5_pretest_) {
    const CirclingOptions& o = options_;
    const int np = static_cast<int>(prepared_.size());
    const double span = 2.0 * (o.r_max_m + o.p_max_m) + 1.0;
    const double inv_max = 0.5 / (std::max(o.r_min_m, 0.0) + o.p_min_m);
    // Per segment, PairStage1's window test again (same tolerances), then
    // eq. (5) in float: R_f = num_f / den_f of eq. (3) (num = A − 2 z_i t,
    // den = 2 (t + B)) and the centre o_i + (z_i + R_f) u against the widened
    // beam j's edge normals n± (Prepare). With |num_f − num| ≤ δn and
    // |den_f − den| ≤ δd (δn = 1e-4 + 4e-6 span², δd = 1e-4 + 4e-6 span,
    // ~60× the float rounding of values ≤ span² resp. span), R_f − R = (num_f − num)/den_f
    // + R (den − den_f)/den_f, so |R_f − R| ≤ (δn + p_max δd)/den_f for an
    // accepted R < p_max: the centre moves by at most that, plus tol_m for the
    // rounding of the coordinates and of n±·(centre − o_j). A pair is kept
    // when some segment passes the interval test and n±·(centre − o_j) ≥
    // −(tol_m + (δn + p_max δd)/den_f), or when den_f ≤ 10 δd (then den_f
    // says nothing; an accepted R needs den > 0).
    const double delta_num = 1e-4 + 4e-6 * span * span;
    const double delta_den = 1e-4 + 4e-6 * span;
    const float tol_m = static_cast<float>(1e-4 + 4e-6 * span);
    const __m128 r_err = _mm_set1_ps(static_cast<float>(delta_num + o.p_max_m * delta_den));
    const __m128 min_den = _mm_set1_ps(static_cast<float>(10.0 * delta_den));
    const __m128 two = _mm_set1_ps(2.0f), one = _mm_set1_ps(1.0f);
    const __m128 tol_rel = _mm_set1_ps(4e-6f * static_cast<float>(1.0 + inv_max));
    const __m128 tol_abs =
        _mm_set1_ps(static_cast<float>((4e-6 + 4.0 * coord_tol_) * (1.0 + inv_max) + 1e-6));
    const __m128 tol_d2 = _mm_set1_ps(static_cast<float>(2.0 * coord_tol_ * (1.0 + inv_max)));
    const __m128 two_pmin = _mm_set1_ps(static_cast<float>(2.0 * o.p_min_m));
    const __m128 two_pmax = _mm_set1_ps(static_cast<float>(2.0 * o.p_max_m));
    const __m128 tol_m4 = _mm_set1_ps(tol_m);
    const __m128 zero = _mm_setzero_ps();
    // Four pairs at a time from the flat list (any
    // rows); padding lanes use the all-NaN entries np and pass nothing.
    const int n = num_cand_;
    for (int l = 0; l < 15; ++l) {
      cand_pos_[n + l] = overlap_begin_[np];
      cand_row_[n + l] = np;
    }
    int kept = 0;
    for (int q0 = 0; q0 < n; q0 += 4) {
      int pos[4], row[4];
      for (int l = 0; l < 4; ++l) {
        pos[l] = cand_pos_[q0 + l];
        row[l] = cand_row_[q0 + l];
      }
      const float* fj[4];
      const float* fi[4];
      const float* di[4];
      for (int l = 0; l < 4; ++l) {
        fj[l] = &pair_f_[kPairFloats * static_cast<size_t>(overlap_[pos[l]])];
        fi[l] = &pair_f_[kPairFloats * static_cast<size_t>(row[l])];
        di[l] = &dir4_[8 * static_cast<size_t>(row[l])];
      }
      // Rows of the records -> columns (one value of the four pairs each).
      __m128 bx = _mm_loadu_ps(fj[0]), by = _mm_loadu_ps(fj[1]);
      __m128 zj = _mm_loadu_ps(fj[2]), zzj = _mm_loadu_ps(fj[3]);
      _MM_TRANSPOSE4_PS(bx, by, zj, zzj);  // j: x, y, z, z²
      __m128 npx = _mm_loadu_ps(fj[0] + 4), npy = _mm_loadu_ps(fj[1] + 4);
      __m128 nmx = _mm_loadu_ps(fj[2] + 4), nmy = _mm_loadu_ps(fj[3] + 4);
      _MM_TRANSPOSE4_PS(npx, npy, nmx, nmy);  // j: n+, n−
      __m128 ox = _mm_loadu_ps(fi[0]), oy = _mm_loadu_ps(fi[1]);
      __m128 zi = _mm_loadu_ps(fi[2]), zzi = _mm_loadu_ps(fi[3]);
      _MM_TRANSPOSE4_PS(ox, oy, zi, zzi);  // i: x, y, z, z²
      __m128 inv_pmin = _mm_loadu_ps(fi[0] + 8), inv_pmax = _mm_loadu_ps(fi[1] + 8);
      __m128 pad0 = _mm_loadu_ps(fi[2] + 8), pad1 = _mm_loadu_ps(fi[3] + 8);
      _MM_TRANSPOSE4_PS(inv_pmin, inv_pmax, pad0, pad1);  // i: 1/(2(z + p))
      __m128 ux[4], uy[4];
      for (int l = 0; l < 4; ++l) {
        ux[l] = _mm_loadu_ps(di[l]);
        uy[l] = _mm_loadu_ps(di[l] + 4);
      }
      _MM_TRANSPOSE4_PS(ux[0], ux[1], ux[2], ux[3]);  // i: segment s across pairs
      _MM_TRANSPOSE4_PS(uy[0], uy[1], uy[2], uy[3]);
      const __m128 dx = _mm_sub_ps(bx, ox);
      const __m128 dy = _mm_sub_ps(by, oy);
      const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
      const __m128 A = _mm_add_ps(_mm_sub_ps(zzi, zzj), d2);
      const __m128 B = _mm_sub_ps(zj, zi);
      const __m128 tol_t4 =
          _mm_add_ps(_mm_add_ps(tol_abs, _mm_mul_ps(tol_rel, _mm_add_ps(_mm_add_ps(zzi, zzj), d2))),
                     _mm_mul_ps(tol_d2, d2));
      const __m128 t_hi =
          _mm_add_ps(_mm_mul_ps(_mm_sub_ps(A, _mm_mul_ps(two_pmin, B)), inv_pmin), tol_t4);
      const __m128 t_lo =
          _mm_sub_ps(_mm_max_ps(_mm_sub_ps(zero, B),
                                _mm_mul_ps(_mm_sub_ps(A, _mm_mul_ps(two_pmax, B)), inv_pmax)),
                     tol_t4);
      // n±·(o_i − o_j), so that n±·(centre − o_j) = c± + (z_i + R) n±·u.
      const __m128 cp = _mm_sub_ps(zero, _mm_add_ps(_mm_mul_ps(npx, dx), _mm_mul_ps(npy, dy)));
      const __m128 cm = _mm_sub_ps(zero, _mm_add_ps(_mm_mul_ps(nmx, dx), _mm_mul_ps(nmy, dy)));
      __m128 any = zero;
      uint64_t seg[4] = {0, 0, 0, 0};
      for (int s = 0; s < 4; ++s) {  // NaN directions (no segment s) pass nothing
        const __m128 sx = ux[s], sy = uy[s];
        const __m128 t = _mm_add_ps(_mm_mul_ps(dx, sx), _mm_mul_ps(dy, sy));
        const __m128 in_window = _mm_and_ps(_mm_cmpgt_ps(t, t_lo), _mm_cmplt_ps(t, t_hi));
        const __m128 den = _mm_mul_ps(two, _mm_add_ps(t, B));
        const __m128 num = _mm_sub_ps(A, _mm_mul_ps(_mm_mul_ps(two, zi), t));
        // One division: R_f = num · (1/den) adds a rounding of 2^-23 |R_f|,
        // far inside tol_m for an accepted R < p_max.
        const __m128 inv_den = _mm_div_ps(one, den);
        const __m128 reach_c = _mm_add_ps(zi, _mm_mul_ps(num, inv_den));  // z_i + R_f
        const __m128 lim = _mm_sub_ps(zero, _mm_add_ps(tol_m4, _mm_mul_ps(r_err, inv_den)));
        const __m128 fp = _mm_add_ps(
            cp, _mm_mul_ps(reach_c, _mm_add_ps(_mm_mul_ps(npx, sx), _mm_mul_ps(npy, sy))));
        const __m128 fm = _mm_add_ps(
            cm, _mm_mul_ps(reach_c, _mm_add_ps(_mm_mul_ps(nmx, sx), _mm_mul_ps(nmy, sy))));
        const __m128 in_beam = _mm_or_ps(_mm_cmple_ps(den, min_den),
                                         _mm_and_ps(_mm_cmpge_ps(fp, lim), _mm_cmpge_ps(fm, lim)));
        const __m128 pass = _mm_and_ps(in_window, in_beam);
        any = _mm_or_ps(any, pass);
        // Per pair, the segments that may pass: ProcessPair tests only these.
        const int ms = _mm_movemask_ps(pass);
        for (int l = 0; l < 4; ++l) seg[l] |= static_cast<uint64_t>((ms >> l) & 1) << s;
      }
      // Branch-free compaction in place (kept ≤ q0 + l: already read).
      const int m = _mm_movemask_ps(any) & (n - q0 >= 4 ? 15 : (1 << (n - q0)) - 1);
      for (int l = 0; l < 4; ++l) {
        cand_pos_[kept] = pos[l];
        cand_row_[kept] = row[l];
        seg_out[kept] = seg[l];
        kept += (m >> l) & 1;
      }
    }
    num_cand_ = kept;
    return;
  }
#endif
  // No float eq. (5) stage (no SSE, or beams of more than four segments):
  // every segment of the stage-1 pairs is tried.
  for (int q = 0; q < num_cand_; ++q) seg_out[q] = ~uint64_t{0};
}

void CirclingFast::ExactPairs() {
#if defined(SALIENT_CIRCLING_AVX)
  const CirclingOptions& o = options_;
  const size_t lanes = 4 * static_cast<size_t>(num_cand_) + 4;
  if (ex_radius_.size() < lanes) {
    ex_radius_.resize(lanes);
    ex_cx_.resize(lanes);
    ex_cy_.resize(lanes);
    ex_ids_.resize(lanes);
  }
  ExactConstants k;
  k.minb2 = o.min_baseline_m * o.min_baseline_m;
  k.p_min = o.p_min_m;
  k.p_max = o.p_max_m;
  // ExactPairsAvx stores every lane's values at 4q + s, ExactLanesAvx512
  // the passing ones in order.
  const bool compressed = avx512_;
  if (compressed) ex_lanes_.resize(lanes + 16);
  const int num_ids =
      compressed ? ExactLanesAvx512(pair_d_.data(), cand_row_.data(), cand_col_.data(),
                                    cand_segs_.data(), num_cand_, k, ex_lanes_.data(),
                                    ex_radius_.data(), ex_cx_.data(), ex_cy_.data(), ex_ids_.data())
                 : ExactPairsAvx(pair_d_.data(), cand_row_.data(), cand_pos_.data(),
                                 overlap_.data(), num_cand_, k, ex_radius_.data(), ex_cx_.data(),
                                 ex_cy_.data(), ex_ids_.data());
  // The circles in order (pairs, then segments), as ProcessPair appends
  // them.
  const size_t first = circle_cands_.size();
  circle_cands_.resize(first + num_ids);
  CircleCand* out = circle_cands_.data() + first;
  for (int t = 0; t < num_ids; ++t) {
    const int id = ex_ids_[t];
    const int v = compressed ? t : id;
    const int q = id >> 2;
    const int a = cand_row_[q];
    const int pos = cand_pos_[q];
    out[t] = {Vec2(ex_cx_[v], ex_cy_[v]), ex_radius_[v], a, overlap_[pos], id & 3, pos + 1,
              overlap_begin_[a + 1]};
  }
#endif
}

void CirclingFast::ProcessPair(int a, int pos, uint64_t segments) {
  const int b = overlap_[pos];
  const CirclingOptions& o = options_;
  const Prepared& pi = prepared_[a];
  const Prepared& pj = prepared_[b];
  const double zi = pi.range_m;
  const double zj = pj.range_m;
  const Vec2 delta = pj.origin - pi.origin;
  const double d2 = delta.squaredNorm();
  const double minb2 = o.min_baseline_m * o.min_baseline_m;
  if (d2 < minb2) return;
  // (The distance bounds |z_i − z_j| ≤ d ≤ z_i + z_j + 2 p_max are pure
  // pruning, done in float by PairStage1; the segment tests below decide.)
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
  // Segments by chunks of 64: those of `segments` (chunk 0) or all (later
  // chunks), in order, each through the exact interval test and then eq. (3).
  for (int s0 = 0; s0 < pi.num_segments; s0 += 64) {
    const int s1 = std::min(pi.num_segments, s0 + 64);
    uint64_t mask = s0 == 0 ? segments : ~uint64_t{0};
    if (s1 - s0 < 64) mask &= (uint64_t{1} << (s1 - s0)) - 1;
    while (mask != 0) {
      const int s = s0 + __builtin_ctzll(mask);
      mask &= mask - 1;
      const double t = delta.dot(dirs_[pi.dir_begin + s]);
      if (!(t > t_lo && t < t_hi)) continue;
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
      // and k, so k overlaps both i and j: k follows j in i's overlap list
      // (from pos + 1 to the row's end) and has bit k in row j, which
      // TestThirdFootprints tests.
      circle_cands_.push_back({center, radius, a, b, s, pos + 1, overlap_begin_[a + 1]});
    }
  }
}

#if defined(SALIENT_CIRCLING_AVX)
// TestThirdFootprints' squared (i) pass eight k at a time (the same double
// operations lane by lane, no FMA, so the same (circle, k) pass), kept pairs
// compress-stored in order. `overlap` is readable eight entries past each
// list; k without bit k in row `second` of `adjacency` (words per row) are
// masked off, and masked lanes are not loaded. Origins and ranges of k are
// read from the pair_d_ records `rec`.
__attribute__((target("avx512f,popcnt"))) int CirclingFast::SquaredTangencyAvx512(
    const CircleCand* cands, int num_cands, const int* overlap, const uint64_t* adjacency,
    int words, const double* rec, double sigma, int* tri_circle, int* tri_k) {
  const __m512d sig = _mm512_set1_pd(sigma);
  const __m512d zero = _mm512_setzero_pd();
  const __m512i ones = _mm512_set1_epi64(1);
  const __m256i low6 = _mm256_set1_epi32(63);
  int n = 0;
  for (int ci = 0; ci < num_cands; ++ci) {
    const CircleCand& c = cands[ci];
    const __m512d cx = _mm512_set1_pd(c.center.x()), cy = _mm512_set1_pd(c.center.y());
    const __m512d radius = _mm512_set1_pd(c.radius_m);
    const __m512i circle = _mm512_set1_epi32(ci);
    const long long* row_j =
        reinterpret_cast<const long long*>(adjacency + static_cast<size_t>(c.second) * words);
    // Rows of up to 512 bits in a register (words past the row masked to 0).
    const __m512i row_reg =
        words <= 8 ? _mm512_maskz_loadu_epi64(static_cast<__mmask8>((1u << words) - 1), row_j)
                   : _mm512_setzero_si512();
    for (int q = c.list_begin; q < c.list_end; q += 8) {
      const __mmask8 in_list = c.list_end - q >= 8
                                   ? static_cast<__mmask8>(0xff)
                                   : static_cast<__mmask8>((1u << (c.list_end - q)) - 1);
      const __m256i k = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(overlap + q));
      // Bit k of row j: word k >> 6, bit k & 63.
      const __m256i word_index = _mm256_srli_epi32(k, 6);
      const __m512i word =
          words <= 8
              ? _mm512_permutexvar_epi64(_mm512_cvtepu32_epi64(word_index), row_reg)
              : _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), in_list, word_index, row_j, 8);
      const __m512i bit = _mm512_srlv_epi64(word, _mm512_cvtepi32_epi64(_mm256_and_si256(k, low6)));
      const __mmask8 valid = _mm512_mask_test_epi64_mask(in_list, bit, ones);
      const __m256i rk = _mm256_slli_epi32(k, 4);  // k · kPairDoubles
      const __m512d vx = _mm512_sub_pd(cx, _mm512_mask_i32gather_pd(zero, valid, rk, rec, 8));
      const __m512d vy = _mm512_sub_pd(cy, _mm512_mask_i32gather_pd(zero, valid, rk, rec + 1, 8));
      const __m512d zk = _mm512_mask_i32gather_pd(zero, valid, rk, rec + 2, 8);
      // Not contracted into FMA (Mul, Add): the scalar loop's roundings.
      const __m512d dist2 = Add(Mul(vx, vx), Mul(vy, vy));
      const __m512d lo = _mm512_sub_pd(_mm512_add_pd(radius, zk), sig);
      const __m512d hi = _mm512_add_pd(_mm512_add_pd(radius, zk), sig);
      const __mmask8 below_hi = _mm512_cmp_pd_mask(dist2, Mul(hi, hi), _CMP_LT_OQ);
      const __mmask8 lo_pos = _mm512_cmp_pd_mask(lo, zero, _CMP_GT_OQ);
      const __mmask8 above_lo = _mm512_cmp_pd_mask(dist2, Mul(lo, lo), _CMP_GT_OQ);
      const __mmask8 pass = below_hi & static_cast<__mmask8>(~lo_pos | above_lo) & valid;
      _mm512_mask_compressstoreu_epi32(tri_k + n, pass, _mm512_castsi256_si512(k));
      _mm512_mask_compressstoreu_epi32(tri_circle + n, pass, circle);
      n += __builtin_popcount(pass);
    }
  }
  return n;
}
#endif

void CirclingFast::TestThirdFootprints(CircleCloud* out) {
  const CirclingOptions& o = options_;
  const double minb2 = o.min_baseline_m * o.min_baseline_m;
  // Flat loops over all circles of the window (independent iterations, no
  // per-circle latency chain). First the squared form of (i) for every
  // (circle, k overlapping i and j), without branches: (circle, k) kept in
  // order.
  size_t total = 0;
  for (const CircleCand& c : circle_cands_) total += c.list_end - c.list_begin;
  tri_circle_.resize(total + 16);
  tri_k_.resize(total + 16);
  int n = 0;
#if defined(SALIENT_CIRCLING_AVX)
  if (avx512_) {
    n = SquaredTangencyAvx512(circle_cands_.data(), static_cast<int>(circle_cands_.size()),
                              overlap_.data(), adjacency_.data(), words_, pair_d_.data(), o.sigma_m,
                              tri_circle_.data(), tri_k_.data());
  } else
#endif
    for (int ci = 0; ci < static_cast<int>(circle_cands_.size()); ++ci) {
      const CircleCand& c = circle_cands_[ci];
      const uint64_t* row_j = adjacency_.data() + static_cast<size_t>(c.second) * words_;
      for (int q = c.list_begin; q < c.list_end; ++q) {
        const int k = overlap_[q];
        const Prepared& pk = prepared_[k];
        const Vec2 v = c.center - pk.origin;
        // (i): |D − R − z_k| < σ, on D² (D ≥ 0).
        const double dist2 = v.squaredNorm();
        const double lo = c.radius_m + pk.range_m - o.sigma_m;
        const double hi = c.radius_m + pk.range_m + o.sigma_m;
        tri_circle_[n] = ci;
        tri_k_[n] = k;
        n += static_cast<int>((row_j[k >> 6] >> (k & 63)) & 1) & (dist2 < hi * hi) &
             !((lo > 0.0) & !(dist2 > lo * lo));
      }
    }
  // Then the exact tests ((i), the third beam, the baselines), compacted the
  // same way, and the support of each circle.
  support_.assign(circle_cands_.size(), 0);
  int kept = 0;
  for (int t = 0; t < n; ++t) {
    const CircleCand& c = circle_cands_[tri_circle_[t]];
    const Prepared& pk = prepared_[tri_k_[t]];
    const Vec2 v = c.center - pk.origin;
    const double dist = std::sqrt(v.squaredNorm());
    const bool ok = (std::abs(dist - c.radius_m - pk.range_m) < o.sigma_m) &
                    !(v.dot(pk.axis) < dist * pk.cos_half) &
                    !((pk.origin - prepared_[c.first].origin).squaredNorm() < minb2) &
                    !((pk.origin - prepared_[c.second].origin).squaredNorm() < minb2);
    tri_circle_[kept] = tri_circle_[t];
    tri_k_[kept] = tri_k_[t];
    kept += ok;
  }
  for (int t = 0; t < kept; ++t) ++support_[tri_circle_[t]];
  // Circles with support, in order (pairs, then segments), each with its
  // confirmers ascending.
  // `out` is empty. Branch-free: every candidate is written at the next
  // slot, which only those with support keep.
  out->confirmers.resize(kept);
  for (int t = 0; t < kept; ++t) out->confirmers[t] = prepared_[tri_k_[t]].index;
  out->circles.resize(circle_cands_.size());
  CircleHypothesis* circles = out->circles.data();
  int num_circles = 0, begin = 0;
  for (size_t ci = 0; ci < circle_cands_.size(); ++ci) {
    const CircleCand& c = circle_cands_[ci];
    CircleHypothesis& h = circles[num_circles];
    h.center = c.center;
    h.radius_m = c.radius_m;
    h.first = prepared_[c.first].index;
    h.second = prepared_[c.second].index;
    h.segment = c.segment;
    h.support = support_[ci];
    h.confirm_begin = begin;
    begin += h.support;
    num_circles += h.support > 0;
  }
  out->circles.resize(num_circles);
}

bool CirclingFast::PairMayHaveCircle(int a, int b) const {
  // The early tests of ProcessPair (the same comparisons in the same
  // arithmetic) and the distance bounds |z_i − z_j| ≤ d ≤ z_i + z_j + 2 p_max
  // (with 1e-6 m margins; pairs violating them get no R in the window),
  // branch-free: a pair rejected here would return nothing there.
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
  circle_cands_.clear();
  adjacency_.assign(static_cast<size_t>(np) * words_, 0);
  // Two footprints can only share a circle centre where their boxes
  // overlap. All rows first: third footprints k > j come from rows i and j.
#if defined(SALIENT_CIRCLING_AVX)
  const bool avx512 = avx512_;
#else
  const bool avx512 = false;
#endif
  if (!avx512) {
    for (int a = 0; a < np; ++a) FillBoxRow(a);
  }
  // The rows as ascending lists (CSR).
  int num_overlap = 0;
  overlap_begin_.resize(np + 1);
  for (int a = 0; a < np; ++a) {
    if (static_cast<size_t>(num_overlap + np + 16) > overlap_.size()) {
      overlap_.resize(2 * overlap_.size() + np + 16);
    }
    overlap_begin_[a] = num_overlap;
    uint64_t* adj = adjacency_.data() + static_cast<size_t>(a) * words_;
#if defined(SALIENT_CIRCLING_AVX)
    if (avx512) {  // the row and its list at once
      num_overlap =
          BoxRowAvx512(box_min_x_.data(), box_max_x_.data(), box_min_y_.data(), box_max_y_.data(),
                       box_min_x_[a], box_max_x_[a], box_min_y_[a], box_max_y_[a], a + 1, np,
                       words_, adj, overlap_.data(), num_overlap);
      continue;
    }
#endif
    for (int word = (a + 1) >> 6; word < words_; ++word) {
      num_overlap = AppendBits(adj[word], word << 6, overlap_.data(), num_overlap);
    }
  }
  overlap_.resize(num_overlap);
  overlap_begin_[np] = static_cast<int>(overlap_.size());
  overlap_.insert(overlap_.end(), 15, np);
  // Candidate pairs: at most all overlapping pairs, plus padding.
  cand_pos_.resize(overlap_.size() + 16);
  cand_row_.resize(overlap_.size() + 16);
  cand_seg_.resize(overlap_.size() + 16);
  cand_col_.resize(overlap_.size() + 16);
  cand_segs_.resize(overlap_.size() + 16);
  // Pairs (i < j) in input order, segments ascending: circles come out in
  // the reference order (first, second, segment) and confirmers ascending.
  CircleCloud out;
  num_cand_ = 0;
  // AVX or AVX-512 with beams of at most four segments: the pair stage runs
  // over all rows at once and the exact tests are vectorised.
  const bool vector_path = avx_ && eq5_pretest_;
#if defined(SALIENT_CIRCLING_AVX)
  if (vector_path) {
    const Stage1Row r = MakeStage1Row(options_, coord_tol_);
    num_cand_ = avx512_ ? Stage1Avx512(r, pair_f_.data(), kPairFloats, dir4_.data(),
                                       overlap_.data(), overlap_begin_.data(), np, cand_pos_.data(),
                                       cand_row_.data(), cand_col_.data(), cand_segs_.data())
                        : Stage1Avx(r, pair_f_.data(), kPairFloats, dir4_.data(), overlap_.data(),
                                    overlap_begin_.data(), np, cand_pos_.data(), cand_row_.data());
  } else
#endif
    for (int a = 0; a < np; ++a) PairStage1(a);
  if (vector_path) {
    ExactPairs();
  } else {
    FilterEq5();
    for (int q = 0; q < num_cand_; ++q) ProcessPair(cand_row_[q], cand_pos_[q], cand_seg_[q]);
  }
  TestThirdFootprints(&out);
  return out;
}

}  // namespace salient
