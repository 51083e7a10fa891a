#include "salient/geometry/shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace salient {

double Polygon::SignedArea() const {
  double a = 0.0;
  const size_t n = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = vertices[i];
    const Vec2& q = vertices[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool Polygon::Contains(const Vec2& p) const {
  bool inside = false;
  const size_t n = vertices.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<Segment> Polygon::Edges() const {
  std::vector<Segment> edges;
  const size_t n = vertices.size();
  edges.reserve(n);
  for (size_t i = 0; i < n; ++i) edges.push_back({vertices[i], vertices[(i + 1) % n]});
  return edges;
}

void Box2::Extend(const Vec2& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

Box2 Box2::Invalid() {
  const double inf = std::numeric_limits<double>::infinity();
  return {Vec2(inf, inf), Vec2(-inf, -inf)};
}

double DistanceToSegment(const Vec2& p, const Segment& s, Vec2* closest) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (p - s.a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 c = s.a + t * d;
  if (closest) *closest = c;
  return (p - c).norm();
}

namespace {
double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
bool OnSegment(const Vec2& p, const Segment& s) {
  return std::min(s.a.x(), s.b.x()) <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) &&
         std::min(s.a.y(), s.b.y()) <= p.y() && p.y() <= std::max(s.a.y(), s.b.y());
}
}  // namespace

bool SegmentsIntersect(const Segment& s, const Segment& t) {
  const double d1 = Cross(t.a, t.b, s.a), d2 = Cross(t.a, t.b, s.b);
  const double d3 = Cross(s.a, s.b, t.a), d4 = Cross(s.a, s.b, t.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  if (d1 == 0 && OnSegment(s.a, t)) return true;
  if (d2 == 0 && OnSegment(s.b, t)) return true;
  if (d3 == 0 && OnSegment(t.a, s)) return true;
  if (d4 == 0 && OnSegment(t.b, s)) return true;
  return false;
}

bool IsSelfIntersecting(const Polygon& polygon) {
  const std::vector<Segment> e = polygon.Edges();
  const size_t n = e.size();
  // Sweep along x: a crossing or touching point lies in both edges' closed
  // bounding boxes, so only edges whose x-ranges overlap need the exact test
  // (SegmentsIntersect, as in the all-pairs loop). O(n log n) plus the
  // overlapping pairs, instead of n²/2: a sampled arc of 4096 vertices cost
  // seconds in the fuzzed DXF importer.
  auto min_x = [&](size_t k) { return std::min(e[k].a.x(), e[k].b.x()); };
  auto max_x = [&](size_t k) { return std::max(e[k].a.x(), e[k].b.x()); };
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t p, size_t q) {
    return min_x(p) < min_x(q) || (min_x(p) == min_x(q) && p < q);
  });
  std::vector<size_t> active;
  for (size_t k : order) {
    const double lo = min_x(k);
    active.erase(
        std::remove_if(active.begin(), active.end(), [&](size_t q) { return max_x(q) < lo; }),
        active.end());
    const double y_lo = std::min(e[k].a.y(), e[k].b.y());
    const double y_hi = std::max(e[k].a.y(), e[k].b.y());
    for (size_t q : active) {
      const size_t i = std::min(k, q), j = std::max(k, q);
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (std::max(e[q].a.y(), e[q].b.y()) < y_lo || std::min(e[q].a.y(), e[q].b.y()) > y_hi) {
        continue;
      }
      if (SegmentsIntersect(e[i], e[j])) return true;
    }
    active.push_back(k);
  }
  return false;
}

}  // namespace salient
