#include "salient/report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "salient/io/atomic_file.h"
#include "salient/report/placement_io.h"
#include "salient/viz/canvas.h"

namespace salient {
namespace {

const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrey(120, 120, 120);
const cv::Scalar kOdomBlue(200, 90, 20), kSlamRed(30, 30, 220), kFeatureGreen(40, 150, 40);
const cv::Scalar kOccupied(150, 90, 150), kFreeTint(246, 240, 232);
const cv::Scalar kCylinderRed(20, 20, 200), kRandomGrey(110, 110, 110),
    kCentroidOrange(0, 140, 255);

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}
std::string Pct(double v) { return Fmt("%.1f %%", 100.0 * v); }
std::string SignedPct(double v) { return Fmt("%+.0f %%", 100.0 * v); }

Canvas PlanCanvas(const SurveyResult& r, const ReportOptions& o) {
  Box2 b = r.plan.Bounds();
  for (const Vec2& w : r.plan.route.waypoints) b.Extend(w);
  const double width_m = (b.max.x() - b.min.x()) + 1.0;
  CanvasOptions co;
  co.resolution_m = width_m / o.panel_width_px;
  co.margin_m = 0.5;
  return Canvas(b, co);
}

// A title strip above `body`, the whole as wide as the body.
cv::Mat WithTitle(const cv::Mat& body, const std::string& title, const ReportOptions& o) {
  const int strip = o.font_px * 2 + 8;
  cv::Mat out(body.rows + strip, body.cols, CV_8UC3, kWhite);
  body.copyTo(out(cv::Rect(0, strip, body.cols, body.rows)));
  PutText(out, title, {10, 6}, static_cast<int>(o.font_px * 1.3), kBlack);
  cv::line(out, {0, strip - 1}, {out.cols, strip - 1}, cv::Scalar(200, 200, 200), 1);
  return out;
}

std::vector<Vec2> Points(const Trajectory& t) {
  std::vector<Vec2> p;
  p.reserve(t.size());
  for (const StampedPose& s : t) p.push_back(s.pose.translation());
  return p;
}

void DrawOccupancy(Canvas& c, const SurveyResult& r) {
  if (r.occupancy.empty()) return;
  cv::Mat& img = c.image();
  for (int row = 0; row < img.rows; ++row) {
    for (int col = 0; col < img.cols; ++col) {
      const cv::Point cell = r.occupancy_frame.ToCell(c.ToPlan(cv::Point2d(col, row)));
      if (!r.occupancy_frame.Contains(cell)) continue;
      const uint8_t v = r.occupancy(cell.y, cell.x);
      if (v == 254) {
        img.at<cv::Vec3b>(row, col) = cv::Vec3b(kFreeTint[0], kFreeTint[1], kFreeTint[2]);
      } else if (v == 0) {
        img.at<cv::Vec3b>(row, col) = cv::Vec3b(kOccupied[0], kOccupied[1], kOccupied[2]);
      }
    }
  }
}

void DrawLandmarks(Canvas& c, const LandmarkMap& map, const cv::Scalar& color) {
  for (const LineLandmark& l : map.lines) c.DrawPolyline({l.end_a, l.end_b}, color, 2);
  for (const PointLandmark& p : map.points) {
    c.DrawCovarianceEllipse(p.position, p.covariance, color, 2.0, 1);
    const cv::Point px(cvRound(c.ToPixel(p.position).x), cvRound(c.ToPixel(p.position).y));
    cv::drawMarker(c.image(), px, color, cv::MARKER_CROSS, 9, 2, cv::LINE_AA);
  }
}

// BGR colour of a field value through the viridis map; v in [0, 1].
cv::Vec3b Viridis(double v) {
  static cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i) ramp.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
    cv::Mat colored;
    cv::applyColorMap(ramp, colored, cv::COLORMAP_VIRIDIS);
    return colored;
  }();
  const int i = std::clamp(static_cast<int>(std::lround(v * 255.0)), 0, 255);
  return lut.at<cv::Vec3b>(0, i);
}

