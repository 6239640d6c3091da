// PCD v0.7 (and the v0.5-style headers PCL still reads): header keywords in the documented
// order, DATA ascii / binary (records of the fields in order) / binary_compressed (LZF of the
// fields one after another, each for all points). "# landmarker origin X Y Z" restores the
// origin our writer stored.
#include "io/columns.h"
#include "io/huge_pages.h"
#include "io/readers.h"
#include "io/text_scan.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/io/lzf.h"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <limits>
#include <memory>

namespace landmarker::io_detail {
namespace {

constexpr std::array<std::string_view, 10> kKeywords = {
    "VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
constexpr int kMaxCount = 1 << 20;

struct PcdHeader {
  std::vector<std::string> names;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  std::vector<Scalar> scalars;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  std::uint64_t points = 0;
  bool have_points = false;
  std::string data;
  std::size_t body_offset = 0;
  std::size_t body_first_line = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::size_t point_size = 0;
  std::size_t elements = 0;  ///< values per point (sum of COUNT)
};

std::uint64_t ParseCount(std::string_view token, std::string_view keyword, std::size_t line,
                         const std::string& path) {
  const auto v = ParseUnsigned(token);
  if (!v) {
    throw InputError(path, fmt::format("line {}: {} must be a non-negative integer, got {}", line,
                                       keyword, Quote(token)));
  }
  return *v;
}

PcdHeader ParseHeader(std::string_view text, const std::string& path) {
  PcdHeader h;
  LineReader lines(text);
  std::string_view line;
  int last = -1;
  bool seen[kKeywords.size()] = {};
  while (lines.Next(line)) {
    const std::size_t ln = lines.line_number();
    const std::string_view t = Trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      if (auto o = ParseOriginComment(t.substr(1), path)) h.origin = *o;
      continue;
    }
    std::vector<std::string_view> tok = SplitWhitespace(t);
    int kw = -1;
    for (std::size_t k = 0; k < kKeywords.size(); ++k) {
      if (EqualsIgnoreCase(tok[0], kKeywords[k])) kw = static_cast<int>(k);
    }
    if (kw < 0) {
      throw InputError(path, fmt::format("line {}: unknown PCD header keyword {}{}", ln,
                                         Quote(tok[0]), ln == 1 ? " (not a PCD file?)" : ""));
    }
    const std::string_view name = kKeywords[static_cast<std::size_t>(kw)];
    if (kw <= last) {
      throw InputError(path,
                       fmt::format("line {}: {} {} (header order: VERSION FIELDS SIZE TYPE COUNT "
                                   "WIDTH HEIGHT VIEWPOINT POINTS DATA)",
                                   ln, name, seen[kw] ? "appears twice" : "is out of order"));
    }
    last = kw;
    seen[kw] = true;
    const std::size_t nargs = tok.size() - 1;
    const std::size_t nfields = h.names.size();
    auto need_fields = [&] {
      if (nfields == 0) throw InputError(path, fmt::format("line {}: {} before FIELDS", ln, name));
      if (nargs != nfields) {
        throw InputError(path, fmt::format("line {}: {} has {} entries for {} FIELDS", ln, name,
                                           nargs, nfields));
      }
    };
    auto need_one = [&] {
      if (nargs != 1) {
        throw InputError(path, fmt::format("line {}: {} needs one value, got {}", ln, name, nargs));
      }
    };
    switch (kw) {
      case 0:  // VERSION: any (0.5, .7, 0.7)
        break;
      case 1:
        if (nargs == 0) throw InputError(path, fmt::format("line {}: FIELDS lists no fields", ln));
        for (std::size_t i = 1; i < tok.size(); ++i) h.names.emplace_back(tok[i]);
        break;
      case 2:
        need_fields();
        for (std::size_t i = 1; i < tok.size(); ++i) {
          const std::uint64_t s = ParseCount(tok[i], "SIZE", ln, path);
          if (s != 1 && s != 2 && s != 4 && s != 8) {
            throw InputError(path, fmt::format("line {}: SIZE {} of field {} is not 1, 2, 4 or 8",
                                               ln, s, h.names[i - 1]));
          }
          h.sizes.push_back(static_cast<int>(s));
        }
        break;
      case 3:
        need_fields();
        if (h.sizes.empty()) throw InputError(path, fmt::format("line {}: TYPE before SIZE", ln));
        for (std::size_t i = 1; i < tok.size(); ++i) {
          const auto s =
              tok[i].size() == 1 ? ScalarFromPcd(tok[i][0], h.sizes[i - 1]) : std::nullopt;
          if (!s) {
            throw InputError(path, fmt::format("line {}: TYPE {} with SIZE {} of field {} is not a "
                                               "valid type (F 4/8, U or I 1/2/4/8)",
                                               ln, Quote(tok[i]), h.sizes[i - 1], h.names[i - 1]));
          }
          h.types.push_back(ScalarTypeChar(*s));
          h.scalars.push_back(*s);
        }
        break;
      case 4:
        need_fields();
        for (std::size_t i = 1; i < tok.size(); ++i) {
          const std::uint64_t c = ParseCount(tok[i], "COUNT", ln, path);
          if (c < 1 || c > kMaxCount) {
            throw InputError(path, fmt::format("line {}: COUNT {} of field {} is not in 1..{}", ln,
                                               c, h.names[i - 1], kMaxCount));
          }
          h.counts.push_back(static_cast<int>(c));
        }
        break;
      case 5:
        need_one();
        h.width = ParseCount(tok[1], "WIDTH", ln, path);
        break;
      case 6:
        need_one();
        h.height = ParseCount(tok[1], "HEIGHT", ln, path);
        break;
      case 7:
        if (nargs != 7) {
          throw InputError(path,
                           fmt::format("line {}: VIEWPOINT needs 7 numbers, got {}", ln, nargs));
        }
        for (std::size_t i = 1; i < tok.size(); ++i) {
          if (!ParseDouble(tok[i])) {
            throw InputError(path, fmt::format("line {}: VIEWPOINT value {} is not a number", ln,
                                               Quote(tok[i])));
          }
        }
        break;
      case 8:
        need_one();
        h.points = ParseCount(tok[1], "POINTS", ln, path);
        h.have_points = true;
        break;
      case 9: {
        need_one();
        std::string kind(tok[1]);
        for (char& c : kind) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (kind != "ascii" && kind != "binary" && kind != "binary_compressed") {
          throw InputError(path, fmt::format("line {}: unknown DATA encoding {} (expected ascii, "
                                             "binary or binary_compressed)",
                                             ln, Quote(tok[1])));
        }
        h.data = kind;
        h.body_offset = lines.offset();
        h.body_first_line = ln + 1;
        break;
      }
    }
    if (kw == 9) break;
  }
  if (h.data.empty()) {
    throw InputError(path, "no DATA line: not a PCD file, or its header is truncated");
  }
  if (h.names.empty()) throw InputError(path, "PCD header has no FIELDS line");
  if (h.sizes.empty()) throw InputError(path, "PCD header has no SIZE line");
  if (h.types.empty()) throw InputError(path, "PCD header has no TYPE line");
  if (!seen[5]) throw InputError(path, "PCD header has no WIDTH line");
  if (h.counts.empty()) h.counts.assign(h.names.size(), 1);
  if (h.width != 0 && h.height > std::numeric_limits<std::uint64_t>::max() / h.width) {
    throw InputError(path, fmt::format("WIDTH {} x HEIGHT {} overflows", h.width, h.height));
  }
  if (!h.have_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points) {
    throw InputError(path, fmt::format("WIDTH {} x HEIGHT {} = {} does not match POINTS {}",
                                       h.width, h.height, h.width * h.height, h.points));
  }
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    h.point_size += static_cast<std::size_t>(h.sizes[i]) * static_cast<std::size_t>(h.counts[i]);
    h.elements += static_cast<std::size_t>(h.counts[i]);
  }
  return h;
}

std::string Bytes(std::uint64_t n) {
  return fmt::format("{} bytes", n);
}

/// The binary body, checked against the bytes present (never allocates from header numbers).
const std::uint8_t* BinaryBody(const PcdHeader& h, const MappedFile& file,
                               const std::string& path) {
  const std::size_t available = file.size() - h.body_offset;
  if (h.points > available / h.point_size) {
    throw InputError(path, fmt::format("truncated: POINTS {} x {} bytes per point needs more than "
                                       "the {} after the header",
                                       h.points, h.point_size, Bytes(available)));
  }
  return file.data() + h.body_offset;
}

std::unique_ptr<std::uint8_t[]> DecompressBody(const PcdHeader& h, const MappedFile& file,
                                               const std::string& path) {
  const std::size_t available = file.size() - h.body_offset;
  if (available < 8) {
    throw InputError(path, "truncated: binary_compressed data has no size words");
  }
  std::uint32_t sizes[2];
  std::memcpy(sizes, file.data() + h.body_offset, 8);
  const std::uint64_t compressed = sizes[0];
  const std::uint64_t uncompressed = sizes[1];
  if (compressed > available - 8) {
    throw InputError(path, fmt::format("truncated: {} of compressed data announced, {} present",
                                       Bytes(compressed), Bytes(available - 8)));
  }
  if (h.points > std::numeric_limits<std::uint64_t>::max() / h.point_size ||
      uncompressed != h.points * h.point_size) {
    throw InputError(path, fmt::format("binary_compressed: uncompressed size {} does not match "
                                       "POINTS {} x {} bytes per point",
                                       uncompressed, h.points, h.point_size));
  }
  // LZF expands at most 88:1 (3 bytes -> 264), so a larger claim is corrupt: refuse before
  // allocating.
  if (uncompressed > compressed * 90 + 64) {
    throw InputError(path, fmt::format("binary_compressed: {} cannot expand to {} (corrupt header)",
                                       Bytes(compressed), Bytes(uncompressed)));
  }
  std::unique_ptr<std::uint8_t[]> out = AllocateBuffer(uncompressed);
  const auto produced =
      LzfDecompress(file.data() + h.body_offset + 8, compressed, out.get(), uncompressed);
  if (!produced) throw InputError(path, "binary_compressed: corrupt LZF data");
  if (*produced != uncompressed) {
    throw InputError(path,
                     fmt::format("binary_compressed: LZF data decompressed to {} instead of {}",
                                 Bytes(*produced), Bytes(uncompressed)));
  }
  return out;
}

bool IsPackedRgbName(const std::string& name) {
  return EqualsIgnoreCase(name, "rgb") || EqualsIgnoreCase(name, "rgba");
}

std::unique_ptr<std::uint8_t[]> ParseAsciiBody(const PcdHeader& h, const MappedFile& file,
                                               const std::string& path) {
  const std::string_view body = file.view().substr(h.body_offset);
  // Every value needs a character and a separator: refuse counts the file cannot hold.
  if (h.points > 0 && (h.points > body.size() || h.elements > (body.size() / 2 + 1) / h.points)) {
    throw InputError(path, fmt::format("truncated: POINTS {} with {} values each cannot fit in the "
                                       "{} after the header",
                                       h.points, h.elements, Bytes(body.size())));
  }
  struct Slot {
    Scalar type;
    std::size_t offset;
    std::size_t field;
    bool rgb_bits;
  };
  std::vector<Slot> slots;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < h.names.size(); ++f) {
    for (int k = 0; k < h.counts[f]; ++k) {
      slots.push_back({h.scalars[f], offset, f, IsPackedRgbName(h.names[f]) && h.sizes[f] == 4});
      offset += static_cast<std::size_t>(h.sizes[f]);
    }
  }
  std::unique_ptr<std::uint8_t[]> out = AllocateBuffer(h.points * h.point_size);
  LineReader lines(body, h.body_first_line);
  std::string_view line;
  std::uint64_t done = 0;
  while (done < h.points && lines.Next(line)) {
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end && IsSpace(*p)) ++p;
    if (p == end) continue;  // blank line
    std::uint8_t* record = out.get() + done * h.point_size;
    std::size_t k = 0;
    while (p < end) {
      const char* start = p;
      while (p < end && !IsSpace(*p)) ++p;
      const std::string_view token(start, static_cast<std::size_t>(p - start));
      while (p < end && IsSpace(*p)) ++p;
      if (k >= slots.size()) {
        throw InputError(
            path, fmt::format("line {}: more than {} values", lines.line_number(), slots.size()));
      }
      const Slot& s = slots[k++];
      bool ok = false;
      if (s.rgb_bits) {
        // An F-typed rgb written as the integer of its bits (as some writers do): keep the bits.
        if (const auto bits = ParseUnsigned(token); bits && *bits <= 0xFFFFFFFFu) {
          const auto v = static_cast<std::uint32_t>(*bits);
          std::memcpy(record + s.offset, &v, 4);
          ok = true;
        }
      }
      if (!ok) ok = ParseScalarInto(token, s.type, record + s.offset);
      if (!ok) {
        throw InputError(path, fmt::format("line {}: {} is not a valid {}{} value for field {}",
                                           lines.line_number(), Quote(token), h.types[s.field],
                                           h.sizes[s.field], h.names[s.field]));
      }
    }
    if (k != slots.size()) {
      throw InputError(path, fmt::format("line {}: expected {} values, found {}",
                                         lines.line_number(), slots.size(), k));
    }
    if (++done % (1u << 20) == 0) ThrowIfCancelled();
  }
  if (done < h.points) {
    throw InputError(path,
                     fmt::format("truncated: POINTS {} but only {} data lines", h.points, done));
  }
  while (lines.Next(line)) {
    if (!Trim(line).empty()) {
      throw InputError(path, fmt::format("line {}: more data lines than POINTS {}",
                                         lines.line_number(), h.points));
    }
  }
  return out;
}

}  // namespace

