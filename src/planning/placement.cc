#include "salient/planning/placement.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <sstream>

#include "salient/io/error.h"
#include "salient/sim/random.h"

namespace salient {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << v;
  return s.str();
}

int Components4(const cv::Mat& mask) {
  cv::Mat labels;
  return cv::connectedComponents(mask, labels, 4, CV_32S) - 1;
}

}  // namespace

PlacementOptimizer::PlacementOptimizer(const Scene& scene, const ObservabilityField& field,
                                       const PlacementOptions& options)
    : field_(field), options_(options), criterion_(field.options().criterion) {
  const PlacementOptions& o = options_;
  if (!(o.cylinder_radius_m > o.min_radius_m && o.cylinder_radius_m < o.max_radius_m)) {
    throw InputError("placement: cylinder radius " + Fmt(o.cylinder_radius_m) +
                     " m outside (p_min, p_max) = (" + Fmt(o.min_radius_m) + ", " +
                     Fmt(o.max_radius_m) + ") m");
  }
  if (!(o.candidate_stride_m > 0.0)) throw InputError("placement: expected a positive stride");
  if (!(o.min_spacing_m >= 0.0) || !(o.clearance_gap_m >= 0.0) || !(o.prior_sigma_m > 0.0)) {
    throw InputError("placement: expected spacing, gap >= 0 and prior sigma > 0");
  }
  if (o.candidate_visibility_rays < 8) throw InputError("placement: expected >= 8 rays");
  const FloorPlan& plan = scene.plan();
  robot_radius_m_ =
      field.options().robot_radius_m > 0.0 ? field.options().robot_radius_m : plan.RobotRadius();
  block_radius_m_ = o.cylinder_radius_m + robot_radius_m_;
  const std::vector<Vec2>& wp = plan.route.waypoints;
  for (size_t i = 0; i + 1 < wp.size(); ++i) legs_.push_back({wp[i], wp[i + 1]});
  if (wp.size() == 1) legs_.push_back({wp[0], wp[0]});
  // Landmarks usable somewhere in the operating area (one nobody sees there
  // cannot be confused with a cylinder).
  for (const LandmarkFootprint& fp : field.footprints()) {
    if (!fp.is_line) fixed_points_.push_back(field.landmarks().points[fp.index].position);
  }
  for (const Circle& c : scene.cylinders()) fixed_points_.push_back(c.center);
  if (o.spacing_from_plan_corners) {
    for (const Corner& c : scene.corners()) {
      if (c.kind == SurfaceKind::kConvexCorner) fixed_points_.push_back(c.point);
    }
  }
  BuildOffsets();
  BuildCandidates(scene);
  base_state_ = ComputeBaseState();
  const State& base = base_state_;
  base_objective_ = base.objective;
  base_gain_.resize(candidates_.size());
  for (size_t i = 0; i < candidates_.size(); ++i) {
    base_gain_[i] = GainOf(static_cast<int>(i), base);
  }
  by_base_gain_.resize(candidates_.size());
  for (size_t i = 0; i < candidates_.size(); ++i) by_base_gain_[i] = static_cast<int>(i);
  std::stable_sort(by_base_gain_.begin(), by_base_gain_.end(),
                   [&](int a, int b) { return base_gain_[b] < base_gain_[a]; });
}

void PlacementOptimizer::BuildOffsets() {
  const FieldGrid& grid = field_.grid();
  const ObservabilityOptions& fo = field_.options();
  const double res = grid.resolution_m;
  const int n = static_cast<int>(std::ceil(fo.max_range_m / res));
  const int rays = options_.candidate_visibility_rays;
  const double bin = kTwoPi / rays;
  const Mat2 prior = options_.prior_sigma_m * options_.prior_sigma_m * Mat2::Identity();
  const Mat2 R = Eigen::Vector2d(fo.range_sigma_m * fo.range_sigma_m,
                                 fo.bearing_sigma_rad * fo.bearing_sigma_rad)
                     .asDiagonal();
  offsets_.clear();
  for (int dr = -n; dr <= n; ++dr) {
    for (int dc = -n; dc <= n; ++dc) {
      const Vec2 d(dc * res, -dr * res);
      const double dist = d.norm();
      if (dist < fo.min_range_m || dist > fo.max_range_m) continue;
      double angle = std::atan2(d.y(), d.x());
      if (angle < 0.0) angle += kTwoPi;
      Offset off;
      off.linear = dr * grid.cols + dc;
      off.dr = dr;
      off.dc = dc;
      off.dist = static_cast<float>(dist);
      off.bin0 = std::min(rays - 1, static_cast<int>(angle / bin));
      off.bin1 = (off.bin0 + 1) % rays;
      off.information = PointLandmarkInformation(d, Vec2::Zero(), prior, R);
      offsets_.push_back(off);
    }
  }
}

