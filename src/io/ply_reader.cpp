// PLY (ascii, binary_little_endian, binary_big_endian): the "vertex" element becomes the
// points; elements before it are skipped (walking list properties), elements after it are not
// read. A vertex element without list properties is read in place from the mapped file.
#include "io/columns.h"
#include "io/huge_pages.h"
#include "io/readers.h"
#include "io/text_scan.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <cstring>
#include <memory>

namespace landmarker::io_detail {
namespace {

struct PlyProperty {
  std::string name;
  Scalar type = Scalar::kF32;  ///< scalar type, or the item type of a list
  bool list = false;
  Scalar count_type = Scalar::kU8;  ///< type of a list's length
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  bool has_list() const {
    for (const auto& p : properties) {
      if (p.list) return true;
    }
    return false;
  }
  std::size_t fixed_size() const {  ///< record size of the scalar properties
    std::size_t s = 0;
    for (const auto& p : properties) {
      if (!p.list) s += static_cast<std::size_t>(ScalarSize(p.type));
    }
    return s;
  }
};

enum class PlyEncoding { kAscii, kLittle, kBig };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::kAscii;
  std::string encoding_name;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
  std::size_t body_first_line = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

std::optional<Scalar> PlyType(std::string_view t) {
  if (t == "char" || t == "int8") return Scalar::kI8;
  if (t == "uchar" || t == "uint8") return Scalar::kU8;
  if (t == "short" || t == "int16") return Scalar::kI16;
  if (t == "ushort" || t == "uint16") return Scalar::kU16;
  if (t == "int" || t == "int32") return Scalar::kI32;
  if (t == "uint" || t == "uint32") return Scalar::kU32;
  if (t == "float" || t == "float32") return Scalar::kF32;
  if (t == "double" || t == "float64") return Scalar::kF64;
  return std::nullopt;
}

PlyHeader ParseHeader(std::string_view text, const std::string& path) {
  PlyHeader h;
  LineReader lines(text);
  std::string_view line;
  if (!lines.Next(line) || Trim(line) != "ply")
    throw InputError(path, "not a PLY file (no 'ply' line)");
  bool have_format = false;
  bool ended = false;
  while (lines.Next(line)) {
    const std::size_t ln = lines.line_number();
    const std::vector<std::string_view> tok = SplitWhitespace(line);
    if (tok.empty()) continue;
    const std::string_view kw = tok[0];
    if (kw == "comment" || kw == "obj_info") {
      if (kw == "comment") {
        const std::string_view rest = Trim(line).substr(7);
        if (auto o = ParseOriginComment(rest, path)) h.origin = *o;
      }
      continue;
    }
    if (kw == "end_header") {
      ended = true;
      h.body_offset = lines.offset();
      h.body_first_line = ln + 1;
      break;
    }
    if (kw == "format") {
      if (tok.size() != 3) throw InputError(path, fmt::format("line {}: bad format line", ln));
      if (tok[1] == "ascii") {
        h.encoding = PlyEncoding::kAscii;
      } else if (tok[1] == "binary_little_endian") {
        h.encoding = PlyEncoding::kLittle;
      } else if (tok[1] == "binary_big_endian") {
        h.encoding = PlyEncoding::kBig;
      } else {
        throw InputError(path, fmt::format("line {}: unknown PLY format {} (expected ascii, "
                                           "binary_little_endian or binary_big_endian)",
                                           ln, Quote(tok[1])));
      }
      h.encoding_name = std::string(tok[1]);
      have_format = true;
      continue;
    }
    if (kw == "element") {
      if (tok.size() != 3)
        throw InputError(path, fmt::format("line {}: element needs a name and a count", ln));
      const auto count = ParseUnsigned(tok[2]);
      if (!count) {
        throw InputError(path,
                         fmt::format("line {}: element count {} is not a non-negative integer", ln,
                                     Quote(tok[2])));
      }
      h.elements.push_back({std::string(tok[1]), *count, {}});
      continue;
    }
    if (kw == "property") {
      if (h.elements.empty())
        throw InputError(path, fmt::format("line {}: property before any element", ln));
      PlyProperty p;
      if (tok.size() == 5 && tok[1] == "list") {
        const auto ct = PlyType(tok[2]);
        const auto it = PlyType(tok[3]);
        if (!ct || !it || IsFloat(*ct)) {
          throw InputError(path, fmt::format("line {}: bad list property types {} {}", ln,
                                             Quote(tok[2]), Quote(tok[3])));
        }
        p = {std::string(tok[4]), *it, true, *ct};
      } else if (tok.size() == 3) {
        const auto t = PlyType(tok[1]);
        if (!t)
          throw InputError(path,
                           fmt::format("line {}: unknown property type {}", ln, Quote(tok[1])));
        p = {std::string(tok[2]), *t, false, Scalar::kU8};
      } else {
        throw InputError(path, fmt::format("line {}: bad property line", ln));
      }
      h.elements.back().properties.push_back(std::move(p));
      continue;
    }
    throw InputError(path, fmt::format("line {}: unknown PLY header keyword {}", ln, Quote(kw)));
  }
  if (!ended) throw InputError(path, "no end_header line: truncated or not a PLY file");
  if (!have_format) throw InputError(path, "PLY header has no format line");
  return h;
}

template <class T>
T LoadSwapped(const std::uint8_t* p, bool big) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (big) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
  }
  return v;
}

