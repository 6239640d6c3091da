#pragma once
// Helpers shared by the drive readers (not part of the public API).

#include "landmarker/core/error.h"
#include "landmarker/dataset/drive.h"

#include <filesystem>
#include <map>
#include <string>

namespace landmarker::detail {

/// Files in `folder` named <digits><extension> (e.g. 0000000005.bin), by number; an absent
/// folder gives an empty map.
std::map<int, std::filesystem::path> ListNumberedFiles(const std::filesystem::path& folder,
                                                       const std::string& extension);

/// Checks the size of every image of `camera` against its model; throws InputError naming the
/// image, the calibrated size and the actual size. `calib_source` names the calibration file.
void CheckImageSizes(const CameraStream& camera, const std::string& calib_source);

/// Keeps the frames of `camera` that have a pose at their exposure time; the others are added
/// to `skipped`.
void DropImagesWithoutPose(const Trajectory& trajectory, CameraStream& camera,
                           std::vector<SkippedFrame>& skipped);

/// True if the whole sweep [start, end] of `frame` has poses; otherwise adds a skip entry.
bool SweepHasPoses(const Trajectory& trajectory, const ScanFrame& frame, const std::string& stream,
                   std::vector<SkippedFrame>& skipped);

/// The error for a std::filesystem error met while opening the drive that `source` names: a
/// path the system cannot even look up (a name over NAME_MAX, a folder without permission) is
/// bad input like a missing file, not a crash.
Error UnreadablePath(const std::filesystem::path& source,
                     const std::filesystem::filesystem_error& error);

/// Resolves PointTimeSource from dataset.point_time and a reader's default.
PointTimeSource ResolvePointTime(const std::string& option, PointTimeSource reader_default);

}  // namespace landmarker::detail
