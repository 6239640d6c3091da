#pragma once
// KITTI odometry sequences (dataset/sequences/NN/): calib.txt (P0..P3, Tr = velodyne ->
// rectified cam0), times.txt (seconds), velodyne/NNNNNN.bin, optional image_0..3/ and
// SemanticKITTI labels/, and 3x4 cam0 poses from dataset/poses/NN.txt, the sequence's
// poses.txt, or dataset.poses_file. The body is the LiDAR; the map frame is the LiDAR frame of
// the first scan used: map_from_lidar_i = inv(Tr) * inv(P_first) * P_i * Tr.

#include "landmarker/dataset/drive.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <vector>

namespace landmarker {

/// Reads a poses file: one row-major 3x4 matrix per line (12 numbers); rotations validated.
std::vector<Eigen::Isometry3d> ReadKittiPoses(const std::filesystem::path& path);

/// Where the poses of a sequence folder are looked for, in order (the first existing wins).
std::vector<std::filesystem::path> KittiPoseCandidates(const std::filesystem::path& sequence);

Drive OpenKittiOdometry(const std::filesystem::path& sequence, const DatasetOptions& dataset,
                        const PoseOptions& poses);

}  // namespace landmarker
