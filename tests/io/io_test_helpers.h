#pragma once
// Helpers for the io tests: hand-made files (bytes written exactly as given), little/big-endian
// byte packing, and an expectation that reading fails with an InputError naming the file.

#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace landmarker::test {

inline std::filesystem::path WriteBytes(const std::filesystem::path& path,
                                        const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

inline std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Appends the bytes of `v` (little endian, or big endian when `big`).
template <class T>
void Put(std::string& out, T v, bool big = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

template <class T>
T Get(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

/// A LAS header (and optional VLR bytes) for hand-made point records.
struct LasSpec {
  int minor = 2;
  int format = 1;
  std::uint16_t record_length = 28;
  double scale[3] = {0.01, 0.01, 0.01};
  double offset[3] = {0, 0, 0};
  std::uint32_t legacy_count = 0;
  std::uint64_t count64 = 0;
  std::string vlr;  ///< bytes between the header and the points
};

inline std::string LasFile(const LasSpec& s, const std::string& records) {
  std::string h(s.minor >= 4 ? 375 : 227, '\0');
  auto set = [&](std::size_t at, auto v) { std::memcpy(h.data() + at, &v, sizeof(v)); };
  std::memcpy(h.data(), "LASF", 4);
  h[24] = 1;
  h[25] = static_cast<char>(s.minor);
  set(94, static_cast<std::uint16_t>(h.size()));
  set(96, static_cast<std::uint32_t>(h.size() + s.vlr.size()));
  set(100, static_cast<std::uint32_t>(s.vlr.empty() ? 0 : 1));
  h[104] = static_cast<char>(s.format);
  set(105, s.record_length);
  set(107, s.legacy_count);
  for (int k = 0; k < 3; ++k) {
    set(131 + 8 * static_cast<std::size_t>(k), s.scale[k]);
    set(155 + 8 * static_cast<std::size_t>(k), s.offset[k]);
  }
  if (s.minor >= 4) set(247, s.count64);
  return h + s.vlr + records;
}

/// The message of the InputError reading `path` throws (and a test failure if it does not).
inline std::string ReadError(const std::filesystem::path& path,
                             const CloudReadOptions& options = {}) {
  try {
    ReadCloudFile(path, options);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u)
        << "message does not start with the path: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "reading " << path << " did not fail";
  return "";
}

/// A cloud with every channel in use and awkward values (negative, tiny, large, all bits).
inline PointCloud CloudWithEveryChannel(std::size_t n, bool with_origin) {
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const float f = static_cast<float>(i);
    c.points.emplace_back(0.1f * f - 3.3f, -1e-7f * f, 1234.5678f + f / 3.0f);
    c.intensity.push_back(f * 0.37f);
    c.time.push_back(1.6e9 + static_cast<double>(i) * 1e-6 + 1e-9);
    c.ring.push_back(static_cast<std::uint16_t>(i % 128));
    c.label.push_back(static_cast<std::uint32_t>(i * 2654435761u));  // all 32 bits
    c.rgb.push_back(static_cast<std::uint32_t>((i * 2246822519u) & 0x00FFFFFFu));
    c.source.push_back(static_cast<std::uint32_t>(i / 7));
  }
  c.extra.push_back({"curvature", {}});
  c.extra.push_back({"normal_x", {}});
  for (std::size_t i = 0; i < n; ++i) {
    c.extra[0].values.push_back(static_cast<float>(i) * -0.001f);
    c.extra[1].values.push_back(1.0f / (1.0f + static_cast<float>(i)));
  }
  if (with_origin) c.origin = Eigen::Vector3d(691234.125, 5336789.5, 112.25);
  return c;
}

/// Expects two clouds to be bit-identical, channel by channel.
inline void ExpectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.origin, b.origin);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.points[i], b.points[i]) << "point " << i;
  }
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.ring, b.ring);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.extra.size(), b.extra.size());
  for (std::size_t e = 0; e < a.extra.size(); ++e) {
    EXPECT_EQ(a.extra[e].name, b.extra[e].name);
    EXPECT_EQ(a.extra[e].values, b.extra[e].values) << a.extra[e].name;
  }
}

}  // namespace landmarker::test
