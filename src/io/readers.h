#pragma once
// The format readers behind ReadCloudFile. Each parses its format's header, checks every size
// against the bytes present before allocating, describes the point records as Columns and
// hands them to AssembleCloud; errors are InputError(path, ...).

#include "io/mapped_file.h"
#include "landmarker/io/cloud_io.h"

#include <string>

namespace landmarker::io_detail {

CloudReadResult ReadPcd(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options);
CloudReadResult ReadPly(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options);
/// KITTI velodyne scans: float32 x y z intensity (floats_per_point 4), or nuScenes' x y z
/// intensity ring (5).
CloudReadResult ReadKittiBin(const MappedFile& file, const std::string& path,
                             const CloudReadOptions& options, int floats_per_point);
CloudReadResult ReadXyzText(const MappedFile& file, const std::string& path,
                            const CloudReadOptions& options);
CloudReadResult ReadLas(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options);

/// The error text for LASzip-compressed input.
std::string LazHint(const std::string& path);

/// Printable, shortened version of untrusted text for error messages.
std::string Quote(std::string_view text);

}  // namespace landmarker::io_detail
