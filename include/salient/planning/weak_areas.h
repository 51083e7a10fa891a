// Weak SLAM-able areas (DESIGN §5): cells of the operating area where the
// pose is not observable with margin (ObservabilityCriterion: λ_min(D J D)
// below the threshold, or the run's own P_vv outside the reference there,
// ObservabilityField::RunWeak), grouped into 8-connected regions.
#ifndef SALIENT_PLANNING_WEAK_AREAS_H_
#define SALIENT_PLANNING_WEAK_AREAS_H_

#include <opencv2/core.hpp>
#include <vector>

#include "salient/geometry/shapes.h"
#include "salient/planning/observability_field.h"

namespace salient {

// Why a cell is weak.
enum class WeakReason {
  kNoLandmark,          // no usable landmark at all
  kOneLandmark,         // a single landmark: rank(J) ≤ 2, one direction unobservable
  kDegenerateGeometry,  // ≥ 2 landmarks, but J ill-conditioned (nearly collinear,
                        // too far, too uncertain)
  kRunUncertain,        // the prediction passes, but the run's own P_vv here was
                        // outside the reference (first pass: the area's landmarks
                        // were not mapped yet; ObservabilityField::RunWeak)
};
constexpr int kNumWeakReasons = 4;
const char* ToString(WeakReason reason);

// Returns the reason a cell with `usable_count` landmarks fails the
// prediction.
WeakReason WeakReasonOf(int usable_count);
// Returns the reason weak cell `index` of `field` is weak.
WeakReason WeakReasonOf(const ObservabilityField& field, int index);

struct WeakArea {
  int label = 0;  // 1-based, also the value in WeakAreaMap::labels
  int cells = 0;
  double area_m2 = 0.0;
  Vec2 centroid = Vec2::Zero();                 // plan frame, mean of the cell centres
  Box2 bbox;                                    // plan frame, cell extents
  WeakReason reason = WeakReason::kNoLandmark;  // the most frequent cell reason
                                                // (ties: the lower enum value)
  int reason_cells[kNumWeakReasons] = {};       // cells per reason, indexed by WeakReason
};

struct WeakAreaOptions {
  // Regions smaller than this (m²) are dropped (0 keeps every region).
  double min_area_m2 = 0.0;
};

struct WeakAreaMap {
  // CV_32S, grid-sized: region label (≥ 1) of each weak cell, 0 elsewhere;
  // dropped regions are 0 too.
  cv::Mat labels;
  // CV_8U: 255 at every weak cell of the operating area (before dropping).
  cv::Mat weak_mask;
  std::vector<WeakArea> areas;  // by decreasing area, then label; labels renumbered 1..n
  double weak_fraction = 0.0;   // weak cells / operating-area cells
};

// Returns the weak areas of the field (cv::connectedComponentsWithStats,
// 8-connectivity).
WeakAreaMap FindWeakAreas(const ObservabilityField& field, const WeakAreaOptions& options = {});

}  // namespace salient

#endif  // SALIENT_PLANNING_WEAK_AREAS_H_
