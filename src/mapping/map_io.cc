#include "salient/mapping/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "salient/io/atomic_file.h"
#include "salient/io/error.h"

namespace salient {

void WriteOctomapBinaryStream(std::ostream& os, const octomap::OcTree& tree) {
  // The header of AbstractOccupancyOcTree::writeBinaryConst, byte for byte,
  // then its data: Debian's liboctomap is built with debug output on, and
  // writeBinaryConst prints " done." to stderr after every file (three
  // stray lines in every `salient survey -q`).
  os << "# Octomap OcTree binary file\n"
     << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
     << "id " << tree.getTreeType() << "\n"
     << "size " << tree.size() << "\n"
     << "res " << tree.getResolution() << "\n"
     << "data\n";
  tree.writeBinaryData(os);
}

void WriteOctomapBinary(const std::string& bt_path, const octomap::OcTree& tree) {
  WriteStreamAtomic(bt_path, [&](std::ostream& os) {
    WriteOctomapBinaryStream(os, tree);
    if (!os.good()) throw InputError(bt_path, 0, "", "octomap binary write failed");
  });
}

void WriteOctomapFull(const std::string& ot_path, const octomap::OcTree& tree) {
  WriteStreamAtomic(ot_path, [&](std::ostream& os) {
    if (!tree.write(os)) throw InputError(ot_path, 0, "", "octomap write failed");
  });
}

void WriteMapServer(const std::string& yaml_path, const cv::Mat1b& trinary,
                    const GridFrame& frame) {
  namespace fs = std::filesystem;
  const fs::path yaml(yaml_path);
  fs::path pgm = yaml;
  pgm.replace_extension(".pgm");
  std::vector<uchar> buf;
  if (!cv::imencode(".pgm", trinary, buf, {cv::IMWRITE_PXM_BINARY, 1})) {
    throw InputError(pgm.string(), 0, "", "PGM encoding failed");
  }
  WriteFileAtomic(pgm.string(), std::string(buf.begin(), buf.end()));
  std::ostringstream y;
  y << std::setprecision(17);
  y << "image: " << pgm.filename().string() << "\n"
    << "mode: trinary\n"
    << "resolution: " << frame.resolution_m << "\n"
    << "origin: [" << frame.origin.x() << ", " << frame.origin.y() << ", 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  WriteFileAtomic(yaml_path, y.str());
}

MapServerMap ReadMapServer(const std::string& yaml_path) {
  namespace fs = std::filesystem;
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path, e.mark.line + 1, "", e.msg);
  }
  auto need = [&](const char* key) {
    if (!root[key]) throw InputError(yaml_path, 0, key, "missing");
    return root[key];
  };
  MapServerMap map;
  try {
    const std::string image = need("image").as<std::string>();
    map.frame.resolution_m = need("resolution").as<double>();
    const YAML::Node origin = need("origin");
    if (!origin.IsSequence() || origin.size() != 3) {
      throw InputError(yaml_path, origin.Mark().line + 1, "origin", "expected [x, y, yaw]");
    }
    map.frame.origin = Vec2(origin[0].as<double>(), origin[1].as<double>());
    map.origin_yaw_rad = origin[2].as<double>();
    map.negate = need("negate").as<int>() != 0;
    map.occupied_thresh = need("occupied_thresh").as<double>();
    map.free_thresh = need("free_thresh").as<double>();
    if (root["mode"]) map.mode = root["mode"].as<std::string>();
    fs::path img(image);
    if (img.is_relative()) img = fs::path(yaml_path).parent_path() / img;
    map.image_path = img.string();
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path, e.mark.line + 1, "", e.msg);
  }
  if (!(map.frame.resolution_m > 0.0)) {
    throw InputError(yaml_path, 0, "resolution", "must be positive");
  }
  map.image = cv::imread(map.image_path, cv::IMREAD_GRAYSCALE);
  if (map.image.empty()) throw InputError(map.image_path, 0, "image", "cannot read image");
  map.frame.rows = map.image.rows;
  map.frame.cols = map.image.cols;
  return map;
}

int MapServerCellValue(const MapServerMap& map, int row, int col) {
  const double shade = map.image(row, col) / 255.0;
  const double occ = map.negate ? shade : 1.0 - shade;
  if (occ > map.occupied_thresh) return 100;
  if (occ < map.free_thresh) return 0;
  return -1;
}

}  // namespace salient
