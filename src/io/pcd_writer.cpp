// PCD v0.7 output. The origin goes in a comment right after the first line, where PCL and
// other readers skip it and ours restores it.
#include "io/output_fields.h"
#include "io/writers.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/io/lzf.h"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <limits>

namespace landmarker::io_detail {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the writers assume a little-endian host");

std::string Header(const PointCloud& cloud, const OutputFields& f, const std::string& encoding) {
  std::string names, sizes, types, counts;
  for (const auto& field : f.fields) {
    names += " " + field.name;
    sizes += fmt::format(" {}", field.size());
    types += fmt::format(" {}", ScalarTypeChar(field.type));
    counts += " 1";
  }
  std::string h = "# .PCD v0.7 - Point Cloud Data file format\n";
  if (cloud.origin != Eigen::Vector3d::Zero()) {
    h += fmt::format("# landmarker origin {}\n", FormatOrigin(cloud.origin));
  }
  h += fmt::format(
      "VERSION 0.7\nFIELDS{}\nSIZE{}\nTYPE{}\nCOUNT{}\nWIDTH {}\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS {}\nDATA {}\n",
      names, sizes, types, counts, cloud.size(), cloud.size(), encoding);
  return h;
}

void AppendValue(fmt::memory_buffer& out, const OutField& field, std::size_t i) {
  const std::uint8_t* p = field.src + i * field.stride;
  switch (field.type) {
    case Scalar::kF32: {
      float v;
      std::memcpy(&v, p, 4);
      fmt::format_to(std::back_inserter(out), "{}", v);
      return;
    }
    case Scalar::kF64: {
      double v;
      std::memcpy(&v, p, 8);
      fmt::format_to(std::back_inserter(out), "{}", v);
      return;
    }
    case Scalar::kU8:
      fmt::format_to(std::back_inserter(out), "{}", *p);
      return;
    case Scalar::kU16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      fmt::format_to(std::back_inserter(out), "{}", v);
      return;
    }
    case Scalar::kU32: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      fmt::format_to(std::back_inserter(out), "{}", v);
      return;
    }
    default:
      return;  // not produced by BuildOutputFields
  }
}

void WriteAscii(std::ostream& out, const OutputFields& f, std::size_t n) {
  fmt::memory_buffer buffer;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < f.fields.size(); ++k) {
      if (k > 0) buffer.push_back(' ');
      AppendValue(buffer, f.fields[k], i);
    }
    buffer.push_back('\n');
    if (buffer.size() > (1 << 20)) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

void WriteCompressed(std::ostream& out, const OutputFields& f, std::size_t n,
                     const std::string& path) {
  const std::size_t total = n * f.record_size;
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw IoError(path, "too large for binary_compressed (4 GiB limit): use binary");
  }
  // Field after field, each for all points: the layout PCL's reader expects.
  std::vector<std::uint8_t> soa(total);
  std::size_t offset = 0;
  for (const auto& field : f.fields) {
    const std::size_t size = field.size();
    std::uint8_t* dst = soa.data() + offset;
    const std::uint8_t* src = field.src;
    for (std::size_t i = 0; i < n; ++i, dst += size, src += field.stride)
      std::memcpy(dst, src, size);
    offset += size * n;
  }
  const std::vector<std::uint8_t> packed = LzfCompress(soa.data(), soa.size());
  if (packed.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw IoError(path, "too large for binary_compressed (4 GiB limit): use binary");
  }
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()),
                                  static_cast<std::uint32_t>(total)};
  out.write(reinterpret_cast<const char*>(sizes), sizeof(sizes));
  out.write(reinterpret_cast<const char*>(packed.data()),
            static_cast<std::streamsize>(packed.size()));
}

}  // namespace

void WritePcd(const std::filesystem::path& path, const PointCloud& cloud,
              const std::string& encoding) {
  if (encoding != "binary" && encoding != "binary_compressed" && encoding != "ascii") {
    throw UsageError(
        fmt::format("unknown PCD encoding '{}' (binary, binary_compressed or ascii)", encoding));
  }
  const OutputFields f = BuildOutputFields(cloud, ColourStyle::kPacked);
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  const std::string header = Header(cloud, f, encoding);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  if (encoding == "binary") {
    WriteRecords(out, f, cloud.size());
  } else if (encoding == "binary_compressed") {
    WriteCompressed(out, f, cloud.size(), path.string());
  } else {
    WriteAscii(out, f, cloud.size());
  }
  file.Commit();
}

}  // namespace landmarker::io_detail