/// A list length; negative lengths are errors.
std::uint64_t ListLength(const std::uint8_t* p, Scalar type, bool big, const std::string& path,
                         const std::string& element) {
  std::int64_t v = 0;
  switch (type) {
    case Scalar::kI8:
      v = LoadSwapped<std::int8_t>(p, big);
      break;
    case Scalar::kU8:
      v = LoadSwapped<std::uint8_t>(p, big);
      break;
    case Scalar::kI16:
      v = LoadSwapped<std::int16_t>(p, big);
      break;
    case Scalar::kU16:
      v = LoadSwapped<std::uint16_t>(p, big);
      break;
    case Scalar::kI32:
      v = LoadSwapped<std::int32_t>(p, big);
      break;
    case Scalar::kU32:
      v = LoadSwapped<std::uint32_t>(p, big);
      break;
    default:
      break;
  }
  if (v < 0) throw InputError(path, fmt::format("element {}: negative list length", element));
  return static_cast<std::uint64_t>(v);
}

std::string Truncated(const PlyElement& e) {
  return fmt::format("truncated: element {} ({} records) runs past the end of the file", e.name,
                     e.count);
}

/// Binary: the size of one record of `e` starting at `p` (lists walked), bounded by `end`.
std::size_t BinaryRecordSize(const PlyElement& e, const std::uint8_t* p, const std::uint8_t* end,
                             bool big, const std::string& path) {
  std::size_t size = 0;
  for (const auto& prop : e.properties) {
    const std::size_t left = static_cast<std::size_t>(end - p) - size;
    if (!prop.list) {
      const std::size_t s = static_cast<std::size_t>(ScalarSize(prop.type));
      if (s > left) throw InputError(path, Truncated(e));
      size += s;
      continue;
    }
    const std::size_t cs = static_cast<std::size_t>(ScalarSize(prop.count_type));
    if (cs > left) throw InputError(path, Truncated(e));
    const std::uint64_t n = ListLength(p + size, prop.count_type, big, path, e.name);
    const std::size_t item = static_cast<std::size_t>(ScalarSize(prop.type));
    if (n > (left - cs) / item) throw InputError(path, Truncated(e));
    size += cs + static_cast<std::size_t>(n) * item;
  }
  return size;
}

