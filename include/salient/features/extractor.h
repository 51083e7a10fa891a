// The feature front end: a sliding window of the last n sonar scans placed by
// their odometry poses, convex saliency circling + classification (salient
// point features) and arc-Hough line features, emitted relative to the newest
// robot pose (second paper, Fig. 7).
//
// Windowing policy (the filter must not see the same readings twice):
//  - Every reading in the window carries a `consumed` flag. Circling and line
//    extraction run on the unconsumed readings only.
//  - A hypothesis (circle group or line) is emitted once it is *mature*: the
//    newest scan adds no reading to it (the robot has moved past, so more
//    evidence is unlikely) or it holds a reading of the oldest scan of a full
//    window (the evidence is about to slide out). Until then it is recomputed
//    each scan and nothing is emitted, so nothing is counted twice.
//  - On emission, every reading the hypothesis used (i, j and the confirming
//    k of each circle of the group; the supporting readings of a line) is
//    consumed. Each reading therefore contributes to at most one emitted
//    observation, and successive observations of one landmark are built from
//    disjoint data: statistically independent up to the odometry they share.
//  - Point features are extracted first; lines use what they leave.
// Flush() emits the hypotheses that are still immature (end of a run).
#ifndef SALIENT_FEATURES_EXTRACTOR_H_
#define SALIENT_FEATURES_EXTRACTOR_H_

#include <deque>
#include <vector>

#include "salient/features/circling.h"
#include "salient/features/classify.h"
#include "salient/features/line_extractor.h"
#include "salient/features/observation.h"
#include "salient/io/exploration_log.h"
#include "salient/sensors/sonar_ring.h"

namespace salient {

// What one AddScan saw, in the newest robot frame (for plots and tests).
struct ExtractionDetail {
  std::vector<Footprint> footprints;  // unconsumed echoes of the window
  CircleCloud cloud;                  // indices into footprints
  std::vector<SalientGroup> groups;   // all surviving groups
  std::vector<bool> group_emitted;    // per group
  std::vector<Vec2> points;           // per group: emitted (or would-be) point
  std::vector<LineFit> lines;         // all line hypotheses
  std::vector<bool> line_emitted;
  // Readings consumed by this call's observations: (scan number counted from
  // the first AddScan since construction or Reset, sonar index).
  std::vector<std::pair<long long, int>> consumed;
};

class FeatureExtractor {
 public:
  struct Options {
    int window_scans = 25;  // n collections (DESIGN §3)
    CirclingOptions circling;
    ClassifyOptions classify;
    LineExtractorOptions lines;
    // Emit the least-squares refined point (classify.h RefineGroup) instead
    // of the paper's centroid of circle centres; a group whose refinement
    // fails is not emitted. The range σ of the refinement is taken from the
    // ring, its radius bound from circling.p_max_m.
    bool refine_points = true;
    RefineOptions refine;
    bool extract_points = true;
    bool extract_lines = true;
  };

  // `ring` gives the mounts, the active set and β (footprints take β from it).
  explicit FeatureExtractor(const SonarRing& ring, const Options& options);

  // Adds one scan taken at `odom_pose` (odometry frame) and returns the
  // observations that matured, relative to that pose. Throws InputError when
  // the scan's width differs from the ring's size.
  FeatureObservations AddScan(const Pose2& odom_pose, const SonarScanRecord& scan,
                              ExtractionDetail* detail = nullptr);

  // Emits every hypothesis still in the window (relative to the newest pose)
  // and consumes its readings.
  FeatureObservations Flush(ExtractionDetail* detail = nullptr);

  // Forgets the window.
  void Reset() {
    window_.clear();
    scans_seen_ = 0;
  }

  const Options& options() const { return options_; }

 private:
  struct Scan {
    double t = 0.0;
    long long seq = 0;
    Pose2 odom;
    std::vector<double> ranges;  // per ring index
    std::vector<bool> consumed;
  };
  FeatureObservations Extract(bool flush, ExtractionDetail* detail);

  SonarRing ring_;
  Options options_;
  std::vector<int> active_;
  std::deque<Scan> window_;
  CirclingFast circling_;
  LineExtractor lines_;  // options_.lines as completed by the constructor
  long long scans_seen_ = 0;
};

// Range–bearing of a robot-frame point and its covariance from the point's
// covariance (J Σ Jᵀ, J = ∂(r, b)/∂p).
PointObservation MakePointObservation(double t, const Vec2& point_robot, const Mat2& cov_point,
                                      int num_circles);

}  // namespace salient

#endif  // SALIENT_FEATURES_EXTRACTOR_H_