void PlacementOptimizer::BuildCandidates(const Scene& scene) {
  const FieldGrid& grid = field_.grid();
  const FloorPlan& plan = scene.plan();
  const PlacementOptions& o = options_;
  const double res = grid.resolution_m;
  const double need_clearance = o.cylinder_radius_m + o.clearance_gap_m;
  // Distance (cells) to the nearest operating-area cell.
  cv::Mat outside;
  cv::compare(field_.operating_area(), 0, outside, cv::CMP_EQ);
  cv::Mat to_area;
  cv::distanceTransform(outside, to_area, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const int stride = std::max(1, static_cast<int>(std::lround(o.candidate_stride_m / res)));
  const cv::Mat& area = field_.operating_area();
  for (int r = stride / 2; r < grid.rows; r += stride) {
    for (int c = stride / 2; c < grid.cols; c += stride) {
      if (to_area.at<float>(r, c) * res > robot_radius_m_ + res) continue;
      const Vec2 q = grid.CellCenter(r, c);
      if (scene.InsideSolid(q) || scene.Clearance(q) < need_clearance) continue;
      bool ok = true;
      for (const KeepOutZone& z : plan.keep_out) {
        if (z.polygon.Contains(q)) ok = false;
        for (const Segment& e : z.polygon.Edges()) {
          if (DistanceToSegment(q, e) < need_clearance) ok = false;
        }
      }
      for (const Segment& leg : legs_) {
        if (DistanceToSegment(q, leg) < block_radius_m_) ok = false;
      }
      for (const Vec2& p : fixed_points_) {
        if ((p - q).norm() < o.min_spacing_m) ok = false;
      }
      if (!ok) continue;
      PlacementCandidate cand;
      cand.position = q;
      cand.cell = grid.Index(r, c);
      candidates_.push_back(cand);
      if (!KeepsConnected(static_cast<int>(candidates_.size()) - 1, area)) {
        candidates_.pop_back();
        continue;
      }
      const std::vector<float> profile =
          VisibilityProfile(scene, q, field_.options().max_range_m, o.candidate_visibility_rays,
                            field_.options().occlusion_tolerance_m);
      std::vector<int> fp;
      for (size_t k = 0; k < offsets_.size(); ++k) {
        const Offset& off = offsets_[k];
        const int rr = r + off.dr, cc = c + off.dc;
        if (rr < 0 || cc < 0 || rr >= grid.rows || cc >= grid.cols) continue;
        if (!field_.InArea(cand.cell + off.linear)) continue;
        if (off.dist > std::min(profile[off.bin0], profile[off.bin1])) continue;
        fp.push_back(static_cast<int>(k));
      }
      footprints_.push_back(std::move(fp));
    }
  }
  assert(footprints_.size() == candidates_.size());
}

PlacementOptimizer::State PlacementOptimizer::BaseState() const { return base_state_; }

PlacementOptimizer::State PlacementOptimizer::ComputeBaseState() const {
  State s;
  const int n = field_.grid().size();
  s.information = field_.information();
  if (field_.HasRun()) s.run_information.assign(n, PoseInformation{});
  s.able.assign(n, 0);
  s.gain.assign(n, 0.0);
  int cells = 0;
  double info = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!field_.InArea(i)) continue;
    if (field_.RunNear(i)) {
      s.run_information[i] = field_.RunInformation(i) + field_.SurveyedInformation(i);
    }
    s.able[i] = Able(s, i, s.information[i], PoseInformation{}) ? 1 : 0;
    s.gain[i] = criterion_.InformationGain(s.information[i]);
    cells += s.able[i];
    info += s.gain[i];
  }
  s.objective.slam_able_cells = cells;
  s.objective.total_information = info;
  s.objective.slam_able_fraction =
      field_.AreaCells() > 0 ? static_cast<double>(cells) / field_.AreaCells() : 0.0;
  return s;
}

