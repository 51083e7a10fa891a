// Small hand-made floor plans for unit tests.
#ifndef SALIENT_TESTS_TESTING_PLANS_H_
#define SALIENT_TESTS_TESTING_PLANS_H_

#include <cmath>

#include "salient/geometry/angles.h"
#include "salient/world/floor_plan.h"

namespace salient {
namespace testing_support {

// Returns a closed rectangular room [0, w] × [0, h] (one wall polyline,
// "outline") named "room", whose route runs from (0.6, 0.6) to
// (route_end_x_m, 0.6).
inline FloorPlan RectangularRoom(double w, double h, double route_end_x_m = 0.8) {
  FloorPlan plan;
  plan.name = "room";
  plan.walls.push_back({"outline", {{0, 0}, {w, 0}, {w, h}, {0, h}, {0, 0}}});
  plan.route.waypoints = {{0.6, 0.6}, {route_end_x_m, 0.6}};
  return plan;
}

// Returns the axis-aligned box [x0, x1] × [y0, y1] as a counter-clockwise polygon.
inline Polygon Box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// Returns the regular n-gon of circumradius r about c, first vertex at angle 0.
inline Polygon RegularPolygon(const Vec2& c, double r, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.vertices.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

// The synthetic 12 m × 10 m home of the scene and sonar benchmarks: three
// rooms, kitchen and living room with furniture. `detailed` (the sonar
// benchmark, about 200 segments): 32-gon table and pillar, three 16-gon
// stools, six more pieces and a third cylinder; otherwise (the scene
// benchmark, about 100 segments): 16-gon table, 12-gon pillar, one 8-gon
// stool and two cylinders.
inline FloorPlan SyntheticBenchHome(bool detailed) {
  FloorPlan plan;
  plan.walls.push_back({"outer", {{0, 0}, {12, 0}, {12, 10}, {0, 10}, {0, 0}}});
  plan.walls.push_back({"w1", {{4, 0}, {4, 3}}});
  plan.walls.push_back({"w2", {{4, 4}, {4, 6}, {0, 6}}});
  plan.walls.push_back({"w3", {{8, 0}, {8, 3}}});
  plan.walls.push_back({"w4", {{8, 4}, {8, 6}, {9, 6}}});
  plan.walls.push_back({"w5", {{10, 6}, {12, 6}}});
  plan.walls.push_back({"w6", {{4, 6}, {4, 7}}});
  plan.obstacles.push_back({"bed", "bed", Box(0.2, 0.2, 1.8, 2.2)});
  plan.obstacles.push_back({"wardrobe", "wardrobe", Box(2.8, 0.2, 3.8, 0.8)});
  plan.obstacles.push_back({"desk", "table", Box(5.0, 0.2, 6.5, 0.9)});
  plan.obstacles.push_back({"bed2", "bed", Box(6.1, 1.5, 7.8, 2.9)});
  plan.obstacles.push_back({"shelf", "bookshelf", Box(8.2, 0.2, 8.6, 2.5)});
  plan.obstacles.push_back(
      {"sofa", "sofa", Polygon{{{5, 8}, {7.5, 8}, {7.5, 9.8}, {6.8, 9.8}, {6.8, 8.7}, {5, 8.7}}}});
  plan.obstacles.push_back({"table", "table", RegularPolygon({2.0, 8.0}, 0.5, detailed ? 32 : 16)});
  plan.obstacles.push_back(
      {"counter", "kitchen",
       Polygon{{{9.0, 9.4}, {11.8, 9.4}, {11.8, 7.0}, {11.2, 7.0}, {11.2, 8.8}, {9.0, 8.8}}}});
  for (int i = 0; i < 4; ++i) {
    const double x = i % 2 == 0 ? 1.0 : 2.6, y = i / 2 == 0 ? 7.0 : 8.6;
    plan.obstacles.push_back({"chair", "chair", Box(x, y, x + 0.4, y + 0.4)});
  }
  plan.obstacles.push_back(
      {"pillar", "pillar", RegularPolygon({6.0, 5.0}, 0.2, detailed ? 32 : 12)});
  plan.obstacles.push_back({"cabinet", "wardrobe", Box(9.3, 3.2, 9.9, 4.6)});
  if (!detailed) {
    plan.obstacles.push_back({"stool", "chair", RegularPolygon({10.0, 2.0}, 0.25, 8)});
  } else {
    for (int i = 0; i < 3; ++i) {
      plan.obstacles.push_back(
          {"stool", "chair", RegularPolygon({9.5 + 0.8 * i, 2.0 + 0.3 * i}, 0.2, 16)});
    }
    plan.obstacles.push_back({"tv", "cabinet", Box(5.2, 6.3, 6.8, 6.7)});
    plan.obstacles.push_back({"armchair", "sofa", Box(7.2, 6.5, 7.9, 7.2)});
    plan.obstacles.push_back({"fridge", "kitchen", Box(8.3, 9.2, 8.9, 9.8)});
    plan.obstacles.push_back({"nightstand", "cabinet", Box(2.0, 1.0, 2.4, 1.4)});
    plan.obstacles.push_back({"dresser", "cabinet", Box(0.2, 4.8, 1.2, 5.3)});
    plan.obstacles.push_back({"washer", "kitchen", Box(11.2, 6.2, 11.8, 6.8)});
  }
  plan.cylinders.push_back({"c1", {{3.0, 4.5}, 0.1}});
  plan.cylinders.push_back({"c2", {{10.5, 5.0}, 0.1}});
  if (detailed) plan.cylinders.push_back({"c3", {{6.0, 3.6}, 0.08}});
  return plan;
}

}  // namespace testing_support
}  // namespace salient

#endif  // SALIENT_TESTS_TESTING_PLANS_H_
