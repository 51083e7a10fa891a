// Malformed floor plans (issue "hardening"): every plan reader — native
// YAML, ARIA 2D-Map, ROS map_server YAML + image, DXF, and the format-detecting
// loader — must reject broken input with an InputError whose message names
// the file, the line (where the format has lines) or key, and what was
// expected. Table-driven: each row is one malformed input and the fragments
// its message must contain.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "salient/io/error.h"
#include "salient/world/import_aria.h"
#include "salient/world/import_dxf.h"
#include "salient/world/import_ros.h"
#include "salient/world/plan_io.h"
#include "salient/world/plan_loader.h"
#include "tests/testing/input_errors.h"

namespace salient {
namespace {

namespace fs = std::filesystem;
using testing_support::ExpectFragments;
using testing_support::Join;
using testing_support::MessageOf;

// A valid two-room plan; the cases below replace, drop or append lines. The
// line numbers in the comments are the ones the expected messages name.
const std::vector<std::string> kBasePlan = {
    "salient_plan: 1",                                                 // 1
    "name: t",                                                         // 2
    "walls:",                                                          // 3
    "  - name: outline",                                               // 4
    "    points: [[0, 0], [8, 0], [8, 3], [0, 3], [0, 0]]",            // 5
    "  - {name: divider_south, points: [[4, 0], [4, 1.05]]}",          // 6
    "  - {name: divider_north, points: [[4, 1.95], [4, 3]]}",          // 7
    "obstacles:",                                                      // 8
    "  - {name: table, box: {center: [1.5, 2.2], size: [1.4, 0.8]}}",  // 9
    "cylinders:",                                                      // 10
    "  - {name: pillar, center: [6.0, 2.2], radius: 0.15}",            // 11
    "route:",                                                          // 12
    "  speed: 0.25",                                                   // 13
    "  waypoints:",                                                    // 14
    "    - [1.0, 1.0]",                                                // 15
    "    - [3.0, 1.5]",                                                // 16
    "    - [5.0, 1.5]",                                                // 17
    "    - [7.0, 1.0]",                                                // 18
};

// The base plan with 1-based line `line` replaced by `text` (several lines
// when `text` holds newlines; "" deletes the line).
std::string WithLine(int line, const std::string& text) {
  std::vector<std::string> lines = kBasePlan;
  if (text.empty()) {
    lines.erase(lines.begin() + (line - 1));
  } else {
    lines[line - 1] = text;
  }
  return Join(lines);
}

std::string Appended(const std::string& text) { return Join(kBasePlan) + text + "\n"; }

// ---------------------------------------------------------------------------
// Native plan YAML.

struct NativeCase {
  std::string name;
  std::string text;
  std::vector<std::string> expected;  // fragments of the message
};

std::ostream& operator<<(std::ostream& os, const NativeCase& c) { return os << c.name; }

std::vector<NativeCase> NativeCases() {
  return {
      {"EmptyFile", "", {"bad.yaml", "salient_plan"}},
      {"OnlyComment", "# nothing here\n", {"bad.yaml", "salient_plan"}},
      {"TruncatedInsideFlowList", Join(kBasePlan).substr(0, 80), {"bad.yaml:", "invalid YAML"}},
      {"TruncatedAfterWallsKey", "salient_plan: 1\nwalls:\n", {"bad.yaml:", "walls"}},
      {"MissingVersion", WithLine(1, ""), {"bad.yaml:", "salient_plan", "missing"}},
      {"WrongVersion", WithLine(1, "salient_plan: 2"), {"bad.yaml:1:", "salient_plan", "1"}},
      {"VersionIsText", WithLine(1, "salient_plan: one"), {"bad.yaml:1:", "salient_plan"}},
      {"RootIsList", "- salient_plan: 1\n", {"bad.yaml:1:", "expected a YAML mapping"}},
      {"NoWalls",
       "salient_plan: 1\nroute: {waypoints: [[1, 1], [2, 1]]}\n",
       {"bad.yaml:", "walls", "missing"}},
      {"EmptyWallList", "salient_plan: 1\nwalls: []\n", {"bad.yaml:2:", "walls", "at least one"}},
      {"WallsIsScalar", "salient_plan: 1\nwalls: 5\n", {"bad.yaml:2:", "walls", "expected a list"}},
      {"WallWithOnePoint",
       WithLine(6, "  - {name: d, points: [[4, 0]]}"),
       {"bad.yaml:6:", "walls[1].points", "at least 2"}},
      {"WallPointNaN",
       WithLine(6, "  - {name: d, points: [[4, .nan], [4, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].points[0]", "finite"}},
      {"WallPointInfinite",
       WithLine(6, "  - {name: d, points: [[4, 0], [.inf, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].points[1]", "finite"}},
      {"WallPointIsText",
       WithLine(6, "  - {name: d, points: [[four, 0], [4, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].points[0]", "number"}},
      {"WallPointThreeCoordinates",
       WithLine(6, "  - {name: d, points: [[4, 0, 1], [4, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].points[0]", "[x, y]"}},
      {"WallRepeatedPoint",
       WithLine(6, "  - {name: d, points: [[4, 0], [4, 0], [4, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].points[1]", "zero-length"}},
      {"SelfIntersectingPolygon",
       WithLine(9, "  - {name: bowtie, polygon: [[1, 2], [2, 2.6], [2, 2], [1, 2.6]]}"),
       {"bad.yaml:9:", "obstacles[0].polygon", "simple polygon"}},
      {"PolygonTwoPoints",
       WithLine(9, "  - {name: sliver, polygon: [[1, 2], [2, 2.6]]}"),
       {"bad.yaml:9:", "obstacles[0].polygon", "at least 3"}},
      {"PolygonZeroArea",
       WithLine(9, "  - {name: flat, polygon: [[1, 2], [2, 2], [3, 2]]}"),
       {"bad.yaml:9:", "obstacles[0].polygon"}},
      {"PolygonAndBox",
       WithLine(9,
                "  - {name: x, polygon: [[1, 2], [2, 2], [2, 2.5]], box: {center: [1, 2], "
                "size: [1, 1]}}"),
       {"bad.yaml:9:", "obstacles[0]", "not both"}},
      {"BoxNegativeSize",
       WithLine(9, "  - {name: x, box: {center: [1.5, 2.2], size: [-1.4, 0.8]}}"),
       {"bad.yaml:9:", "obstacles[0].box.size", "positive"}},
      {"ObstacleWithoutShape",
       WithLine(9, "  - {name: x, kind: table}"),
       {"bad.yaml:9:", "obstacles[0].polygon", "missing"}},
      {"CylinderNegativeRadius",
       WithLine(11, "  - {name: pillar, center: [6.0, 2.2], radius: -0.15}"),
       {"bad.yaml:11:", "cylinders[0].radius", "positive"}},
      {"CylinderRadiusIsList",
       WithLine(11, "  - {name: pillar, center: [6.0, 2.2], radius: [1]}"),
       {"bad.yaml:11:", "cylinders[0].radius", "number"}},
      {"UnknownTopLevelKey", Appended("wals: []"), {"bad.yaml:19:", "wals", "unknown key"}},
      {"DuplicateKey", Appended("name: again"), {"bad.yaml:19:", "name", "duplicate"}},
      {"UnknownWallKey",
       WithLine(6, "  - {name: d, pionts: [[4, 0], [4, 1.05]]}"),
       {"bad.yaml:6:", "walls[1].pionts", "unknown key"}},
      {"ZeroSpeed", WithLine(13, "  speed: 0"), {"bad.yaml:13:", "route.speed", "positive"}},
      {"NegativeSpeed", WithLine(13, "  speed: -0.2"), {"bad.yaml:13:", "route.speed", "positive"}},
      {"SpeedIsText", WithLine(13, "  speed: fast"), {"bad.yaml:13:", "route.speed", "number"}},
      {"OneWaypoint",
       Join({kBasePlan.begin(), kBasePlan.begin() + 15}),
       {"bad.yaml:", "route.waypoints", "at least 2"}},
      {"RouteThroughWall",
       WithLine(16, "    - [3.0, 0.6]\n    - [5.0, 0.6]"),
       {"bad.yaml:", "route", "divider_south"}},
      {"WaypointInsideObstacle",
       WithLine(16, "    - [1.5, 2.2]"),
       {"bad.yaml:16:", "route.waypoints[1]"}},
      {"WaypointOutsideBuilding", WithLine(18, "    - [9.0, 1.0]"), {"bad.yaml:", "route"}},
      {"BeamWidthZero",
       Appended("robot: {beam_width_deg: 0}"),
       {"bad.yaml:19:", "robot.beam_width_deg", "(0, 180)"}},
      {"SonarOutOfRange",
       Appended("robot: {active_sonars: [0, 1, 16]}"),
       {"bad.yaml:19:", "robot.active_sonars[2]", "0..15"}},
      {"SonarListedTwice",
       Appended("robot: {active_sonars: [0, 1, 1]}"),
       {"bad.yaml:19:", "robot.active_sonars[2]", "twice"}},
      {"NegativeMaxRange",
       Appended("robot: {max_range: -4}"),
       {"bad.yaml:19:", "robot.max_range", "positive"}},
      {"TabIndentation", WithLine(13, "\tspeed: 0.25"), {"bad.yaml:", "YAML"}},
  };
}

class MalformedNativePlan : public testing::TestWithParam<NativeCase> {};

TEST_P(MalformedNativePlan, RejectedWithFileLineAndKey) {
  const NativeCase& c = GetParam();
  const std::string msg = MessageOf([&] { ParsePlanYaml(c.text, "bad.yaml"); });
  ExpectFragments(msg, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedNativePlan, testing::ValuesIn(NativeCases()),
                         [](const testing::TestParamInfo<NativeCase>& i) { return i.param.name; });

// The base plan itself is valid: the table's failures come from the edits.
TEST(MalformedNativePlanBase, BaseIsValid) {
  const FloorPlan plan = ParsePlanYaml(Join(kBasePlan), "base.yaml");
  EXPECT_EQ(plan.walls.size(), 3u);
  EXPECT_EQ(plan.route.waypoints.size(), 4u);
}

// ---------------------------------------------------------------------------
// ARIA 2D-Map.

const char* const kAriaBase =
    "2D-Map\n"                                            // 1
    "LineMinPos: 0 0\n"                                   // 2
    "LineMaxPos: 6000 4000\n"                             // 3
    "Cairn: RobotHome 1000 1000 90 \"\" ICON \"Home\"\n"  // 4
    "LINES\n"                                             // 5
    "0 0 6000 0\n"                                        // 6
    "6000 0 6000 4000\n"                                  // 7
    "6000 4000 0 4000\n"                                  // 8
    "0 4000 0 0\n";                                       // 9

struct AriaCase {
  std::string name;
  std::string text;
  std::vector<std::string> expected;
};

std::ostream& operator<<(std::ostream& os, const AriaCase& c) { return os << c.name; }

std::vector<AriaCase> AriaCases() {
  const std::string base = kAriaBase;
  return {
      {"Empty", "", {"bad.map", "2D-Map"}},
      {"WrongMagic", "3D-Map\nLINES\n0 0 1 1\n", {"bad.map:1:", "2D-Map"}},
      {"NoLines", "2D-Map\nLineMinPos: 0 0\n", {"bad.map", "LINES"}},
      {"EmptyLinesSection", "2D-Map\nLINES\nDATA\n100 100\n", {"bad.map", "LINES"}},
      {"TruncatedLine", base + "0 0 3000\n", {"bad.map:10:", "LINES", "x1 y1 x2 y2"}},
      {"NaNCoordinate", base + "0 0 nan 1500\n", {"bad.map:10:", "LINES"}},
      {"InfCoordinate", base + "0 0 inf 1500\n", {"bad.map:10:", "LINES"}},
      {"TextCoordinate", base + "0 0 three 1500\n", {"bad.map:10:", "LINES"}},
      {"HeaderLineWithoutColon",
       "2D-Map\nLineMinPos 0 0\nLINES\n0 0 1 1\n",
       {"bad.map:2:", "Key: value"}},
      {"CairnWithoutPosition",
       "2D-Map\nCairn: RobotHome\nLINES\n0 0 1000 0\n",
       {"bad.map:2:", "Cairn"}},
      {"ForbiddenAreaZeroArea",
       "2D-Map\nCairn: ForbiddenArea 0 0 0 \"\" ICON \"x\" 100 100 100 900\nLINES\n0 0 1000 0\n",
       {"bad.map:2:", "Cairn", "zero area"}},
      {"ForbiddenAreaWithoutCorners",
       "2D-Map\nCairn: ForbiddenArea 0 0 0 \"\" ICON \"x\"\nLINES\n0 0 1000 0\n",
       {"bad.map:2:", "Cairn", "corners"}},
      {"DataPointTruncated", base + "DATA\n100\n", {"bad.map:11:", "DATA"}},
      {"NumLinesNotACount",
       "2D-Map\nNumLines: many\nLINES\n0 0 1000 0\n",
       {"bad.map:2:", "NumLines", "count"}},
  };
}

class MalformedAriaMap : public testing::TestWithParam<AriaCase> {};

TEST_P(MalformedAriaMap, RejectedWithFileAndLine) {
  const AriaCase& c = GetParam();
  const std::string msg = MessageOf([&] { ParseAriaMap(c.text, "bad.map"); });
  ExpectFragments(msg, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedAriaMap, testing::ValuesIn(AriaCases()),
                         [](const testing::TestParamInfo<AriaCase>& i) { return i.param.name; });

TEST(MalformedAriaMapBase, BaseIsValid) {
  const ImportedPlan p = ParseAriaMap(kAriaBase, "base.map");
  EXPECT_FALSE(p.plan.walls.empty());
}

// ---------------------------------------------------------------------------
// File-based readers: each case writes its files into a fresh directory.

// A fresh directory per case under the test temp dir.
class ScratchDir : public testing_support::ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : testing_support::ScratchDir("salient_malformed", name) {}
};

// A 40×30 binary PGM: free inside, a 2-pixel occupied border.
std::string RoomPgm() {
  const int w = 40, h = 30;
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const bool wall = r < 2 || c < 2 || r >= h - 2 || c >= w - 2;
      s.push_back(static_cast<char>(wall ? 0 : 254));
    }
  }
  return s;
}

const char* const kRosBase =
    "image: room.pgm\n"          // 1
    "resolution: 0.05\n"         // 2
    "origin: [-1.0, -0.5, 0]\n"  // 3
    "negate: 0\n"                // 4
    "occupied_thresh: 0.65\n"    // 5
    "free_thresh: 0.196\n";      // 6

std::string RosWith(const std::string& from, const std::string& to) {
  std::string s = kRosBase;
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

struct RosCase {
  std::string name;
  std::string yaml;
  std::string image;  // written as room.pgm unless empty
  std::vector<std::string> expected;
};

std::ostream& operator<<(std::ostream& os, const RosCase& c) { return os << c.name; }

std::vector<RosCase> RosCases() {
  const std::string pgm = RoomPgm();
  return {
      {"MissingImageFile", kRosBase, "", {"map.yaml", "image", "room.pgm"}},
      {"CorruptImage", kRosBase, "P5\n40 30\n255\n\x01\x02", {"map.yaml", "image"}},
      {"NotAnImage", kRosBase, "this is not a picture\n", {"map.yaml", "image"}},
      {"MissingImageKey", RosWith("image: room.pgm\n", ""), pgm, {"map.yaml"}},
      {"ImageIsList",
       RosWith("image: room.pgm", "image: [room.pgm]"),
       pgm,
       {"map.yaml:1:", "image"}},
      {"ZeroResolution",
       RosWith("resolution: 0.05", "resolution: 0"),
       pgm,
       {"map.yaml:2:", "resolution"}},
      {"NegativeResolution",
       RosWith("resolution: 0.05", "resolution: -0.05"),
       pgm,
       {"map.yaml:2:", "resolution"}},
      {"ResolutionNaN",
       RosWith("resolution: 0.05", "resolution: .nan"),
       pgm,
       {"map.yaml:2:", "resolution", "finite"}},
      {"ResolutionIsText",
       RosWith("resolution: 0.05", "resolution: fine"),
       pgm,
       {"map.yaml:2:", "resolution", "number"}},
      {"OriginTwoNumbers",
       RosWith("[-1.0, -0.5, 0]", "[-1.0, -0.5]"),
       pgm,
       {"map.yaml:3:", "origin", "three"}},
      {"OriginText", RosWith("[-1.0, -0.5, 0]", "[-1.0, oops, 0]"), pgm, {"map.yaml:3:", "origin"}},
      {"OriginMissing", RosWith("origin: [-1.0, -0.5, 0]\n", ""), pgm, {"map.yaml", "origin"}},
      {"NegateNotBoolean", RosWith("negate: 0", "negate: 7"), pgm, {"map.yaml:4:", "negate"}},
      {"ThresholdsSwapped",
       RosWith("occupied_thresh: 0.65", "occupied_thresh: 0.1"),
       pgm,
       {"map.yaml:5:", "occupied_thresh"}},
      {"UnknownMode", std::string(kRosBase) + "mode: fuzzy\n", pgm, {"map.yaml:7:", "mode"}},
      {"InvalidYaml", "image: [room.pgm\nresolution: 0.05\n", pgm, {"map.yaml:"}},
      {"AllFreeImage",
       kRosBase,
       "P5\n20 20\n255\n" + std::string(400, static_cast<char>(254)),
       {"map.yaml"}},
  };
}

class MalformedRosMap : public testing::TestWithParam<RosCase> {};

TEST_P(MalformedRosMap, RejectedWithFileAndKey) {
  const RosCase& c = GetParam();
  const ScratchDir dir("ros_" + c.name);
  const std::string yaml = dir.Write("map.yaml", c.yaml);
  if (!c.image.empty()) dir.Write("room.pgm", c.image);
  const std::string msg = MessageOf([&] { LoadPlanAnyFormat(yaml); });
  ExpectFragments(msg, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedRosMap, testing::ValuesIn(RosCases()),
                         [](const testing::TestParamInfo<RosCase>& i) { return i.param.name; });

TEST(MalformedRosMapBase, BaseIsValid) {
  const ScratchDir dir("ros_base");
  const std::string yaml = dir.Write("map.yaml", kRosBase);
  dir.Write("room.pgm", RoomPgm());
  const ImportedPlan p = ImportRosMap(yaml);
  EXPECT_FALSE(p.plan.walls.empty());
}

// ---------------------------------------------------------------------------
// DXF.

// Group-code / value pairs, one per line.
std::string Dxf(const std::vector<std::string>& pairs) {
  std::string s;
  for (const std::string& p : pairs) s += p + "\n";
  return s;
}

std::vector<std::string> DxfLine(const std::string& x1, const std::string& y1,
                                 const std::string& x2, const std::string& y2) {
  return {"0", "LINE", "8", "walls", "10", x1, "20", y1, "30", "0", "11", x2, "21", y2, "31", "0"};
}

std::string DxfDocument(const std::vector<std::vector<std::string>>& entities) {
  std::vector<std::string> v = {"0", "SECTION", "2", "ENTITIES"};
  for (const auto& e : entities) v.insert(v.end(), e.begin(), e.end());
  v.insert(v.end(), {"0", "ENDSEC", "0", "EOF"});
  return Dxf(v);
}

struct DxfCase {
  std::string name;
  std::string text;
  std::vector<std::string> expected;
};

std::ostream& operator<<(std::ostream& os, const DxfCase& c) { return os << c.name; }

std::vector<DxfCase> DxfCases() {
  const std::string box = DxfDocument({DxfLine("0", "0", "6", "0"), DxfLine("6", "0", "6", "4"),
                                       DxfLine("6", "4", "0", "4"), DxfLine("0", "4", "0", "0")});
  return {
      {"EmptyFile", "", {"bad.dxf"}},
      {"NotDxf", "hello world\nthis is no drawing\n", {"bad.dxf"}},
      {"NoEntities", DxfDocument({}), {"bad.dxf", "ENTITIES"}},
      {"OnlyZeroLengthLines", DxfDocument({DxfLine("1", "1", "1", "1")}), {"bad.dxf"}},
      {"TruncatedMidEntity", box.substr(0, box.size() / 2), {"bad.dxf"}},
      {"NaNCoordinate",
       DxfDocument({DxfLine("0", "0", "nan", "0"), DxfLine("6", "0", "6", "4"),
                    DxfLine("6", "4", "0", "4"), DxfLine("0", "4", "0", "0")}),
       {"bad.dxf"}},
      {"AbsurdCoordinate",
       DxfDocument({DxfLine("0", "0", "1e300", "0"), DxfLine("6", "0", "6", "4"),
                    DxfLine("6", "4", "0", "4"), DxfLine("0", "4", "0", "0")}),
       {"bad.dxf"}},
      // dxflib would allocate 4·2^30 doubles (the size overflows int).
      {"HugeLwPolylineCount",
       DxfDocument({{"0", "LWPOLYLINE", "8", "Walls", "90", "1073741824", "70", "0", "10", "0",
                     "20", "0", "10", "6", "20", "0"}}),
       {"bad.dxf:10:", "LWPOLYLINE group 90", "count"}},
      // strtol gives -3758096384, which dxflib's int keeps as 2^29: 4·n
      // overflows again. The group code "090" is 90 to dxflib.
      {"NegativeCountWrappingToHuge",
       DxfDocument({{"0", "LWPOLYLINE", "8", "Walls", "090", "-3758096384", "70", "0", "10", "0",
                     "20", "0", "10", "6", "20", "0"}}),
       {"bad.dxf:10:", "LWPOLYLINE group 90", "count"}},
      // Group 9 switches dxflib's current object just as group 0 does.
      {"SplineCountAfterGroupNine",
       DxfDocument({{"9", "SPLINE", "73", "2000000000", "10", "0", "20", "0"}}),
       {"bad.dxf:", "SPLINE group 73", "count"}},
      // dxflib reads lines in chunks of 1023 characters: the comment's tail
      // "90" is a group code to dxflib and the next line its count.
      {"CountBehindLongLine",
       DxfDocument({{"0", "LWPOLYLINE", "8", "Walls", "999", std::string(1023, 'x') + "90",
                     "1073741824", "70", "0", "10", "0", "20", "0", "10", "6", "20", "0"}}),
       {"bad.dxf:11:", "LWPOLYLINE group 90", "count"}},
      // dxflib would call substr(7) on "dxflib" and throw out of its reader.
      {"DxflibCommentWithoutVersion", "999\ndxflib\n" + box, {"bad.dxf:2:", "group 999", "dxflib"}},
  };
}

class MalformedDxf : public testing::TestWithParam<DxfCase> {};

TEST_P(MalformedDxf, RejectedWithFileName) {
  const DxfCase& c = GetParam();
  const ScratchDir dir("dxf_" + c.name);
  const std::string path = dir.Write("bad.dxf", c.text);
  const std::string msg = MessageOf([&] { LoadPlanAnyFormat(path); });
  ExpectFragments(msg, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedDxf, testing::ValuesIn(DxfCases()),
                         [](const testing::TestParamInfo<DxfCase>& i) { return i.param.name; });

TEST(MalformedDxfBase, BaseIsValid) {
  const ScratchDir dir("dxf_base");
  const std::string path = dir.Write(
      "room.dxf", DxfDocument({DxfLine("0", "0", "6", "0"), DxfLine("6", "0", "6", "4"),
                               DxfLine("6", "4", "0", "4"), DxfLine("0", "4", "0", "0")}));
  const ImportedPlan p = ImportDxf(path);
  EXPECT_FALSE(p.plan.walls.empty());
}

// ---------------------------------------------------------------------------
// The format-detecting loader.

TEST(MalformedPlanLoader, NonexistentFile) {
  const std::string msg = MessageOf([] { LoadPlanAnyFormat("/nonexistent/plan.yaml"); });
  ExpectFragments(msg, {"/nonexistent/plan.yaml"});
}

TEST(MalformedPlanLoader, DirectoryInsteadOfFile) {
  const ScratchDir dir("loader_dir");
  const std::string msg = MessageOf([&] { LoadPlanAnyFormat(dir.Path("")); });
  ExpectFragments(msg, {"directory"});
}

TEST(MalformedPlanLoader, UnrecognisedFormat) {
  const ScratchDir dir("loader_unknown");
  const std::string path = dir.Write("plan.txt", "just: some\nyaml: keys\n");
  const std::string msg = MessageOf([&] { LoadPlanAnyFormat(path); });
  ExpectFragments(msg, {"plan.txt"});
}

TEST(MalformedPlanLoader, NativeErrorsKeepTheirLine) {
  const ScratchDir dir("loader_native");
  const std::string path = dir.Write("bad.yaml", WithLine(13, "  speed: -1"));
  const std::string msg = MessageOf([&] { LoadPlanAnyFormat(path); });
  ExpectFragments(msg, {"bad.yaml:13:", "route.speed"});
}

}  // namespace
}  // namespace salient