/// Binary: bytes taken by all records of `e` starting at `p`.
std::size_t SkipBinaryElement(const PlyElement& e, const std::uint8_t* p, const std::uint8_t* end,
                              bool big, const std::string& path) {
  if (e.properties.empty() || e.count == 0) return 0;
  const std::size_t available = static_cast<std::size_t>(end - p);
  if (!e.has_list()) {
    if (e.count > available / e.fixed_size()) throw InputError(path, Truncated(e));
    return static_cast<std::size_t>(e.count) * e.fixed_size();
  }
  // Every record takes at least one byte, so this loop is bounded by the file size.
  if (e.count > available) throw InputError(path, Truncated(e));
  std::size_t total = 0;
  for (std::uint64_t i = 0; i < e.count; ++i)
    total += BinaryRecordSize(e, p + total, end, big, path);
  return total;
}

/// Whitespace-separated tokens across lines, with the line of each token.
class TokenReader {
 public:
  TokenReader(std::string_view text, std::size_t first_line) : text_(text), line_(first_line) {}
  bool Next(std::string_view& token) {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !IsSpace(text_[pos_])) ++pos_;
    token = text_.substr(start, pos_ - start);
    return true;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

std::string_view NeedToken(TokenReader& tokens, const PlyElement& e, const std::string& path) {
  std::string_view token;
  if (!tokens.Next(token)) {
    throw InputError(path, fmt::format("truncated: element {} ({} records) ends early at line {}",
                                       e.name, e.count, tokens.line()));
  }
  return token;
}

std::uint64_t AsciiListLength(TokenReader& tokens, const PlyElement& e, const std::string& path) {
  const std::string_view token = NeedToken(tokens, e, path);
  const auto n = ParseUnsigned(token);
  if (!n) {
    throw InputError(path, fmt::format("line {}: list length {} of element {} is not a "
                                       "non-negative integer",
                                       tokens.line(), Quote(token), e.name));
  }
  return *n;
}

/// ASCII: reads the records of `e`; scalar values go to `out` (records of e.fixed_size()
/// bytes) when it is not null.
void ReadAsciiElement(const PlyElement& e, TokenReader& tokens, std::uint8_t* out,
                      const std::string& path) {
  const std::size_t record = e.fixed_size();
  for (std::uint64_t i = 0; i < e.count; ++i) {
    std::size_t offset = 0;
    for (const auto& prop : e.properties) {
      if (prop.list) {
        const std::uint64_t n = AsciiListLength(tokens, e, path);
        for (std::uint64_t k = 0; k < n; ++k) NeedToken(tokens, e, path);  // ends with the text
        continue;
      }
      const std::string_view token = NeedToken(tokens, e, path);
      if (out) {
        if (!ParseScalarInto(token, prop.type, out + i * record + offset)) {
          throw InputError(path, fmt::format("line {}: {} is not a valid value for property {}",
                                             tokens.line(), Quote(token), prop.name));
        }
      }
      offset += static_cast<std::size_t>(ScalarSize(prop.type));
    }
    if (e.properties.empty()) break;
    if ((i + 1) % (1u << 20) == 0) ThrowIfCancelled();
  }
}

FileField ToFileField(const PlyProperty& p) {
  FileField f;
  f.name = p.name;
  f.type = ScalarTypeChar(p.type);
  f.size = ScalarSize(p.type);
  f.count = p.list ? 0 : 1;
  f.list = p.list;
  return f;
}

}  // namespace