// log10 λ_min mapped from [-2, 1] to [0, 1]; the SLAM-able threshold (λ = 1)
// sits at 2/3.
double FieldScale(float lambda) {
  const double l = std::log10(std::max(1e-6, static_cast<double>(lambda)));
  return std::clamp((l + 2.0) / 3.0, 0.0, 1.0);
}

void DrawFieldRaster(Canvas& c, const SurveyResult& r, const cv::Mat& raster) {
  cv::Mat& img = c.image();
  for (int row = 0; row < img.rows; ++row) {
    for (int col = 0; col < img.cols; ++col) {
      int fr = 0, fc = 0;
      if (!r.field_grid.CellOf(c.ToPlan(cv::Point2d(col, row)), &fr, &fc)) continue;
      const float v = raster.at<float>(fr, fc);
      if (std::isnan(v)) continue;
      img.at<cv::Vec3b>(row, col) = Viridis(FieldScale(v));
    }
  }
}

void DrawColorBar(cv::Mat& img, const ReportOptions& o) {
  const int w = 220, h = 14, x0 = img.cols - w - 20, y0 = img.rows - 3 * o.font_px - 10;
  for (int i = 0; i < w; ++i) {
    const cv::Vec3b c = Viridis(static_cast<double>(i) / (w - 1));
    cv::line(img, {x0 + i, y0}, {x0 + i, y0 + h}, cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(img, cv::Rect(x0, y0, w, h), kBlack, 1);
  const int thr = x0 + static_cast<int>(w * 2.0 / 3.0);
  cv::line(img, {thr, y0 - 4}, {thr, y0 + h + 4}, kWhite, 2);
  PutText(img, "0.01", {x0 - 8, y0 + h + 3}, o.font_px * 3 / 4, kBlack);
  PutText(img, "1 (SLAM-able)", {thr - 30, y0 + h + 3}, o.font_px * 3 / 4, kBlack);
  PutText(img, "10", {x0 + w - 14, y0 + h + 3}, o.font_px * 3 / 4, kBlack);
  PutText(img, "normalised λmin of pose information", {x0 - 30, y0 - o.font_px - 4},
          o.font_px * 3 / 4, kBlack);
}

void OutlineWeakAreas(Canvas& c, const SurveyResult& r, const ReportOptions& o) {
  if (r.weak.labels.empty()) return;
  for (const WeakArea& a : r.weak.areas) {
    cv::Mat mask = (r.weak.labels == a.label);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    for (const auto& contour : contours) {
      std::vector<Vec2> pts;
      for (const cv::Point& p : contour) pts.push_back(r.field_grid.CellCenter(p.y, p.x));
      if (!pts.empty()) pts.push_back(pts.front());
      c.DrawPolyline(pts, cv::Scalar(0, 0, 255), 2);
    }
    if (a.area_m2 >= 0.3) {
      c.DrawTextAt("W" + std::to_string(a.label) + " " + Fmt("%.1f m²", a.area_m2) + " (" +
                       ToString(a.reason) + ")",
                   a.centroid, o.font_px * 3 / 4, cv::Scalar(0, 0, 180));
    }
  }
}

struct PlotSeries {
  std::string label;
  cv::Scalar color;
  std::vector<double> mean, lo, hi;  // same length, at t = i·step
};

cv::Mat DrawTimePlot(const std::vector<PlotSeries>& series, double step_s,
                     const std::string& ylabel, const ReportOptions& o) {
  const int W = o.panel_width_px, H = o.panel_width_px * 5 / 9;
  cv::Mat img(H, W, CV_8UC3, kWhite);
  const int left = 90, right = 20, top = 20, bottom = 60;
  const cv::Rect plot(left, top, W - left - right, H - top - bottom);
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  size_t n = 0;
  for (const PlotSeries& s : series) {
    n = std::max(n, s.mean.size());
    // The range ignores the first 5 % (det P_vv starts at 0: P0 = 0).
    const size_t skip = s.mean.size() / 20;
    for (const auto* v : {&s.mean, &s.lo, &s.hi}) {
      for (size_t i = skip; i < v->size(); ++i) {
        const double x = (*v)[i];
        if (x > 0 && std::isfinite(x)) {
          vmin = std::min(vmin, std::log10(x));
          vmax = std::max(vmax, std::log10(x));
        }
      }
    }
  }
  if (!std::isfinite(vmin)) vmin = -10, vmax = -9;
  vmin = std::floor(vmin);
  vmax = std::max(vmin + 1, std::ceil(vmax));
  const double t_max = std::max(1.0, (n > 0 ? n - 1 : 1) * step_s / 60.0);
  auto X = [&](double t_min) { return plot.x + static_cast<int>(plot.width * t_min / t_max); };
  auto Y = [&](double v) {
    const double l = std::clamp(std::log10(std::max(v, 1e-300)), vmin, vmax);
    return plot.y + plot.height - static_cast<int>(plot.height * (l - vmin) / (vmax - vmin));
  };
  cv::rectangle(img, plot, kBlack, 1);
  for (int d = static_cast<int>(vmin); d <= static_cast<int>(vmax); ++d) {
    const int y = plot.y + plot.height - static_cast<int>(plot.height * (d - vmin) / (vmax - vmin));
    cv::line(img, {plot.x, y}, {plot.x + plot.width, y}, cv::Scalar(225, 225, 225), 1);
    PutText(img, "1e" + std::to_string(d), {8, y - o.font_px / 2}, o.font_px * 3 / 4, kBlack);
  }
  const double tick = t_max > 20 ? 5.0 : (t_max > 8 ? 2.0 : 1.0);
  for (double t = 0; t <= t_max + 1e-9; t += tick) {
    const int x = X(t);
    cv::line(img, {x, plot.y + plot.height}, {x, plot.y + plot.height + 5}, kBlack, 1);
    PutText(img, Fmt("%g", t), {x - 6, plot.y + plot.height + 8}, o.font_px * 3 / 4, kBlack);
  }
  PutText(img, "time (min)", {plot.x + plot.width / 2 - 40, H - o.font_px - 8}, o.font_px, kBlack);
  PutText(img, ylabel, {plot.x + 8, plot.y + 6}, o.font_px * 3 / 4, kGrey);
  for (const PlotSeries& s : series) {
    if (s.mean.empty()) continue;
    std::vector<cv::Point> band;
    for (size_t i = 0; i < s.hi.size(); ++i) band.push_back({X(i * step_s / 60.0), Y(s.hi[i])});
    for (size_t i = s.lo.size(); i-- > 0;) band.push_back({X(i * step_s / 60.0), Y(s.lo[i])});
    if (band.size() >= 3) {
      cv::Mat layer = img.clone();
      cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{band}, s.color, cv::LINE_AA);
      cv::addWeighted(layer, 0.18, img, 0.82, 0, img);
    }
    std::vector<cv::Point> line;
    for (size_t i = 0; i < s.mean.size(); ++i) line.push_back({X(i * step_s / 60.0), Y(s.mean[i])});
    cv::polylines(img, std::vector<std::vector<cv::Point>>{line}, false, s.color, 2, cv::LINE_AA);
  }
  // Legend.
  int y = plot.y + 10;
  for (const PlotSeries& s : series) {
    const int x = plot.x + plot.width - 260;
    cv::line(img, {x, y + o.font_px / 2}, {x + 30, y + o.font_px / 2}, s.color, 3, cv::LINE_AA);
    PutText(img, s.label, {x + 38, y}, o.font_px * 3 / 4, kBlack);
    y += o.font_px + 4;
  }
  return img;
}

const ArmResult* FindArm(const SurveyResult& r, const std::string& name) {
  for (const ArmResult& a : r.verification.arms) {
    if (a.arm.name == name) return &a;
  }
  return nullptr;
}

const PairedComparison* FindComparison(const SurveyResult& r, const std::string& name) {
  for (const PairedComparison& c : r.verification.comparisons) {
    if (c.arm == name) return &c;
  }
  return nullptr;
}

std::string MeanCiText(const MeanCi& m, const char* format) {
  return Fmt(format, m.mean) + " [" + Fmt(format, m.ci_low) + ", " + Fmt(format, m.ci_high) + "]";
}

std::string Base64(const std::vector<uchar>& data) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (size_t i = 0; i < data.size(); i += 3) {
    const uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0,
                   b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < data.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

nlohmann::json StatsJson(const ErrorStats& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"count", s.count}};
}

