// `salient slam`: EKF-SLAM over an exploration log (sonar → features →
// filter, or `lm` landmark records) or a range–bearing log (shared/data/rb
// format). Writes trajectory_{truth,odom,slam}.tum, landmarks.{json,csv},
// timeseries.csv, summary.json and slam.png into --out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "salient/features/extractor.h"
#include "salient/geometry/angles.h"
#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/io/exploration_log.h"
#include "salient/slam/rb_log.h"
#include "salient/slam/slam_runner.h"
#include "salient/viz/canvas.h"
#include "salient/world/plan_io.h"

namespace salient::cli {
namespace {

struct SlamArgs {
  std::string log;
  std::string out;
  std::string map;
  std::string format = "auto";       // auto | exploration | rb
  std::string source = "auto";       // auto | lm | sonar
  std::string association = "auto";  // auto | known | nn | jcbb
  std::string update = "joseph";     // joseph | cholesky
  double gate_chi2 = 0.0;            // 0 = default
  int confirm_hits = 0;              // 0 = default
  double odom_variance_per_m = 0.0;  // 0 = default
  // The library default, so `salient slam` runs the filter exactly as
  // survey, verify and batch do.
  double obs_cov_scale = SlamRunnerOptions{}.observation_covariance_scale;
  bool no_lines = false;
};

const cv::Scalar kTruth(0, 150, 0), kOdom(200, 80, 0), kSlam(0, 0, 220), kLandmark(0, 0, 0),
    kLine(160, 0, 160);

std::vector<Vec2> Points(const Trajectory& t) {
  std::vector<Vec2> p;
  for (const StampedPose& s : t) p.push_back(s.pose.translation());
  return p;
}

// det P_vv(t) on a log scale (Fig. 11c), as an image `width` wide.
cv::Mat DetPlot(const SlamResult& r, int width) {
  const int height = 260, left = 80, right = 20, top = 30, bottom = 40;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<std::pair<double, double>> pts;
  for (const SlamStep& s : r.steps)
    if (s.det_Pvv > 0.0) pts.emplace_back(s.t, std::log10(s.det_Pvv));
  PutText(img, "det P_vv (log10) over time", {left, 4}, 16, cv::Scalar(0, 0, 0));
  if (pts.size() < 2) return img;
  double t0 = pts.front().first, t1 = pts.back().first, lo = pts[0].second, hi = lo;
  for (const auto& p : pts) {
    lo = std::min(lo, p.second);
    hi = std::max(hi, p.second);
  }
  lo = std::floor(lo);
  hi = std::ceil(hi);
  if (hi <= lo) hi = lo + 1;
  if (t1 <= t0) t1 = t0 + 1;
  const int w = width - left - right, h = height - top - bottom;
  auto px = [&](double t, double v) {
    return cv::Point(left + static_cast<int>((t - t0) / (t1 - t0) * w),
                     top + static_cast<int>((hi - v) / (hi - lo) * h));
  };
  cv::rectangle(img, {left, top}, {left + w, top + h}, cv::Scalar(120, 120, 120), 1);
  for (int e = static_cast<int>(lo); e <= static_cast<int>(hi); ++e) {
    const cv::Point a = px(t0, e);
    cv::line(img, a, {left + w, a.y}, cv::Scalar(225, 225, 225), 1);
    PutText(img, "1e" + std::to_string(e), {4, a.y - 8}, 13, cv::Scalar(60, 60, 60));
  }
  for (size_t i = 1; i < pts.size(); ++i)
    cv::line(img, px(pts[i - 1].first, pts[i - 1].second), px(pts[i].first, pts[i].second), kSlam,
             1, cv::LINE_AA);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "t = %.0f s", t0);
  PutText(img, buf, {left, top + h + 8}, 13, cv::Scalar(60, 60, 60));
  std::snprintf(buf, sizeof(buf), "t = %.0f s", t1);
  PutText(img, buf, {left + w - 80, top + h + 8}, 13, cv::Scalar(60, 60, 60));
  return img;
}

void DrawPng(const std::string& path, const SlamResult& r, const std::optional<FloorPlan>& plan,
             const std::string& title) {
  Box2 bounds = plan ? plan->Bounds() : Box2::Invalid();
  for (const Trajectory* t : {&r.truth, &r.odom, &r.slam})
    for (const StampedPose& s : *t) bounds.Extend(s.pose.translation());
  for (const PointLandmark& p : r.map.points) bounds.Extend(p.position);
  if (bounds.Empty()) bounds.Extend(Vec2::Zero());
  bounds.Extend({bounds.max.x() + 3.5, bounds.max.y()});  // legend room
  CanvasOptions copt;
  const double span = std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
  copt.resolution_m = std::max(0.01, span / 1400.0);
  Canvas canvas(bounds, copt);
  if (plan) canvas.DrawPlan(*plan);
  canvas.DrawPolyline(Points(r.truth), kTruth, 2);
  canvas.DrawPolyline(Points(r.odom), kOdom, 1, true);
  canvas.DrawPolyline(Points(r.slam), kSlam, 2);
  for (const PointLandmark& p : r.map.points) {
    canvas.DrawPoint(p.position, kLandmark, 3);
    canvas.DrawCovarianceEllipse(p.position, p.covariance, kSlam, 2.0, 1);
  }
  for (const LineLandmark& l : r.map.lines) {
    canvas.DrawPolyline({l.end_a, l.end_b}, kLine, 3);
    canvas.DrawCovarianceEllipse(l.end_a, l.covariance.topLeftCorner<2, 2>(), kLine, 2.0, 1);
    canvas.DrawCovarianceEllipse(l.end_b, l.covariance.bottomRightCorner<2, 2>(), kLine, 2.0, 1);
  }
  canvas.DrawLegend({{"truth", kTruth},
                     {"odometry", kOdom},
                     {"SLAM", kSlam},
                     {"landmark (2σ)", kLandmark},
                     {"line feature", kLine}});
  canvas.DrawText(title, {10, 8}, 16, cv::Scalar(0, 0, 0));
  canvas.DrawScaleBar();
  const cv::Mat plot = DetPlot(r, canvas.image().cols);
  cv::Mat sheet;
  cv::vconcat(canvas.image(), plot, sheet);
  WritePngAtomic(path, sheet);
}

void RunSlam(const SlamArgs& args) {
  const std::string text = ReadFile(args.log);
  const bool rb = args.format == "rb" || (args.format == "auto" && LooksLikeRbLog(text));
  SlamRunnerOptions o;
  o.ekf.covariance_update =
      args.update == "cholesky" ? CovarianceUpdate::kCholesky : CovarianceUpdate::kJoseph;
  if (args.association == "nn" || args.association == "jcbb") o.use_known_ids = false;
  if (args.association == "jcbb") o.association.method = AssociationMethod::kJcbb;
  if (args.gate_chi2 > 0.0) o.association.gate_chi2 = args.gate_chi2;
  if (args.confirm_hits > 0) o.tentative.confirm_hits = args.confirm_hits;
  if (args.odom_variance_per_m > 0.0) o.odometry.variance_per_m = args.odom_variance_per_m;
  o.observation_covariance_scale = args.obs_cov_scale;
  SlamResult result;
  std::string description;
  if (rb) {
    const RbLog log = ParseRbLog(text, args.log);
    SlamRunner runner(o);
    result = runner.Run(log);
    description = "rb log " + args.log;
  } else {
    const ExplorationLog log = ParseExplorationLog(text, args.log);
    bool has_lm = false, has_sonar = false;
    for (const LogRecord& r : log.records) {
      has_lm = has_lm || std::holds_alternative<LandmarkRecord>(r);
      has_sonar = has_sonar || std::holds_alternative<SonarScanRecord>(r);
    }
    const bool use_lm = args.source == "lm" || (args.source == "auto" && has_lm);
    const bool use_sonar = args.source == "sonar" || (args.source == "auto" && !has_lm);
    if (use_lm && !has_lm) throw InputError(args.log, 0, "lm", "the log has no lm records");
    if (use_sonar && !has_sonar)
      throw InputError(args.log, 0, "sonar", "the log has neither lm nor sonar records");
    FeatureExtractor::Options fo;
    fo.extract_lines = !args.no_lines;
    auto extractor = std::make_shared<FeatureExtractor>(log.header.ring, fo);
    FrontEnd fe;
    if (use_sonar) {
      fe.add_scan = [extractor](const Pose2& p, const SonarScanRecord& s) {
        return extractor->AddScan(p, s);
      };
      fe.flush = [extractor]() { return extractor->Flush(); };
    }
    SlamRunner runner(o);
    result = runner.Run(log, fe, use_lm);
    description = std::string(use_lm ? "lm records" : "sonar features") + " of " + args.log;
  }
  WriteSlamOutputs(args.out, result, description);
  std::optional<FloorPlan> plan;
  if (!args.map.empty()) plan = LoadPlanYaml(args.map);
  const ErrorStats ate = ComputeAte(result.truth, result.slam);
  const ErrorStats odo = ComputeAte(result.truth, result.odom);
  char title[256];
  std::snprintf(title, sizeof(title),
                "EKF-SLAM: %zu landmarks, %zu lines; ATE RMSE SLAM %.3f m, odometry %.3f m",
                result.map.points.size(), result.map.lines.size(), ate.rmse, odo.rmse);
  DrawPng(args.out + "/slam.png", result, plan, title);
  if (!Globals().quiet) {
    std::fprintf(stderr, "%s; %.3f ms per step\n", title,
                 result.steps.empty() ? 0.0 : 1e3 * result.total_seconds / result.steps.size());
  }
}

}  // namespace

