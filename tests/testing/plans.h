// Small hand-made floor plans for unit tests.
#ifndef SALIENT_TESTS_TESTING_PLANS_H_
#define SALIENT_TESTS_TESTING_PLANS_H_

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

}  // namespace testing_support
}  // namespace salient

#endif  // SALIENT_TESTS_TESTING_PLANS_H_
