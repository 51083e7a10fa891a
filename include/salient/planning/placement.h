// Cylinder placement (DESIGN §5): choose k cylinders that make most of the
// operating area SLAM-able. A cylinder at c is what SLAM will map: a point
// landmark at c with a small prior covariance, usable wherever the field's
// visibility rules allow (it is a new point landmark of the field; its own
// occlusion of other landmarks is neglected).
//
// Objective (lexicographic): the number of SLAM-able cells of the operating
// area (ObservabilityField::SlamAble, with the placed cylinders as surveyed
// landmarks, so they also count in the run test near the run's path, unless
// surveyed_cylinders is false; the fraction quantised to a cell) first, then
// Σ_cells log det(I + D J D) (information gain, nats). The evaluation domain is
// the field's operating area as computed (cells a placed cylinder makes
// undrivable still count).
//
// Constraints on a placement (all checked on the field's grid):
//   - candidates are cell centres on a stride (candidate_stride_m) at most
//     one robot radius + one cell from the operating area, with clearance
//     ≥ radius + clearance_gap_m from walls, furniture and plan cylinders, the
//     disc (radius + clearance_gap_m) outside every keep-out zone;
//   - the cylinder keeps ≥ cylinder radius + robot radius from every route leg
//     (every waypoint and leg stays drivable);
//   - the operating area without the discs of radius (cylinder radius + robot
//     radius) around all placed cylinders stays one 4-connected component
//     (so no room is cut off and the route stays connected);
//   - cylinders are ≥ min_spacing_m from each other, from the landmark map's
//     point landmarks usable in the operating area and the plan's cylinders (and optionally its
//     convex corners), so data association stays unambiguous.
#ifndef SALIENT_PLANNING_PLACEMENT_H_
#define SALIENT_PLANNING_PLACEMENT_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "salient/planning/observability_field.h"
#include "salient/planning/weak_areas.h"
#include "salient/world/floor_plan.h"
#include "salient/world/scene.h"

namespace salient {

struct PlacementOptions {
  // Cylinder radius (metres); must lie in (min_radius_m, max_radius_m), the
  // FPA circle radius range (p_min, p_max) so that the extractor sees it.
  double cylinder_radius_m = 0.1;
  double min_radius_m = 0.03;
  double max_radius_m = 0.3;
  // Extra clearance from surfaces and keep-out zones beyond the radius.
  double clearance_gap_m = 0.05;
  // Spacing of the candidate lattice (metres; rounded to whole cells).
  double candidate_stride_m = 0.2;
  // Minimum distance between a cylinder and any other point landmark.
  double min_spacing_m = 1.0;
  bool spacing_from_plan_corners = false;
  // Prior σ of a placed cylinder's landmark (metres): P_l = σ² I.
  double prior_sigma_m = 0.02;
  // The placed cylinders are surveyed landmarks (the SLAM knows their planned
  // centres), so near the run's path they count in the field's run test.
  // False: unknown landmarks, which cannot help where the run was blind on
  // its first pass; they count in the prediction only.
  bool surveyed_cylinders = true;
  // Visibility sweep from each candidate (rays).
  int candidate_visibility_rays = 720;
  // Local search: rounds over the chosen set, and how many alternatives are
  // evaluated at least per chosen cylinder (beyond them the search stops once
  // no remaining candidate's gain on the empty set can beat the best swap).
  int swap_rounds = 4;
  int swap_min_evaluations = 32;
  // Optimize runs greedy + swaps from this many openers (the plain greedy,
  // then greedy forced to start at the next-best spaced-apart candidates) and
  // keeps the best: the cell count is not submodular (a bare area needs two
  // new landmarks), so one greedy run can miss pairs.
  int greedy_starts = 6;
  // Largest k tried by the target-fraction mode.
  int max_k = 40;
};

// The objective value; operator< is lexicographic (cells, then information).
struct PlacementObjective {
  int slam_able_cells = 0;
  double slam_able_fraction = 0.0;
  double total_information = 0.0;  // Σ log det(I + D J D) over the area (nats)

  bool operator<(const PlacementObjective& o) const {
    return slam_able_cells != o.slam_able_cells ? slam_able_cells < o.slam_able_cells
                                                : total_information < o.total_information;
  }
};

struct PlacementCandidate {
  Vec2 position = Vec2::Zero();
  int cell = -1;  // FieldGrid index
};

struct PlacementResult {
  std::string method;           // "greedy", "greedy+swap", "exhaustive", "random", ...
  std::vector<int> candidates;  // ids into PlacementOptimizer::candidates(), in choice order
  std::vector<Vec2> positions;  // cylinder centres (plan frame)
  PlacementObjective before;    // field alone
  PlacementObjective after;     // with the cylinders
  int requested_k = 0;          // fewer were placed when no valid candidate remained
  bool target_reached = false;  // target-fraction mode only
  int gain_evaluations = 0;     // candidate gain evaluations (work measure)
  int swaps = 0;                // accepted swaps
};

class PlacementOptimizer {
 public:
  // Builds the candidate set for `field` (which must have been computed on
  // `scene`'s plan and must outlive the optimizer; `scene` is only used here). Throws InputError on
  // bad options (radius outside (min_radius_m, max_radius_m), non-positive stride, ...).
  PlacementOptimizer(const Scene& scene, const ObservabilityField& field,
                     const PlacementOptions& options);

