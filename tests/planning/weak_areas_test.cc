#include "salient/planning/weak_areas.h"

#include <gtest/gtest.h>

#include "salient/world/scene.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

FloorPlan Room(double w, double h) { return testing_support::RectangularRoom(w, h); }

PointLandmark Point(double x, double y, double sigma = 0.02) {
  PointLandmark l;
  l.position = Vec2(x, y);
  l.covariance = sigma * sigma * Mat2::Identity();
  return l;
}

ObservabilityOptions Options(double max_range) {
  ObservabilityOptions o;
  o.resolution_m = 0.1;
  o.padding_m = 0.2;
  o.max_range_m = max_range;
  return o;
}

TEST(WeakAreasTest, EmptyRoomIsOneAreaWithoutLandmarks) {
  const FloorPlan plan = Room(3.0, 2.0);
  const Scene scene(plan);
  const ObservabilityField field(scene, LandmarkMap{}, Options(3.0));
  const WeakAreaMap weak = FindWeakAreas(field);
  ASSERT_EQ(weak.areas.size(), 1u);
  const WeakArea& a = weak.areas[0];
  EXPECT_EQ(a.reason, WeakReason::kNoLandmark);
  EXPECT_EQ(a.cells, field.AreaCells());
  EXPECT_NEAR(a.area_m2, field.AreaM2(), 1e-9);
  // Drivable cell centres x ∈ [0.25, 2.75], y ∈ [0.25, 1.75] (clearance ≥
  // 0.25 m, inclusive): 26 × 16 cells of 0.1 m.
  EXPECT_EQ(a.cells, 26 * 16);
  EXPECT_NEAR(a.centroid.x(), 1.5, 0.06);
  EXPECT_NEAR(a.centroid.y(), 1.0, 0.06);
  EXPECT_NEAR(a.bbox.min.x(), 0.25, 0.1);
  EXPECT_NEAR(a.bbox.max.y(), 1.75, 0.1);
  EXPECT_DOUBLE_EQ(weak.weak_fraction, 1.0);
  EXPECT_STREQ(ToString(a.reason), "no_landmark");
}

TEST(WeakAreasTest, SingleLandmarkLeavesRankTwo) {
  const FloorPlan plan = Room(3.0, 2.0);
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point(1.5, 1.0));
  const ObservabilityField field(scene, map, Options(4.0));
  const WeakAreaMap weak = FindWeakAreas(field);
  ASSERT_EQ(weak.areas.size(), 1u);
  // Every cell but those closer than min_range sees the landmark.
  EXPECT_EQ(weak.areas[0].reason, WeakReason::kOneLandmark);
  EXPECT_EQ(weak.areas[0].reason_cells[static_cast<int>(WeakReason::kOneLandmark)],
            weak.areas[0].cells);
  EXPECT_DOUBLE_EQ(weak.weak_fraction, 1.0);
}

TEST(WeakAreasTest, CoincidentLandmarksAreDegenerateGeometry) {
  const FloorPlan plan = Room(3.0, 2.0);
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point(1.5, 1.0));
  map.points.push_back(Point(1.52, 1.0));  // two landmarks, nearly the same point
  const ObservabilityField field(scene, map, Options(4.0));
  const WeakAreaMap weak = FindWeakAreas(field);
  ASSERT_FALSE(weak.areas.empty());
  EXPECT_EQ(weak.areas[0].reason, WeakReason::kDegenerateGeometry);
  EXPECT_GT(weak.weak_fraction, 0.9);
}

TEST(WeakAreasTest, WellSpreadLandmarksLeaveNoWeakArea) {
  const FloorPlan plan = Room(3.0, 2.0);
  const Scene scene(plan);
  LandmarkMap map;
  for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(3.0, 0.0), Vec2(3.0, 2.0), Vec2(0.0, 2.0)}) {
    map.points.push_back(Point(p.x(), p.y()));
  }
  const ObservabilityField field(scene, map, Options(4.0));
  const WeakAreaMap weak = FindWeakAreas(field);
  EXPECT_TRUE(weak.areas.empty());
  EXPECT_DOUBLE_EQ(weak.weak_fraction, 0.0);
  EXPECT_EQ(cv::countNonZero(weak.labels), 0);
  EXPECT_DOUBLE_EQ(field.SlamAbleFraction(), 1.0);
}

TEST(WeakAreasTest, TwoSeparateRegionsSortedByAreaWithReasons) {
  // A 8 m × 2 m corridor; landmarks cover its middle only (range 2 m), so
  // both ends are weak: the left end sees nothing, the right end one
  // landmark.
  const FloorPlan plan = Room(8.0, 2.0);
  const Scene scene(plan);
  LandmarkMap map;
  map.points.push_back(Point(3.5, 0.0));
  map.points.push_back(Point(4.5, 2.0));
  map.points.push_back(Point(4.0, 0.0));
  map.points.push_back(Point(6.0, 2.0));
  const ObservabilityField field(scene, map, Options(2.0));
  WeakAreaMap weak = FindWeakAreas(field);
  ASSERT_EQ(weak.areas.size(), 2u);
  const WeakArea& left = weak.areas[0].centroid.x() < 4.0 ? weak.areas[0] : weak.areas[1];
  const WeakArea& right = weak.areas[0].centroid.x() < 4.0 ? weak.areas[1] : weak.areas[0];
  EXPECT_LT(left.centroid.x(), 2.0);
  EXPECT_GT(right.centroid.x(), 6.0);
  EXPECT_GE(weak.areas[0].cells, weak.areas[1].cells);
  EXPECT_EQ(weak.areas[0].label, 1);
  EXPECT_EQ(weak.areas[1].label, 2);
  EXPECT_EQ(left.reason, WeakReason::kNoLandmark);
  EXPECT_EQ(right.reason, WeakReason::kOneLandmark);
  // Labels raster agrees with the region sizes.
  int r, c;
  ASSERT_TRUE(field.grid().CellOf(left.centroid, &r, &c));
  EXPECT_EQ(weak.labels.at<int>(r, c), left.label);
  EXPECT_EQ(cv::countNonZero(weak.labels == left.label), left.cells);
  // Dropping small regions.
  WeakAreaOptions drop;
  drop.min_area_m2 = std::max(left.area_m2, right.area_m2) - 1e-9;
  weak = FindWeakAreas(field, drop);
  EXPECT_EQ(weak.areas.size(), 1u);
}

}  // namespace
}  // namespace salient
