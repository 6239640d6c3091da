#pragma once
// Generic rigs described by a rig.yaml (schema in calib/README.md): cameras (name, image size,
// K, distortion, cam_from_lidar, time offset, images), one LiDAR (scans in any readable format,
// optional per-point time, body_from_lidar, ego box) and an optional trajectory, either poses
// (`timestamp_ns x y z qx qy qz qw`, map_from_body) or GNSS/INS fixes
// (`timestamp_ns lat lon alt roll pitch yaw`). Without a trajectory the rig is static: one
// identity pose for every scan and image. Paths are relative to the rig file (or to its
// data_root) and may use ${VAR} / ${VAR:-default}. A rig may instead point at a KITTI drive
// (`dataset: {kind: kitti_raw, path: ...}`), which is then opened by that reader.

#include "landmarker/dataset/drive.h"

#include <filesystem>
#include <string>

namespace landmarker {

/// Expands ${NAME} and ${NAME:-default} from the environment; throws InputError naming `file`
/// and `key` for an unset variable without a default or an unclosed "${".
std::string ExpandVariables(const std::string& text, const std::string& file,
                            const std::string& key);

/// Opens a rig file (or a folder holding rig.yaml).
Drive OpenRig(const std::filesystem::path& rig_file, const DatasetOptions& dataset,
              const PoseOptions& poses);

}  // namespace landmarker
