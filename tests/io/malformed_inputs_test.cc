// Malformed inputs for the non-plan readers (issue "hardening"): exploration
// logs, TUM trajectories, range–bearing logs, landmark maps, placement files
// and map_server occupancy maps. Each must reject broken input with an
// InputError naming the file, the line (or key) and what was expected.
// Then the CLI level: the `salient` binary exits with status 2 and names
// file:line on stderr, and an interrupted write (SIGINT / SIGTERM) leaves no
// temporary or half-written file behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/LU>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "salient/batch/sweep.h"
#include "salient/io/atomic_file.h"
#include "salient/io/error.h"
#include "salient/io/exploration_log.h"
#include "salient/io/trajectory_io.h"
#include "salient/mapping/map_io.h"
#include "salient/report/placement_io.h"
#include "salient/slam/landmark_map.h"
#include "salient/slam/rb_log.h"
#include "salient/slam/slam_runner.h"
#include "tests/testing/input_errors.h"

namespace salient {
namespace {

namespace fs = std::filesystem;
using testing_support::ExpectFragments;
using testing_support::Join;
using testing_support::MessageOf;

// Returns the base text with 1-based line `line` replaced ("" deletes it).
std::string Replace(std::vector<std::string> lines, int line, const std::string& text) {
  if (text.empty()) {
    lines.erase(lines.begin() + (line - 1));
  } else {
    lines[line - 1] = text;
  }
  return Join(lines);
}

struct TextCase {
  std::string name;
  std::string text;
  std::vector<std::string> expected;
};

std::ostream& operator<<(std::ostream& os, const TextCase& c) { return os << c.name; }

std::string CaseName(const testing::TestParamInfo<TextCase>& i) { return i.param.name; }

// ---------------------------------------------------------------------------
// Exploration logs.

const std::vector<std::string> kLog = {
    "salient-log 1",             // 1
    "robot pioneer3dx",          // 2
    "beam_width_deg 30",         // 3
    "max_range_m 4.335",         // 4
    "sonar 0 0.069 0.136 90 1",  // 5
    "sonar 1 0.114 0.119 50 1",  // 6
    "sonar 2 0.148 0.078 30 1",  // 7
    "end_header",                // 8
    "odom 0 0 0 0",              // 9
    "sonar 0 1.0 - 2.5",         // 10
    "truth 0 1 2 0",             // 11
    "odom 1 0.2 0 0",            // 12
    "sonar 1 1.1 - 2.4",         // 13
    "lm 1 3 2.0 0.5",            // 14
};

std::vector<TextCase> LogCases() {
  const std::string full = Join(kLog);
  return {
      {"Empty", "", {"bad.log", "empty log", "salient-log 1"}},
      {"OnlyComments", "# a comment\n\n# another\n", {"bad.log", "empty log"}},
      {"WrongMagic", Replace(kLog, 1, "salient-lag 1"), {"bad.log:1:", "salient-log"}},
      {"UnsupportedVersion", Replace(kLog, 1, "salient-log 7"), {"bad.log:1:", "version 7"}},
      {"TruncatedInHeader", Join({kLog.begin(), kLog.begin() + 6}), {"bad.log:", "end_header"}},
      {"NoSonarAtAll",
       Join({"salient-log 1", "robot pioneer3dx", "end_header", "odom 0 0 0 0"}),
       {"bad.log:3:", "declares no sonar"}},
      {"UnknownHeaderKey",
       Replace(kLog, 2, "robbot pioneer3dx"),
       {"bad.log:2:", "robbot", "unknown header key"}},
      {"SonarIdsOutOfOrder",
       Replace(kLog, 6, "sonar 5 0.114 0.119 50 1"),
       {"bad.log:6:", "sonar", "expected sonar id 1"}},
      {"SonarActiveFlagTwo",
       Replace(kLog, 6, "sonar 1 0.114 0.119 50 2"),
       {"bad.log:6:", "active", "0 or 1"}},
      {"BeamWidthAbsurd",
       Replace(kLog, 3, "beam_width_deg 200"),
       {"bad.log:3:", "beam_width_deg", "(0, 180)"}},
      {"MaxRangeNegative", Replace(kLog, 4, "max_range_m -4"), {"bad.log:4:", "max_range_m"}},
      {"MaxRangeAbsurd", Replace(kLog, 4, "max_range_m 1e9"), {"bad.log:4:", "max_range_m"}},
      {"WheelRadiusZero", Replace(kLog, 2, "wheels 0 0.33"), {"bad.log:2:", "wheels", "positive"}},
      {"UnknownRecordType", full + "laser 2 1 2 3\n", {"bad.log:15:", "laser", "unknown record"}},
      {"TimestampBackwards", full + "odom 0.5 0.3 0 0\n", {"bad.log:15:", "odom", "backwards"}},
      {"TimestampNaN", full + "odom nan 0.3 0 0\n", {"bad.log:15:", "odom", "finite"}},
      {"TimestampInfinite", full + "odom inf 0.3 0 0\n", {"bad.log:15:", "odom", "finite"}},
      {"PoseNaN", full + "odom 2 0.3 NaN 0\n", {"bad.log:15:", "odom", "finite"}},
      {"RangeNaN", full + "sonar 2 nan - 2.4\n", {"bad.log:15:", "sonar", "finite"}},
      {"RangeNegative", full + "sonar 2 -1.0 - 2.4\n", {"bad.log:15:", "sonar", "(0, 100]"}},
      {"RangeZero", full + "sonar 2 0 - 2.4\n", {"bad.log:15:", "sonar", "(0, 100]"}},
      {"RangeAbsurd", full + "sonar 2 1e6 - 2.4\n", {"bad.log:15:", "sonar", "(0, 100]"}},
      {"SonarTooFewRanges", full + "sonar 2 1.0 2.0\n", {"bad.log:15:", "sonar", "3 ranges"}},
      {"SonarTooManyRanges", full + "sonar 2 1.0 2.0 3.0 4.0\n", {"bad.log:15:", "3 ranges"}},
      {"TruncatedLastRecord", full.substr(0, full.size() - 8), {"bad.log:14:", "lm"}},
      {"RecordWithoutTimestamp", full + "odom\n", {"bad.log:15:", "timestamp"}},
      {"NumberWithTrailingText", full + "odom 2 0.3x 0 0\n", {"bad.log:15:", "0.3x"}},
      {"LandmarkIdBelowMinusOne", full + "lm 2 -5 2.0 0.5\n", {"bad.log:15:", "lm", "id"}},
      {"LandmarkZeroRange", full + "lm 2 3 0 0.5\n", {"bad.log:15:", "lm", "range"}},
      {"WheelsRecordMissingField", full + "wheels 2 1.0\n", {"bad.log:15:", "wheels"}},
  };
}

class MalformedExplorationLog : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedExplorationLog, RejectedWithFileLineAndKey) {
  const TextCase& c = GetParam();
  const std::string msg = MessageOf([&] { ParseExplorationLog(c.text, "bad.log"); });
  ExpectFragments(msg, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedExplorationLog, testing::ValuesIn(LogCases()), CaseName);

TEST(MalformedExplorationLogBase, BaseIsValid) {
  const ExplorationLog log = ParseExplorationLog(Join(kLog), "base.log");
  EXPECT_EQ(log.header.ring.size(), 3);
  EXPECT_EQ(log.records.size(), 6u);
}

TEST(MalformedExplorationLogFile, MissingFileNamesThePath) {
  const std::string msg = MessageOf([] { ReadExplorationLog("/nonexistent/run.log"); });
  ExpectFragments(msg, {"/nonexistent/run.log", "cannot open"});
}

// ---------------------------------------------------------------------------
// TUM trajectories.

std::vector<TextCase> TumCases() {
  const std::string ok = "0 1 2 0 0 0 0 1\n1 1.1 2 0 0 0 0 1\n";
  return {
      {"WrongFieldCount", ok + "2 1 2 0 0 0 1\n", {"bad.tum:3:", "8 fields"}},
      {"TimestampRepeated", ok + "1 1.2 2 0 0 0 0 1\n", {"bad.tum:3:", "increase"}},
      {"TimestampBackwards", ok + "0.5 1.2 2 0 0 0 0 1\n", {"bad.tum:3:", "increase"}},
      {"NaNPosition", ok + "2 nan 2 0 0 0 0 1\n", {"bad.tum:3:", "finite"}},
      {"ZeroQuaternion", ok + "2 1 2 0 0 0 0 0\n", {"bad.tum:3:", "quaternion"}},
  };
}

class MalformedTum : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedTum, RejectedWithFileAndLine) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParseTum(c.text, "bad.tum"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedTum, testing::ValuesIn(TumCases()), CaseName);

// ---------------------------------------------------------------------------
// Range–bearing logs.

std::vector<TextCase> RbCases() {
  const std::string head = "sigma 0.01 0.01 0.005 0.05 0.01\n";
  return {
      {"Empty", "", {"bad.rb", "sigma", "missing"}},
      {"RecordBeforeSigma", "odom 0 0.1 0 0\n" + head, {"bad.rb:1:", "odom", "sigma"}},
      {"SigmaRepeated", head + head, {"bad.rb:2:", "sigma", "repeated"}},
      {"SigmaNegative", "sigma 0.01 -0.01 0.005 0.05 0.01\n", {"bad.rb:1:", "sigma", "σ"}},
      {"TimeBackwards", head + "odom 1 0.1 0 0\nobs 0.5 3 1.0 0.2\n", {"bad.rb:3:", "obs", "back"}},
      {"UnknownRecord", head + "odom 1 0.1 0 0\nlaser 1 2\n", {"bad.rb:3:", "laser", "unknown"}},
      {"NaNRange", head + "odom 1 0.1 0 0\nobs 1 3 nan 0.2\n", {"bad.rb:3:", "obs", "finite"}},
      {"TruncatedObs", head + "odom 1 0.1 0 0\nobs 1 3\n", {"bad.rb:3:", "obs", "fields"}},
  };
}

class MalformedRbLog : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedRbLog, RejectedWithFileAndLine) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParseRbLog(c.text, "bad.rb"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedRbLog, testing::ValuesIn(RbCases()), CaseName);