PlacementOptimizer::State PlacementOptimizer::StateWith(const std::vector<int>& ids) const {
  State s = BaseState();
  for (int id : ids) Apply(id, &s);
  return s;
}

PlacementOptimizer::Gain PlacementOptimizer::GainOf(int candidate, const State& state) const {
  Gain g;
  const int base = candidates_[candidate].cell;
  for (int k : footprints_[candidate]) {
    const Offset& off = offsets_[k];
    const int idx = base + off.linear;
    const PoseInformation J = state.information[idx] + off.information;
    g.cells += (Able(state, idx, J, off.information) ? 1 : 0) - state.able[idx];
    g.information += criterion_.InformationGain(J) - state.gain[idx];
  }
  return g;
}

void PlacementOptimizer::Apply(int candidate, State* state) const {
  const int base = candidates_[candidate].cell;
  for (int k : footprints_[candidate]) {
    const Offset& off = offsets_[k];
    const int idx = base + off.linear;
    state->information[idx] += off.information;
    if (options_.surveyed_cylinders && field_.RunNear(idx)) {
      state->run_information[idx] += off.information;
    }
    const unsigned char able =
        Able(*state, idx, state->information[idx], PoseInformation{}) ? 1 : 0;
    const double gain = criterion_.InformationGain(state->information[idx]);
    state->objective.slam_able_cells += able - state->able[idx];
    state->objective.total_information += gain - state->gain[idx];
    state->able[idx] = able;
    state->gain[idx] = gain;
  }
  state->objective.slam_able_fraction =
      field_.AreaCells() > 0
          ? static_cast<double>(state->objective.slam_able_cells) / field_.AreaCells()
          : 0.0;
}

cv::Mat PlacementOptimizer::BlockedMask(const std::vector<int>& ids) const {
  cv::Mat free = field_.operating_area().clone();
  const FieldGrid& grid = field_.grid();
  for (int id : ids) {
    const int r0 = candidates_[id].cell / grid.cols;
    const int c0 = candidates_[id].cell % grid.cols;
    const int w = static_cast<int>(std::ceil(block_radius_m_ / grid.resolution_m)) + 1;
    for (int r = std::max(0, r0 - w); r <= std::min(grid.rows - 1, r0 + w); ++r) {
      for (int c = std::max(0, c0 - w); c <= std::min(grid.cols - 1, c0 + w); ++c) {
        if ((grid.CellCenter(r, c) - candidates_[id].position).norm() < block_radius_m_) {
          free.at<uint8_t>(r, c) = 0;
        }
      }
    }
  }
  return free;
}

bool PlacementOptimizer::KeepsConnected(int candidate, const cv::Mat& free) const {
  const FieldGrid& grid = field_.grid();
  const double res = grid.resolution_m;
  const Vec2 q = candidates_[candidate].position;
  const int r0 = candidates_[candidate].cell / grid.cols;
  const int c0 = candidates_[candidate].cell % grid.cols;
  const double ring_out = block_radius_m_ + 1.5 * res;
  const int w = static_cast<int>(std::ceil(ring_out / res)) + 1;
  const int ra = std::max(0, r0 - w), rb = std::min(grid.rows - 1, r0 + w);
  const int ca = std::max(0, c0 - w), cb = std::min(grid.cols - 1, c0 + w);
  // Ring test: a 4-path through the disc enters and leaves it through the
  // ring (width ≥ one cell), so when the free ring cells are 4-connected
  // among themselves no component of `free` splits.
  cv::Mat ring(rb - ra + 1, cb - ca + 1, CV_8U, cv::Scalar(0));
  bool disc_free = false;
  int ring_cells = 0;
  for (int r = ra; r <= rb; ++r) {
    for (int c = ca; c <= cb; ++c) {
      if (!free.at<uint8_t>(r, c)) continue;
      const double d = (grid.CellCenter(r, c) - q).norm();
      if (d < block_radius_m_) {
        disc_free = true;
      } else if (d < ring_out) {
        ring.at<uint8_t>(r - ra, c - ca) = 255;
        ++ring_cells;
      }
    }
  }
  if (!disc_free) return true;
  if (ring_cells == 0) return false;  // the disc would swallow a whole component
  if (Components4(ring) == 1) return true;
  // Global test.
  cv::Mat after = free.clone();
  for (int r = ra; r <= rb; ++r) {
    for (int c = ca; c <= cb; ++c) {
      if ((grid.CellCenter(r, c) - q).norm() < block_radius_m_) after.at<uint8_t>(r, c) = 0;
    }
  }
  return Components4(after) <= Components4(free);
}

