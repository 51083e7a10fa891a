// Convex saliency circling, first paper §II.B and Table I.
//
// Over a window of footprints (n collections × m sonars), every ordered pair
// (i < j) of in-range readings (r_min < z < r_max, Table I (b), (d)) is
// associated by the FPA model (fpa.h) for each of the β/δ + 1 directions
// φ = θ_min + sδ of footprint i's beam (Table I (e), (f)); a circle whose
// radius lies in (p_min, p_max) (g) is registered once for every third
// footprint k > j (h) that is tangent to it within the gap σ, |D − q_r − z_k| <
// σ with D = |o_k − q_o| (i), and whose beam contains the direction from o_k to
// q_o (the third footprint's angular constraint). Table I appends the circle
// to C once per such k (j); we store it once with `support` = that count and
// the list of confirming k, which is the same multiset.
//
// Footprints of one triple must come from different sensor positions: pairs
// or triples whose transducer origins are closer than `min_baseline_m` are
// skipped. Readings of one sonar repeated at one place (a robot standing
// still) carry no parallax, and a third footprint at the place of the first
// would "confirm" any circle trivially. Different sonars of one scan are at
// different positions (≥ 48 mm apart on the Pioneer ring) and are used.
//
// Two implementations with the same output: the same circles (pair, segment,
// support, confirmers) in the same order, centres and radii equal to 1e-9
// (the reference forms the centre direction through atan2, the fast path
// from the segment's unit vector); CirclingFast's output is the same at every
// SIMD level to the bit. CirclingReference is the literal loop (the test
// oracle); CirclingFast
//  1. bounds, per footprint, the annular sector that holds every circle
//     centre it can take part in (radii z + p_min − σ … z + p_max + σ inside
//     the beam) by a box, and tests every pair's boxes for overlap in float
//     (boxes rounded outwards; SSE, AVX or AVX-512 chosen at run time) into
//     an upper-triangular bit matrix (np²/8 bytes) and its rows as lists;
//  2. rejects most overlapping pairs with a vectorised float form of eq.
//     (3)'s radius window on the φ1 segments (PairStage1, conservative
//     margins; with AVX-512 it also names the segments that may pass), and
//     with SSE2 only a float form of eq. (5) (FilterEq5, likewise);
//  3. repeats the exact double tests on the surviving pairs (i < j) in input
//     order, so circles come out in the reference order without sorting:
//     ProcessPair (SSE2, or beams of more than four segments), or
//     ExactPairs with the same double operations per lane (no FMA
//     contraction, IEEE division, so the same bits): AVX one pair's four
//     segments per vector, AVX-512 eight of the (pair, segment) lanes named
//     in step 2;
//  4. takes third footprints k > j from the footprints overlapping both i
//     and j (the centre lies in all three boxes: k follows j in i's list and
//     has bit k in row j) and tests them for all circles in flat loops
//     (TestThirdFootprints).
#ifndef SALIENT_FEATURES_CIRCLING_H_
#define SALIENT_FEATURES_CIRCLING_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "salient/features/fpa.h"

namespace salient {

struct CirclingOptions {
  double r_min_m = 0.05;  // acceptable sonar range (r_min, r_max), Table I (b)
  double r_max_m = 4.0;
  double delta_rad = 0.17453292519943295;  // angular increment δ = 10°, Table I (e)
  double p_min_m = 0.03;                   // circle radius window (p_min, p_max), (g)
  double p_max_m = 0.3;
  double sigma_m = 0.02;         // tangency gap σ of the third footprint, (i)
  double min_baseline_m = 0.03;  // footprints of a triple at least this far apart
};

// One registered circle. Indices refer to the input footprint vector.
struct CircleHypothesis {
  Vec2 center = Vec2::Zero();  // q_o
  double radius_m = 0.0;       // q_r
  int first = -1;              // i
  int second = -1;             // j
  int segment = -1;            // s: φ = axis_i − β/2 + s·δ
  int support = 0;             // number of confirming third footprints (≥ 1)
  int confirm_begin = 0;       // confirmers are CircleCloud::confirmers[begin, begin+support)
};

struct CircleCloud {
  // Ordered by (first, second, segment).
  std::vector<CircleHypothesis> circles;
  // Confirming third footprints k, ascending within each circle.
  std::vector<int> confirmers;
  // Returns the size of Table I's storage C (Σ support).
  int TotalSupport() const;
};

// Returns the number of angular segments β/δ + 1 (4 for 30°/10°).
int NumSegments(double beam_width_rad, double delta_rad);

// Literal Table I (the oracle): O((mn)^2 · segments · mn).
CircleCloud CirclingReference(const std::vector<Footprint>& footprints,
                              const CirclingOptions& options);

// Same result as CirclingReference, fast. Keeps scratch buffers between calls
// (not thread-safe; use one instance per thread).
// Instruction sets CirclingFast may use, chosen at run time from what the
// CPU has, up to a cap. Every level returns the same bytes; the tests cap
// the level to check each path on a machine that has them all.
enum class CirclingSimd { kSse2, kAvx, kAvx512 };

class CirclingFast {
 public:
  explicit CirclingFast(const CirclingOptions& options,
                        CirclingSimd max_simd = CirclingSimd::kAvx512);

  CircleCloud Run(const std::vector<Footprint>& footprints);

  const CirclingOptions& options() const { return options_; }
  // The level in use: the cap, or less when the CPU lacks it.
  CirclingSimd simd() const {
    return avx512_ ? CirclingSimd::kAvx512 : avx_ ? CirclingSimd::kAvx : CirclingSimd::kSse2;
  }