// ---------------------------------------------------------------------------
// Landmark maps (JSON: no lines in the messages, keys instead).

std::vector<TextCase> LandmarkCases() {
  const std::string pt =
      R"({"id": 1, "position": [1, 2], "covariance": [[1, 0], [0, 1]], "num_observations": 3})";
  return {
      {"Empty", "", {"bad.json", "JSON"}},
      {"Truncated", R"({"version": 1, "points": [)", {"bad.json", "JSON"}},
      {"NotAnObject", "[1, 2, 3]", {"bad.json", "object"}},
      {"WrongVersion", R"({"version": 9, "points": [], "lines": []})", {"bad.json", "version"}},
      {"PointsNotArray", R"({"version": 1, "points": 3, "lines": []})", {"bad.json", "points"}},
      {"PositionWrongType",
       R"({"version": 1, "points": [{"id": 1, "position": "here", "covariance": [[1, 0], [0, 1]],
           "num_observations": 3}], "lines": []})",
       {"bad.json", "points[0].position"}},
      {"CovarianceAsymmetric",
       R"({"version": 1, "points": [{"id": 1, "position": [1, 2], "covariance": [[1, 0.5], [0, 1]],
           "num_observations": 3}], "lines": []})",
       {"bad.json", "points[0].covariance", "symmetric"}},
      {"MissingLines", R"({"version": 1, "points": [)" + pt + "]}", {"bad.json", "lines"}},
      {"SurveyedNotBool",
       R"({"version": 1, "points": [{"id": 1, "position": [1, 2], "covariance": [[1, 0], [0, 1]],
           "num_observations": 0, "surveyed": 1}], "lines": []})",
       {"bad.json", "points[0].surveyed", "true or false"}},
  };
}

