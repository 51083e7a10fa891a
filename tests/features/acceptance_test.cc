// Acceptance of the feature front end on simulated runs of maps/home.yaml
// (salient::Simulator): scoring against the plan's own convex corners and
// cylinders, the paper's repeatability experiment, line accuracy and the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "salient/features/extractor.h"
#include "salient/features/log_replay.h"
#include "salient/features/scoring.h"
#include "salient/geometry/angles.h"
#include "salient/io/exploration_log.h"
#include "salient/sim/simulator.h"
#include "salient/sim/sonar_model.h"
#include "salient/world/plan_io.h"
#include "salient/world/scene.h"

namespace salient {
namespace {

const std::string kHome = std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml";

struct RunFeatures {
  std::vector<Vec2> points;  // plan frame, placed by the true pose at emission
  std::vector<Segment> lines;
  std::vector<ScanWithPose> scans;
};

RunFeatures Extract(const ExplorationLog& log) {
  RunFeatures out;
  out.scans = SonarScansWithPoses(log);
  FeatureExtractor extractor(log.header.ring, FeatureExtractor::Options{});
  for (size_t k = 0; k <= out.scans.size(); ++k) {
    const ScanWithPose& s = out.scans[std::min(k, out.scans.size() - 1)];
    const FeatureObservations obs =
        k < out.scans.size() ? extractor.AddScan(s.odom, s.scan) : extractor.Flush();
    for (const PointObservation& p : obs.points)
      out.points.push_back(TransformPoint(*s.truth, p.point_robot));
    for (const LineObservation& l : obs.lines) {
      out.lines.push_back({TransformPoint(*s.truth, l.end_a), TransformPoint(*s.truth, l.end_b)});
    }
  }
  return out;
}

// True salient points "passed within range": convex corners and cylinders
// that returned at least `min_echoes` noise-free echoes (within 4 m) to the
// ring along the true path, i.e. that the sonars actually saw.
std::vector<Vec2> SeenTruth(const Scene& scene, const Simulator& sim, const ExplorationLog& log,
                            const std::vector<ScanWithPose>& scans, int min_echoes) {
  const SonarModel model(&scene, sim.SonarOptionsFor(log.header.ring));
  std::vector<Vec2> cand;
  std::vector<double> radius;
  for (const Corner& c : scene.corners()) {
    if (c.kind != SurfaceKind::kConvexCorner) continue;
    cand.push_back(c.point);
    radius.push_back(0.0);
  }
  for (const Circle& c : scene.cylinders()) {
    cand.push_back(c.center);
    radius.push_back(c.radius_m);
  }
  std::vector<int> count(cand.size(), 0);
  for (const ScanWithPose& s : scans) {
    for (int a : log.header.ring.ActiveIndices()) {
      const auto e = model.IdealEcho(Compose(*s.truth, log.header.ring.mounts[a]));
      if (!e || e->range_m > 4.0) continue;
      if (e->kind != SurfaceKind::kConvexCorner && e->kind != SurfaceKind::kCylinder) continue;
      for (size_t i = 0; i < cand.size(); ++i) {
        if (std::abs((e->point - cand[i]).norm() - radius[i]) < 0.03) {
          ++count[i];
          break;
        }
      }
    }
  }
  std::vector<Vec2> out;
  for (size_t i = 0; i < cand.size(); ++i) {
    if (count[i] >= min_echoes) out.push_back(cand[i]);
  }
  return out;
}

TEST(AcceptanceTest, HomeRunPrecisionRecallAndLines) {
  const FloorPlan plan = LoadPlanYaml(kHome);
  Simulator::Options so;
  so.seed = 1;
  const Simulator sim(so);
  const ExplorationLog log = sim.Run(plan);
  const RunFeatures f = Extract(log);
  const Scene scene(plan);
  const std::vector<Vec2> truth = SeenTruth(scene, sim, log, f.scans, 15);
  ASSERT_GT(truth.size(), 30u);
  const FeatureScore s = ScoreFeatures(f.points, truth, 0.15);
  std::printf(
      "home seed 1: %d salient features, %d true points, precision %.3f recall %.3f "
      "(0.15 m), error mean %.3f rmse %.3f m\n",
      s.num_detections, s.num_truth, s.precision, s.recall, s.mean_error_m, s.rmse_m);
  EXPECT_GE(s.precision, 0.9);
  EXPECT_GE(s.recall, 0.8);
  // No salient features on the middle of plain walls: none within 10 cm of a
  // surface and farther than 0.5 m from every corner (convex or concave) and
  // cylinder.
  int mid_wall = 0;
  for (const Vec2& p : f.points) {
    if (scene.Clearance(p) > 0.10) continue;
    double nearest = 1e9;
    for (const Corner& c : scene.corners()) nearest = std::min(nearest, (c.point - p).norm());
    for (const Circle& c : scene.cylinders()) nearest = std::min(nearest, (c.center - p).norm());
    if (nearest > 0.5) {
      ++mid_wall;
      std::printf("mid-wall feature at %.2f %.2f\n", p.x(), p.y());
    }
  }
  // The spec asks for none. (The seed-1 run used to emit one at (3.48, 5.58):
  // a group of hall-wall echoes seen from the south plus dresser-corner echoes
  // seen from the west, whose six refinement inliers came from only four
  // sensor places; RefineOptions::min_inlier_places now rejects it.)
  EXPECT_EQ(mid_wall, 0);
  const LineScore ls = ScoreLines(f.lines, scene.segments(), DegToRad(15), 0.3);
  std::printf("lines: %d, matched %d, median angle error %.2f deg, median offset %.3f m\n",
              ls.num_lines, ls.matched, RadToDeg(ls.median_angle_error_rad), ls.median_offset_m);
  ASSERT_GT(ls.matched, 50);
  EXPECT_LT(ls.median_angle_error_rad, DegToRad(3.0));
  EXPECT_LT(ls.median_offset_m, 0.05);
}

// The paper's Fig. 6 experiment: one convex corner (the TV stand's free
// south-east corner at (3.3, 3.95) in the living room), ten explorations past
// it along different paths (both directions, 0.8–1.3 m away) with different
// seeds. Per exploration, the feature is the mean of the salient features
// emitted within 0.3 m of the corner; passes without one count as misses.
TEST(AcceptanceTest, CornerRepeatability) {
  FloorPlan plan = LoadPlanYaml(kHome);
  const Vec2 corner(3.3, 3.95);
  std::vector<Vec2> features;
  for (int run = 0; run < 10; ++run) {
    Vec2 a(4.8, 2.7 + 0.04 * run), b(1.3, 3.1 - 0.03 * run);
    if (run % 2) std::swap(a, b);
    plan.route.waypoints = {a, b};
    Simulator::Options so;
    so.seed = 100 + run;
    const ExplorationLog log = Simulator(so).Run(plan);
    const RunFeatures f = Extract(log);
    Vec2 sum = Vec2::Zero();
    int n = 0;
    for (const Vec2& p : f.points) {
      if ((p - corner).norm() < 0.3) {
        sum += p;
        ++n;
      }
    }
    std::printf("run %d: %zu scans, %zu features, %d near the corner, mean (%.3f, %.3f)\n", run,
                f.scans.size(), f.points.size(), n, n ? sum.x() / n : 0.0, n ? sum.y() / n : 0.0);
    if (n > 0) features.push_back(sum / n);
  }
  // The corner must be found on (nearly) every pass.
  ASSERT_GE(features.size(), 8u);
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : features) mean += p / features.size();
  Vec2 var = Vec2::Zero();
  for (const Vec2& p : features) var += (p - mean).cwiseAbs2() / (features.size() - 1);
  const Vec2 sd = var.cwiseSqrt();
  std::printf("tv-stand corner: mean (%.3f, %.3f), std (%.3f, %.3f) m, |mean - corner| %.3f m\n",
              mean.x(), mean.y(), sd.x(), sd.y(), (mean - corner).norm());
  EXPECT_LE(sd.x(), 0.03);
  EXPECT_LE(sd.y(), 0.04);
  EXPECT_LT((mean - corner).norm(), 0.05);
}

TEST(AcceptanceTest, CliWritesFeaturesLinesAndPng) {
  const std::string dir = ::testing::TempDir() + "/salient_features_cli";
  FloorPlan plan = LoadPlanYaml(kHome);
  Simulator::Options so;
  so.duration_s = 120.0;
  WriteExplorationLog(dir + "/run.log", Simulator(so).Run(plan));
  const std::string cmd = std::string(SALIENT_CLI) + " -q features --log " + dir +
                          "/run.log --out " + dir + "/out --map " + kHome;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* name : {"features.csv", "lines.csv", "features.png", "features_summary.json"}) {
    std::ifstream in(dir + "/out/" + name);
    EXPECT_TRUE(in.good()) << name;
  }
  std::ifstream csv(dir + "/out/features.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) rows += (!line.empty() && line[0] != '#' && line[0] != 't');
  EXPECT_GT(rows, 0);
  // A bad log is an input error (exit code 2).
  std::ofstream(dir + "/bad.log") << "salient-log 1\nnonsense\n";
  const std::string bad = std::string(SALIENT_CLI) + " -q features --log " + dir +
                          "/bad.log --out " + dir + "/bad 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
}

}  // namespace
}  // namespace salient
