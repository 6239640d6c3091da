// PLY output, binary little endian, one vertex element; colour as red/green/blue uchar.
#include "io/output_fields.h"
#include "io/writers.h"
#include "landmarker/core/atomic_file.h"

#include <fmt/format.h>

namespace landmarker::io_detail {
namespace {

const char* PlyTypeName(Scalar s) {
  switch (s) {
    case Scalar::kI8:
      return "char";
    case Scalar::kU8:
      return "uchar";
    case Scalar::kI16:
      return "short";
    case Scalar::kU16:
      return "ushort";
    case Scalar::kI32:
      return "int";
    case Scalar::kU32:
      return "uint";
    case Scalar::kF32:
      return "float";
    case Scalar::kF64:
      return "double";
    default:
      return "double";  // 64-bit integers are never produced by BuildOutputFields
  }
}

}  // namespace

void WritePly(const std::filesystem::path& path, const PointCloud& cloud) {
  const OutputFields f = BuildOutputFields(cloud, ColourStyle::kComponents);
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by landmarker\n";
  if (cloud.origin != Eigen::Vector3d::Zero()) {
    header += fmt::format("comment landmarker origin {}\n", FormatOrigin(cloud.origin));
  }
  header += fmt::format("element vertex {}\n", cloud.size());
  for (const auto& field : f.fields) {
    header += fmt::format("property {} {}\n", PlyTypeName(field.type), field.name);
  }
  header += "end_header\n";
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  WriteRecords(out, f, cloud.size());
  file.Commit();
}

}  // namespace landmarker::io_detail