TEST(LandmarkMapJson, SurveyedFlagRoundTripsAndIsOptional) {
  LandmarkMap map;
  map.points.resize(2);
  map.points[1].surveyed = true;
  const std::string text = LandmarkMapToJson(map);
  const LandmarkMap back = ParseLandmarkMapJson(text, "m.json");
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_FALSE(back.points[0].surveyed);
  EXPECT_TRUE(back.points[1].surveyed);
  // Written only when true: an ordinary map's file is unchanged.
  EXPECT_EQ(text.find("surveyed"), text.rfind("surveyed"));
}

class MalformedLandmarkMap : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedLandmarkMap, RejectedWithFileAndKey) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParseLandmarkMapJson(c.text, "bad.json"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedLandmarkMap, testing::ValuesIn(LandmarkCases()), CaseName);

// ---------------------------------------------------------------------------
// SLAM time series (timeseries.csv, read back by `salient plan`).

const std::string kTimeseriesHeader =
    "t,x,y,theta,det_Pvv,sigma_x,sigma_y,sigma_theta,nees,num_landmarks,num_updates,mean_nis,"
    "cov_xy,cov_xtheta,cov_ytheta\n";

std::vector<TextCase> TimeseriesCases() {
  const std::string ok = "0,1,2,0.1,1e-9,0.1,0.2,0.01,,3,0,,0.001,0,0\n";
  return {
      {"Empty", "", {"bad.csv:1", "header"}},
      {"OldHeader",
       "t,x,y,theta,det_Pvv,sigma_x,sigma_y,sigma_theta,nees,num_landmarks,num_updates,mean_nis\n",
       {"bad.csv:1", "cov_xy"}},
      {"ShortRow", kTimeseriesHeader + ok + "1,2,3\n", {"bad.csv:3", "15", "found 3"}},
      {"NotANumber",
       kTimeseriesHeader + "0,one,2,0.1,1e-9,0.1,0.2,0.01,,3,0,,0,0,0\n",
       {"bad.csv:2", "x", "one"}},
      {"NegativeSigma",
       kTimeseriesHeader + "0,1,2,0.1,1e-9,-0.1,0.2,0.01,,3,0,,0,0,0\n",
       {"bad.csv:2", "sigma"}},
      {"InfiniteCovariance",
       kTimeseriesHeader + "0,1,2,0.1,1e-9,0.1,0.2,0.01,,3,0,,inf,0,0\n",
       {"bad.csv:2", "cov_xy", "finite"}},
  };
}