nlohmann::json CiJson(const MeanCi& m) {
  return {{"mean", m.mean}, {"std", m.std}, {"ci95", {m.ci_low, m.ci_high}}, {"n", m.n}};
}

nlohmann::json OccJson(const OccupancyScore& s) {
  return {{"precision", s.precision},
          {"recall", s.recall},
          {"f1", s.f1},
          {"map_occupied", s.map_occupied},
          {"cad_observed", s.cad_observed}};
}

nlohmann::json PlacementJson(const PlacementResult& p) {
  nlohmann::json pos = nlohmann::json::array();
  for (const Vec2& v : p.positions) pos.push_back({v.x(), v.y()});
  return {{"method", p.method},
          {"positions", pos},
          {"slam_able_fraction_before", p.before.slam_able_fraction},
          {"slam_able_fraction_after", p.after.slam_able_fraction},
          {"information_before", p.before.total_information},
          {"information_after", p.after.total_information}};
}

}  // namespace

cv::Mat DrawMapPanel(const SurveyResult& r, const ReportOptions& o) {
  Canvas c = PlanCanvas(r, o);
  DrawOccupancy(c, r);
  c.DrawPlan(r.plan);
  c.DrawPolyline(Points(r.slam.odom), kOdomBlue, 2);
  c.DrawPolyline(Points(r.slam.truth), kBlack, 1, true);
  c.DrawPolyline(Points(r.slam.slam), kSlamRed, 2);
  DrawLandmarks(c, r.slam.map, kFeatureGreen);
  c.DrawLegend({{"odometry", kOdomBlue},
                {"SLAM", kSlamRed},
                {"truth (dashed)", kBlack},
                {"features, 2σ", kFeatureGreen},
                {"sonar occupancy", kOccupied}});
  c.DrawScaleBar();
  return WithTitle(c.image(),
                   "1  Exploration: CAD plan, sonar occupancy, trajectories, feature map", o);
}