CloudReadResult ReadPly(const MappedFile& file, const std::string& path,
                        const CloudReadOptions& options) {
  const PlyHeader h = ParseHeader(file.view(), path);
  std::size_t vertex_index = h.elements.size();
  for (std::size_t i = 0; i < h.elements.size(); ++i) {
    if (h.elements[i].name == "vertex") {
      vertex_index = i;
      break;
    }
  }
  if (vertex_index == h.elements.size()) throw InputError(path, "PLY file has no vertex element");
  const PlyElement& vertex = h.elements[vertex_index];

  CloudReadResult result;
  result.format = CloudFormat::kPly;
  result.encoding = h.encoding_name;
  result.points_in_file = vertex.count;
  result.width = vertex.count;
  for (const auto& p : vertex.properties) result.fields.push_back(ToFileField(p));

  Records records;
  records.count = vertex.count;
  records.file_origin = h.origin;
  std::unique_ptr<std::uint8_t[]> repacked;  // scalar properties only, when the file has lists
  const std::uint8_t* base = nullptr;
  std::size_t stride = vertex.fixed_size();
  bool big = false;
  const std::uint8_t* end = file.data() + file.size();

  if (h.encoding == PlyEncoding::kAscii) {
    const std::string_view body = file.view().substr(h.body_offset);
    TokenReader tokens(body, h.body_first_line);
    for (std::size_t i = 0; i < vertex_index; ++i)
      ReadAsciiElement(h.elements[i], tokens, nullptr, path);
    std::size_t scalars = 0;
    for (const auto& p : vertex.properties) scalars += p.list ? 0 : 1;
    if (vertex.count > 0 && scalars > 0 && vertex.count > body.size() / (2 * scalars) + 1) {
      throw InputError(path,
                       fmt::format("truncated: {} vertices cannot fit in the {} bytes of data",
                                   vertex.count, body.size()));
    }
    if (vertex.count > body.size() + 1) {
      throw InputError(path,
                       fmt::format("truncated: {} vertices cannot fit in the {} bytes of data",
                                   vertex.count, body.size()));
    }
    repacked = AllocateBuffer(vertex.count * stride);
    ReadAsciiElement(vertex, tokens, repacked.get(), path);
    base = repacked.get();
  } else {
    big = h.encoding == PlyEncoding::kBig;
    const std::uint8_t* p = file.data() + h.body_offset;
    for (std::size_t i = 0; i < vertex_index; ++i)
      p += SkipBinaryElement(h.elements[i], p, end, big, path);
    const std::size_t available = static_cast<std::size_t>(end - p);
    if (!vertex.has_list()) {
      if (stride > 0 && vertex.count > available / stride)
        throw InputError(path, Truncated(vertex));
      base = p;
    } else {
      // A record holds at least its scalars and its list lengths: bound the count before
      // allocating.
      std::size_t min_record = stride;
      for (const auto& prop : vertex.properties) {
        if (prop.list) min_record += static_cast<std::size_t>(ScalarSize(prop.count_type));
      }
      if (vertex.count > available / min_record) throw InputError(path, Truncated(vertex));
      repacked = AllocateBuffer(vertex.count * stride);
      for (std::uint64_t i = 0; i < vertex.count; ++i) {
        const std::size_t record = BinaryRecordSize(vertex, p, end, big, path);
        std::size_t in = 0;
        std::size_t out = 0;
        for (const auto& prop : vertex.properties) {
          if (prop.list) {
            const std::uint64_t n = ListLength(p + in, prop.count_type, big, path, vertex.name);
            in += static_cast<std::size_t>(ScalarSize(prop.count_type)) +
                  static_cast<std::size_t>(n) * static_cast<std::size_t>(ScalarSize(prop.type));
            continue;
          }
          const std::size_t s = static_cast<std::size_t>(ScalarSize(prop.type));
          std::memcpy(repacked.get() + i * stride + out, p + in, s);
          in += s;
          out += s;
        }
        p += record;
      }
      base = repacked.get();
    }
  }
  std::size_t offset = 0;
  for (const auto& prop : vertex.properties) {
    if (prop.list) continue;
    AddFieldColumns(records.columns, prop.name, prop.type, 1, base + offset, stride, big);
    offset += static_cast<std::size_t>(ScalarSize(prop.type));
  }
  AssembleCloud(records, options, path, result);
  return result;
}

}  // namespace landmarker::io_detail