 private:
  struct Prepared {  // the fields the pair and triple tests read, 96 bytes
    Vec2 origin;
    double range_m;
    double cos_half;  // cos(β/2 + tolerance)
    Vec2 axis;
    double cos_half2;
    int index;  // into the input vector
    int num_segments;
    double inv_2_pmin;  // 1 / (2 (z + p_min)), 1 / (2 (z + p_max))
    double inv_2_pmax;
    int dir_begin;  // into dirs_
  };

  void Prepare(const std::vector<Footprint>& footprints);
  // Appends the circles of the ordered pair (i = prepared a, j = prepared
  // b = overlap_[pos], a < b) that pass (g) and eq. (5) to circle_cands_.
  // Only the segments s < 64 whose bit is set in `segments` are tried (a
  // superset of those with circles); segments ≥ 64 all.
  void ProcessPair(int a, int pos, uint64_t segments);
  // ProcessPair for all candidate pairs with vectorised exact tests (AVX or
  // AVX-512; beams of at most four segments), in place of FilterEq5 +
  // ProcessPair: appends the same circle_cands_ in the same order.
  void ExactPairs();
  // Third footprints of all circle_cands_ (h)–(j): fills the empty `out`
  // with the circles with support, in order.
  void TestThirdFootprints(CircleCloud* out);
  struct CircleCand;
  // TestThirdFootprints' squared pass with AVX-512 (only called when the CPU
  // has it); returns the number of kept (circle, k).
  static int SquaredTangencyAvx512(const CircleCand* cands, int num_cands, const int* overlap,
                                   const uint64_t* adjacency, int words, const double* rec,
                                   double sigma, int* tri_circle, int* tri_k);
  // False when ProcessPair(a, b) certainly registers no circle.
  bool PairMayHaveCircle(int a, int b) const;
  // Fills row a of adjacency_ (bits b > a).
  void FillBoxRow(int a);
  // Appends to the candidate pairs (cand_pos_, cand_row_) the footprints
  // b > a overlapping a that pass PairMayHaveCircle's tests in float
  // (conservative), ascending. (With AVX or AVX-512 and beams of at most
  // four segments, Run does all rows in one Stage1Avx or Stage1Avx512 call
  // instead; the latter also sets cand_col_ and cand_segs_.)
  void PairStage1(int a);
  // Keeps the candidate pairs of which some segment may pass eq. (5) (float,
  // conservative) and sets their cand_seg_.
  void FilterEq5();

  CirclingOptions options_;
  bool avx_ = false;                // AVX paths (box pass, pair stage 1)
  bool avx512_ = false;             // AVX-512 paths
  std::vector<Prepared> prepared_;  // in input order
  std::vector<Vec2> dirs_;          // segment directions φ1 (unit vectors)
  // Upper-triangular overlap matrix of the prepared footprints' boxes (bit
  // b of row a set for overlapping b > a), one row of words_ 64-bit words
  // per footprint (np²/8 bytes).
  int words_ = 0;
  std::vector<uint64_t> adjacency_;
  // The rows of adjacency_ as ascending lists: footprints b > a overlapping
  // a are overlap_[overlap_begin_[a], overlap_begin_[a + 1]).
  std::vector<int> overlap_;
  std::vector<int> overlap_begin_;
  // Candidate pairs [0, num_cand_), ordered by (a, b): position of b in
  // overlap_, a, and the segments that may pass.
  std::vector<int> cand_pos_, cand_row_;
  std::vector<uint64_t> cand_seg_;
  // With AVX-512 also b and the segments s < 4 passing PairStage1's float
  // window test (bit s).
  std::vector<int> cand_col_, cand_segs_;
  int num_cand_ = 0;
  // Four segment directions (x, then y) per footprint, NaN-padded.
  std::vector<float> dir4_;
  bool eq5_pretest_ = false;  // every footprint has ≤ 4 segments
  // Circles of pairs passing (g) and eq. (5), in output order, with their
  // third-footprint candidates: overlap_[list_begin, list_end) are the k > j
  // overlapping i (the rest of i's list after j); those with bit k in row j
  // overlap j too.
  struct CircleCand {
    Vec2 center;
    double radius_m;
    int first, second, segment;  // prepared indices a, b; segment s
    int list_begin, list_end;
  };
  std::vector<CircleCand> circle_cands_;
  std::vector<int> tri_circle_, tri_k_;  // (circle, k) passing the squared (i)
  std::vector<int> support_;
  // Float copies (SoA, padded to whole 64-bit words) for the vectorised pair
  // filters: boxes rounded outwards, origins relative to the first prepared
  // footprint. They only reject pairs the exact tests would reject.
  std::vector<float> box_min_x_, box_max_x_, box_min_y_, box_max_y_;
  // (x, y, z, z², n+, n−, 1/(2(z + p_min)), 1/(2(z + p_max)), 0, 0) per
  // footprint, origins relative, then one all-NaN entry.
  std::vector<float> pair_f_;
  std::vector<float> dir_x_, dir_y_;  // dirs_ as floats
  // (x, y, z, 1/(2(z + p_min)), 1/(2(z + p_max)), axis x, y, cos_half2, four
  // segment directions x, then y (NaN-padded)) per footprint for
  // ExactPairs, absolute; its lane results (4 per candidate pair) and the
  // passing lanes.
  std::vector<double> pair_d_;
  std::vector<double> ex_radius_, ex_cx_, ex_cy_;
  std::vector<int> ex_ids_;
  std::vector<int> ex_lanes_;  // ExactLanesAvx512's (pair, segment) lanes
  double coord_tol_ = 0.0;     // error bound of pair_f_'s coordinate differences
  std::vector<Vec2> seg_rot_;  // Prepare's rotations (reused)
};

}  // namespace salient

#endif  // SALIENT_FEATURES_CIRCLING_H_