cv::Mat DrawFieldPanel(const SurveyResult& r, const ReportOptions& o) {
  Canvas c = PlanCanvas(r, o);
  if (!r.min_eigen_before.empty()) DrawFieldRaster(c, r, r.min_eigen_before);
  c.DrawPlan(r.plan);
  DrawLandmarks(c, r.slam.map, cv::Scalar(255, 255, 255));
  OutlineWeakAreas(c, r, o);
  DrawColorBar(c.image(), o);
  c.DrawScaleBar();
  return WithTitle(c.image(),
                   "2  Observability: SLAM-able " + Pct(r.slam_able_before) +
                       " of the operating area; weak areas outlined",
                   o);
}

cv::Mat DrawPlacementPanel(const SurveyResult& r, const ReportOptions& o) {
  Canvas c = PlanCanvas(r, o);
  if (!r.min_eigen_after.empty()) DrawFieldRaster(c, r, r.min_eigen_after);
  c.DrawPlan(r.plan);
  for (const Vec2& p : r.random_baseline.positions) {
    const cv::Point2d px = c.ToPixel(p);
    cv::drawMarker(c.image(), cv::Point(cvRound(px.x), cvRound(px.y)), kRandomGrey,
                   cv::MARKER_TILTED_CROSS, 12, 2, cv::LINE_AA);
  }
  for (const Vec2& p : r.centroid_baseline.positions) {
    const cv::Point2d px = c.ToPixel(p);
    cv::drawMarker(c.image(), cv::Point(cvRound(px.x), cvRound(px.y)), kCentroidOrange,
                   cv::MARKER_DIAMOND, 12, 2, cv::LINE_AA);
  }
  for (size_t i = 0; i < r.optimized.positions.size(); ++i) {
    const Vec2& p = r.optimized.positions[i];
    const int rad = std::max(6, static_cast<int>(r.cylinder_radius_m / c.resolution_m()));
    const cv::Point2d px = c.ToPixel(p);
    const cv::Point center(cvRound(px.x), cvRound(px.y));
    cv::circle(c.image(), center, rad, kCylinderRed, cv::FILLED, cv::LINE_AA);
    cv::circle(c.image(), center, rad, kBlack, 1, cv::LINE_AA);
    const double gain = i < r.cylinder_gain.size() ? r.cylinder_gain[i] : 0.0;
    const std::string label = std::to_string(i + 1) + "  (" + Fmt("%.2f", p.x()) + ", " +
                              Fmt("%.2f", p.y()) + ")  " + SignedPct(gain);
    // Labels go right of the cylinder, or left of it near the right edge.
    const int text_w = TextSize(label, o.font_px * 3 / 4).width;
    const int x = center.x + rad + 4 + text_w < c.image().cols ? center.x + rad + 4
                                                               : center.x - rad - 4 - text_w;
    PutText(c.image(), label, {x, center.y - o.font_px / 2}, o.font_px * 3 / 4, kBlack);
  }
  c.DrawLegend({{"suggested cylinder (n: x, y, gain)", kCylinderRed},
                {"random baseline (first of the per-seed draws)", kRandomGrey},
                {"weak-area centroid baseline", kCentroidOrange},
                {"keep-out zone", cv::Scalar(40, 40, 220)}});
  c.DrawScaleBar();
  return WithTitle(c.image(),
                   "3  Suggested cylinders (r = " + Fmt("%.2f", r.cylinder_radius_m) +
                       " m): predicted SLAM-able " + Pct(r.slam_able_before) + " -> " +
                       Pct(r.slam_able_after_predicted),
                   o);
}