bool PlacementOptimizer::Spaced(int candidate, const std::vector<int>& chosen) const {
  for (int id : chosen) {
    if (id == candidate) return false;
    if ((candidates_[id].position - candidates_[candidate].position).norm() <
        options_.min_spacing_m) {
      return false;
    }
  }
  return true;
}

PlacementObjective PlacementOptimizer::Evaluate(const std::vector<int>& ids) const {
  // Sorted, so that a set's figures do not depend on the choice order.
  std::vector<int> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  const State s = StateWith(sorted);
  // Re-sum in cell order so that every method reports identical figures.
  PlacementObjective obj;
  double info = 0.0;
  for (int i = 0; i < field_.grid().size(); ++i) {
    if (!field_.InArea(i)) continue;
    obj.slam_able_cells += s.able[i];
    info += s.gain[i];
  }
  obj.total_information = info;
  obj.slam_able_fraction =
      field_.AreaCells() > 0 ? static_cast<double>(obj.slam_able_cells) / field_.AreaCells() : 0.0;
  return obj;
}

std::string PlacementOptimizer::CheckSet(const std::vector<int>& ids) const {
  cv::Mat free = field_.operating_area().clone();
  std::vector<int> prev;
  for (size_t i = 0; i < ids.size(); ++i) {
    const int id = ids[i];
    if (id < 0 || id >= static_cast<int>(candidates_.size())) {
      return "candidate id " + std::to_string(id) + " out of range";
    }
    for (int p : prev) {
      const double d = (candidates_[p].position - candidates_[id].position).norm();
      if (d < options_.min_spacing_m) {
        return "candidate " + std::to_string(id) + " is " + Fmt(d) + " m from candidate " +
               std::to_string(p) + " (min " + Fmt(options_.min_spacing_m) + " m)";
      }
    }
    if (!KeepsConnected(id, free)) {
      return "candidate " + std::to_string(id) + " disconnects the operating area";
    }
    prev.push_back(id);
    free = BlockedMask(prev);
  }
  return "";
}

PlacementResult PlacementOptimizer::Finish(const std::string& method, int k,
                                           const std::vector<int>& ids) const {
  PlacementResult r;
  r.method = method;
  r.candidates = ids;
  for (int id : ids) r.positions.push_back(candidates_[id].position);
  r.before = base_objective_;
  r.after = Evaluate(ids);
  r.requested_k = k;
  return r;
}

std::vector<int> PlacementOptimizer::GreedyFrom(int k, int first, int* evaluations) const {
  struct Entry {
    Gain gain;
    int id;
    int stamp;
  };
  auto worse = [](const Entry& a, const Entry& b) {
    if (a.gain < b.gain) return true;
    if (b.gain < a.gain) return false;
    return a.id > b.id;  // ties: the lower id first
  };
  State state = BaseState();
  cv::Mat free = field_.operating_area().clone();
  std::vector<int> chosen;
  if (first >= 0 && k > 0) {  // every candidate is valid on its own
    Apply(first, &state);
    chosen.push_back(first);
    free = BlockedMask(chosen);
  }
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> queue(worse);
  for (size_t i = 0; i < candidates_.size(); ++i) {
    if (static_cast<int>(i) != first) queue.push({base_gain_[i], static_cast<int>(i), 0});
  }
  while (static_cast<int>(chosen.size()) < k && !queue.empty()) {
    Entry e = queue.top();
    queue.pop();
    if (!Spaced(e.id, chosen)) continue;  // the set only grows: invalid for good
    if (e.stamp != static_cast<int>(chosen.size())) {
      e.gain = GainOf(e.id, state);
      e.stamp = static_cast<int>(chosen.size());
      ++*evaluations;
      queue.push(e);
      continue;
    }
    if (!KeepsConnected(e.id, free)) continue;
    Apply(e.id, &state);
    chosen.push_back(e.id);
    free = BlockedMask(chosen);
  }
  return chosen;
}

