#pragma once
// The format writers behind WriteCloud; each writes through an AtomicFile it commits.

#include "landmarker/io/cloud_io.h"

#include <filesystem>

namespace landmarker::io_detail {

void WritePcd(const std::filesystem::path& path, const PointCloud& cloud,
              const std::string& encoding);
void WritePly(const std::filesystem::path& path, const PointCloud& cloud);
/// KITTI float32 x y z intensity records; with `with_ring`, nuScenes' fifth float.
void WriteKittiBin(const std::filesystem::path& path, const PointCloud& cloud, bool with_ring);

}  // namespace landmarker::io_detail