cv::Mat DrawDetPanel(const SurveyResult& r, const ReportOptions& o) {
  std::vector<PlotSeries> series;
  const std::pair<const char*, cv::Scalar> arms[] = {
      {"none", kOdomBlue}, {"optimized", kSlamRed}, {"random", kRandomGrey}};
  for (const auto& [name, color] : arms) {
    const ArmResult* a = FindArm(r, name);
    if (!a) continue;
    series.push_back({std::string(name == std::string("none") ? "without cylinders" : name) +
                          " (mean, 10-90 % band, " + std::to_string(a->runs.size()) + " seeds)",
                      color, a->det_curve_mean, a->det_curve_p10, a->det_curve_p90});
  }
  cv::Mat plot = DrawTimePlot(series, r.verification.curve_step_s, "det P_vv (log scale)", o);
  return WithTitle(plot, "4  det of the robot pose covariance over time (cf. Fig. 11c)", o);
}

cv::Mat DrawTablePanel(const SurveyResult& r, const ReportOptions& o) {
  std::vector<std::pair<std::string, std::string>> rows;
  const ErrorStats ate_slam = ComputeAte(r.slam.truth, r.slam.slam);
  const ErrorStats ate_odom = ComputeAte(r.slam.truth, r.slam.odom);
  rows.push_back({"Exploration run", r.run_source});
  rows.push_back({"ATE RMSE exploration: SLAM / odometry",
                  Fmt("%.3f m", ate_slam.rmse) + " / " + Fmt("%.3f m", ate_odom.rmse)});
  const ArmResult* none = FindArm(r, "none");
  const ArmResult* opt = FindArm(r, "optimized");
  const PairedComparison* cmp = FindComparison(r, "optimized");
  if (none && opt) {
    rows.push_back({"ATE RMSE without cylinders (mean [95 % CI])",
                    MeanCiText(none->ate_rmse_m, "%.3f") + " m"});
    rows.push_back({"ATE RMSE with cylinders", MeanCiText(opt->ate_rmse_m, "%.3f") + " m"});
  }
  if (cmp) {
    rows.push_back({"ATE change (paired)", SignedPct(cmp->ate_change) + ",  diff " +
                                               MeanCiText(cmp->ate_diff_m, "%+.3f") + " m"});
    rows.push_back({"time-avg det P_vv change (paired)",
                    SignedPct(cmp->det_change) + " [" + SignedPct(cmp->det_change_ci_low) + ", " +
                        SignedPct(cmp->det_change_ci_high) + "]"});
    rows.push_back({"  second half", SignedPct(cmp->det2_change) + " [" +
                                         SignedPct(cmp->det2_change_ci_low) + ", " +
                                         SignedPct(cmp->det2_change_ci_high) + "]"});
  }
  rows.push_back(
      {"Cylinders in the verification SLAM",
       r.options.surveyed_cylinders
           ? Fmt("surveyed landmarks, placement σ %.3f m", r.options.placement.prior_sigma_m)
           : std::string("unknown landmarks (found by the front end)")});
  if (const PairedComparison* rnd = FindComparison(r, "random")) {
    rows.push_back({"random placement (redrawn per seed): det / ATE change",
                    SignedPct(rnd->det_change) + " / " + SignedPct(rnd->ate_change)});
  }
  rows.push_back({"SLAM-able fraction before / after (predicted)",
                  Pct(r.slam_able_before) + " / " + Pct(r.slam_able_after_predicted)});
  rows.push_back({"Operating area, weak areas", Fmt("%.1f m²", r.operating_area_m2) + ", " +
                                                    std::to_string(r.weak.areas.size()) +
                                                    " regions"});
  rows.push_back(
      {"Features: salient points / lines",
       std::to_string(r.slam.map.points.size()) + " / " + std::to_string(r.slam.map.lines.size())});
  rows.push_back({"Salient features vs CAD: precision / recall",
                  Fmt("%.2f", r.feature_score.precision) + " / " +
                      Fmt("%.2f", r.feature_score.recall) +
                      Fmt("  (match radius %.2f m)", r.options.feature_match_radius_m)});
  rows.push_back(
      {"Occupancy F1: SLAM / odometry / truth", Fmt("%.2f", r.occupancy_score_slam.f1) + " / " +
                                                    Fmt("%.2f", r.occupancy_score_odom.f1) + " / " +
                                                    Fmt("%.2f", r.occupancy_score_truth.f1)});
  rows.push_back({"Verdict", r.verification.verdict});

  const int line_h = o.font_px + 10;
  const int W = o.panel_width_px;
  cv::Mat img(static_cast<int>(rows.size()) * line_h + 20, W, CV_8UC3, kWhite);
  int y = 10;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (i % 2 == 0)
      cv::rectangle(img, cv::Rect(0, y - 3, W, line_h), cv::Scalar(245, 245, 245), cv::FILLED);
    PutText(img, rows[i].first, {10, y}, o.font_px * 7 / 8, kBlack);
    std::string value = rows[i].second;
    const int max_w = W / 2 - 20;
    while (value.size() > 4 && TextSize(value, o.font_px * 7 / 8).width > max_w) {
      value = value.substr(0, value.size() - 4) + "…";
    }
    PutText(img, value, {W / 2, y}, o.font_px * 7 / 8, kBlack);
    y += line_h;
  }
  return WithTitle(img, "5  Key figures", o);
}