class MalformedTimeseries : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedTimeseries, RejectedWithFileLineAndColumn) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParseSlamTimeseries(c.text, "bad.csv"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedTimeseries, testing::ValuesIn(TimeseriesCases()),
                         CaseName);

TEST(SlamTimeseries, WrittenStepsReadBackWithTheirCovariance) {
  SlamResult r;
  SlamStep s;
  s.t = 0.5;
  s.pose = {1.0, 2.0, -0.3};
  s.Pvv << 0.04, 0.01, -0.002, 0.01, 0.09, 0.003, -0.002, 0.003, 0.0004;
  s.det_Pvv = s.Pvv.determinant();
  s.nees = 2.5;
  s.num_landmarks = 4;
  r.steps = {s, s};
  r.steps[1].nees.reset();
  const testing_support::ScratchDir dir("salient_ts", "roundtrip");
  WriteSlamOutputs(dir.dir().string(), r, "test");
  const std::vector<SlamStep> back = ReadSlamTimeseries((dir.dir() / "timeseries.csv").string());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_LT((back[0].Pvv - s.Pvv).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(back[0].pose.theta, -0.3, 1e-12);
  EXPECT_NEAR(*back[0].nees, 2.5, 1e-12);
  EXPECT_FALSE(back[1].nees.has_value());
  EXPECT_EQ(back[1].num_landmarks, 4);
}

// ---------------------------------------------------------------------------
// Placement files.

const std::vector<std::string> kPlacement = {
    "salient_placement: 1",                      // 1
    "plan: home",                                // 2
    "cylinders:",                                // 3
    "  - {id: 1, x: 3.2, y: 4.5, radius: 0.1}",  // 4
    "  - id: 2",                                 // 5
    "    x: 5.0",                                // 6
    "    y: 1.5",                                // 7
    "    radius: 0.08",                          // 8
    "    reference_corner: [4.8, 1.2]",          // 9
};

std::vector<TextCase> PlacementCases() {
  return {
      {"Empty", "", {"bad.yaml", "salient_placement"}},
      {"WrongVersion",
       Replace(kPlacement, 1, "salient_placement: 2"),
       {"bad.yaml:1:", "salient_placement", "version 1"}},
      {"MissingCylinders", Join({kPlacement[0], kPlacement[1]}), {"bad.yaml", "cylinders"}},
      {"CylindersNotList", Join({kPlacement[0], "cylinders: 3"}), {"bad.yaml:2:", "cylinders"}},
      {"UnknownTopKey", Join(kPlacement) + "colour: red\n", {"bad.yaml:10:", "colour", "unknown"}},
      {"UnknownCylinderKey",
       Replace(kPlacement, 4, "  - {id: 1, x: 3.2, y: 4.5, radius: 0.1, z: 1}"),
       {"bad.yaml:4:", "cylinders[0].z", "unknown"}},
      {"ZeroRadius",
       Replace(kPlacement, 8, "    radius: 0"),
       {"bad.yaml:8:", "cylinders[1].radius"}},
      {"AbsurdRadius",
       Replace(kPlacement, 8, "    radius: 1e6"),
       {"bad.yaml:8:", "cylinders[1].radius", "[0.005, 2]"}},
      {"NaNCoordinate",
       Replace(kPlacement, 6, "    x: .nan"),
       {"bad.yaml:6:", "cylinders[1].x", "finite"}},
      {"CoordinateIsText",
       Replace(kPlacement, 6, "    x: left"),
       {"bad.yaml:6:", "cylinders[1].x", "number"}},
      {"MissingY", Replace(kPlacement, 7, ""), {"bad.yaml", "cylinders[1].y", "missing"}},
      {"CornerThreeNumbers",
       Replace(kPlacement, 9, "    reference_corner: [4.8, 1.2, 0]"),
       {"bad.yaml:9:", "reference_corner", "[x, y]"}},
      {"TruncatedFlowMapping",
       Replace(kPlacement, 4, "  - {id: 1, x: 3.2, y: 4.5"),
       {"bad.yaml:", "invalid YAML"}},
      {"IdNotAnInteger",
       Replace(kPlacement, 5, "  - id: 1e30"),
       {"bad.yaml:5:", "cylinders[1].id"}},
  };
}

class MalformedPlacement : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedPlacement, RejectedWithFileLineAndKey) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParsePlacementYaml(c.text, "bad.yaml"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedPlacement, testing::ValuesIn(PlacementCases()), CaseName);

