#include "salient/world/import_dxf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "salient/io/error.h"
#include "salient/world/plan_loader.h"
#include "salient/world/plan_validation.h"

namespace salient {
namespace {

const std::string kFixtures = std::string(SALIENT_SOURCE_DIR) + "/tests/data/import/";

// room_mm.dxf ($INSUNITS 4, millimetres): layer Walls — a 5000 x 4000 room
// of four LINEs, a partition LINE (2500, 0)-(2500, 2500) and an ARC centre
// (4000, 3000) r 500 from 0° to 90°; layer Furniture — a closed LWPOLYLINE
// table (500..1500, 500..1100), CIRCLE r 100 at (2000, 3000), CIRCLE r 400 at
// (1200, 3000) and an INSERT of block "chair" (a CIRCLE r 150); layer KeepOut
// — a closed LWPOLYLINE (3500..4500, 500..1500); layer Notes — one LINE
// (3000, 3500)-(3400, 3500).

const Wall* FindWall(const FloorPlan& plan, const std::function<bool(const Wall&)>& pred) {
  for (const Wall& w : plan.walls) {
    if (pred(w)) return &w;
  }
  return nullptr;
}

TEST(ImportDxf, MillimetreRoomWithLayers) {
  const ImportedPlan p = ImportDxf(kFixtures + "room_mm.dxf");
  const FloorPlan& plan = p.plan;
  EXPECT_EQ(plan.name, "room_mm");
  const Box2 b = plan.Bounds();
  EXPECT_NEAR(b.min.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.min.y(), 0.0, 1e-12);
  EXPECT_NEAR(b.max.x(), 5.0, 1e-12);
  EXPECT_NEAR(b.max.y(), 4.0, 1e-12);
  // Outer LINEs chained into one closed wall of 20 m² .
  const Wall* outer = FindWall(plan, [](const Wall& w) { return w.points.size() == 5; });
  ASSERT_NE(outer, nullptr);
  EXPECT_EQ(outer->points.front(), outer->points.back());
  Polygon room;
  room.vertices.assign(outer->points.begin(), outer->points.end() - 1);
  EXPECT_NEAR(std::abs(room.SignedArea()), 20.0, 1e-9);
  // The partition.
  EXPECT_NE(FindWall(plan,
                     [](const Wall& w) {
                       return w.points.size() == 2 && std::abs(w.points[0].x() - 2.5) < 1e-12 &&
                              std::abs(w.points[1].x() - 2.5) < 1e-12;
                     }),
            nullptr);
  // The arc: sampled on its circle, ends exact, chord error <= 1 cm.
  const Wall* arc = FindWall(plan, [](const Wall& w) { return w.points.size() > 5; });
  ASSERT_NE(arc, nullptr);
  const Vec2 c(4.0, 3.0);
  for (const Vec2& q : arc->points) EXPECT_NEAR((q - c).norm(), 0.5, 1e-9);
  EXPECT_NEAR((arc->points.front() - Vec2(4.5, 3.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((arc->points.back() - Vec2(4.0, 3.5)).norm(), 0.0, 1e-9);
  for (size_t i = 0; i + 1 < arc->points.size(); ++i) {
    const Vec2 mid = 0.5 * (arc->points[i] + arc->points[i + 1]);
    EXPECT_LE(0.5 - (mid - c).norm(), 0.01 + 1e-12);
  }
  // Notes (matches no pattern) takes the default role: walls.
  EXPECT_NE(FindWall(plan, [](const Wall& w) { return std::abs(w.points[0].y() - 3.5) < 1e-12; }),
            nullptr);
  // Furniture: the table polygon and the large circle as obstacles.
  ASSERT_EQ(plan.obstacles.size(), 2u);
  EXPECT_NEAR(plan.obstacles[0].polygon.SignedArea(), 1.0 * 0.6, 1e-9);
  const Polygon& disc = plan.obstacles[1].polygon;
  for (const Vec2& q : disc.vertices) EXPECT_NEAR((q - Vec2(1.2, 3.0)).norm(), 0.4, 1e-9);
  EXPECT_GE(disc.vertices.size(), 16u);
  // The small circle is a cylinder; the block's circle is not imported.
  ASSERT_EQ(plan.cylinders.size(), 1u);
  EXPECT_NEAR((plan.cylinders[0].circle.center - Vec2(2.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(plan.cylinders[0].circle.radius_m, 0.1, 1e-12);
  // Keep-out.
  ASSERT_EQ(plan.keep_out.size(), 1u);
  EXPECT_NEAR(plan.keep_out[0].polygon.SignedArea(), 1.0, 1e-9);
  bool insert_noted = false;
  for (const std::string& n : p.notes) insert_noted |= n.find("INSERT") != std::string::npos;
  EXPECT_TRUE(insert_noted);
}

TEST(ImportDxf, LayerPatternsAreConfigurable) {
  DxfImportOptions o;
  o.default_role = DxfLayerRole::kIgnore;
  const size_t walls_all = ImportDxf(kFixtures + "room_mm.dxf").plan.walls.size();
  EXPECT_EQ(ImportDxf(kFixtures + "room_mm.dxf", o).plan.walls.size(), walls_all - 1);  // Notes
  // With no keep-out pattern, the KeepOut layer falls back to walls.
  DxfImportOptions k;
  k.keep_out_layer_regex = "^$";
  const FloorPlan plan = ImportDxf(kFixtures + "room_mm.dxf", k).plan;
  EXPECT_TRUE(plan.keep_out.empty());
  EXPECT_EQ(plan.walls.size(), walls_all + 1);
  DxfImportOptions bad;
  bad.walls_layer_regex = "(";
  EXPECT_THROW(ImportDxf(kFixtures + "room_mm.dxf", bad), InputError);
}

TEST(ImportDxf, UnitsOverrideAndInches) {
  DxfImportOptions o;
  o.units_scale_m = 1.0;  // pretend the millimetre drawing is in metres
  EXPECT_NEAR(ImportDxf(kFixtures + "room_mm.dxf", o).plan.Bounds().max.x(), 5000.0, 1e-9);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(1), 0.0254);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(2), 0.3048);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(4), 0.001);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(5), 0.01);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(6), 1.0);
  EXPECT_DOUBLE_EQ(DxfInsUnitsToMetres(0), 0.0);

  // room_inch.dxf ($INSUNITS 1): old-style POLYLINE (0,0)-(100,0)-(100,100)
  // -(0,100) whose second vertex has bulge 1 (a CCW half circle bulging to
  // +x), a LINE closing it, a CIRCLE r 4 at (50, 50), layer "Mauer".
  const FloorPlan plan = ImportDxf(kFixtures + "room_inch.dxf").plan;
  const double in = 0.0254;
  ASSERT_EQ(plan.walls.size(), 2u);
  const Wall& poly = plan.walls[0];
  EXPECT_NEAR((poly.points.front() - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((poly.points.back() - Vec2(0, 100 * in)).norm(), 0.0, 1e-12);
  double max_x = 0.0;
  for (const Vec2& q : poly.points) {
    max_x = std::max(max_x, q.x());
    if (q.x() > 100 * in + 1e-9) {
      EXPECT_NEAR((q - Vec2(100 * in, 50 * in)).norm(), 50 * in, 1e-9);
    }
  }
  EXPECT_NEAR(max_x, 150 * in, 1e-9);
  ASSERT_EQ(plan.cylinders.size(), 1u);
  EXPECT_NEAR(plan.cylinders[0].circle.radius_m, 4 * in, 1e-12);
  EXPECT_NEAR((plan.cylinders[0].circle.center - Vec2(50 * in, 50 * in)).norm(), 0.0, 1e-12);
}

// ARC angles are degrees of any finite size: start −360·2^60° (exactly
// representable, ≡ 0°) to 90° is a quarter circle. A loop adding 2π would
// run 2^60 times (the DXF fuzzer's timeout).
TEST(ImportDxf, ArcAnglesOfAnySizeAreReducedNotLooped) {
  std::string dxf = "0\nSECTION\n2\nENTITIES\n";
  auto line = [&](double x1, double y1, double x2, double y2) {
    dxf += "0\nLINE\n8\nwalls\n10\n" + std::to_string(x1) + "\n20\n" + std::to_string(y1) +
           "\n11\n" + std::to_string(x2) + "\n21\n" + std::to_string(y2) + "\n";
  };
  line(0, 0, 6, 0);
  line(6, 0, 6, 4);
  line(6, 4, 0, 4);
  line(0, 4, 0, 0);
  dxf += "0\nARC\n8\nwalls\n10\n2\n20\n2\n40\n1\n50\n-415051741658464911360\n51\n90\n";
  dxf += "0\nENDSEC\n0\nEOF\n";
  const std::string path = ::testing::TempDir() + "/salient_dxf_huge_arc_angles.dxf";
  { std::ofstream(path, std::ios::binary) << dxf; }
  DxfImportOptions o;
  o.units_scale_m = 1.0;
  const FloorPlan plan = ImportDxf(path, o).plan;
  const Wall* arc = FindWall(plan, [](const Wall& w) { return w.points.size() > 2; });
  ASSERT_NE(arc, nullptr);
  EXPECT_NEAR((arc->points.front() - Vec2(3, 2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((arc->points.back() - Vec2(2, 3)).norm(), 0.0, 1e-9);
  for (const Vec2& q : arc->points) {
    EXPECT_NEAR((q - Vec2(2, 2)).norm(), 1.0, 1e-9);
    EXPECT_GE(q.x(), 2.0 - 1e-9);
    EXPECT_GE(q.y(), 2.0 - 1e-9);
  }
}

TEST(ImportDxf, UnreadablePathIsAnInputErrorNotALoop) {
  // fopen succeeds on a directory, fgets then fails without ever reaching
  // EOF; dxflib's read loop would spin.
  const std::string dir = ::testing::TempDir() + "/salient_dxf_dir.dxf";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(ImportDxf(dir), InputError);
  EXPECT_THROW(ImportDxf(dir + "/missing.dxf"), InputError);
}

TEST(ImportDxf, LoadAnyFormatRoutesAroundFurnitureAndKeepOut) {
  const LoadedPlan lp = LoadPlanWithNotes(kFixtures + "room_mm.dxf");
  EXPECT_EQ(lp.format, PlanFormat::kDxf);
  ASSERT_GE(lp.plan.route.waypoints.size(), 2u);
  EXPECT_TRUE(FindPlanProblems(lp.plan, PlanValidationOptions{}).empty());
  for (const Vec2& w : lp.plan.route.waypoints) {
    EXPECT_FALSE(lp.plan.keep_out[0].polygon.Contains(w));
    EXPECT_FALSE(lp.plan.obstacles[0].polygon.Contains(w));
  }
  EXPECT_THROW(ImportDxf(kFixtures + "does_not_exist.dxf"), InputError);
}

}  // namespace
}  // namespace salient