  const std::vector<PlacementCandidate>& candidates() const { return candidates_; }
  const PlacementOptions& options() const { return options_; }
  const ObservabilityField& field() const { return field_; }

  // Returns the objective of the field alone.
  PlacementObjective Baseline() const { return base_objective_; }
  // Returns the objective with the given candidates placed (no validity check).
  PlacementObjective Evaluate(const std::vector<int>& ids) const;
  // Returns "" when the set satisfies every constraint, else the first
  // violation ("candidate 3 is 0.6 m from candidate 1 (min 1.0 m)", ...).
  std::string CheckSet(const std::vector<int>& ids) const;

  // Greedy with lazy evaluation (priority queue of stale gains; a popped
  // candidate is re-evaluated until it stays on top).
  PlacementResult Greedy(int k) const;
  // Greedy, then swap-based local search: each chosen cylinder is replaced by
  // the best valid alternative while that improves the objective; repeated
  // from greedy_starts openers, the best result is returned.
  PlacementResult Optimize(int k) const;
  // Returns the smallest k (≤ max_k) for which Optimize reaches
  // slam_able_fraction ≥ target (target_reached = false and the max_k
  // placement when none does).
  PlacementResult OptimizeForFraction(double target) const;
  // Exhaustive search over all valid subsets of at most k candidates (the
  // oracle; small instances only: C(n, k) sets).
  PlacementResult Exhaustive(int k) const;
  // Baseline: k valid candidates drawn at random (seeded).
  PlacementResult RandomPlacement(int k, uint64_t seed) const;
  // Baseline: one cylinder per weak area, at the valid candidate nearest its
  // centroid (areas in the given order; at most k when k ≥ 0).
  PlacementResult WeakAreaCentroids(const std::vector<WeakArea>& areas, int k = -1) const;

 private:
  struct Offset {
    int linear;  // cell index delta
    int dr, dc;
    float dist;
    int bin0, bin1;  // visibility bins enclosing the direction
    PoseInformation information;
  };
  // Per-cell running state of the objective.
  struct State {
    std::vector<PoseInformation> information;
    // Near the run's path: P_run⁻¹ + surveyed information (the field's and
    // the placed cylinders', which are surveyed landmarks); empty when the
    // field has no run.
    std::vector<PoseInformation> run_information;
    std::vector<unsigned char> able;
    std::vector<double> gain;
    PlacementObjective objective;
  };
  struct Gain {
    int cells = 0;
    double information = 0.0;
    bool operator<(const Gain& o) const {
      return cells != o.cells ? cells < o.cells : information < o.information;
    }
  };

  // The objective's cell test: the field's SlamAble with information J and,
  // near the run's path, run-test information state.run_information[index]
  // + J_added (ObservabilityField::RunWeak; formed only when J passes).
  bool Able(const State& state, int index, const PoseInformation& J,
            const PoseInformation& J_added) const {
    return criterion_.SlamAble(J) &&
           (!field_.RunNear(index) || criterion_.SlamAble(state.run_information[index] + J_added));
  }
  void BuildOffsets();
  void BuildCandidates(const Scene& scene);
  State ComputeBaseState() const;
  State BaseState() const;
  State StateWith(const std::vector<int>& ids) const;
  Gain GainOf(int candidate, const State& state) const;
  void Apply(int candidate, State* state) const;
  cv::Mat BlockedMask(const std::vector<int>& ids) const;
  // Returns true when adding `candidate` to a set whose free area is `free`
  // (op area minus the set's discs) keeps it one component.
  bool KeepsConnected(int candidate, const cv::Mat& free) const;
  bool Spaced(int candidate, const std::vector<int>& chosen) const;
  std::vector<int> GreedyFrom(int k, int first, int* evaluations) const;
  PlacementResult Finish(const std::string& method, int k, const std::vector<int>& ids) const;
  void SwapSearch(std::vector<int>* chosen, PlacementResult* result) const;

  const ObservabilityField& field_;
  PlacementOptions options_;
  ObservabilityCriterion criterion_;
  double robot_radius_m_ = 0.25;
  double block_radius_m_ = 0.35;
  std::vector<Segment> legs_;
  std::vector<Vec2> fixed_points_;  // landmarks that constrain spacing
  std::vector<Offset> offsets_;
  std::vector<PlacementCandidate> candidates_;
  // Per candidate: indices into offsets_ of the cells where it is usable.
  std::vector<std::vector<int>> footprints_;
  std::vector<Gain> base_gain_;
  std::vector<int> by_base_gain_;  // candidate ids, best base gain first
  State base_state_;
  PlacementObjective base_objective_;
};

}  // namespace salient

#endif  // SALIENT_PLANNING_PLACEMENT_H_
