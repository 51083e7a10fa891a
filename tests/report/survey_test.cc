// End-to-end survey on a small plan, and the report written from it.
#include "salient/report/survey.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/report/placement_io.h"
#include "salient/report/report.h"

namespace salient {
namespace {

namespace fs = std::filesystem;

// One survey of the bundled apartment, shared by the tests (it takes a few
// seconds: a 4-minute exploration and 2 seeds × 4 arms of verification).
const SurveyResult& Apartment() {
  static const SurveyResult r = [] {
    SurveyOptions o;
    o.plan_path = std::string(SALIENT_SOURCE_DIR) + "/maps/apartment.yaml";
    o.k = 2;
    o.verification_seeds = 2;
    o.simulator.duration_s = 240.0;
    o.threads = 2;
    return RunSurvey(o);
  }();
  return r;
}

TEST(SurveyTest, RunsEveryStageOnASmallPlan) {
  const SurveyResult& r = Apartment();
  EXPECT_EQ(r.plan.name, "apartment");
  ASSERT_FALSE(r.slam.slam.empty());
  EXPECT_FALSE(r.slam.map.points.empty());
  EXPECT_FALSE(r.occupancy.empty());
  EXPECT_GT(r.operating_area_m2, 5.0);
  EXPECT_GE(r.slam_able_before, 0.0);
  EXPECT_LE(r.slam_able_before, 1.0);
  // The predicted fraction after placement never falls below the one before.
  EXPECT_GE(r.slam_able_after_predicted + 1e-12, r.slam_able_before);
  EXPECT_LE(r.optimized.positions.size(), 2u);
  EXPECT_EQ(r.cylinder_gain.size(), r.optimized.positions.size());
  ASSERT_EQ(r.verification.arms.size(), 4u);
  EXPECT_EQ(r.verification.arms[0].arm.name, "none");
  for (const ArmResult& a : r.verification.arms) EXPECT_EQ(a.runs.size(), 2u);
  // Paired seeds: every arm runs seeds 1 and 2.
  EXPECT_EQ(r.verification.arms[1].runs[1].seed, 2u);
  const std::vector<std::string> stages = {"plan",  "exploration", "slam",        "map",
                                           "field", "placement",   "verification"};
  ASSERT_EQ(r.stage_seconds.size(), stages.size());
  for (size_t i = 0; i < stages.size(); ++i) EXPECT_EQ(r.stage_seconds[i].first, stages[i]);
}

TEST(SurveyTest, ReportFilesDecodeAndMatchTheRun) {
  const SurveyResult& r = Apartment();
  const std::string dir = testing::TempDir() + "/salient_survey_test";
  fs::remove_all(dir);
  WriteSurveyOutputs(dir, r);
  for (const char* name : {"panel_map.png", "panel_field.png", "panel_placement.png",
                           "panel_det.png", "panel_table.png"}) {
    const cv::Mat img = cv::imread(dir + "/" + name, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_EQ(img.cols, ReportOptions{}.panel_width_px) << name;
    // Not blank: a good share of non-white pixels.
    cv::Mat gray;
    cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(gray < 250), img.total() / 50) << name;
  }
  const cv::Mat sheet = cv::imread(dir + "/report.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(sheet.empty());
  EXPECT_GT(sheet.cols, 2 * ReportOptions{}.panel_width_px);

  std::ifstream in(dir + "/report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["plan"]["name"], "apartment");
  EXPECT_DOUBLE_EQ(j["exploration"]["ate_slam"]["rmse"].get<double>(),
                   ComputeAte(r.slam.truth, r.slam.slam).rmse);
  EXPECT_EQ(j["exploration"]["point_landmarks"].get<size_t>(), r.slam.map.points.size());
  EXPECT_DOUBLE_EQ(j["observability"]["slam_able_fraction_before"].get<double>(),
                   r.slam_able_before);
  EXPECT_EQ(j["observability"]["weak_areas"].size(), r.weak.areas.size());
  ASSERT_EQ(j["verification"]["arms"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["verification"]["arms"][1]["ate_rmse_m"]["mean"].get<double>(),
                   r.verification.arms[1].ate_rmse_m.mean);
  EXPECT_EQ(j["verification"]["verdict"], r.verification.verdict);

  const PlacementFile placement = ReadPlacementYaml(dir + "/placement.yaml");
  ASSERT_EQ(placement.cylinders.size(), r.optimized.positions.size());
  for (size_t i = 0; i < placement.cylinders.size(); ++i) {
    EXPECT_NEAR(placement.cylinders[i].circle.center.x(), r.optimized.positions[i].x(), 1e-4);
    EXPECT_NEAR(placement.cylinders[i].circle.radius_m, r.cylinder_radius_m, 1e-4);
    EXPECT_TRUE(placement.cylinders[i].reference_corner.has_value());
  }
  const std::string html = ReadFile(dir + "/report.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find(r.verification.verdict.substr(0, 20)), std::string::npos);
  for (const char* f :
       {"run.log", "slam/summary.json", "slam/trajectory_slam.tum", "map/map_scores.json",
        "field/weak_areas.json", "field/min_eigen_before.tiff"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  // Nothing half-written is left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(SurveyTest, SameSeedSameReport) {
  SurveyOptions o;
  o.plan_path = std::string(SALIENT_SOURCE_DIR) + "/maps/apartment.yaml";
  o.k = 2;
  o.verification_seeds = 2;
  o.simulator.duration_s = 240.0;
  o.threads = 1;  // a different thread count must not change anything
  const SurveyResult again = RunSurvey(o);
  EXPECT_EQ(ReportJson(again).dump(), ReportJson(Apartment()).dump());
  EXPECT_EQ(PlacementYaml(again), PlacementYaml(Apartment()));
}

TEST(PlacementIoTest, RoundTripAndErrors) {
  PlacementFile f;
  f.plan = "home";
  f.cylinders.push_back({1, {{3.25, 4.5}, 0.1}, Vec2(3.0, 4.0), 0.04});
  f.cylinders.push_back({2, {{-1.0, 2.0}, 0.12}, std::nullopt, 0.0});
  const PlacementFile back = ParsePlacementYaml(FormatPlacementYaml(f), "p.yaml");
  ASSERT_EQ(back.cylinders.size(), 2u);
  EXPECT_DOUBLE_EQ(back.cylinders[0].circle.center.x(), 3.25);
  EXPECT_DOUBLE_EQ(back.cylinders[1].circle.radius_m, 0.12);
  EXPECT_FALSE(back.cylinders[1].reference_corner.has_value());
  // What the reader accepts, the writer writes back readably: the smallest
  // radius survives 0.1 mm rounding, huge numbers keep all their digits, and
  // a plan name with quotes and line breaks is escaped.
  PlacementFile edge;
  edge.plan = "a \"quoted\"\nname: [x]";
  edge.cylinders.push_back({1, {{1e300, -2.5e12}, 0.005}, std::nullopt, 1e200});
  const PlacementFile edge_back = ParsePlacementYaml(FormatPlacementYaml(edge), "e.yaml");
  EXPECT_EQ(edge_back.plan, edge.plan);
  ASSERT_EQ(edge_back.cylinders.size(), 1u);
  EXPECT_DOUBLE_EQ(edge_back.cylinders[0].circle.center.x(), 1e300);
  EXPECT_DOUBLE_EQ(edge_back.cylinders[0].circle.center.y(), -2.5e12);
  EXPECT_DOUBLE_EQ(edge_back.cylinders[0].circle.radius_m, 0.005);
  EXPECT_THROW(
      ParsePlacementYaml("salient_placement: 1\ncylinders:\n  - {x: 1, y: 2, radius: 0.00004}\n",
                         "p.yaml"),
      InputError);
  EXPECT_THROW(ParsePlacementYaml("salient_placement: 2\ncylinders: []\n", "p.yaml"), InputError);
  try {
    ParsePlacementYaml("salient_placement: 1\ncylinders:\n  - {x: 1, y: 2, radius: -1}\n",
                       "p.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("cylinders[0].radius"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace salient