TEST(MalformedPlacementBase, BaseIsValid) {
  const PlacementFile p = ParsePlacementYaml(Join(kPlacement), "base.yaml");
  ASSERT_EQ(p.cylinders.size(), 2u);
  EXPECT_TRUE(p.cylinders[1].reference_corner.has_value());
}

// ---------------------------------------------------------------------------
// Sweep files (batch). Map files need not exist at parse time (their runs
// fail when executed), so the base names a map that does not exist.

const std::vector<std::string> kSweep = {
    "salient_sweep: 1",               // 1
    "name: s",                        // 2
    "maps: [home.yaml]",              // 3
    "strategies:",                    // 4
    "  - none",                       // 5
    "  - optimized: [2, 4]",          // 6
    "sensors:",                       // 7
    "  beam_width_deg: [30, 20]",     // 8
    "  noise_scale: 1",               // 9
    "seeds: {first: 1, count: 3}",    // 10
    "simulation: {duration_s: 120}",  // 11
};

std::vector<TextCase> SweepCases() {
  return {
      {"Empty", "", {"bad.sweep.yaml", "salient_sweep"}},
      {"WrongVersion",
       Replace(kSweep, 1, "salient_sweep: 3"),
       {"bad.sweep.yaml:1:", "salient_sweep"}},
      {"NoMaps", Replace(kSweep, 3, ""), {"bad.sweep.yaml", "maps"}},
      {"EmptyMaps", Replace(kSweep, 3, "maps: []"), {"bad.sweep.yaml:3:", "maps", "at least one"}},
      {"UnknownKey", Join(kSweep) + "colour: red\n", {"bad.sweep.yaml:12:", "colour", "unknown"}},
      {"ZeroCylinders",
       Replace(kSweep, 6, "  - optimized: [0, 4]"),
       {"bad.sweep.yaml:6:", "strategies", "1..1000"}},
      {"UnknownStrategy", Replace(kSweep, 5, "  - clever"), {"bad.sweep.yaml:5:", "strategies"}},
      {"BeamWidthAbsurd",
       Replace(kSweep, 8, "  beam_width_deg: [30, 720]"),
       {"bad.sweep.yaml:8:", "beam_width_deg", "180"}},
      {"NegativeNoiseScale",
       Replace(kSweep, 9, "  noise_scale: -1"),
       {"bad.sweep.yaml:9:", "noise_scale"}},
      {"SeedCountZero",
       Replace(kSweep, 10, "seeds: {first: 1, count: 0}"),
       {"bad.sweep.yaml:10:", "seeds.count"}},
      {"SeedNegative", Replace(kSweep, 10, "seeds: [1, -2]"), {"bad.sweep.yaml:10:", "seeds"}},
      {"SeedDuplicate",
       Replace(kSweep, 10, "seeds: [1, 2, 1]"),
       {"bad.sweep.yaml:10:", "seeds", "duplicate"}},
      {"NegativeDuration",
       Replace(kSweep, 11, "simulation: {duration_s: -5}"),
       {"bad.sweep.yaml:11:", "simulation.duration_s"}},
      {"DurationIsText",
       Replace(kSweep, 11, "simulation: {duration_s: long}"),
       {"bad.sweep.yaml:11:", "simulation.duration_s", "number"}},
      {"TruncatedYaml",
       Replace(kSweep, 10, "seeds: {first: 1, count: 3"),
       {"bad.sweep.yaml:", "invalid YAML"}},
  };
}

