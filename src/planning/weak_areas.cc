#include "salient/planning/weak_areas.h"

#include <algorithm>
#include <cassert>
#include <opencv2/imgproc.hpp>

namespace salient {

const char* ToString(WeakReason reason) {
  switch (reason) {
    case WeakReason::kNoLandmark:
      return "no_landmark";
    case WeakReason::kOneLandmark:
      return "one_landmark";
    case WeakReason::kDegenerateGeometry:
      return "degenerate_geometry";
    case WeakReason::kRunUncertain:
      return "run_uncertain";
  }
  return "?";
}

WeakReason WeakReasonOf(int usable_count) {
  if (usable_count <= 0) return WeakReason::kNoLandmark;
  if (usable_count == 1) return WeakReason::kOneLandmark;
  return WeakReason::kDegenerateGeometry;
}

WeakReason WeakReasonOf(const ObservabilityField& field, int index) {
  if (field.PredictedAble(index)) return WeakReason::kRunUncertain;
  return WeakReasonOf(field.UsableCount(index));
}

WeakAreaMap FindWeakAreas(const ObservabilityField& field, const WeakAreaOptions& options) {
  const FieldGrid& grid = field.grid();
  const double res = grid.resolution_m;
  WeakAreaMap out;
  out.weak_mask = cv::Mat(grid.rows, grid.cols, CV_8U, cv::Scalar(0));
  int weak = 0;
  for (int r = 0; r < grid.rows; ++r) {
    uint8_t* row = out.weak_mask.ptr<uint8_t>(r);
    for (int c = 0; c < grid.cols; ++c) {
      const int idx = grid.Index(r, c);
      if (field.InArea(idx) && !field.SlamAble(idx)) {
        row[c] = 255;
        ++weak;
      }
    }
  }
  out.weak_fraction = field.AreaCells() > 0 ? static_cast<double>(weak) / field.AreaCells() : 0.0;

  cv::Mat labels, stats, centroids;
  const int n =
      cv::connectedComponentsWithStats(out.weak_mask, labels, stats, centroids, 8, CV_32S);
  std::vector<WeakArea> areas(std::max(0, n - 1));
  for (int i = 1; i < n; ++i) {
    WeakArea& a = areas[i - 1];
    a.label = i;
    a.bbox = Box2::Invalid();
  }
  std::vector<Vec2> sums(areas.size(), Vec2::Zero());
  for (int r = 0; r < grid.rows; ++r) {
    const int* lrow = labels.ptr<int>(r);
    for (int c = 0; c < grid.cols; ++c) {
      const int l = lrow[c];
      if (l <= 0) continue;
      WeakArea& a = areas[l - 1];
      const Vec2 q = grid.CellCenter(r, c);
      ++a.cells;
      sums[l - 1] += q;
      a.bbox.Extend(q - Vec2::Constant(0.5 * res));
      a.bbox.Extend(q + Vec2::Constant(0.5 * res));
      ++a.reason_cells[static_cast<int>(WeakReasonOf(field, grid.Index(r, c)))];
    }
  }
  std::vector<int> relabel(n, 0);
  for (size_t i = 0; i < areas.size(); ++i) {
    WeakArea& a = areas[i];
    assert(a.cells == stats.at<int>(static_cast<int>(i) + 1, cv::CC_STAT_AREA));
    a.area_m2 = a.cells * res * res;
    a.centroid = sums[i] / a.cells;
    int best = 0;
    for (int k = 1; k < kNumWeakReasons; ++k) {
      if (a.reason_cells[k] > a.reason_cells[best]) best = k;
    }
    a.reason = static_cast<WeakReason>(best);
  }
  std::vector<WeakArea> kept;
  for (const WeakArea& a : areas) {
    if (a.area_m2 >= options.min_area_m2) kept.push_back(a);
  }
  std::stable_sort(kept.begin(), kept.end(), [](const WeakArea& x, const WeakArea& y) {
    return x.cells != y.cells ? x.cells > y.cells : x.label < y.label;
  });
  for (size_t i = 0; i < kept.size(); ++i) {
    relabel[kept[i].label] = static_cast<int>(i) + 1;
    kept[i].label = static_cast<int>(i) + 1;
  }
  out.labels = cv::Mat(grid.rows, grid.cols, CV_32S, cv::Scalar(0));
  for (int r = 0; r < grid.rows; ++r) {
    const int* lrow = labels.ptr<int>(r);
    int* orow = out.labels.ptr<int>(r);
    for (int c = 0; c < grid.cols; ++c) orow[c] = lrow[c] > 0 ? relabel[lrow[c]] : 0;
  }
  out.areas = std::move(kept);
  return out;
}

}  // namespace salient
