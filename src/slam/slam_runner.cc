#include "salient/slam/slam_runner.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "salient/geometry/angles.h"
#include "salient/io/atomic_file.h"
#include "salient/io/error.h"

namespace salient {
namespace {

// The columns of timeseries.csv, in order; its header line joins them.
constexpr const char* kTimeseriesColumns[] = {
    "t",           "x",        "y",           "theta",      "det_Pvv",
    "sigma_x",     "sigma_y",  "sigma_theta", "nees",       "num_landmarks",
    "num_updates", "mean_nis", "cov_xy",      "cov_xtheta", "cov_ytheta"};
constexpr int kNumTimeseriesColumns = 15;
static_assert(sizeof(kTimeseriesColumns) / sizeof(kTimeseriesColumns[0]) == kNumTimeseriesColumns);

std::string TimeseriesHeader() {
  std::string h;
  for (const char* c : kTimeseriesColumns) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

// Returns +1 when p is left of the directed line a→b (or on it), −1 when right.
int SideOfLine(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a, r = p - a;
  return d.x() * r.y() - d.y() * r.x() >= 0.0 ? 1 : -1;
}

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void PushPose(Trajectory* tr, double t, const Pose2& p) {
  if (!tr->empty() && tr->back().t >= t) {
    if (tr->back().t == t) tr->back().pose = p;
    return;
  }
  tr->push_back({t, p});
}

}  // namespace

ErrorStats Stats(std::vector<double> v) {
  ErrorStats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (double e : v) {
    sum += e;
    sq += e * e;
  }
  s.mean = sum / v.size();
  s.rmse = std::sqrt(sq / v.size());
  s.std = std::sqrt(std::max(0.0, sq / v.size() - s.mean * s.mean));
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

ErrorStats ComputeAte(const Trajectory& truth, const Trajectory& estimate) {
  std::vector<double> e;
  if (truth.empty()) return Stats(e);
  for (const StampedPose& p : estimate) {
    if (p.t < truth.front().t - 1e-9 || p.t > truth.back().t + 1e-9) continue;
    const Pose2 g = InterpolatePose(truth, p.t);
    e.push_back(std::hypot(p.pose.x - g.x, p.pose.y - g.y));
  }
  return Stats(e);
}

SlamRunner::SlamRunner(const SlamRunnerOptions& options) : options_(options), ekf_(options.ekf) {}

void SlamRunner::Start(const Pose2& pose) {
  ekf_.Reset(pose, Mat3::Zero());
  num_surveyed_ = 0;
  id_to_landmark_.clear();
  source_ids_.clear();
  result_ = SlamResult{};
}

void SlamRunner::AddSurveyedPoints(double t) {
  assert(ekf_.num_landmarks() == 0);
  num_surveyed_ = static_cast<int>(options_.surveyed_points.size());
  for (const SurveyedPoint& p : options_.surveyed_points) {
    const int l = ekf_.AddSurveyedPoint(p.position, p.covariance, -1, t);
    ekf_.SetConfirmed(l, true);
    source_ids_.emplace_back();
  }
}

void SlamRunner::Predict(const Pose2& delta, const Mat3& Q) {
  const auto t0 = Clock::now();
  ekf_.Predict(delta, Q);
  result_.predict_seconds += Seconds(t0, Clock::now());
  result_.num_predicts++;
}

void SlamRunner::Observe(double t, const std::vector<PointObservation>& points,
                         const std::vector<LineObservation>& lines) {
  const auto t0 = Clock::now();
  const double cs = obs_scale_;
  std::vector<PairedMeasurement> paired;
  std::vector<int> paired_obs;  // index into points, or −(1 + line index)
  std::vector<int> new_known, new_unknown;
  auto too_soon = [&](int l) {
    const LandmarkInfo& info = ekf_.landmark(l);
    return options_.min_update_interval_s > 0.0 &&
           t - info.last_t < options_.min_update_interval_s && t != info.first_t;
  };
  auto add_pair = [&](int l, const Vec2& z, const Mat2& R, int tag) {
    if (too_soon(l)) return;
    Vec2 zz = z;
    // A round surveyed landmark is seen at its surface: range |c − s| − ρ.
    if (tag >= 0 && l < num_surveyed_) zz(0) += options_.surveyed_points[l].radius_m;
    paired.push_back({l, zz, R});
    paired_obs.push_back(tag);
  };
  // --- points
  std::vector<int> unknown;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const PointObservation& o = points[i];
    if (o.range_m < options_.min_range_m) continue;
    if (options_.use_known_ids && o.id >= 0) {
      if (o.id < static_cast<int>(id_to_landmark_.size()) && id_to_landmark_[o.id] >= 0) {
        add_pair(id_to_landmark_[o.id], {o.range_m, o.bearing_rad}, cs * o.covariance, i);
      } else {
        new_known.push_back(i);
      }
    } else {
      unknown.push_back(i);
    }
  }
  if (!unknown.empty()) {
    std::vector<Vec2> z;
    std::vector<Mat2> R;
    for (int i : unknown) {
      z.emplace_back(points[i].range_m, points[i].bearing_rad);
      R.push_back(cs * points[i].covariance);
    }
    const std::vector<int> a = Associate(ekf_, LandmarkKind::kPoint, z, R, options_.association);
    for (size_t k = 0; k < a.size(); ++k) {
      if (a[k] >= 0) {
        add_pair(a[k], z[k], R[k], unknown[k]);
      } else if (a[k] == kNewLandmark &&
                 (points[unknown[k]].range_m >= options_.min_new_landmark_range_m ||
                  MinPointDistanceChi2(ekf_, z[k], R[k]) >=
                      options_.association.new_landmark_chi2)) {
        new_unknown.push_back(unknown[k]);
      } else {
        result_.discarded++;
      }
    }
  }
  // --- lines
  const Pose2 x0 = ekf_.pose();
  std::vector<int> new_lines;
  if (!lines.empty()) {
    std::vector<Vec2> z;
    std::vector<Mat2> R;
    for (const LineObservation& o : lines) {
      z.emplace_back(o.rho_m, o.alpha_rad);
      R.push_back(cs * options_.line_covariance_scale * o.covariance);
    }
    auto overlap = [&](int i, int l) {
      Vec2 a, b;
      ekf_.line(l, &a, &b);
      const double L = (b - a).norm();
      if (L < 1e-9) return false;
      const Vec2 u = (b - a) / L;
      const double ta = (TransformPoint(x0, lines[i].end_a) - a).dot(u);
      const double tb = (TransformPoint(x0, lines[i].end_b) - a).dot(u);
      return std::max(ta, tb) >= -options_.line_max_gap_m &&
             std::min(ta, tb) <= L + options_.line_max_gap_m;
    };
    // A face seen from behind: the same landmark only on a tight match (a
    // thin wall's other face), otherwise another object that neither gates
    // nor makes the observation ambiguous.
    auto front_or_thin = [&](int i, int l) {
      const int first_side = ekf_.landmark(l).side;
      Vec2 a, b;
      ekf_.line(l, &a, &b);
      if (first_side == 0 || SideOfLine(a, b, x0.translation()) == first_side) return true;
      Vec2 zp;
      Mat2 S;
      if (!ekf_.Predicted(l, R[i], &zp, &S)) return false;
      const Vec2 nu(z[i].x() - zp.x(), AngleDiff(z[i].y(), zp.y()));
      return nu.dot(S.ldlt().solve(nu)) < options_.back_face_gate_chi2;
    };
    const std::vector<int> a =
        Associate(ekf_, LandmarkKind::kLine, z, R, options_.association, overlap, front_or_thin);
    for (size_t k = 0; k < a.size(); ++k) {
      if (a[k] >= 0) {
        add_pair(a[k], z[k], R[k], -1 - static_cast<int>(k));
      } else if (a[k] == kNewLandmark) {
        new_lines.push_back(static_cast<int>(k));
      } else {
        result_.discarded++;
      }
    }
  }
  // --- update
  if (!paired.empty()) {
    const UpdateResult u = ekf_.Update(paired);
    result_.num_update_calls++;
    if (u.applied) {
      for (size_t k = 0; k < paired.size(); ++k) {
        if (!u.used[k]) continue;
        ekf_.MarkObserved(paired[k].landmark, t);
        step_nis_ += u.nis_each[k];
        result_.nis_sum += u.nis_each[k];
        result_.nis_count++;
        step_updates_++;
        result_.total_updates++;
        const int tag = paired_obs[k];
        if (tag >= 0 && points[tag].id >= 0)
          source_ids_[paired[k].landmark].push_back(points[tag].id);
      }
      for (size_t k = 0; k < paired.size(); ++k) {
        if (paired_obs[k] >= 0 || !u.used[k]) continue;
        const LineObservation& o = lines[-1 - paired_obs[k]];
        ekf_.ExtendLine(paired[k].landmark, o.end_a, o.end_b, options_.line_along_sigma_m);
      }
    }
  }
  // --- new landmarks (eqs. 8–10 at the updated pose)
  auto add_point = [&](int i) {
    const PointObservation& o = points[i];
    const int l = ekf_.AddPoint({o.range_m, o.bearing_rad}, cs * o.covariance,
                                options_.use_known_ids ? o.id : -1, t);
    source_ids_.emplace_back();
    if (o.id >= 0) source_ids_[l].push_back(o.id);
    result_.new_landmarks++;
    return l;
  };
  for (int i : new_known) {
    const int l = add_point(i);
    const int id = points[i].id;
    if (id >= static_cast<int>(id_to_landmark_.size())) id_to_landmark_.resize(id + 1, -1);
    id_to_landmark_[id] = l;
  }
  const bool confirm_now = options_.tentative.confirm_hits <= 1;
  for (int i : new_unknown) ekf_.SetConfirmed(add_point(i), confirm_now);
  for (int k : new_lines) {
    const LineObservation& o = lines[k];
    if ((o.end_b - o.end_a).norm() < 1e-6) continue;
    Vec4 z;
    z << o.rho_m, o.alpha_rad, AlongLine(o.alpha_rad, o.end_a), AlongLine(o.alpha_rad, o.end_b);
    Mat4 R = Mat4::Zero();
    R.topLeftCorner<2, 2>() = cs * options_.line_covariance_scale * o.covariance;
    R(2, 2) = R(3, 3) = options_.line_along_sigma_m * options_.line_along_sigma_m;
    const int l = ekf_.AddLine(z, R, -1, t);
    ekf_.SetConfirmed(l, confirm_now);
    Vec2 a, b;
    ekf_.line(l, &a, &b);
    ekf_.SetSide(l, SideOfLine(a, b, ekf_.pose().translation()));
    source_ids_.emplace_back();
    result_.new_landmarks++;
  }
  Maintain(t);
  result_.update_seconds += Seconds(t0, Clock::now());
}

int SlamRunner::NumConfirmed() const {
  int n = 0;
  for (const LandmarkInfo& l : ekf_.landmarks()) n += l.confirmed;
  return n;
}

void SlamRunner::Maintain(double t) {
  for (int l = ekf_.num_landmarks() - 1; l >= 0; --l) {
    const LandmarkInfo& info = ekf_.landmark(l);
    if (info.confirmed) continue;
    if (info.num_observations >= options_.tentative.confirm_hits) {
      ekf_.SetConfirmed(l, true);
    } else if (options_.tentative.timeout_s > 0.0 &&
               t - info.last_t > options_.tentative.timeout_s) {
      ekf_.RemoveLandmark(l);
      source_ids_.erase(source_ids_.begin() + l);
      for (int& m : id_to_landmark_)
        if (m > l) --m;
      result_.removed_tentative++;
    }
  }
}

void SlamRunner::Record(double t, const std::optional<Pose2>& truth) {
  SlamStep s;
  s.t = t;
  s.pose = ekf_.pose();
  s.Pvv = ekf_.pose_covariance();
  s.det_Pvv = s.Pvv.determinant();
  s.num_landmarks = NumConfirmed();
  s.num_updates = step_updates_;
  if (step_updates_ > 0) s.mean_nis = step_nis_ / step_updates_;
  (void)truth;
  step_updates_ = 0;
  step_nis_ = 0.0;
  if (!result_.steps.empty() && result_.steps.back().t == t) {
    s.num_updates += result_.steps.back().num_updates;
    result_.steps.back() = s;
  } else if (result_.steps.empty() || result_.steps.back().t < t) {
    result_.steps.push_back(s);
  }
  PushPose(&result_.slam, t, s.pose);
}

SlamResult SlamRunner::Finish() {
  SlamResult& r = result_;
  r.tentative_pending = ekf_.num_landmarks() - NumConfirmed();
  if (!r.truth.empty()) {
    for (SlamStep& s : r.steps) {
      if (s.t < r.truth.front().t - 1e-9 || s.t > r.truth.back().t + 1e-9) continue;
      if (s.det_Pvv <= 1e-30) continue;  // P0 = 0 before the first motion
      const Pose2 g = InterpolatePose(r.truth, s.t);
      const Vec3 e(s.pose.x - g.x, s.pose.y - g.y, AngleDiff(s.pose.theta, g.theta));
      const Eigen::LDLT<Mat3> ldlt(s.Pvv);
      s.nees = e.dot(ldlt.solve(e));
    }
  }
  r.map = LandmarkMap{};
  for (int l = 0; l < ekf_.num_landmarks(); ++l) {
    const LandmarkInfo& info = ekf_.landmark(l);
    if (!info.confirmed) continue;
    if (info.kind == LandmarkKind::kPoint) {
      PointLandmark p;
      p.id = info.id >= 0 ? info.id : l;
      p.position = ekf_.point(l);
      p.covariance = ekf_.point_covariance(l);
      p.num_observations = info.num_observations;
      p.surveyed = l < num_surveyed_;
      r.map.points.push_back(p);
    } else {
      LineLandmark q;
      q.id = l;
      ekf_.line(l, &q.end_a, &q.end_b);
      q.covariance = ekf_.line_covariance(l);
      q.num_observations = info.num_observations;
      r.map.lines.push_back(q);
    }
  }
  // Duplicate scoring from hidden ids (own association only).
  if (!options_.use_known_ids) {
    std::map<int, int> claimed;
    int with_majority = 0;
    for (int l = 0; l < ekf_.num_landmarks(); ++l) {
      const std::vector<int>& ids = source_ids_[l];
      if (ids.empty() || !ekf_.landmark(l).confirmed) continue;
      std::map<int, int> count;
      for (int id : ids) count[id]++;
      const auto best = std::max_element(count.begin(), count.end(),
                                         [](auto& a, auto& b) { return a.second < b.second; });
      claimed[best->first]++;
      with_majority++;
    }
    if (with_majority > 0) {
      r.distinct_true_ids = static_cast<int>(claimed.size());
      r.duplicate_landmarks = with_majority - r.distinct_true_ids;
    }
  }
  return r;
}

SlamResult SlamRunner::Run(const RbLog& log) {
  const auto t0 = Clock::now();
  Pose2 start;
  if (!log.steps.empty() && log.steps.front().truth) start = *log.steps.front().truth;
  Start(start);
  Pose2 odom = start;
  Mat2 R = Mat2::Zero();
  R(0, 0) = log.range_sigma_m * log.range_sigma_m;
  R(1, 1) = log.bearing_sigma_rad * log.bearing_sigma_rad;
  const Mat3 Qlog = log.odom_sigma.cwiseAbs2().asDiagonal();
  std::vector<PointObservation> obs;
  for (size_t k = 0; k < log.steps.size(); ++k) {
    const RbStep& s = log.steps[k];
    if (k > 0) {
      Predict(s.odom, options_.rb_use_log_sigma ? Qlog : IncrementNoise(s.odom, options_.odometry));
      odom = Compose(odom, s.odom);
    }
    PushPose(&result_.odom, s.t, odom);
    if (s.truth) PushPose(&result_.truth, s.t, *s.truth);
    obs.clear();
    for (const RbObservation& o : s.observations) {
      PointObservation p;
      p.t = s.t;
      p.range_m = o.range_m;
      p.bearing_rad = o.bearing_rad;
      p.covariance = R;
      p.id = o.id;
      obs.push_back(p);
    }
    obs_scale_ = 1.0;  // the rb header's σ is the generator's
    Observe(s.t, obs, {});
    Record(s.t, s.truth);
  }
  SlamResult r = Finish();
  r.total_seconds = Seconds(t0, Clock::now());
  return r;
}

SlamResult SlamRunner::Run(const ExplorationLog& log, const FrontEnd& front_end, bool use_lm) {
  const auto t0 = Clock::now();
  const LogHeader& h = log.header;
  options_.odometry.wheel_base_m = h.robot_geometry.wheel_base_m;
  // Start pose and the odometry frame.
  Pose2 start;
  bool start_known = h.start_in_plan.has_value();
  if (start_known) {
    start = *h.start_in_plan;
  } else {
    for (const LogRecord& rec : log.records)
      if (const auto* tr = std::get_if<TruthRecord>(&rec)) {
        start = tr->pose;
        break;
      }
  }
  Start(start);
  if (start_known) AddSurveyedPoints(log.records.empty() ? 0.0 : RecordTime(log.records.front()));
  std::optional<Pose2> prev_odom;  // last odom-pose record (odometry frame)
  if (start_known) prev_odom = Pose2{};
  Pose2 dead;  // dead-reckoned pose in the odometry frame (origin = start)
  bool first_odom = true;
  // Held speeds (wheels / vw).
  enum class Held { kNone, kWheels, kVw } held = Held::kNone;
  double held_a = 0.0, held_b = 0.0, held_t = 0.0;
  const double b = h.robot_geometry.wheel_base_m, wr = h.robot_geometry.wheel_radius_m;
  Mat2 Rlm = Mat2::Zero();
  Rlm(0, 0) = h.landmark_sigma_range_m * h.landmark_sigma_range_m;
  Rlm(1, 1) = h.landmark_sigma_bearing_rad * h.landmark_sigma_bearing_rad;
  std::vector<PointObservation> pending;
  double pending_t = 0.0;
  const LogRecord* last_scan = nullptr;
  for (const LogRecord& rec : log.records)
    if (std::holds_alternative<SonarScanRecord>(rec)) last_scan = &rec;
  auto flush = [&]() {
    if (pending.empty()) return;
    obs_scale_ = 1.0;  // lm records carry the header's σ
    Observe(pending_t, pending, {});
    Record(pending_t, std::nullopt);
    pending.clear();
  };
  auto apply_increment = [&](double t, const Pose2& delta, const Mat3& Q) {
    Predict(delta, Q);
    dead = Compose(dead, delta);
    PushPose(&result_.odom, t, Compose(start, dead));
    Record(t, std::nullopt);
  };
  auto integrate_held = [&](double t) {
    if (held == Held::kNone || t <= held_t) {
      held_t = std::max(held_t, t);
      return;
    }
    const double dt = t - held_t;
    double dl, drr;
    if (held == Held::kWheels) {
      dl = held_a * wr * dt;
      drr = held_b * wr * dt;
    } else {
      dl = (held_a - 0.5 * held_b * b) * dt;
      drr = (held_a + 0.5 * held_b * b) * dt;
    }
    held_t = t;
    apply_increment(t, WheelIncrement(dl, drr, b), WheelTravelNoise(dl, drr, options_.odometry));
  };
  for (const LogRecord& rec : log.records) {
    const double t = RecordTime(rec);
    if (!std::holds_alternative<LandmarkRecord>(rec) || t != pending_t) flush();
    if (!std::holds_alternative<TruthRecord>(rec)) integrate_held(t);
    if (first_odom) {
      PushPose(&result_.odom, t, start);
      first_odom = false;
    }
    if (const auto* o = std::get_if<OdometryPoseRecord>(&rec)) {
      if (!prev_odom) {
        prev_odom = o->pose;
        PushPose(&result_.odom, t, start);
        continue;
      }
      const Pose2 delta = Between(*prev_odom, o->pose);
      prev_odom = o->pose;
      apply_increment(t, delta, IncrementNoise(delta, options_.odometry));
    } else if (const auto* d = std::get_if<OdometryDeltaRecord>(&rec)) {
      apply_increment(t, d->delta, IncrementNoise(d->delta, options_.odometry));
    } else if (const auto* w = std::get_if<WheelSpeedRecord>(&rec)) {
      held = Held::kWheels;
      held_a = w->left_radps;
      held_b = w->right_radps;
      held_t = t;
    } else if (const auto* v = std::get_if<VelocityRecord>(&rec)) {
      held = Held::kVw;
      held_a = v->v_mps;
      held_b = v->w_radps;
      held_t = t;
    } else if (const auto* tr = std::get_if<TruthRecord>(&rec)) {
      PushPose(&result_.truth, t, tr->pose);
    } else if (const auto* lm = std::get_if<LandmarkRecord>(&rec)) {
      if (!use_lm) continue;
      PointObservation p;
      p.t = t;
      p.range_m = lm->range_m;
      p.bearing_rad = lm->bearing_rad;
      p.covariance = Rlm;
      p.id = lm->id;
      p.point_robot = lm->range_m * Vec2(std::cos(lm->bearing_rad), std::sin(lm->bearing_rad));
      pending.push_back(p);
      pending_t = t;
    } else if (const auto* s = std::get_if<SonarScanRecord>(&rec)) {
      if (!front_end.add_scan) continue;
      FeatureObservations f = front_end.add_scan(dead, *s);
      if (&rec == last_scan && front_end.flush) {
        // End of the sonar data: emit what is still in the window, relative
        // to this same pose.
        FeatureObservations rest = front_end.flush();
        f.points.insert(f.points.end(), rest.points.begin(), rest.points.end());
        f.lines.insert(f.lines.end(), rest.lines.begin(), rest.lines.end());
      }
      if (!f.points.empty() || !f.lines.empty()) {
        obs_scale_ = options_.observation_covariance_scale;
        Observe(t, f.points, f.lines);
        Record(t, std::nullopt);
      }
    }
  }
  flush();
  SlamResult r = Finish();
  r.total_seconds = Seconds(t0, Clock::now());
  return r;
}

std::vector<SlamStep> ParseSlamTimeseries(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int line_no = 1;
  const std::string header = TimeseriesHeader();
  if (!std::getline(in, line) || line != header) {
    throw InputError(
        name, 1, "header",
        "expected the header line \"" + header + "\" (timeseries.csv of salient slam)");
  }
  std::vector<SlamStep> steps;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    if (static_cast<int>(cells.size()) != kNumTimeseriesColumns) {
      throw InputError(name, line_no, "",
                       "expected " + std::to_string(kNumTimeseriesColumns) +
                           " comma-separated values, found " + std::to_string(cells.size()));
    }
    auto number = [&](int c, bool optional) -> std::optional<double> {
      if (cells[c].empty() && optional) return std::nullopt;
      double v = 0.0;
      const char* b = cells[c].data();
      const char* e = b + cells[c].size();
      const auto res = std::from_chars(b, e, v);
      if (res.ec != std::errc() || res.ptr != e || !std::isfinite(v)) {
        throw InputError(name, line_no, kTimeseriesColumns[c],
                         "expected a finite number, found \"" + cells[c] + "\"");
      }
      return v;
    };
    SlamStep s;
    s.t = *number(0, false);
    s.pose = {*number(1, false), *number(2, false), *number(3, false)};
    s.det_Pvv = *number(4, false);
    const double sx = *number(5, false), sy = *number(6, false), st = *number(7, false);
    if (sx < 0.0 || sy < 0.0 || st < 0.0) {
      throw InputError(name, line_no, "sigma_x", "expected non-negative sigmas");
    }
    s.nees = number(8, true);
    s.num_landmarks = static_cast<int>(*number(9, false));
    s.num_updates = static_cast<int>(*number(10, false));
    s.mean_nis = number(11, true);
    s.Pvv << sx * sx, *number(12, false), *number(13, false), 0.0, sy * sy, *number(14, false), 0.0,
        0.0, st * st;
    s.Pvv(1, 0) = s.Pvv(0, 1);
    s.Pvv(2, 0) = s.Pvv(0, 2);
    s.Pvv(2, 1) = s.Pvv(1, 2);
    steps.push_back(s);
  }
  return steps;
}

std::vector<SlamStep> ReadSlamTimeseries(const std::string& path) {
  return ParseSlamTimeseries(ReadFile(path), path);
}

void WriteSlamOutputs(const std::string& dir, const SlamResult& r,
                      const std::string& input_description) {
  MakeDirs(dir);
  WriteTum(dir + "/trajectory_truth.tum", r.truth);
  WriteTum(dir + "/trajectory_odom.tum", r.odom);
  WriteTum(dir + "/trajectory_slam.tum", r.slam);
  WriteLandmarkMap(dir + "/landmarks.json", dir + "/landmarks.csv", r.map);
  WriteStreamAtomic(dir + "/timeseries.csv", [&](std::ostream& os) {
    os.precision(10);
    os << TimeseriesHeader() << '\n';
    for (const SlamStep& s : r.steps) {
      os << s.t << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ',' << s.det_Pvv
         << ',' << std::sqrt(std::max(0.0, s.Pvv(0, 0))) << ','
         << std::sqrt(std::max(0.0, s.Pvv(1, 1))) << ',' << std::sqrt(std::max(0.0, s.Pvv(2, 2)))
         << ',';
      if (s.nees) os << *s.nees;
      os << ',' << s.num_landmarks << ',' << s.num_updates << ',';
      if (s.mean_nis) os << *s.mean_nis;
      os << ',' << s.Pvv(1, 0) << ',' << s.Pvv(2, 0) << ',' << s.Pvv(2, 1) << '\n';
    }
  });
  using nlohmann::json;
  auto stats = [](const ErrorStats& e) {
    return json{{"rmse", e.rmse}, {"mean", e.mean}, {"median", e.median}, {"std", e.std},
                {"min", e.min},   {"max", e.max},   {"count", e.count}};
  };
  double det_sum = 0.0, det_half = 0.0, nees_sum = 0.0;
  int half_n = 0, nees_n = 0;
  const size_t n = r.steps.size();
  for (size_t i = 0; i < n; ++i) {
    det_sum += r.steps[i].det_Pvv;
    if (i >= n / 2) {
      det_half += r.steps[i].det_Pvv;
      half_n++;
    }
    if (r.steps[i].nees) {
      nees_sum += *r.steps[i].nees;
      nees_n++;
    }
  }
  json j;
  j["input"] = input_description;
  j["ate_slam"] = stats(ComputeAte(r.truth, r.slam));
  j["ate_odom"] = stats(ComputeAte(r.truth, r.odom));
  j["det_Pvv"] = {{"final", n ? r.steps.back().det_Pvv : 0.0},
                  {"time_average", n ? det_sum / n : 0.0},
                  {"time_average_second_half", half_n ? det_half / half_n : 0.0}};
  j["landmarks"] = {{"points", r.map.points.size()},
                    {"lines", r.map.lines.size()},
                    {"created", r.new_landmarks},
                    {"tentative_pending", r.tentative_pending},
                    {"tentative_removed", r.removed_tentative}};
  if (r.duplicate_landmarks >= 0) {
    j["landmarks"]["duplicates"] = r.duplicate_landmarks;
    j["landmarks"]["distinct_true_ids"] = r.distinct_true_ids;
  }
  j["nees"] = {{"mean", nees_n ? nees_sum / nees_n : 0.0}, {"count", nees_n}, {"dof", 3}};
  j["nis"] = {
      {"mean", r.nis_count ? r.nis_sum / r.nis_count : 0.0}, {"count", r.nis_count}, {"dof", 2}};
  j["association"] = {{"updates", r.total_updates}, {"discarded", r.discarded}};
  j["timing"] = {
      {"total_s", r.total_seconds},
      {"steps", n},
      {"ms_per_step", n ? 1e3 * r.total_seconds / n : 0.0},
      {"predict_us_mean", r.num_predicts ? 1e6 * r.predict_seconds / r.num_predicts : 0.0},
      {"observe_us_mean", r.num_update_calls ? 1e6 * r.update_seconds / r.num_update_calls : 0.0}};
  WriteFileAtomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace salient