PlacementResult PlacementOptimizer::Greedy(int k) const {
  int evaluations = static_cast<int>(candidates_.size());
  const std::vector<int> chosen = GreedyFrom(k, -1, &evaluations);
  PlacementResult r = Finish("greedy", k, chosen);
  r.gain_evaluations = evaluations;
  return r;
}

void PlacementOptimizer::SwapSearch(std::vector<int>* chosen, PlacementResult* result) const {
  for (int round = 0; round < options_.swap_rounds; ++round) {
    bool improved = false;
    for (size_t i = 0; i < chosen->size(); ++i) {
      std::vector<int> others;
      for (size_t j = 0; j < chosen->size(); ++j) {
        if (j != i) others.push_back((*chosen)[j]);
      }
      const State state = StateWith(others);
      const cv::Mat free = BlockedMask(others);
      Gain best_gain = GainOf((*chosen)[i], state);
      ++result->gain_evaluations;
      int best = -1;
      int evaluated = 0;
      for (int a : by_base_gain_) {
        // Gains on the empty set bound gains on larger sets for the
        // (submodular) information term; the cell count only approximately.
        if (evaluated >= options_.swap_min_evaluations && !(best_gain < base_gain_[a])) break;
        if (a == (*chosen)[i] || !Spaced(a, others)) continue;
        const Gain g = GainOf(a, state);
        ++evaluated;
        ++result->gain_evaluations;
        if (best_gain < g && KeepsConnected(a, free)) {
          best = a;
          best_gain = g;
        }
      }
      if (best >= 0) {
        (*chosen)[i] = best;
        ++result->swaps;
        improved = true;
      }
    }
    if (!improved) break;
  }
}

PlacementResult PlacementOptimizer::Optimize(int k) const {
  // Starts: the plain greedy, then greedy forced to open with each of the
  // next-best (by gain on the empty set) candidates that are spaced apart
  // from the earlier openers; each is refined by swaps, the best is kept.
  std::vector<int> openers = {-1};
  std::vector<int> spaced;
  for (int a : by_base_gain_) {
    if (static_cast<int>(openers.size()) >= std::max(1, options_.greedy_starts)) break;
    if (!Spaced(a, spaced)) continue;
    spaced.push_back(a);
    if (spaced.size() > 1) openers.push_back(a);  // the first is the plain greedy's pick
  }
  PlacementResult best;
  bool have = false;
  int evaluations = static_cast<int>(candidates_.size());
  for (int first : openers) {
    std::vector<int> chosen = GreedyFrom(k, first, &evaluations);
    PlacementResult r;
    SwapSearch(&chosen, &r);
    evaluations += r.gain_evaluations;
    PlacementResult out = Finish("greedy+swap", k, chosen);
    out.swaps = r.swaps;
    if (!have || best.after < out.after) {
      best = out;
      have = true;
    }
  }
  best.gain_evaluations = evaluations;
  return best;
}

PlacementResult PlacementOptimizer::OptimizeForFraction(double target) const {
  if (base_objective_.slam_able_fraction >= target) {
    PlacementResult r = Finish("greedy+swap", 0, {});
    r.target_reached = true;
    return r;
  }
  // Lazy greedy is deterministic, so Greedy(j) is the first j picks of
  // Greedy(max_k): find the greedy k, then try smaller k with local search.
  const PlacementResult full = Greedy(options_.max_k);
  int k_greedy = -1;
  for (size_t j = 1; j <= full.candidates.size(); ++j) {
    const std::vector<int> prefix(full.candidates.begin(), full.candidates.begin() + j);
    if (Evaluate(prefix).slam_able_fraction >= target) {
      k_greedy = static_cast<int>(j);
      break;
    }
  }
  if (k_greedy < 0) {
    PlacementResult r = Optimize(options_.max_k);
    r.target_reached = r.after.slam_able_fraction >= target;
    return r;
  }
  PlacementResult best = Optimize(k_greedy);
  for (int k = k_greedy - 1; k >= 1; --k) {
    PlacementResult r = Optimize(k);
    if (r.after.slam_able_fraction < target) break;
    best = r;
  }
  best.target_reached = best.after.slam_able_fraction >= target;
  return best;
}

