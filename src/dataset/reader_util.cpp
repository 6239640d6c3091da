#include "reader_util.h"

#include "landmarker/core/error.h"
#include "landmarker/dataset/image_size.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

namespace landmarker::detail {

Error UnreadablePath(const std::filesystem::path& source,
                     const std::filesystem::filesystem_error& error) {
  return InputError(source.string(), fmt::format("a path it names cannot be read: {}", error.what()));
}

std::map<int, std::filesystem::path> ListNumberedFiles(const std::filesystem::path& folder,
                                                       const std::string& extension) {
  std::map<int, std::filesystem::path> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= extension.size() ||
        name.compare(name.size() - extension.size(), extension.size(), extension) != 0) {
      continue;
    }
    const std::string stem = name.substr(0, name.size() - extension.size());
    if (stem.empty() || stem.size() > 12 ||
        !std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c); })) {
      continue;
    }
    long long index = 0;
    std::from_chars(stem.data(), stem.data() + stem.size(), index);
    if (index > std::numeric_limits<int>::max()) continue;
    files.emplace(static_cast<int>(index), entry.path());
  }
  if (ec) throw InputError(folder.string(), fmt::format("cannot list folder: {}", ec.message()));
  return files;
}

void CheckImageSizes(const CameraStream& camera, const std::string& calib_source) {
  for (const auto& frame : camera.frames) {
    const ImageSize size = ReadImageSize(frame.path);
    if (size.width != camera.model.width || size.height != camera.model.height) {
      throw InputError(frame.path.string(),
                       fmt::format("image is {}x{} but camera '{}' is calibrated for {}x{} in {}",
                                   size.width, size.height, camera.model.name, camera.model.width,
                                   camera.model.height, calib_source));
    }
  }
}

void DropImagesWithoutPose(const Trajectory& trajectory, CameraStream& camera,
                           std::vector<SkippedFrame>& skipped) {
  std::vector<ImageFrame> kept;
  for (const auto& frame : camera.frames) {
    const std::int64_t t = ExposureTime(camera, frame);
    if (trajectory.PoseAt(t)) {
      kept.push_back(frame);
    } else {
      skipped.push_back(
          {camera.model.name, frame.index, "no pose at image time: " + trajectory.WhyNoPose(t)});
    }
  }
  camera.frames = std::move(kept);
}

bool SweepHasPoses(const Trajectory& trajectory, const ScanFrame& frame, const std::string& stream,
                   std::vector<SkippedFrame>& skipped) {
  if (trajectory.Covers(frame.start_ns, frame.end_ns)) return true;
  std::string why = trajectory.WhyNoPose(frame.start_ns);
  if (why.empty()) why = trajectory.WhyNoPose(frame.end_ns);
  if (why.empty()) why = "a gap in the poses during the sweep";
  skipped.push_back({stream, frame.index, "no pose for the whole sweep: " + why});
  return false;
}

PointTimeSource ResolvePointTime(const std::string& option, PointTimeSource reader_default) {
  if (option == "azimuth") return PointTimeSource::kAzimuth;
  if (option == "none") return PointTimeSource::kNone;
  if (option == "auto") return reader_default;
  throw ConfigError(
      fmt::format("dataset.point_time: must be auto, azimuth or none, got '{}'", option));
}

}  // namespace landmarker::detail
