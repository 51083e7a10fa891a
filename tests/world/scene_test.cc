// Scene: hand-solved ray casts, corner classification (DESIGN §2: concave
// corners retro-reflect, convex ones are salient edges), occlusion, clearance,
// and the grid against brute force on random rays.
#include "salient/world/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "salient/geometry/angles.h"
#include "tests/testing/plans.h"

namespace salient {
namespace {

using testing_support::Box;

// A 6 m × 5 m room (closed wall polyline) with a 1 m box obstacle inside.
FloorPlan RoomWithBox(bool clockwise_box = false) {
  FloorPlan plan;
  plan.walls.push_back({"outer", {{0, 0}, {6, 0}, {6, 5}, {0, 5}, {0, 0}}});
  Polygon box = Box(2, 2, 3, 3);
  if (clockwise_box) std::reverse(box.vertices.begin(), box.vertices.end());
  plan.obstacles.push_back({"box", "table", box});
  return plan;
}

// Returns the corners of the scene located at p.
std::vector<Corner> CornersAt(const Scene& scene, const Vec2& p) {
  std::vector<Corner> out;
  for (const Corner& c : scene.corners()) {
    if ((c.point - p).norm() < 1e-9) out.push_back(c);
  }
  return out;
}

TEST(SceneTest, SegmentsAreWallPiecesThenObstacleEdges) {
  const Scene scene(RoomWithBox());
  ASSERT_EQ(scene.segments().size(), 8u);
  EXPECT_EQ(scene.SegmentObstacle(0), -1);
  EXPECT_EQ(scene.SegmentObstacle(3), -1);
  EXPECT_EQ(scene.SegmentObstacle(4), 0);
  EXPECT_TRUE(scene.segments()[4].a.isApprox(Vec2(2, 2)));
  EXPECT_TRUE(scene.bounds().min.isApprox(Vec2(0, 0)));
  EXPECT_TRUE(scene.bounds().max.isApprox(Vec2(6, 5)));
}

TEST(SceneTest, RayHitsWallAtKnownAngle) {
  FloorPlan plan;
  plan.walls.push_back({"w", {{2, -5}, {2, 5}}});
  const Scene scene(plan);
  const double a = DegToRad(30.0);
  const std::optional<RayHit> hit = scene.CastRay({0, 0}, a, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 2.0 / std::cos(a), 1e-12);
  EXPECT_NEAR(hit->point.x(), 2.0, 1e-12);
  EXPECT_NEAR(hit->point.y(), 2.0 * std::tan(a), 1e-12);
  EXPECT_NEAR(hit->normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(hit->normal.y(), 0.0, 1e-12);
  EXPECT_EQ(hit->kind, SurfaceKind::kPlane);
  EXPECT_EQ(hit->segment_index, 0);
  EXPECT_EQ(hit->cylinder_index, -1);

  // Both faces of a wall reflect: from the other side the normal flips.
  const std::optional<RayHit> back = scene.CastRay({5, 1}, kPi - a, 10.0);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->range_m, 3.0 / std::cos(a), 1e-12);
  EXPECT_NEAR(back->normal.x(), 1.0, 1e-12);

  // Out of range, pointing away, or parallel: no hit.
  EXPECT_FALSE(scene.CastRay({0, 0}, a, 2.0));
  EXPECT_FALSE(scene.CastRay({0, 0}, kPi, 10.0));
  EXPECT_FALSE(scene.CastRay({2, 6}, 0.5 * kPi, 10.0));
}

TEST(SceneTest, RayHitsCylinderAtCentreDistanceMinusRadius) {
  FloorPlan plan;
  plan.cylinders.push_back({"c", {{3, 1}, 0.5}});
  const Scene scene(plan);
  const Vec2 c(3, 1);
  const std::optional<RayHit> hit = scene.CastRay({0, 0}, std::atan2(1.0, 3.0), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, c.norm() - 0.5, 1e-12);
  EXPECT_EQ(hit->kind, SurfaceKind::kCylinder);
  EXPECT_EQ(hit->cylinder_index, 0);
  EXPECT_TRUE(hit->normal.isApprox(-c.normalized(), 1e-12));

  // An off-centre chord: y = 1.3 meets the circle at x = 3 − √(0.25 − 0.09).
  const std::optional<RayHit> chord = scene.CastRay({-1, 1.3}, 0.0, 10.0);
  ASSERT_TRUE(chord);
  EXPECT_NEAR(chord->range_m, 4.0 - 0.4, 1e-12);
  EXPECT_NEAR(chord->normal.dot(Vec2(-0.4, 0.3) / 0.5), 1.0, 1e-12);
  EXPECT_FALSE(scene.CastRay({-1, 1.6}, 0.0, 10.0));
}

TEST(SceneTest, RoomCornersConcaveBoxCornersConvex) {
  for (const bool clockwise : {false, true}) {
    const Scene scene(RoomWithBox(clockwise));
    // 4 room vertices × (inner concave + outer convex) + 4 box corners.
    EXPECT_EQ(scene.corners().size(), 12u);
    for (const Vec2& v : {Vec2(0, 0), Vec2(6, 0), Vec2(6, 5), Vec2(0, 5)}) {
      const std::vector<Corner> at = CornersAt(scene, v);
      ASSERT_EQ(at.size(), 2u) << v.transpose();
      int concave = 0, convex = 0;
      for (const Corner& c : at) {
        // Seen from inside the room: the concave one only; from outside (a
        // point diagonally beyond the vertex): the convex one only.
        const Vec2 outward = (v - Vec2(3, 2.5)).normalized();
        if (c.kind == SurfaceKind::kConcaveCorner) {
          ++concave;
          EXPECT_NEAR(c.sector_rad, 0.5 * kPi, 1e-12);
          EXPECT_TRUE(c.Sees(v - 0.5 * outward));
          EXPECT_FALSE(c.Sees(v + 0.5 * outward));
        } else {
          ++convex;
          EXPECT_NEAR(c.sector_rad, 1.5 * kPi, 1e-12);
          EXPECT_FALSE(c.Sees(v - 0.5 * outward));
          EXPECT_TRUE(c.Sees(v + 0.5 * outward));
        }
      }
      EXPECT_EQ(concave, 1);
      EXPECT_EQ(convex, 1);
    }
    for (const Vec2& v : {Vec2(2, 2), Vec2(3, 2), Vec2(3, 3), Vec2(2, 3)}) {
      const std::vector<Corner> at = CornersAt(scene, v);
      ASSERT_EQ(at.size(), 1u) << v.transpose();
      EXPECT_EQ(at[0].kind, SurfaceKind::kConvexCorner);
      EXPECT_NEAR(at[0].sector_rad, 1.5 * kPi, 1e-12);
      // Seen from free space outside the box, not from inside it.
      const Vec2 outward = (v - Vec2(2.5, 2.5)).normalized();
      EXPECT_TRUE(at[0].Sees(v + 0.3 * outward));
      EXPECT_FALSE(at[0].Sees(v - 0.3 * outward));
      // The faces are the box's two edges.
      EXPECT_NEAR(at[0].face_a.dot(at[0].face_b), 0.0, 1e-12);
    }
  }
}

TEST(SceneTest, FreeWallEndsAreConvexFromAllAround) {
  FloorPlan plan;
  plan.walls.push_back({"w", {{0, 0}, {3, 0}}});
  const Scene scene(plan);
  ASSERT_EQ(scene.corners().size(), 2u);
  for (const Corner& c : scene.corners()) {
    EXPECT_EQ(c.kind, SurfaceKind::kConvexCorner);
    EXPECT_NEAR(c.sector_rad, 2.0 * kPi, 1e-12);
    EXPECT_TRUE(c.face_a.isApprox(c.face_b));
  }
  const Corner end = CornersAt(scene, {3, 0}).at(0);
  EXPECT_TRUE(end.face_a.isApprox(Vec2(-1, 0)));
  for (const Vec2& p : {Vec2(4, 0), Vec2(3, 1), Vec2(2, -1), Vec2(5, 0.01)}) {
    EXPECT_TRUE(end.Sees(p)) << p.transpose();
  }
}

TEST(SceneTest, WallJunctionIsConcaveInsideConvexOutside) {
  FloorPlan plan;
  plan.walls.push_back({"l", {{2, 0}, {0, 0}, {0, 2}}});
  const Scene scene(plan);
  const std::vector<Corner> at = CornersAt(scene, {0, 0});
  ASSERT_EQ(at.size(), 2u);
  for (const Corner& c : at) {
    if (c.kind == SurfaceKind::kConcaveCorner) {
      EXPECT_TRUE(c.Sees({1, 1}));
      EXPECT_FALSE(c.Sees({-1, -1}));
      EXPECT_FALSE(c.Sees({-1, 1}));
    } else {
      EXPECT_EQ(c.kind, SurfaceKind::kConvexCorner);
      EXPECT_FALSE(c.Sees({1, 1}));
      EXPECT_TRUE(c.Sees({-1, -1}));
      EXPECT_TRUE(c.Sees({-1, 1}));
      EXPECT_TRUE(c.Sees({1, -1}));
    }
  }
  // Plus the two free ends.
  EXPECT_EQ(scene.corners().size(), 4u);
  // A straight joint of a polyline is flat: no corner.
  FloorPlan straight;
  straight.walls.push_back({"s", {{0, 0}, {1, 0}, {2, 0}}});
  EXPECT_TRUE(CornersAt(Scene(straight), {1, 0}).empty());
}

TEST(SceneTest, TJunctionGivesTwoConcaveCorners) {
  FloorPlan plan;
  plan.walls.push_back({"through", {{0, 0}, {4, 0}}});
  plan.walls.push_back({"stub", {{2, 0}, {2, 2}}});
  const Scene scene(plan);
  const std::vector<Corner> at = CornersAt(scene, {2, 0});
  ASSERT_EQ(at.size(), 2u);
  for (const Corner& c : at) {
    EXPECT_EQ(c.kind, SurfaceKind::kConcaveCorner);
    EXPECT_NEAR(c.sector_rad, 0.5 * kPi, 1e-12);
  }
  EXPECT_NE(at[0].Sees({1, 1}), at[1].Sees({1, 1}));
  EXPECT_FALSE(at[0].Sees({2, -1}) || at[1].Sees({2, -1}));
  EXPECT_EQ(scene.corners().size(), 5u);  // + three free ends
  // A ray into the junction from the left room hits a concave corner.
  const std::optional<RayHit> hit = scene.CastRay({1, 1}, DegToRad(-45.0), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SurfaceKind::kConcaveCorner);
}

TEST(SceneTest, ReflexPolygonVertexIsConcave) {
  FloorPlan plan;
  plan.obstacles.push_back(
      {"l", "sofa", Polygon{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}});
  const Scene scene(plan);
  ASSERT_EQ(scene.corners().size(), 6u);
  const std::vector<Corner> at = CornersAt(scene, {1, 1});
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(at[0].kind, SurfaceKind::kConcaveCorner);
  EXPECT_NEAR(at[0].sector_rad, 0.5 * kPi, 1e-12);
  EXPECT_TRUE(at[0].Sees({1.5, 1.5}));
  for (const Corner& c : scene.corners()) {
    if ((c.point - Vec2(1, 1)).norm() > 1e-9) {
      EXPECT_EQ(c.kind, SurfaceKind::kConvexCorner);
    }
  }
}

TEST(SceneTest, CastRayClassifiesCornerHits) {
  const Scene scene(RoomWithBox());
  // Into the room corner (0, 0) from inside: a retro-reflector.
  std::optional<RayHit> hit = scene.CastRay({1, 1}, DegToRad(-135.0), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SurfaceKind::kConcaveCorner);
  EXPECT_NEAR(hit->range_m, std::sqrt(2.0), 1e-12);
  ASSERT_GE(hit->corner_index, 0);
  EXPECT_TRUE(scene.corners()[hit->corner_index].point.isApprox(Vec2(0, 0)));
  // At the box corner (2, 2) from (1, 1): a salient edge.
  hit = scene.CastRay({1, 1}, DegToRad(45.0), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SurfaceKind::kConvexCorner);
  // Within corner_radius_m of the corner, still the corner; beyond, a plane.
  hit = scene.CastRay({1, 2.01}, 0.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SurfaceKind::kConvexCorner);
  hit = scene.CastRay({1, 2.5}, 0.0, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SurfaceKind::kPlane);
  EXPECT_NEAR(hit->range_m, 1.0, 1e-12);
  EXPECT_EQ(hit->corner_index, -1);
}

TEST(SceneTest, LineOfSightOcclusion) {
  FloorPlan plan = RoomWithBox();
  plan.cylinders.push_back({"c", {{5, 1}, 0.2}});
  const Scene scene(plan);
  EXPECT_FALSE(scene.LineOfSight({1, 2.5}, {5, 2.5}));  // through the box
  EXPECT_TRUE(scene.LineOfSight({1, 1}, {5, 1.5}));
  EXPECT_FALSE(scene.LineOfSight({4, 1}, {5.5, 1}));  // through the cylinder
  EXPECT_FALSE(scene.LineOfSight({1, 1}, {7, 1}));    // through the wall
  // Points on surfaces are visible when nothing lies in between.
  EXPECT_TRUE(scene.LineOfSight({1, 1}, {2, 2}));      // box corner
  EXPECT_TRUE(scene.LineOfSight({1, 1}, {0, 0}));      // room corner
  EXPECT_TRUE(scene.LineOfSight({1, 2.5}, {2, 2.5}));  // box face
  EXPECT_TRUE(scene.LineOfSight({4, 1}, {4.8, 1}));    // cylinder surface
  EXPECT_FALSE(scene.LineOfSight({1, 1}, {3, 3}));     // far box corner
}

TEST(SceneTest, ClearanceAndInsideSolid) {
  FloorPlan plan = RoomWithBox();
  plan.cylinders.push_back({"c", {{5, 1}, 0.2}});
  const Scene scene(plan);
  EXPECT_NEAR(scene.Clearance({1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(scene.Clearance({4, 2.5}), 1.0, 1e-12);
  EXPECT_NEAR(scene.Clearance({5, 1.5}), 0.3, 1e-12);
  EXPECT_NEAR(scene.Clearance({2.5, 2.4}), 0.4, 1e-12);  // inside the box
  EXPECT_NEAR(scene.Clearance({-3, 2.5}), 3.0, 1e-12);   // outside the grid
  EXPECT_NEAR(scene.Clearance({-3, -4}), 5.0, 1e-12);
  EXPECT_TRUE(scene.InsideSolid({2.5, 2.5}));
  EXPECT_TRUE(scene.InsideSolid({5.1, 1.0}));
  EXPECT_FALSE(scene.InsideSolid({1, 1}));
  EXPECT_FALSE(scene.InsideSolid({5.3, 1.0}));
  EXPECT_EQ(Scene(FloorPlan{}).Clearance({0, 0}), std::numeric_limits<double>::infinity());
}

// --- Property tests: the grid must agree with brute force. ----------------

FloorPlan RandomPlan(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FloorPlan plan;
  plan.walls.push_back({"outer", {{0, 0}, {12, 0}, {12, 10}, {0, 10}, {0, 0}}});
  for (int i = 0; i < 12; ++i) {
    const Vec2 a(12 * u(gen), 10 * u(gen));
    const Vec2 b = a + Vec2(4 * u(gen) - 2, 4 * u(gen) - 2);
    plan.walls.push_back({"w", {a, b, b + Vec2(u(gen) - 0.5, u(gen) - 0.5)}});
  }
  for (int i = 0; i < 10; ++i) {
    const Vec2 c(1 + 10 * u(gen), 1 + 8 * u(gen));
    const double w = 0.2 + u(gen), h = 0.2 + u(gen);
    plan.obstacles.push_back({"o", "box", Box(c.x(), c.y(), c.x() + w, c.y() + h)});
  }
  for (int i = 0; i < 8; ++i) {
    plan.cylinders.push_back({"c", {{1 + 10 * u(gen), 1 + 8 * u(gen)}, 0.05 + 0.3 * u(gen)}});
  }
  return plan;
}

struct BruteHit {
  double t = std::numeric_limits<double>::infinity();
  bool cylinder = false;
  int index = -1;
  bool tie = false;  // another primitive within 1e-9 of t
};

BruteHit BruteCast(const Scene& scene, const Vec2& o, double angle, double max_range) {
  const Vec2 d(std::cos(angle), std::sin(angle));
  std::vector<std::pair<double, int>> hits;  // (t, id: segment ≥ 0, cylinder ~i)
  for (size_t i = 0; i < scene.segments().size(); ++i) {
    const Segment& s = scene.segments()[i];
    const Vec2 e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-15 * e.norm()) continue;
    const Vec2 ao = s.a - o;
    const double t = (ao.x() * e.y() - ao.y() * e.x()) / den;
    const double uu = (ao.x() * d.y() - ao.y() * d.x()) / den;
    if (uu >= 0 && uu <= 1 && t > 1e-9 && t <= max_range) hits.push_back({t, static_cast<int>(i)});
  }
  for (size_t i = 0; i < scene.cylinders().size(); ++i) {
    const Circle& c = scene.cylinders()[i];
    const Vec2 f = o - c.center;
    const double b = f.dot(d), disc = b * b - f.squaredNorm() + c.radius_m * c.radius_m;
    if (disc < 0) continue;
    for (const double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)}) {
      if (t > 1e-9 && t <= max_range) {
        hits.push_back({t, ~static_cast<int>(i)});
        break;
      }
    }
  }
  BruteHit best;
  for (const auto& [t, id] : hits) {
    if (t < best.t) {
      best.t = t;
      best.cylinder = id < 0;
      best.index = id < 0 ? ~id : id;
    }
  }
  for (const auto& [t, id] : hits) {
    const bool same = (id < 0) == best.cylinder && (id < 0 ? ~id : id) == best.index;
    if (!same && std::abs(t - best.t) < 1e-9) best.tie = true;
  }
  return best;
}

TEST(ScenePropertyTest, GridRayCastMatchesBruteForce) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0;
  for (const double cell : {0.1, 0.25, 1.0, 7.0}) {
    const FloorPlan plan = RandomPlan(gen);
    Scene::Options options;
    options.grid_cell_m = cell;
    const Scene scene(plan, options);
    for (int k = 0; k < 1000; ++k) {
      // Origins inside and outside the plan's bounds.
      const Vec2 o(-3 + 18 * u(gen), -3 + 16 * u(gen));
      const double angle = 2 * kPi * u(gen) - kPi;
      const double max_range = 0.5 + 15 * u(gen);
      const BruteHit ref = BruteCast(scene, o, angle, max_range);
      const std::optional<RayHit> hit = scene.CastRay(o, angle, max_range);
      ASSERT_EQ(hit.has_value(), std::isfinite(ref.t)) << "cell " << cell << " ray " << k;
      if (!hit) continue;
      ++hits;
      EXPECT_NEAR(hit->range_m, ref.t, 1e-9);
      if (!ref.tie) {
        EXPECT_EQ(hit->cylinder_index >= 0, ref.cylinder);
        EXPECT_EQ(ref.cylinder ? hit->cylinder_index : hit->segment_index, ref.index);
      }
      // Line of sight agrees with the ray: blocked just beyond the hit,
      // clear just before it.
      const Vec2 d(std::cos(angle), std::sin(angle));
      EXPECT_TRUE(scene.LineOfSight(o, o + (ref.t - 1e-6) * d));
      EXPECT_FALSE(scene.LineOfSight(o, o + (ref.t + 1e-3) * d));
    }
  }
  EXPECT_GT(hits, 2000);  // the random rays mostly hit something
}

TEST(ScenePropertyTest, ClearanceAndQueryDiscMatchBruteForce) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Scene scene(RandomPlan(gen));
  std::vector<int> seg_ids, cyl_ids;
  for (int k = 0; k < 1000; ++k) {
    const Vec2 p(-4 + 20 * u(gen), -4 + 18 * u(gen));
    double ref = std::numeric_limits<double>::infinity();
    for (const Segment& s : scene.segments()) ref = std::min(ref, DistanceToSegment(p, s));
    for (const Circle& c : scene.cylinders()) {
      ref = std::min(ref, std::abs((p - c.center).norm() - c.radius_m));
    }
    EXPECT_NEAR(scene.Clearance(p), ref, 1e-12) << p.transpose();

    const double r = 3 * u(gen);
    scene.QueryDisc(p, r, &seg_ids, &cyl_ids);
    EXPECT_TRUE(std::is_sorted(seg_ids.begin(), seg_ids.end()));
    for (size_t i = 0; i < scene.segments().size(); ++i) {
      if (DistanceToSegment(p, scene.segments()[i]) <= r) {
        EXPECT_TRUE(std::binary_search(seg_ids.begin(), seg_ids.end(), static_cast<int>(i)));
      }
    }
    for (size_t i = 0; i < scene.cylinders().size(); ++i) {
      const Circle& c = scene.cylinders()[i];
      if ((p - c.center).norm() - c.radius_m <= r) {
        EXPECT_TRUE(std::binary_search(cyl_ids.begin(), cyl_ids.end(), static_cast<int>(i)));
      }
    }
  }
}

