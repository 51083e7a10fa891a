#include "salient/geometry/shapes.h"

#include <gtest/gtest.h>

#include "salient/sim/random.h"

namespace salient {
namespace {

Polygon Square(double s) { return Polygon{{{0, 0}, {s, 0}, {s, s}, {0, s}}}; }

TEST(ShapesTest, PolygonAreaAndOrientation) {
  Polygon sq = Square(2.0);
  EXPECT_DOUBLE_EQ(sq.SignedArea(), 4.0);
  std::reverse(sq.vertices.begin(), sq.vertices.end());
  EXPECT_DOUBLE_EQ(sq.SignedArea(), -4.0);
}

TEST(ShapesTest, PolygonContains) {
  const Polygon sq = Square(2.0);
  EXPECT_TRUE(sq.Contains({1.0, 1.0}));
  EXPECT_FALSE(sq.Contains({2.5, 1.0}));
  EXPECT_FALSE(sq.Contains({-0.1, 1.9}));
  EXPECT_EQ(sq.Edges().size(), 4u);
}

TEST(ShapesTest, DistanceToSegmentHandSolved) {
  const Segment s{{0, 0}, {4, 0}};
  Vec2 c;
  EXPECT_DOUBLE_EQ(DistanceToSegment({2, 3}, s, &c), 3.0);
  EXPECT_DOUBLE_EQ(c.x(), 2.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment({7, 4}, s), 5.0);  // beyond the end: to (4, 0)
  EXPECT_DOUBLE_EQ(DistanceToSegment({1, 1}, Segment{{1, 1}, {1, 1}}), 0.0);  // degenerate
}

TEST(ShapesTest, SegmentIntersection) {
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}));
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}));
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}));  // shared end point
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {2, 0}}, {{1, 0}, {3, 0}}));  // collinear overlap
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {1, 0}}, {{2, 0}, {3, 0}}));
}

TEST(ShapesTest, SelfIntersectingPolygon) {
  EXPECT_FALSE(IsSelfIntersecting(Square(1.0)));
  const Polygon bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  EXPECT_TRUE(IsSelfIntersecting(bowtie));
}

// The x-sweep gives the all-pairs answer: random polygons (many of them
// self-intersecting, some with touching and collinear edges on a coarse
// grid) against the brute-force loop over non-adjacent edge pairs.
TEST(ShapesTest, SelfIntersectionSweepMatchesAllPairs) {
  Rng rng(7);
  int intersecting = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Polygon p;
    const int n = 3 + static_cast<int>(rng.Uniform(0, 12));
    const bool grid = trial % 2 == 0;
    for (int v = 0; v < n; ++v) {
      Vec2 q(rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      if (grid) q = (q * 2.0).array().round().matrix() * 0.5;
      p.vertices.push_back(q);
    }
    const std::vector<Segment> e = p.Edges();
    bool brute = false;
    for (size_t i = 0; i < e.size() && !brute; ++i) {
      for (size_t j = i + 1; j < e.size() && !brute; ++j) {
        const bool adjacent = (j == i + 1) || (i == 0 && j == e.size() - 1);
        brute = !adjacent && SegmentsIntersect(e[i], e[j]);
      }
    }
    ASSERT_EQ(IsSelfIntersecting(p), brute) << "trial " << trial;
    intersecting += brute;
  }
  EXPECT_GT(intersecting, 500);
  EXPECT_LT(intersecting, 1900);
}

TEST(ShapesTest, BoxExtend) {
  Box2 b = Box2::Invalid();
  EXPECT_TRUE(b.Empty());
  b.Extend({1, 2});
  b.Extend({-1, 5});
  EXPECT_FALSE(b.Empty());
  EXPECT_EQ(b.min, Vec2(-1, 2));
  EXPECT_EQ(b.max, Vec2(1, 5));
}

}  // namespace
}  // namespace salient