nlohmann::json VerificationJson(const VerificationResult& v, int seeds) {
  nlohmann::json arms = nlohmann::json::array();
  for (const ArmResult& a : v.arms) {
    nlohmann::json runs = nlohmann::json::array();
    for (const RunMetrics& m : a.runs) {
      runs.push_back({{"seed", m.seed},
                      {"mean_det", m.mean_det},
                      {"mean_det_second_half", m.mean_det_second_half},
                      {"ate_rmse_m", m.ate_rmse_m},
                      {"max_error_m", m.max_error_m},
                      {"mean_nees", m.mean_nees},
                      {"diverged", m.diverged}});
    }
    arms.push_back({{"name", a.arm.name},
                    {"cylinders", a.arm.cylinders.size()},
                    {"mean_det", CiJson(a.mean_det)},
                    {"mean_det_second_half", CiJson(a.mean_det_second_half)},
                    {"ate_rmse_m", CiJson(a.ate_rmse_m)},
                    {"max_error_m", CiJson(a.max_error_m)},
                    {"mean_nees", CiJson(a.mean_nees)},
                    {"diverged", a.num_diverged},
                    {"runs", runs}});
  }
  nlohmann::json cmps = nlohmann::json::array();
  for (const PairedComparison& c : v.comparisons) {
    cmps.push_back({{"arm", c.arm},
                    {"baseline", c.baseline},
                    {"det_change", c.det_change},
                    {"det_change_ci95", {c.det_change_ci_low, c.det_change_ci_high}},
                    {"det_second_half_change", c.det2_change},
                    {"det_second_half_change_ci95", {c.det2_change_ci_low, c.det2_change_ci_high}},
                    {"ate_change", c.ate_change},
                    {"ate_diff_m", CiJson(c.ate_diff_m)},
                    {"max_error_diff_m", CiJson(c.max_error_diff_m)},
                    {"det_better", c.det_better},
                    {"ate_better", c.ate_better}});
  }
  return {{"seeds", seeds}, {"arms", arms}, {"comparisons", cmps}, {"verdict", v.verdict}};
}