TEST(SceneTest, QueryBoxIsDeduplicated) {
  const Scene scene(RoomWithBox());
  std::vector<int> seg, cyl, cor;
  scene.QueryBox({Vec2(-1, -1), Vec2(7, 6)}, &seg, &cyl, &cor);
  EXPECT_EQ(seg.size(), scene.segments().size());
  EXPECT_EQ(cor.size(), scene.corners().size());
  EXPECT_TRUE(cyl.empty());
  scene.QueryBox({Vec2(2.4, 2.4), Vec2(2.6, 2.6)}, &seg, nullptr, &cor);
  EXPECT_TRUE(seg.empty());  // strictly inside the box: no edge in that cell
  EXPECT_TRUE(cor.empty());
}

TEST(SceneTest, HugePlanEnlargesCells) {
  FloorPlan plan;
  plan.walls.push_back({"w", {{0, 0}, {1000, 0}, {1000, 1000}}});
  Scene::Options options;
  options.max_grid_cells = 10000;
  const Scene scene(plan, options);
  EXPECT_GT(scene.grid_cell_m(), 0.25);
  const std::optional<RayHit> hit = scene.CastRay({500, 500}, -0.5 * kPi, 1000.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 500.0, 1e-9);
}

TEST(SceneTest, SurfaceKindNames) {
  EXPECT_STREQ(ToString(SurfaceKind::kPlane), "plane");
  EXPECT_STREQ(ToString(SurfaceKind::kConcaveCorner), "concave_corner");
  EXPECT_STREQ(ToString(SurfaceKind::kConvexCorner), "convex_corner");
  EXPECT_STREQ(ToString(SurfaceKind::kCylinder), "cylinder");
}

}  // namespace
}  // namespace salient
