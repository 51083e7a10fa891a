#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "salient/io/atomic_file.h"
#include "salient/report/report.h"

namespace salient {
namespace {

// Writes a CV_32F raster as a float TIFF (lossless, NaN kept) atomically.
void WriteFloatTiff(const std::string& path, const cv::Mat& raster) {
  std::vector<uchar> bytes;
  cv::imencode(".tiff", raster, bytes);
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

void WriteFieldOutputs(const std::string& dir, const SurveyResult& r) {
  MakeDirs(dir + "/field");
  if (!r.min_eigen_before.empty()) {
    WriteFloatTiff(dir + "/field/min_eigen_before.tiff", r.min_eigen_before);
    WriteFloatTiff(dir + "/field/min_eigen_after.tiff", r.min_eigen_after);
    WriteFloatTiff(dir + "/field/log_det_before.tiff", r.log_det_before);
    WriteFloatTiff(dir + "/field/det_pvv_along_path.tiff", r.det_pvv_along_path);
  }
  nlohmann::json grid = {{"origin", {r.field_grid.origin.x(), r.field_grid.origin.y()}},
                         {"resolution_m", r.field_grid.resolution_m},
                         {"rows", r.field_grid.rows},
                         {"cols", r.field_grid.cols},
                         {"convention",
                          "row 0 is the top row; origin = plan point at the "
                          "bottom-left corner (map_server)"}};
  nlohmann::json areas = nlohmann::json::array();
  for (const WeakArea& a : r.weak.areas) {
    areas.push_back({{"label", a.label},
                     {"cells", a.cells},
                     {"area_m2", a.area_m2},
                     {"centroid", {a.centroid.x(), a.centroid.y()}},
                     {"bbox", {a.bbox.min.x(), a.bbox.min.y(), a.bbox.max.x(), a.bbox.max.y()}},
                     {"reason", ToString(a.reason)},
                     {"reason_cells",
                      {{"no landmark", a.reason_cells[0]},
                       {"one landmark", a.reason_cells[1]},
                       {"degenerate geometry", a.reason_cells[2]},
                       {"run uncertain", a.reason_cells[3]}}}});
  }
  WriteFileAtomic(dir + "/field/weak_areas.json",
                  nlohmann::json{{"grid", grid},
                                 {"weak_fraction", r.weak.weak_fraction},
                                 {"slam_able_fraction", r.slam_able_before},
                                 {"areas", areas}}
                          .dump(2) +
                      "\n");
}

void WriteSurveyOutputs(const std::string& dir, const SurveyResult& r, const ReportOptions& o) {
  MakeDirs(dir);
  if (!r.options.log_path) WriteExplorationLog(dir + "/run.log", r.log);
  WriteSlamOutputs(dir + "/slam", r.slam, r.run_source);
  if (r.mapping) WriteMapOutputs(dir + "/map", *r.mapping);
  WriteFieldOutputs(dir, r);
  WriteReport(dir, r, o);
}

}  // namespace salient
