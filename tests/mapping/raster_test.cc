#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "salient/mapping/grid_frame.h"
#include "salient/mapping/map_io.h"
#include "salient/mapping/occupancy.h"
#include "salient/mapping/plan_raster.h"
#include "salient/mapping/scores.h"

namespace salient {
namespace {

GridFrame Frame(double ox, double oy, double res, int rows, int cols) {
  GridFrame f;
  f.origin = Vec2(ox, oy);
  f.resolution_m = res;
  f.rows = rows;
  f.cols = cols;
  return f;
}

TEST(GridFrame, KnownPlanPointLandsOnKnownPixel) {
  // 4 m × 5 m at 0.1 m, bottom-left corner at (−1, −2).
  const GridFrame f = Frame(-1.0, -2.0, 0.1, 50, 40);
  // Top-left pixel (0, 0) is x ∈ [−1, −0.9), y ∈ [2.9, 3.0).
  EXPECT_EQ(f.ToCell({-0.95, 2.95}), cv::Point(0, 0));
  // Bottom-left pixel is row 49.
  EXPECT_EQ(f.ToCell({-0.99, -1.99}), cv::Point(0, 49));
  // The plan origin (0, 0): col 10, 20 pixels above the bottom → row 29.
  EXPECT_EQ(f.ToCell({0.0, 0.0}), cv::Point(10, 29));
  const cv::Point2d px = f.ToPixel({0.05, 0.05});  // centre of that pixel
  EXPECT_NEAR(px.x, 10.0, 1e-12);
  EXPECT_NEAR(px.y, 29.0, 1e-12);
  const Vec2 back = f.ToPlan({10.0, 29.0});
  EXPECT_NEAR(back.x(), 0.05, 1e-12);
  EXPECT_NEAR(back.y(), 0.05, 1e-12);
  const Vec2 q(1.234, -0.567);
  const Vec2 rt = f.ToPlan(f.ToPixel(q));
  EXPECT_NEAR((rt - q).norm(), 0.0, 1e-12);
  const Box2 e = f.Extent();
  EXPECT_NEAR(e.max.x(), 3.0, 1e-12);
  EXPECT_NEAR(e.max.y(), 3.0, 1e-12);
}

TEST(GridFrame, CoveringAlignsPixelsWithOctreeVoxels) {
  Box2 box;
  box.min = Vec2(-1.23, 0.61);
  box.max = Vec2(4.02, 3.3);
  const GridFrame f = GridFrame::Covering(box, 0.05, 0.5);
  EXPECT_LE(f.origin.x(), -1.73 + 1e-9);
  EXPECT_LE(f.origin.y(), 0.11 + 1e-9);
  EXPECT_GE(f.Extent().max.x(), 4.52 - 1e-9);
  EXPECT_GE(f.Extent().max.y(), 3.8 - 1e-9);
  octomap::OcTree tree(0.05);
  // Every pixel centre is a voxel centre.
  for (const cv::Point c : {cv::Point(0, 0), cv::Point(f.cols - 1, f.rows - 1), cv::Point(17, 3)}) {
    const Vec2 p = f.CellCenter(c.x, c.y);
    const octomap::point3d v = tree.keyToCoord(tree.coordToKey(p.x(), p.y(), 0.2));
    EXPECT_NEAR(v.x(), p.x(), 1e-5);
    EXPECT_NEAR(v.y(), p.y(), 1e-5);
  }
  const GridFrame fine = f.Refined(4);
  EXPECT_EQ(fine.cols, 4 * f.cols);
  const Vec2 p(0.333, 1.777);
  const cv::Point c = f.ToCell(p), cf = fine.ToCell(p);
  EXPECT_EQ(cf.x / 4, c.x);
  EXPECT_EQ(cf.y / 4, c.y);
}

FloorPlan SquareRoom() {
  // A 4 m × 3 m room with a 1 × 0.5 m table and a cylinder.
  FloorPlan plan;
  plan.walls.push_back({"outer", {{0, 0}, {4, 0}, {4, 3}, {0, 3}, {0, 0}}});
  Obstacle table;
  table.name = "table";
  table.polygon.vertices = {{2.0, 1.0}, {3.0, 1.0}, {3.0, 1.5}, {2.0, 1.5}};
  plan.obstacles.push_back(table);
  plan.cylinders.push_back({"c", {Vec2(1.0, 2.0), 0.1}});
  KeepOutZone k;
  k.polygon.vertices = {{0.5, 0.5}, {1.0, 0.5}, {1.0, 1.0}, {0.5, 1.0}};
  plan.keep_out.push_back(k);
  plan.route.waypoints = {{0.5, 2.5}};
  return plan;
}

TEST(RasterizePlan, LayersSitOnTheKnownPixels) {
  const FloorPlan plan = SquareRoom();
  Box2 box;
  box.min = Vec2(0, 0);
  box.max = Vec2(4, 3);
  const GridFrame f = GridFrame::Covering(box, 0.05, 0.25);
  const PlanLayers L = RasterizePlan(plan, f);
  EXPECT_EQ(L.walls.size(), f.size());
  // The wall y = 0 between x = 1 and 3 covers the pixels straddling it.
  const cv::Point on_wall = f.ToCell({2.01, 0.001});
  EXPECT_TRUE(L.walls(on_wall) || L.walls(on_wall + cv::Point(0, 1)));
  EXPECT_EQ(L.walls(f.ToCell({2.0, 0.3})), 0);
  EXPECT_EQ(L.obstacles(f.ToCell({2.5, 1.25})), 255);
  EXPECT_EQ(L.obstacles(f.ToCell({3.5, 1.25})), 0);
  EXPECT_EQ(L.cylinders(f.ToCell({1.0, 2.0})), 255);
  EXPECT_EQ(L.cylinders(f.ToCell({1.3, 2.0})), 0);
  EXPECT_EQ(L.keep_out(f.ToCell({0.75, 0.75})), 255);
  EXPECT_EQ(L.surfaces(f.ToCell({2.5, 1.25})), 0);  // inside the table
  EXPECT_EQ(L.solid(f.ToCell({2.5, 1.25})), 255);
  EXPECT_EQ(L.free_space(f.ToCell({3.5, 2.5})), 255);  // inside the room
  EXPECT_EQ(L.free_space(f.ToCell({-0.2, 1.0})), 0);   // outside the walls
  EXPECT_EQ(L.free_space(f.ToCell({2.5, 1.25})), 0);
  EXPECT_EQ(L.free_space(f.ToCell({0.75, 0.75})), 255);  // keep-out is not solid
}

TEST(MapServerExport, RoundTripsImageOriginAndResolution) {
  const GridFrame f = Frame(-1.25, 3.5, 0.05, 7, 9);
  cv::Mat1b tri(7, 9, kMapUnknown);
  tri(0, 0) = kMapOccupied;  // top-left
  tri(6, 8) = kMapFree;
  tri(3, 4) = kMapOccupied;
  const std::string dir = ::testing::TempDir() + "/mapping_rt";
  std::filesystem::create_directories(dir);
  WriteMapServer(dir + "/slice.yaml", tri, f);
  ASSERT_TRUE(std::filesystem::exists(dir + "/slice.pgm"));
  const MapServerMap m = ReadMapServer(dir + "/slice.yaml");
  EXPECT_EQ(m.image.size(), tri.size());
  EXPECT_EQ(cv::countNonZero(m.image != tri), 0);
  EXPECT_DOUBLE_EQ(m.frame.origin.x(), -1.25);
  EXPECT_DOUBLE_EQ(m.frame.origin.y(), 3.5);
  EXPECT_DOUBLE_EQ(m.frame.resolution_m, 0.05);
  EXPECT_EQ(m.frame.rows, 7);
  EXPECT_FALSE(m.negate);
  // map_server's trinary interpretation.
  EXPECT_EQ(MapServerCellValue(m, 0, 0), 100);
  EXPECT_EQ(MapServerCellValue(m, 6, 8), 0);
  EXPECT_EQ(MapServerCellValue(m, 1, 1), -1);
  // map_server: cell (row r from the top) has world centre origin + (c+½, rows−r−½)·res.
  const Vec2 top_left = m.frame.CellCenter(0, 0);
  EXPECT_NEAR(top_left.x(), -1.225, 1e-12);
  EXPECT_NEAR(top_left.y(), 3.5 + 6.5 * 0.05, 1e-12);
}

TEST(MapServerExport, ReadsThePublicSample) {
  const MapServerMap m =
      ReadMapServer(std::string(SALIENT_SHARED_DIR) + "/data/ros/aws_small_house/map.yaml");
  EXPECT_EQ(m.frame.rows, 500);
  EXPECT_DOUBLE_EQ(m.frame.origin.x(), -12.5);
  EXPECT_DOUBLE_EQ(m.frame.resolution_m, 0.05);
  EXPECT_THROW(ReadMapServer(::testing::TempDir() + "/nope.yaml"), std::exception);
}

TEST(OctomapExport, BtAndOtReadBack) {
  SonarOccupancyMapper::Options opt;
  Box2 box;
  box.min = Vec2(-3, -3);
  box.max = Vec2(3, 3);
  SonarOccupancyMapper mapper(opt, GridFrame::Covering(box, 0.05, 0.0));
  mapper.InsertReading({0, 0, 0.3}, 1.7);
  mapper.InsertReading({0.2, 0, 0.1}, 1.6);
  const octomap::OcTree& tree = mapper.Finish();
  const std::string dir = ::testing::TempDir();
  WriteOctomapBinary(dir + "/m.bt", tree);
  WriteOctomapFull(dir + "/m.ot", tree);
  octomap::OcTree bt(0.1);
  ASSERT_TRUE(bt.readBinary(dir + "/m.bt"));
  EXPECT_DOUBLE_EQ(bt.getResolution(), 0.05);
  std::unique_ptr<octomap::AbstractOcTree> ot(octomap::AbstractOcTree::read(dir + "/m.ot"));
  ASSERT_NE(ot, nullptr);
  auto* full = dynamic_cast<octomap::OcTree*>(ot.get());
  ASSERT_NE(full, nullptr);
  EXPECT_EQ(full->getNumLeafNodes(), tree.getNumLeafNodes());
  int checked = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it, ++checked) {
    const octomap::OcTreeNode* n = full->search(it.getKey());
    ASSERT_NE(n, nullptr);
    EXPECT_FLOAT_EQ(n->getLogOdds(), it->getLogOdds());
    const octomap::OcTreeNode* b = bt.search(it.getKey());
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(bt.isNodeOccupied(b), tree.isNodeOccupied(*it));
  }
  EXPECT_GT(checked, 100);
  // Same bytes as octomap's own writer (which also prints " done.").
  std::ostringstream ours, theirs;
  WriteOctomapBinaryStream(ours, tree);
  ASSERT_TRUE(tree.writeBinaryConst(theirs));
  EXPECT_EQ(ours.str(), theirs.str());
}

TEST(ScoreOccupancy, HandMadeCase) {
  // 10 × 10 frame; CAD: a vertical wall in column 5.
  const GridFrame f = Frame(0, 0, 0.1, 10, 10);
  PlanLayers cad;
  cad.frame = f;
  cad.surfaces = cv::Mat1b::zeros(10, 10);
  cad.surfaces.col(5).setTo(255);
  cad.solid = cad.surfaces.clone();
  cv::Mat1b tri(10, 10, kMapUnknown);
  // Rows 0..5 observed: free to the left of the wall.
  for (int r = 0; r <= 5; ++r) tri(r, 2) = kMapFree;
  tri(0, 5) = kMapOccupied;  // on the wall
  tri(1, 6) = kMapOccupied;  // one cell off: inside the tolerance band
  tri(2, 4) = kMapOccupied;  // one cell off
  tri(3, 8) = kMapOccupied;  // three cells off: wrong
  // Known cells near the wall column: rows 0..4 (occupied in cols 4..6 within
  // one cell of column 5 for rows 0..3 plus the free cells at col 2 are two
  // cells away, so they do not count as observing the wall).
  const OccupancyScore s = ScoreOccupancy(tri, cad, 1);
  EXPECT_EQ(s.map_occupied, 4);
  EXPECT_EQ(s.map_correct, 3);
  EXPECT_DOUBLE_EQ(s.precision, 0.75);
  // Wall cells observed: those within one cell of a known cell: rows 0..3
  // (known cells at (0,5), (1,6), (2,4) → rows 0..3). (3,8) is 3 away.
  EXPECT_EQ(s.cad_observed, 4);
  // Found: wall cells within one cell of an occupied map cell: rows 0..3.
  EXPECT_EQ(s.cad_found, 4);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_NEAR(s.f1, 2 * 0.75 / 1.75, 1e-12);
  // A free cell on the wall makes the wall observed there but not found.
  tri(7, 5) = kMapFree;
  const OccupancyScore s2 = ScoreOccupancy(tri, cad, 1);
  EXPECT_EQ(s2.cad_observed, 7);  // rows 0..3 and 6..8
  EXPECT_EQ(s2.cad_found, 4);
  // Zero tolerance: only the exact hit counts.
  const OccupancyScore s0 = ScoreOccupancy(tri, cad, 0);
  EXPECT_EQ(s0.map_correct, 1);
}

}  // namespace
}  // namespace salient