CloudReadResult ReadPcd(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options) {
  const PcdHeader h = ParseHeader(file.view(), path);
  CloudReadResult result;
  result.format = CloudFormat::kPcd;
  result.encoding = h.data;
  result.points_in_file = h.points;
  result.width = h.width;
  result.height = h.height;
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    result.fields.push_back({h.names[i], h.types[i], h.sizes[i], h.counts[i]});
  }

  Records records;
  records.count = h.points;
  records.file_origin = h.origin;
  std::unique_ptr<std::uint8_t[]> decoded;
  const bool soa = h.data == "binary_compressed";
  const std::uint8_t* base = nullptr;
  if (h.data == "binary") {
    base = BinaryBody(h, file, path);
  } else if (soa) {
    decoded = DecompressBody(h, file, path);
    base = decoded.get();
  } else {
    decoded = ParseAsciiBody(h, file, path);
    base = decoded.get();
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    const std::size_t field_bytes =
        static_cast<std::size_t>(h.sizes[i]) * static_cast<std::size_t>(h.counts[i]);
    // binary_compressed stores each field for all points before the next field.
    const std::uint8_t* field_base = base + (soa ? offset * h.points : offset);
    AddFieldColumns(records.columns, h.names[i], h.scalars[i], h.counts[i], field_base,
                    soa ? field_bytes : h.point_size, /*big_endian=*/false);
    offset += field_bytes;
  }
  AssembleCloud(records, options, path, result);
  return result;
}

}  // namespace landmarker::io_detail