PlacementResult PlacementOptimizer::Exhaustive(int k) const {
  const int n = static_cast<int>(candidates_.size());
  std::vector<int> best_set;
  PlacementObjective best_obj;
  bool have_best = false;
  int evaluations = 0;
  std::vector<int> current;
  State state = BaseState();
  // Undo log per depth: (cell, old information and run information, old
  // able, old gain).
  struct Undo {
    int idx;
    PoseInformation information, run_information;
    unsigned char able;
    double gain;
  };
  std::vector<cv::Mat> free_stack{field_.operating_area().clone()};
  const int target = std::min(k, n);
  std::function<void(int)> recurse = [&](int start) {
    // Every valid subset of size ≤ k is a leaf (a size-k set may not exist).
    ++evaluations;
    if (!have_best || best_obj < state.objective) {
      best_obj = state.objective;
      best_set = current;
      have_best = true;
    }
    if (static_cast<int>(current.size()) == target) return;
    for (int a = start; a < n; ++a) {
      if (!Spaced(a, current)) continue;
      if (!KeepsConnected(a, free_stack.back())) continue;
      std::vector<Undo> undo;
      undo.reserve(footprints_[a].size());
      const PlacementObjective saved = state.objective;
      const int base = candidates_[a].cell;
      for (int off : footprints_[a]) {
        const int idx = base + offsets_[off].linear;
        const PoseInformation run =
            field_.RunNear(idx) ? state.run_information[idx] : PoseInformation{};
        undo.push_back({idx, state.information[idx], run, state.able[idx], state.gain[idx]});
      }
      Apply(a, &state);
      current.push_back(a);
      free_stack.push_back(BlockedMask(current));
      recurse(a + 1);
      free_stack.pop_back();
      current.pop_back();
      for (const Undo& u : undo) {
        state.information[u.idx] = u.information;
        if (field_.RunNear(u.idx)) state.run_information[u.idx] = u.run_information;
        state.able[u.idx] = u.able;
        state.gain[u.idx] = u.gain;
      }
      state.objective = saved;
    }
  };
  recurse(0);
  PlacementResult r = Finish("exhaustive", k, best_set);
  r.gain_evaluations = evaluations;
  return r;
}

PlacementResult PlacementOptimizer::RandomPlacement(int k, uint64_t seed) const {
  Rng rng(seed);
  std::vector<int> order(candidates_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) {
    const int j = std::min(i, static_cast<int>(rng.Uniform() * (i + 1)));
    std::swap(order[i], order[j]);
  }
  std::vector<int> chosen;
  cv::Mat free = field_.operating_area().clone();
  for (int id : order) {
    if (static_cast<int>(chosen.size()) >= k) break;
    if (!Spaced(id, chosen) || !KeepsConnected(id, free)) continue;
    chosen.push_back(id);
    free = BlockedMask(chosen);
  }
  return Finish("random", k, chosen);
}

PlacementResult PlacementOptimizer::WeakAreaCentroids(const std::vector<WeakArea>& areas,
                                                      int k) const {
  std::vector<int> chosen;
  cv::Mat free = field_.operating_area().clone();
  const int limit = k >= 0 ? k : static_cast<int>(areas.size());
  for (const WeakArea& area : areas) {
    if (static_cast<int>(chosen.size()) >= limit) break;
    std::vector<int> order(candidates_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return (candidates_[a].position - area.centroid).squaredNorm() <
             (candidates_[b].position - area.centroid).squaredNorm();
    });
    for (int id : order) {
      if (!Spaced(id, chosen) || !KeepsConnected(id, free)) continue;
      chosen.push_back(id);
      free = BlockedMask(chosen);
      break;
    }
  }
  return Finish("weak_area_centroids", limit, chosen);
}

}  // namespace salient
