// Occupancy exports (DESIGN §4): OctoMap .bt (binary, max-likelihood) and .ot
// (full probabilities), and a ROS map_server map (YAML + binary PGM, trinary:
// free 254, occupied 0, unknown 205; `origin` = plan point of the image's
// bottom-left corner, as GridFrame). nav2/ROS map_server load it as is.
#ifndef SALIENT_MAPPING_MAP_IO_H_
#define SALIENT_MAPPING_MAP_IO_H_

#include <octomap/OcTree.h>

#include <opencv2/core.hpp>
#include <ostream>
#include <string>

#include "salient/mapping/grid_frame.h"

namespace salient {

// Writes `tree` atomically as .bt (writeBinaryConst: the tree is not pruned
// or thresholded in place) and as .ot. Throws InputError when unwritable.
void WriteOctomapBinary(const std::string& bt_path, const octomap::OcTree& tree);
// The .bt bytes of `tree` (identical to octomap's writeBinaryConst, without
// the line it prints to stderr).
void WriteOctomapBinaryStream(std::ostream& os, const octomap::OcTree& tree);
void WriteOctomapFull(const std::string& ot_path, const octomap::OcTree& tree);

struct MapServerMap {
  cv::Mat1b image;  // pixel values as in the file
  GridFrame frame;
  double origin_yaw_rad = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";
  std::string image_path;  // resolved
};

// Writes `<stem>.yaml` and `<stem>.pgm` (image: the PGM's file name, relative
// to the YAML) for a trinary image (kMapFree / kMapOccupied / kMapUnknown).
// Thresholds 0.65 / 0.196 (map_saver's), so 205 reads back as unknown:
// p = (255 − 205)/255 = 0.19608 is neither < 0.196 nor > 0.65.
void WriteMapServer(const std::string& yaml_path, const cv::Mat1b& trinary, const GridFrame& frame);

// Reads a map_server YAML and its image (path relative to the YAML). Throws
// InputError naming the file and key on missing keys or unreadable images.
MapServerMap ReadMapServer(const std::string& yaml_path);

// Classifies a map_server pixel the way map_server does in trinary mode:
// returns 100 (occupied), 0 (free) or −1 (unknown).
int MapServerCellValue(const MapServerMap& map, int row, int col);

}  // namespace salient

#endif  // SALIENT_MAPPING_MAP_IO_H_
