// Malformed input: every case must be one InputError "PATH: problem" (no crash, no hang, no
// huge allocation). Each file is made by hand to break exactly one rule.
#include "io_test_helpers.h"

#include <gmock/gmock.h>
#include <unistd.h>

namespace landmarker {
namespace {

using test::Put;
using ::testing::HasSubstr;

const std::string kPcdHead =
    "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
    "TYPE F F F\nCOUNT 1 1 1\n";

std::string Pcd(const std::string& tail) {
  return kPcdHead + tail;
}

struct Case {
  const char* name;
  std::string bytes;
  const char* expected;  ///< a part of the message
};

void ExpectErrors(const std::vector<Case>& cases) {
  const auto dir = test::ScratchDir();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto path = test::WriteBytes(dir / c.name, c.bytes);
    EXPECT_THAT(test::ReadError(path), HasSubstr(c.expected));
  }
}

std::string Floats(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) Put(s, static_cast<float>(i));
  return s;
}

TEST(BadFiles, Pcd) {
  std::string huge_compressed =
      Pcd("WIDTH 300000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 300000000\nDATA "
          "binary_compressed\n");
  Put(huge_compressed, std::uint32_t{10});
  Put(huge_compressed, std::uint32_t{3600000000u});
  huge_compressed += std::string(10, '\0');
  std::string corrupt_lzf = Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n");
  Put(corrupt_lzf, std::uint32_t{4});
  Put(corrupt_lzf, std::uint32_t{24});
  corrupt_lzf += std::string(
      "\x00"
      "a"
      "\x20\x09",
      4);  // a reference before the start
  std::string short_lzf = Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n");
  Put(short_lzf, std::uint32_t{3});
  Put(short_lzf, std::uint32_t{24});
  short_lzf += std::string(
      "\x01"
      "ab",
      3);  // valid LZF, but only 2 of 24 bytes
  std::string wrong_uncompressed = Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n");
  Put(wrong_uncompressed, std::uint32_t{3});
  Put(wrong_uncompressed, std::uint32_t{20});
  wrong_uncompressed +=
      "\x01"
      "ab";
  std::string compressed_cut = Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n");
  Put(compressed_cut, std::uint32_t{400});
  Put(compressed_cut, std::uint32_t{24});
  compressed_cut +=
      "\x01"
      "ab";

  ExpectErrors({
      {"truncated_binary.pcd", Pcd("WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary\n") + Floats(8),
       "truncated"},
      {"truncated_ascii.pcd", Pcd("WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n"),
       "truncated"},
      {"points_mismatch.pcd", Pcd("WIDTH 3\nHEIGHT 1\nPOINTS 4\nDATA binary\n") + Floats(12),
       "does not match POINTS"},
      {"width_height.pcd", Pcd("WIDTH 2\nHEIGHT 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n"),
       "WIDTH 2 x HEIGHT 2"},
      {"unknown_data.pcd", Pcd("WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_lz4\n") + Floats(3),
       "unknown DATA encoding 'binary_lz4'"},
      {"no_data.pcd", Pcd("WIDTH 1\nHEIGHT 1\nPOINTS 1\n"), "no DATA line"},
      {"order.pcd",
       "VERSION 0.7\nSIZE 4 4 4\nFIELDS x y z\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "SIZE before FIELDS"},
      {"repeated.pcd", Pcd("WIDTH 1\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n"),
       "WIDTH appears twice"},
      {"out_of_order.pcd", Pcd("HEIGHT 1\nWIDTH 1\nDATA ascii\n1 2 3\n"), "WIDTH is out of order"},
      {"unknown_keyword.pcd", Pcd("WIDTH 1\nCOLOR 1\nDATA ascii\n1 2 3\n"),
       "unknown PCD header keyword 'COLOR'"},
      {"size_count.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "SIZE has 2 entries for 3 FIELDS"},
      {"bad_type.pcd", "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "SIZE 3 of field z"},
      {"f2.pcd", "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "not a valid type"},
      {"bad_width.pcd", Pcd("WIDTH -5\nHEIGHT 1\nDATA ascii\n"),
       "WIDTH must be a non-negative integer"},
      {"no_xyz.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "no x, y and z fields"},
      {"ragged_ascii.pcd", Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5\n"),
       "line 12: expected 3 values, found 2"},
      {"long_ascii.pcd", Pcd("WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n"),
       "line 11: more than 3 values"},
      {"word_ascii.pcd", Pcd("WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 two 3\n"),
       "'two' is not a valid F4 value for field y"},
      {"range_ascii.pcd",
       "FIELDS x y z i\nSIZE 4 4 4 1\nTYPE F F F U\nWIDTH 1\nDATA ascii\n1 2 3 300\n",
       "'300' is not a valid U1 value for field i"},
      {"extra_lines.pcd", Pcd("WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n4 5 6\n"),
       "more data lines than POINTS 1"},
      {"huge_points.pcd",
       Pcd("WIDTH 100000000000000\nHEIGHT 1\nPOINTS 100000000000000\nDATA binary\n") + Floats(3),
       "truncated"},
      {"huge_ascii.pcd",
       Pcd("WIDTH 100000000000000\nHEIGHT 1\nPOINTS 100000000000000\nDATA ascii\n1 2 3\n"),
       "truncated"},
      {"overflow.pcd", Pcd("WIDTH 18446744073709551615\nHEIGHT 3\nDATA ascii\n"), "overflows"},
      {"huge_compressed.pcd", huge_compressed, "cannot expand"},
      {"corrupt_lzf.pcd", corrupt_lzf, "corrupt LZF data"},
      {"short_lzf.pcd", short_lzf, "decompressed to 2 bytes instead of 24"},
      {"wrong_uncompressed.pcd", wrong_uncompressed, "uncompressed size 20 does not match"},
      {"compressed_cut.pcd", compressed_cut, "truncated"},
      {"no_sizes.pcd", Pcd("WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\nab"),
       "no size words"},
      {"garbage.pcd", std::string("\x89PNG\r\n\x1a\n\x00\x00", 10), "not a PCD file"},
      {"empty.pcd", "", "no DATA line"},
      {"bad_origin.pcd", "# landmarker origin 1 2\n" + Pcd("WIDTH 0\nDATA ascii\n"),
       "bad origin comment"},
  });
}

TEST(BadFiles, Ply) {
  std::string cut =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n" +
      Floats(8);
  std::string face_cut =
      "ply\nformat binary_little_endian 1.0\nelement face 2\n"
      "property list uchar int vertex_indices\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  face_cut += '\x03';
  Put(face_cut, 0);
  Put(face_cut, 1);
  Put(face_cut, 2);
  face_cut += '\xff';  // a list of 255 ints that is not there
  std::string huge =
      "ply\nformat binary_big_endian 1.0\nelement vertex 4000000000000\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n" +
      Floats(6);
  ExpectErrors({
      {"cut.ply", cut, "truncated: element vertex"},
      {"face_cut.ply", face_cut, "truncated: element face"},
      {"huge.ply", huge, "truncated"},
      {"no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
       "no end_header"},
      {"not_ply.ply", "plx\nformat ascii 1.0\n", "not a PLY file"},
      {"bad_format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "unknown PLY format"},
      {"bad_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
       "unknown property type 'float128'"},
      {"no_vertex.ply",
       "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int i\nend_header\n",
       "no vertex element"},
      {"no_xyz.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 "
       "2\n",
       "no x, y and z fields"},
      {"ascii_short.ply",
       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty "
       "float z\nend_header\n1 2 3\n4 5\n",
       "ends early"},
      {"ascii_word.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
       "float z\nend_header\n1 b 3\n",
       "line 8: 'b' is not a valid value for property y"},
      {"negative_list.ply",
       "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list char int i\nelement "
       "vertex 0\n"
       "property float x\nproperty float y\nproperty float z\nend_header\n\xff",
       "negative list length"},
      {"property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
       "property before any element"},
  });
}

std::string LasHeader(int minor, int format, std::uint16_t record_length, std::uint32_t count,
                      std::uint32_t point_offset) {
  std::string h(minor >= 4 ? 375 : 227, '\0');
  std::memcpy(h.data(), "LASF", 4);
  h[24] = 1;
  h[25] = static_cast<char>(minor);
  const std::uint16_t header_size = static_cast<std::uint16_t>(h.size());
  std::memcpy(h.data() + 94, &header_size, 2);
  std::memcpy(h.data() + 96, &point_offset, 4);
  h[104] = static_cast<char>(format);
  std::memcpy(h.data() + 105, &record_length, 2);
  std::memcpy(h.data() + 107, &count, 4);
  const double scale = 0.01;
  for (int k = 0; k < 3; ++k) std::memcpy(h.data() + 131 + 8 * k, &scale, 8);
  return h;
}

TEST(BadFiles, Las) {
  std::string zero_scale = LasHeader(2, 0, 20, 0, 227);
  std::memset(zero_scale.data() + 131, 0, 8);
  ExpectErrors({
      {"short.las", "LASF" + std::string(100, '\0'), "truncated LAS header"},
      {"compressed.las", LasHeader(2, 0x83, 34, 0, 227), "decompress it first"},
      {"format11.las", LasHeader(2, 11, 40, 0, 227), "unsupported LAS point format 11"},
      {"version.las",
       [] {
         auto h = LasHeader(2, 0, 20, 0, 227);
         h[24] = 2;
         return h;
       }(),
       "unsupported LAS version 2.2"},
      {"record.las", LasHeader(2, 1, 20, 0, 227), "too short for point format 1"},
      {"cut.las", LasHeader(2, 0, 20, 5, 227) + std::string(60, '\0'), "truncated: 5 points"},
      {"offset.las", LasHeader(2, 0, 20, 0, 100000), "outside the file"},
      {"scale.las", zero_scale, "bad LAS scale"},
      {"huge14.las",
       [] {
         auto h = LasHeader(4, 6, 30, 0, 375);
         const std::uint64_t n = 1ull << 60;
         std::memcpy(h.data() + 247, &n, 8);
         return h;
       }(),
       "truncated"},
      {"not_las.las", "hello", "truncated LAS header"},
      {"points.laz", "LASF anything", "decompress it first"},
  });
}

TEST(BadFiles, BinAndText) {
  ExpectErrors({
      {"odd.bin", Floats(5), "not a multiple of 16"},
      {"scan.pcd.bin", Floats(8), "not a multiple of 20"},
      {"ragged.xyz", "1 2 3\n4 5 6\n7 8\n", "line 3: expected 3 values, found 2"},
      {"word.xyz", "# comment\n1 2 3\n4 five 6\n", "line 3: 'five' is not a number"},
      {"two.xyz", "1 2\n3 4\n", "line 1: expected at least 3 values"},
      {"empty_field.csv", "1,,3\n", "line 1: '' is not a number"},
      {"points.foo", "1 2 3\n", "unknown point-cloud format '.foo'"},
      {"noext", "1 2 3\n", "unknown point-cloud format"},
  });
}

TEST(BadFiles, UnreadablePaths) {
  const auto dir = test::ScratchDir();
  EXPECT_THAT(test::ReadError(dir / "missing.pcd"), HasSubstr("no such file"));
  EXPECT_THAT(test::ReadError(dir), HasSubstr("is a folder"));
  const auto locked = test::WriteBytes(dir / "locked.pcd", "FIELDS x y z\n");
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  if (geteuid() != 0) {  // root reads anything
    EXPECT_THAT(test::ReadError(locked), HasSubstr("cannot open"));
  }
}

}  // namespace
}  // namespace landmarker