class MalformedSweep : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedSweep, RejectedWithFileLineAndKey) {
  const TextCase& c = GetParam();
  ExpectFragments(MessageOf([&] { ParseSweep(c.text, "bad.sweep.yaml"); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedSweep, testing::ValuesIn(SweepCases()), CaseName);

TEST(MalformedSweepBase, BaseIsValid) {
  const Sweep s = ParseSweep(Join(kSweep), "base.sweep.yaml");
  EXPECT_EQ(s.runs.size(), 1u * 3u * 2u * 3u);
}

// ---------------------------------------------------------------------------
// Scratch directories and the CLI.

// A fresh directory per case under the test temp dir.
class ScratchDir : public testing_support::ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : testing_support::ScratchDir("salient_io_malformed", name) {}
};

// Returns the names of the entries under `dir` (recursively) that contain
// ".tmp.".
std::vector<std::string> Temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp.") != std::string::npos) out.push_back(e.path().string());
  }
  return out;
}

std::vector<TextCase> MapServerCases() {
  const std::string ok =
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return {
      {"MissingImage", ok, {"m.pgm", "image"}},
      {"MissingResolution",
       "image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       {"map.yaml", "resolution", "missing"}},
      {"NegativeResolution",
       "image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
       "free_thresh: 0.196\n",
       {"map.yaml", "resolution"}},
      {"OriginTwoNumbers",
       "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
       "free_thresh: 0.196\n",
       {"map.yaml:3:", "origin"}},
  };
}

class MalformedMapServer : public testing::TestWithParam<TextCase> {};

TEST_P(MalformedMapServer, RejectedWithFileAndKey) {
  const TextCase& c = GetParam();
  const ScratchDir dir("mapserver_" + c.name);
  const std::string yaml = dir.Write("map.yaml", c.text);
  ExpectFragments(MessageOf([&] { ReadMapServer(yaml); }), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedMapServer, testing::ValuesIn(MapServerCases()), CaseName);

struct CommandResult {
  int exit_code = -1;
  std::string err;
};

// Runs `args` through the built CLI with stderr captured in a file.
CommandResult RunCli(const std::string& args, const ScratchDir& dir) {
  const std::string err_path = dir.Path("stderr.txt");
  const std::string cmd = std::string(SALIENT_CLI) + " " + args + " >/dev/null 2>" + err_path;
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

TEST(MalformedInputCli, SimulateRejectsBadPlanWithExitCode2) {
  const ScratchDir dir("cli_plan");
  const std::string plan =
      dir.Write("bad.yaml",
                "salient_plan: 1\nwalls:\n  - {points: [[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]}\n"
                "route:\n  speed: -0.2\n  waypoints: [[1, 1], [2, 1]]\n");
  const CommandResult r = RunCli("simulate --map " + plan + " --out " + dir.Path("out"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectFragments(r.err, {"bad.yaml:5:", "route.speed"});
  EXPECT_FALSE(fs::exists(dir.Path("out/run.log")));
}

TEST(MalformedInputCli, SimulateRejectsMissingPlan) {
  const ScratchDir dir("cli_missing");
  const CommandResult r =
      RunCli("simulate --map " + dir.Path("nope.yaml") + " --out " + dir.Path("out"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectFragments(r.err, {"nope.yaml"});
}

TEST(MalformedInputCli, SlamRejectsLogWithBackwardsTime) {
  const ScratchDir dir("cli_log");
  const std::string log = dir.Write("bad.log", Join(kLog) + "odom 0.5 0.3 0 0\n");
  const CommandResult r = RunCli("slam --log " + log + " --out " + dir.Path("out"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectFragments(r.err, {"bad.log:15:", "backwards"});
}

TEST(MalformedInputCli, FeaturesRejectsLogWithoutSonar) {
  const ScratchDir dir("cli_nosonar");
  const std::string log =
      dir.Write("nosonar.log", "salient-log 1\nrobot pioneer3dx\nend_header\nodom 0 0 0 0\n");
  const CommandResult r = RunCli("features --log " + log + " --out " + dir.Path("out"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectFragments(r.err, {"nosonar.log:3:", "no sonar"});
}

TEST(MalformedInputCli, ImportRejectsTruncatedAriaMap) {
  const ScratchDir dir("cli_aria");
  const std::string map = dir.Write("bad.map", "2D-Map\nLINES\n0 0 6000 0\n6000 0 60");
  const CommandResult r = RunCli("import " + map + " --out " + dir.Path("out.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectFragments(r.err, {"bad.map:4:", "LINES"});
  EXPECT_FALSE(fs::exists(dir.Path("out.yaml")));
}

// ---------------------------------------------------------------------------
// Atomic writes and interrupts.

TEST(AtomicWrite, WriterThatThrowsLeavesOldContentsAndNoTemporary) {
  const ScratchDir dir("atomic_throw");
  const std::string path = dir.Path("out.txt");
  WriteFileAtomic(path, "old\n");
  EXPECT_THROW(WriteStreamAtomic(path,
                                 [](std::ostream& os) {
                                   os << "half a fi";
                                   throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ReadFile(path), "old\n");
  EXPECT_TRUE(Temporaries(dir.dir()).empty());
  EXPECT_EQ(NumRegisteredTemporaries(), 0);
}

TEST(AtomicWrite, TemporaryIsRegisteredOnlyWhileWriting) {
  const ScratchDir dir("atomic_registry");
  int during = -1;
  WriteStreamAtomic(dir.Path("a.txt"), [&](std::ostream& os) {
    during = NumRegisteredTemporaries();
    os << "x";
  });
  EXPECT_EQ(during, 1);
  EXPECT_EQ(NumRegisteredTemporaries(), 0);
}

TEST(AtomicWrite, StaleTemporaryOfDeadProcessIsSwept) {
  const ScratchDir dir("atomic_stale");
  // A pid that cannot exist (above the kernel's pid_max limit of 2^22).
  const std::string stale = dir.Write("out.txt.tmp.99999999.0", "half");
  const std::string live = dir.Write("out.txt.tmp." + std::to_string(::getppid()) + ".0", "busy");
  WriteFileAtomic(dir.Path("out.txt"), "complete\n");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live)) << "a live process's temporary must be left alone";
  EXPECT_EQ(ReadFile(dir.Path("out.txt")), "complete\n");
}

// Forks a child that installs the handlers, starts an atomic write of `path`,
// writes half the contents, reports through a pipe and blocks; the parent
// sends `signo` mid-write. Returns the child's wait status.
int InterruptMidWrite(const std::string& path, int signo) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    InstallInterruptHandlers();
    try {
      WriteStreamAtomic(path, [&](std::ostream& os) {
        os << "first half of the file\n";
        os.flush();
        const char ready = 'r';
        if (::write(fds[1], &ready, 1) != 1) ::_exit(3);
        for (;;) ::pause();
      });
    } catch (...) {
    }
    ::_exit(4);  // not reached: the signal kills the child
  }
  ::close(fds[1]);
  char c = 0;
  const bool ready = ::read(fds[0], &c, 1) == 1;
  ::close(fds[0]);
  if (ready) ::kill(pid, signo);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return ready ? status : -1;
}

class InterruptedWrite : public testing::TestWithParam<int> {};

TEST_P(InterruptedWrite, LeavesNoTemporaryAndTheNextRunOverwrites) {
  const int signo = GetParam();
  const ScratchDir dir("interrupt_" + std::to_string(signo));
  const std::string path = dir.Path("result/summary.json");
  // A previous complete result, to be preserved by the interrupted run.
  WriteFileAtomic(path, "{\"previous\": true}\n");
  const int status = InterruptMidWrite(path, signo);
  ASSERT_NE(status, -1) << "child did not reach the write";
  ASSERT_TRUE(WIFSIGNALED(status)) << "child must die of the signal, status " << status;
  EXPECT_EQ(WTERMSIG(status), signo);
  EXPECT_TRUE(Temporaries(dir.dir()).empty()) << Temporaries(dir.dir()).front();
  EXPECT_EQ(ReadFile(path), "{\"previous\": true}\n") << "no half-written file";
  WriteFileAtomic(path, "{\"next\": true}\n");
  EXPECT_EQ(ReadFile(path), "{\"next\": true}\n");
  EXPECT_TRUE(Temporaries(dir.dir()).empty());
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptedWrite, testing::Values(SIGINT, SIGTERM),
                         [](const testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

// The CLI end to end: `salient simulate` killed with SIGTERM at several
// points of its run leaves either nothing or complete files (never a
// temporary), and a rerun completes and overwrites.
TEST(InterruptedCli, SimulateKilledBySigtermLeavesNoPartialOutput) {
  const ScratchDir dir("cli_interrupt");
  const std::string out = dir.Path("out");
  const std::string plan = std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml";
  for (int delay_ms : {50, 200, 600, 1200}) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int devnull = ::open("/dev/null", O_WRONLY);
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
      ::execl(SALIENT_CLI, SALIENT_CLI, "simulate", "--map", plan.c_str(), "--out", out.c_str(),
              "--duration", "600", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
        << "delay " << delay_ms << " ms, status " << status;
    EXPECT_TRUE(Temporaries(out).empty()) << "delay " << delay_ms << " ms";
    // Whatever exists is complete: a log that parses.
    if (fs::exists(out + "/run.log")) {
      EXPECT_NO_THROW(ReadExplorationLog(out + "/run.log")) << "delay " << delay_ms << " ms";
    }
  }
  const CommandResult r =
      RunCli("simulate --map " + plan + " --out " + out + " --duration 600", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NO_THROW(ReadExplorationLog(out + "/run.log"));
  EXPECT_TRUE(fs::exists(out + "/simulate.png"));
  EXPECT_TRUE(Temporaries(out).empty());
}

// Counts runs/<id>/summary.json files under a batch output folder.
std::vector<fs::path> Summaries(const fs::path& out) {
  std::vector<fs::path> v;
  std::error_code ec;
  if (!fs::exists(out / "runs", ec)) return v;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    if (fs::exists(e.path() / "summary.json")) v.push_back(e.path() / "summary.json");
  }
  return v;
}

// `salient batch run` killed with SIGTERM once some runs are complete: no
// temporary or partial file remains, and the rerun keeps the finished runs
// (same bytes, not rerun) and completes the rest.
TEST(InterruptedCli, BatchResumesAfterSigtermWithoutLosingFinishedRuns) {
  const ScratchDir dir("cli_batch");
  const std::string plan = std::string(SALIENT_SOURCE_DIR) + "/maps/home.yaml";
  const std::string sweep =
      dir.Write("sweep.yaml", "salient_sweep: 1\nname: resume\nmaps: [" + plan +
                                  "]\nstrategies: [none]\nseeds: {first: 1, count: 6}\n"
                                  "simulation: {duration_s: 120}\n");
  const std::string out = dir.Path("out");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(SALIENT_CLI, SALIENT_CLI, "batch", "run", sweep.c_str(), "--out", out.c_str(), "-j",
            "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait (at most 120 s) for the first finished run, then kill mid-batch.
  for (int i = 0; i < 6000 && Summaries(out).empty(); ++i) {
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) FAIL() << "batch ended early, status " << st;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::vector<fs::path> done = Summaries(out);
  ASSERT_FALSE(done.empty()) << "no run finished within 120 s";
  ASSERT_LT(done.size(), 6u) << "the batch finished before the kill: nothing to resume";
  EXPECT_TRUE(Temporaries(out).empty()) << Temporaries(out).front();
  std::vector<std::string> before;
  std::vector<fs::file_time_type> mtimes;
  for (const fs::path& p : done) {
    before.push_back(ReadFile(p.string()));
    mtimes.push_back(fs::last_write_time(p));
  }
  const CommandResult r = RunCli("batch run " + sweep + " --out " + out + " -j 1", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Summaries(out).size(), 6u);
  EXPECT_TRUE(Temporaries(out).empty());
  for (size_t i = 0; i < done.size(); ++i) {
    EXPECT_EQ(ReadFile(done[i].string()), before[i]) << done[i];
    EXPECT_TRUE(fs::last_write_time(done[i]) == mtimes[i]) << done[i] << " was rerun";
  }
}

}  // namespace
}  // namespace salient
