// The EKF's landmark map in the plan (world) frame, as written to
// landmarks.json / landmarks.csv by `salient slam` and read by `salient map`
// and `salient plan`.
#ifndef SALIENT_SLAM_LANDMARK_MAP_H_
#define SALIENT_SLAM_LANDMARK_MAP_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "salient/geometry/pose2.h"

namespace salient {

struct PointLandmark {
  int id = -1;
  Vec2 position = Vec2::Zero();
  Mat2 covariance = Mat2::Identity();
  int num_observations = 0;
  // Known before the run (a cylinder placed and measured by the integrator,
  // SlamRunnerOptions::surveyed_points): the robot can use it the first time
  // it sees it. JSON key "surveyed", written only when true.
  bool surveyed = false;
};

struct LineLandmark {
  int id = -1;
  Vec2 end_a = Vec2::Zero();
  Vec2 end_b = Vec2::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  // of (a.x, a.y, b.x, b.y)
  int num_observations = 0;
};

struct LandmarkMap {
  std::vector<PointLandmark> points;
  std::vector<LineLandmark> lines;
};

std::string LandmarkMapToJson(const LandmarkMap& map);
// Throws InputError naming the file and key on malformed JSON.
LandmarkMap ParseLandmarkMapJson(const std::string& text, const std::string& name);
LandmarkMap ReadLandmarkMap(const std::string& path);
void WriteLandmarkMap(const std::string& json_path, const std::string& csv_path,
                      const LandmarkMap& map);

}  // namespace salient

#endif  // SALIENT_SLAM_LANDMARK_MAP_H_