void AddSlamCommand(CLI::App& app) {
  auto args = std::make_shared<SlamArgs>();
  CLI::App* cmd = app.add_subcommand(
      "slam", "EKF-SLAM on an exploration log (sonar features or lm records) or an rb log");
  cmd->add_option("--log", args->log, "Exploration log or range-bearing (rb) log")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_option("--map", args->map, "Floor plan (native YAML) to draw under the result");
  cmd->add_option("--format", args->format, "Input format")
      ->check(CLI::IsMember({"auto", "exploration", "rb"}));
  cmd->add_option("--source", args->source, "Observations of an exploration log")
      ->check(CLI::IsMember({"auto", "lm", "sonar"}));
  cmd->add_option("--association", args->association,
                  "known: use ids when present (default); nn: ML nearest neighbour; jcbb")
      ->check(CLI::IsMember({"auto", "known", "nn", "jcbb"}));
  cmd->add_option("--update", args->update, "Covariance update form")
      ->check(CLI::IsMember({"joseph", "cholesky"}));
  cmd->add_option("--gate", args->gate_chi2, "Mahalanobis gate χ²(2) (default 13.82)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--confirm", args->confirm_hits, "Sightings to confirm a new landmark")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--odom-variance", args->odom_variance_per_m,
                  "Wheel travel variance per metre (m²/m, default 3e-6)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--obs-cov-scale", args->obs_cov_scale,
                  "Multiplies sonar feature covariances (lm/rb records keep their header σ)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-lines", args->no_lines, "Point features only (sonar path)");
  cmd->callback([args]() { RunSlam(*args); });
}

}  // namespace salient::cli