nlohmann::json ReportJson(const SurveyResult& r) {
  nlohmann::json j;
  j["format"] = "salient-report";
  j["version"] = 1;
  j["plan"] = {{"name", r.plan.name}, {"source", r.plan.source_path}};
  j["run"] = {{"source", r.run_source},
              {"seed", r.options.seed},
              {"duration_s", r.slam.steps.empty() ? 0.0 : r.slam.steps.back().t}};
  j["exploration"] = {{"ate_slam", StatsJson(ComputeAte(r.slam.truth, r.slam.slam))},
                      {"ate_odom", StatsJson(ComputeAte(r.slam.truth, r.slam.odom))},
                      {"point_landmarks", r.slam.map.points.size()},
                      {"line_landmarks", r.slam.map.lines.size()}};
  j["features_vs_cad"] = {{"precision", r.feature_score.precision},
                          {"recall", r.feature_score.recall},
                          {"mean_error_m", r.feature_score.mean_error_m},
                          {"match_radius_m", r.options.feature_match_radius_m}};
  j["occupancy"] = {{"slam", OccJson(r.occupancy_score_slam)},
                    {"odom", OccJson(r.occupancy_score_odom)},
                    {"truth", OccJson(r.occupancy_score_truth)}};
  nlohmann::json weak = nlohmann::json::array();
  for (const WeakArea& a : r.weak.areas) {
    weak.push_back({{"label", a.label},
                    {"area_m2", a.area_m2},
                    {"centroid", {a.centroid.x(), a.centroid.y()}},
                    {"reason", ToString(a.reason)}});
  }
  j["observability"] = {{"operating_area_m2", r.operating_area_m2},
                        {"slam_able_fraction_before", r.slam_able_before},
                        {"slam_able_fraction_after_predicted", r.slam_able_after_predicted},
                        {"weak_fraction", r.weak.weak_fraction},
                        {"weak_areas", weak}};
  j["placement"] = {{"cylinder_radius_m", r.cylinder_radius_m},
                    {"optimized", PlacementJson(r.optimized)},
                    {"random", PlacementJson(r.random_baseline)},
                    {"weak_area_centroids", PlacementJson(r.centroid_baseline)},
                    {"gain_per_cylinder", r.cylinder_gain}};
  j["verification"] = VerificationJson(r.verification, r.options.verification_seeds);
  return j;
}

