// Format dispatch: magic bytes first ("LASF", "ply", a PCD header), then the extension; the
// headerless KITTI .bin is chosen by name only (with nuScenes' *.pcd.bin as five floats).
#include "landmarker/io/cloud_io.h"

#include "io/mapped_file.h"
#include "io/readers.h"
#include "io/text_scan.h"
#include "io/writers.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace landmarker {
namespace {

using io_detail::MappedFile;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsNuscenesBin(const std::filesystem::path& path) {
  return EndsWith(Lower(path.filename().string()), ".pcd.bin");
}

/// The first header line that is not a comment starts with VERSION or FIELDS.
bool LooksLikePcd(std::string_view head) {
  io_detail::LineReader lines(head.substr(0, std::min<std::size_t>(head.size(), 4096)));
  std::string_view line;
  while (lines.Next(line)) {
    const std::string_view t = io_detail::Trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto tok = io_detail::SplitWhitespace(t);
    return io_detail::EqualsIgnoreCase(tok[0], "VERSION") ||
           io_detail::EqualsIgnoreCase(tok[0], "FIELDS");
  }
  return false;
}

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

enum class Reader { kPcd, kPly, kBin4, kBin5, kXyz, kLas };

Reader ChooseReader(const std::filesystem::path& path, const MappedFile& file,
                    const std::string& forced) {
  const std::string name = path.string();
  const bool nuscenes = IsNuscenesBin(path);
  if (forced == "pcd") return Reader::kPcd;
  if (forced == "ply") return Reader::kPly;
  if (forced == "bin") return nuscenes ? Reader::kBin5 : Reader::kBin4;
  if (forced == "xyz") return Reader::kXyz;
  if (forced == "las") return Reader::kLas;
  if (forced != "auto") throw ConfigError(fmt::format("io.format: unknown format '{}'", forced));

  const std::string ext = Lower(path.extension().string());
  const std::string_view head = file.view();
  if (ext == ".laz") throw InputError(name, io_detail::LazHint(name));
  if (StartsWith(head, "LASF")) return Reader::kLas;
  if (StartsWith(head, "ply\n") || StartsWith(head, "ply\r\n")) return Reader::kPly;
  if (nuscenes) return Reader::kBin5;
  if (ext == ".bin") return Reader::kBin4;
  if (ext == ".pcd" || LooksLikePcd(head)) return Reader::kPcd;
  if (ext == ".ply") return Reader::kPly;
  if (ext == ".las") return Reader::kLas;
  if (ext == ".xyz" || ext == ".xyzi" || ext == ".txt" || ext == ".csv" || ext == ".asc") {
    return Reader::kXyz;
  }
  throw InputError(name, fmt::format("unknown point-cloud format{} (known: .pcd .ply .bin .las "
                                     ".xyz/.xyzi/.txt/.csv/.asc; set io.format to force one)",
                                     ext.empty() ? "" : " '" + ext + "'"));
}

}  // namespace

namespace io_detail {

std::string Quote(std::string_view text) {
  std::string out = "'";
  std::size_t shown = 0;
  for (char c : text) {
    if (++shown > 40) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    out += std::isprint(u) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
  }
  return out + "'";
}

}  // namespace io_detail

std::string FormatName(CloudFormat format) {
  switch (format) {
    case CloudFormat::kPcd:
      return "pcd";
    case CloudFormat::kPly:
      return "ply";
    case CloudFormat::kKittiBin:
      return "bin";
    case CloudFormat::kXyzText:
      return "xyz";
    case CloudFormat::kLas:
      return "las";
    case CloudFormat::kLaz:
      return "laz";
  }
  return "unknown";
}

CloudReadResult ReadCloudFile(const std::filesystem::path& path, const CloudReadOptions& options) {
  const std::string name = path.string();
  const MappedFile file(path);
  CloudReadResult result;
  switch (ChooseReader(path, file, options.format)) {
    case Reader::kPcd:
      result = io_detail::ReadPcd(file, name, options);
      break;
    case Reader::kPly:
      result = io_detail::ReadPly(file, name, options);
      break;
    case Reader::kBin4:
      result = io_detail::ReadKittiBin(file, name, options, 4);
      break;
    case Reader::kBin5:
      result = io_detail::ReadKittiBin(file, name, options, 5);
      break;
    case Reader::kXyz:
      result = io_detail::ReadXyzText(file, name, options);
      break;
    case Reader::kLas:
      result = io_detail::ReadLas(file, name, options);
      break;
  }
  if (result.invalid_points > 0) {
    LogInfo("{}: dropped {} NaN/Inf points of {}", name, result.invalid_points,
            result.points_in_file);
  }
  if (result.shifted) {
    LogInfo("{}: large coordinates, shifted to the local origin ({}, {}, {})", name,
            result.cloud.origin.x(), result.cloud.origin.y(), result.cloud.origin.z());
  }
  LogDebug("{}: {} {}, {} points", name, FormatName(result.format), result.encoding,
           result.cloud.size());
  return result;
}

PointCloud ReadCloud(const std::filesystem::path& path, const CloudReadOptions& options) {
  return ReadCloudFile(path, options).cloud;
}

void WriteCloud(const std::filesystem::path& path, const PointCloud& cloud,
                const CloudWriteOptions& options) {
  const std::string ext = Lower(path.extension().string());
  if (ext == ".pcd") {
    io_detail::WritePcd(path, cloud, options.pcd_encoding);
  } else if (ext == ".ply") {
    io_detail::WritePly(path, cloud);
  } else if (ext == ".bin") {
    io_detail::WriteKittiBin(path, cloud, IsNuscenesBin(path));
  } else {
    throw UsageError(fmt::format("{}: cannot write '{}' files (use .pcd, .ply or .bin)",
                                 path.string(), ext.empty() ? path.filename().string() : ext));
  }
  LogDebug("{}: wrote {} points", path.string(), cloud.size());
}

}  // namespace landmarker
