#include "salient/features/extractor.h"

#include <cassert>
#include <cmath>
#include <string>

#include "salient/io/error.h"

namespace salient {

PointObservation MakePointObservation(double t, const Vec2& p, const Mat2& cov_point,
                                      int num_circles) {
  PointObservation obs;
  obs.t = t;
  obs.point_robot = p;
  obs.range_m = p.norm();
  obs.bearing_rad = std::atan2(p.y(), p.x());
  obs.num_circles = num_circles;
  const double r = std::max(obs.range_m, 1e-9);
  Mat2 J;
  J << p.x() / r, p.y() / r,  //
      -p.y() / (r * r), p.x() / (r * r);
  obs.covariance = J * cov_point * J.transpose();
  obs.covariance = 0.5 * (obs.covariance + obs.covariance.transpose()).eval();
  return obs;
}

namespace {

// The options with the refinement's and the line fit's range σ taken from the
// ring and the refinement's radius bound from circling.p_max_m.
FeatureExtractor::Options WithRingNoise(FeatureExtractor::Options o, const SonarRing& ring) {
  o.refine.range_sigma_base_m = ring.range_sigma_base_m;
  o.refine.range_sigma_per_m = ring.range_sigma_per_m;
  o.refine.max_radius_m = o.circling.p_max_m;
  o.lines.range_sigma_base_m = ring.range_sigma_base_m;
  o.lines.range_sigma_per_m = ring.range_sigma_per_m;
  return o;
}

}  // namespace

FeatureExtractor::FeatureExtractor(const SonarRing& ring, const Options& options)
    : ring_(ring),
      options_(WithRingNoise(options, ring)),
      active_(ring.ActiveIndices()),
      circling_(options.circling),
      lines_(options_.lines) {
  assert(options_.window_scans >= 1);
}

FeatureObservations FeatureExtractor::AddScan(const Pose2& odom_pose, const SonarScanRecord& scan,
                                              ExtractionDetail* detail) {
  if (static_cast<int>(scan.ranges_m.size()) != ring_.size()) {
    throw InputError("sonar scan at t=" + std::to_string(scan.t) + " has " +
                     std::to_string(scan.ranges_m.size()) + " ranges, the ring has " +
                     std::to_string(ring_.size()) + " sonars");
  }
  Scan s;
  s.t = scan.t;
  s.seq = scans_seen_;
  s.odom = odom_pose;
  s.ranges = scan.ranges_m;
  s.consumed.assign(scan.ranges_m.size(), false);
  window_.push_back(std::move(s));
  while (static_cast<int>(window_.size()) > options_.window_scans) window_.pop_front();
  ++scans_seen_;
  return Extract(/*flush=*/false, detail);
}

FeatureObservations FeatureExtractor::Flush(ExtractionDetail* detail) {
  if (window_.empty()) {
    if (detail) *detail = ExtractionDetail{};
    return {};
  }
  return Extract(/*flush=*/true, detail);
}

FeatureObservations FeatureExtractor::Extract(bool flush, ExtractionDetail* detail) {
  const Scan& newest = window_.back();
  FeatureObservations out;
  out.t = newest.t;
  const int newest_index = static_cast<int>(window_.size()) - 1;
  const bool full = static_cast<int>(window_.size()) == options_.window_scans;

  // Footprints of the unconsumed echoes, in the newest robot frame.
  struct Source {
    int scan;
    int sonar;
  };
  std::vector<Footprint> fp;
  std::vector<Source> src;
  for (int k = 0; k < static_cast<int>(window_.size()); ++k) {
    const Scan& s = window_[k];
    const Pose2 rel = Between(newest.odom, s.odom);
    for (int a : active_) {
      const double r = s.ranges[a];
      if (!IsEcho(r) || s.consumed[a]) continue;
      const Pose2 sensor = Compose(rel, ring_.mounts[a]);
      Footprint f;
      f.origin = sensor.translation();
      f.range_m = r;
      f.axis_rad = sensor.theta;
      f.beam_width_rad = ring_.beam_width_rad;
      fp.push_back(f);
      src.push_back({k, a});
    }
  }
  std::vector<bool> used(fp.size(), false);
  auto mature = [&](const std::vector<int>& readings) {
    if (flush) return true;
    bool has_newest = false, has_oldest = false;
    for (int i : readings) {
      has_newest = has_newest || src[i].scan == newest_index;
      has_oldest = has_oldest || src[i].scan == 0;
    }
    return !has_newest || (full && has_oldest);
  };
  ExtractionDetail local;
  ExtractionDetail& d = detail ? *detail : local;
  d = ExtractionDetail{};
  auto try_consume = [&](const std::vector<int>& readings) {
    for (int i : readings) {
      if (used[i]) return false;  // shared with an observation emitted just now
    }
    for (int i : readings) {
      used[i] = true;
      window_[src[i].scan].consumed[src[i].sonar] = true;
      d.consumed.emplace_back(window_[src[i].scan].seq, src[i].sonar);
    }
    return true;
  };

  if (options_.extract_points) {
    d.cloud = circling_.Run(fp);
    d.groups = ClassifyCircles(d.cloud, options_.classify);
    for (const SalientGroup& g : d.groups) {
      Vec2 point = g.centroid;
      Mat2 cov = g.covariance;
      bool emit = mature(g.readings);
      if (emit && options_.refine_points) {
        const std::optional<RefinedPoint> r = RefineGroup(g, fp, options_.refine);
        emit = r.has_value();
        if (r) {
          point = r->point;
          cov = r->covariance;
        }
      }
      emit = emit && try_consume(g.readings);
      d.group_emitted.push_back(emit);
      d.points.push_back(point);
      if (!emit) continue;
      out.points.push_back(MakePointObservation(newest.t, point, cov, g.num_circles));
    }
  }
  if (options_.extract_lines) {
    std::vector<bool> usable(fp.size());
    for (size_t i = 0; i < fp.size(); ++i) usable[i] = !used[i];
    d.lines = lines_.Extract(fp, usable);
    for (const LineFit& l : d.lines) {
      const bool emit = mature(l.support) && try_consume(l.support);
      d.line_emitted.push_back(emit);
      if (!emit) continue;
      LineObservation obs;
      obs.t = newest.t;
      obs.rho_m = l.rho_m;
      obs.alpha_rad = l.alpha_rad;
      obs.covariance = l.covariance;
      obs.end_a = l.end_a;
      obs.end_b = l.end_b;
      obs.num_points = static_cast<int>(l.support.size());
      out.lines.push_back(obs);
    }
  }
  d.footprints = std::move(fp);
  return out;
}

}  // namespace salient