std::string PlacementYaml(const SurveyResult& r) {
  PlacementFile f;
  f.plan = r.plan.name;
  for (size_t i = 0; i < r.optimized.positions.size(); ++i) {
    PlacedCylinder c;
    c.id = static_cast<int>(i + 1);
    c.circle = {r.optimized.positions[i], r.cylinder_radius_m};
    if (i < r.cylinder_reference_corner.size()) c.reference_corner = r.cylinder_reference_corner[i];
    if (i < r.cylinder_gain.size()) c.predicted_gain = r.cylinder_gain[i];
    f.cylinders.push_back(c);
  }
  return FormatPlacementYaml(f);
}

void WriteReport(const std::string& dir, const SurveyResult& r, const ReportOptions& o) {
  MakeDirs(dir);
  const std::vector<std::pair<std::string, cv::Mat>> panels = {
      {"panel_map.png", DrawMapPanel(r, o)},
      {"panel_field.png", DrawFieldPanel(r, o)},
      {"panel_placement.png", DrawPlacementPanel(r, o)},
      {"panel_det.png", DrawDetPanel(r, o)},
      {"panel_table.png", DrawTablePanel(r, o)}};
  // Sheet: two columns (map | field, placement | det), the table below.
  const int gap = 12, W = o.panel_width_px;
  auto h = [&](int i) { return panels[i].second.rows; };
  const int row1 = std::max(h(0), h(1)), row2 = std::max(h(2), h(3));
  const int header = 2 * o.font_px + 20;
  cv::Mat sheet(header + row1 + row2 + h(4) + 4 * gap, 2 * W + 3 * gap, CV_8UC3, kWhite);
  PutText(sheet, "salient placement report: " + r.plan.name, {gap, 8}, o.font_px * 3 / 2, kBlack);
  int y = header;
  panels[0].second.copyTo(sheet(cv::Rect(gap, y, W, h(0))));
  panels[1].second.copyTo(sheet(cv::Rect(2 * gap + W, y, W, h(1))));
  y += row1 + gap;
  panels[2].second.copyTo(sheet(cv::Rect(gap, y, W, h(2))));
  panels[3].second.copyTo(sheet(cv::Rect(2 * gap + W, y, W, h(3))));
  y += row2 + gap;
  panels[4].second.copyTo(sheet(cv::Rect(gap, y, W, h(4))));

  for (const auto& [name, img] : panels) WritePngAtomic(dir + "/" + name, img);
  WritePngAtomic(dir + "/report.png", sheet);
  const nlohmann::json j = ReportJson(r);
  WriteFileAtomic(dir + "/report.json", j.dump(2) + "\n");
  WriteFileAtomic(dir + "/placement.yaml", PlacementYaml(r));

  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>salient report: " +
      HtmlEscape(r.plan.name) +
      "</title><style>body{font-family:sans-serif;margin:2em;max-width:1900px}"
      "img{max-width:100%;border:1px solid #ccc;margin:0.5em 0}"
      "pre{background:#f6f6f6;padding:1em;overflow:auto}</style></head><body>\n";
  html += "<h1>salient placement report: " + HtmlEscape(r.plan.name) + "</h1>\n";
  html += "<p><b>" + HtmlEscape(r.verification.verdict) + "</b></p>\n";
  for (const auto& [name, img] : panels) {
    std::vector<uchar> png;
    cv::imencode(".png", img, png);
    html +=
        "<div><img alt=\"" + name + "\" src=\"data:image/png;base64," + Base64(png) + "\"></div>\n";
  }
  html += "<h2>placement.yaml</h2><pre>" + HtmlEscape(PlacementYaml(r)) + "</pre>\n";
  html += "<h2>report.json</h2><pre>" + HtmlEscape(j.dump(2)) + "</pre>\n</body></html>\n";
  WriteFileAtomic(dir + "/report.html", html);
}

}  // namespace salient
