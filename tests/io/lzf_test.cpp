// Our LZF against PCL's (an independent implementation of the same format): each side must
// decompress what the other compressed, and corrupt streams must be refused, not overrun.
#include "landmarker/io/lzf.h"

#include <gtest/gtest.h>
#include <pcl/io/lzf.h>

#include <cstring>
#include <random>

namespace landmarker {
namespace {

std::vector<std::uint8_t> Sample(std::size_t n, int kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (kind) {
      case 0:
        v[i] = static_cast<std::uint8_t>(rng());
        break;  // incompressible
      case 1:
        v[i] = static_cast<std::uint8_t>(i % 7 == 0 ? rng() % 4 : 0);
        break;    // runs
      default: {  // float-like: slowly varying values, what point fields look like
        const float f = static_cast<float>(i / 4) * 0.01f;
        std::uint8_t b[4];
        std::memcpy(b, &f, 4);
        v[i] = b[i % 4];
      }
    }
  }
  return v;
}

TEST(Lzf, RoundTripsAndPclDecompressesOurs) {
  for (int kind = 0; kind < 3; ++kind) {
    for (std::size_t n : {0ul, 1ul, 2ul, 3ul, 31ul, 32ul, 33ul, 1000ul, 70000ul}) {
      const auto in = Sample(n, kind, 42 + n);
      const auto packed = LzfCompress(in.data(), in.size());
      EXPECT_LE(packed.size(), n + n / 32 + 1) << "kind " << kind << " n " << n;
      std::vector<std::uint8_t> out(n + 1);
      const auto got = LzfDecompress(packed.data(), packed.size(), out.data(), n);
      ASSERT_TRUE(got.has_value()) << "kind " << kind << " n " << n;
      ASSERT_EQ(*got, n);
      out.resize(n);
      EXPECT_EQ(out, in);
      if (n > 0) {
        std::vector<std::uint8_t> pcl_out(n);
        const unsigned pcl_n =
            pcl::lzfDecompress(packed.data(), static_cast<unsigned>(packed.size()), pcl_out.data(),
                               static_cast<unsigned>(n));
        EXPECT_EQ(pcl_n, n);
        EXPECT_EQ(pcl_out, in);
      }
    }
  }
}

TEST(Lzf, CompressesRepetitiveData) {
  const auto in = Sample(100000, 1, 7);
  EXPECT_LT(LzfCompress(in.data(), in.size()).size(), in.size() / 3);
}

TEST(Lzf, DecompressesPclOutput) {
  const auto in = Sample(50000, 2, 3);
  std::vector<std::uint8_t> packed(in.size() * 2);
  const unsigned n = pcl::lzfCompress(in.data(), static_cast<unsigned>(in.size()), packed.data(),
                                      static_cast<unsigned>(packed.size()));
  ASSERT_GT(n, 0u);
  std::vector<std::uint8_t> out(in.size());
  const auto got = LzfDecompress(packed.data(), n, out.data(), out.size());
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, in.size());
  EXPECT_EQ(out, in);
}

TEST(Lzf, RefusesCorruptStreams) {
  std::vector<std::uint8_t> out(64);
  // A back-reference before the start of the output.
  const std::uint8_t before_start[] = {0x00, 'a', 0x20, 0x05};
  EXPECT_FALSE(LzfDecompress(before_start, sizeof(before_start), out.data(), out.size()));
  // A literal run longer than the input.
  const std::uint8_t long_literal[] = {0x1f, 'a', 'b'};
  EXPECT_FALSE(LzfDecompress(long_literal, sizeof(long_literal), out.data(), out.size()));
  // A back-reference cut off after its control byte.
  const std::uint8_t cut[] = {0x02, 'a', 'b', 'c', 0xe0};
  EXPECT_FALSE(LzfDecompress(cut, sizeof(cut), out.data(), out.size()));
  // Output larger than the buffer given.
  const std::uint8_t big[] = {0x00, 'a', 0xe0, 0xff, 0x00};  // 'a' then 264 copies
  EXPECT_FALSE(LzfDecompress(big, sizeof(big), out.data(), out.size()));
  std::vector<std::uint8_t> roomy(300);
  const auto ok = LzfDecompress(big, sizeof(big), roomy.data(), roomy.size());
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, 1u + 264u);
  EXPECT_EQ(roomy[264], 'a');
}

TEST(Lzf, RandomGarbageNeverOverruns) {
  std::mt19937_64 rng(99);
  std::vector<std::uint8_t> out(4096);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> junk(1 + rng() % 200);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    const std::size_t cap = rng() % out.size();
    const auto got = LzfDecompress(junk.data(), junk.size(), out.data(), cap);
    if (got) {
      EXPECT_LE(*got, cap);
    }
  }
}

}  // namespace
}  // namespace landmarker
