// Seeded random damage to valid files of every format (truncation, byte changes, digits in
// headers changed): each read must either succeed or throw an InputError naming the file. Run
// under -DLANDMARKER_SANITIZE=address,undefined this also checks for out-of-bounds access.
#include "io_test_helpers.h"

#include <random>

namespace landmarker {
namespace {

using test::Put;

std::vector<std::pair<std::string, std::string>> SeedFiles(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> seeds;
  const PointCloud cloud = test::CloudWithEveryChannel(40, true);
  for (const std::string encoding : {"binary", "binary_compressed", "ascii"}) {
    CloudWriteOptions options;
    options.pcd_encoding = encoding;
    const auto path = dir / ("seed_" + encoding + ".pcd");
    WriteCloud(path, cloud, options);
    seeds.emplace_back(".pcd", test::ReadBytes(path));
  }
  WriteCloud(dir / "seed.ply", cloud);
  seeds.emplace_back(".ply", test::ReadBytes(dir / "seed.ply"));
  WriteCloud(dir / "seed.bin", cloud);
  seeds.emplace_back(".bin", test::ReadBytes(dir / "seed.bin"));
  seeds.emplace_back(".ply",
                     "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int i\n"
                     "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
                     "3 0 1 2\n1 2 3 4 5 6\n7 8 9 10 11 12\n-1 -2 -3 0 0 0\n");
  seeds.emplace_back(".xyz", "# c\n1 2 3 4\n5,6,7,8\n9 10 11 12\n");
  test::LasSpec spec;
  spec.minor = 4;
  spec.format = 7;
  spec.record_length = 36;
  spec.count64 = 3;
  std::string records;
  for (int i = 0; i < 3; ++i) {
    std::string r(36, '\0');
    const std::int32_t v = 1000 * i;
    std::memcpy(r.data(), &v, 4);
    records += r;
  }
  seeds.emplace_back(".las", test::LasFile(spec, records));
  return seeds;
}

std::string Mutate(std::string bytes, std::mt19937_64& rng) {
  if (bytes.empty()) return bytes;
  switch (rng() % 4) {
    case 0:  // truncate
      bytes.resize(rng() % bytes.size());
      break;
    case 1:  // overwrite a few bytes anywhere
      for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k) {
        bytes[rng() % bytes.size()] = static_cast<char>(rng());
      }
      break;
    case 2: {  // change a digit in the first 400 bytes (header numbers)
      const std::size_t limit = std::min<std::size_t>(400, bytes.size());
      for (int tries = 0; tries < 50; ++tries) {
        const std::size_t i = rng() % limit;
        if (bytes[i] >= '0' && bytes[i] <= '9') {
          bytes[i] = static_cast<char>('0' + rng() % 10);
          if (rng() % 2) bytes.insert(i, 1, static_cast<char>('0' + rng() % 10));
          break;
        }
      }
      break;
    }
    default:  // set a 4-byte word to an extreme value (sizes, counts, lengths)
      if (bytes.size() >= 4) {
        const std::uint32_t extremes[] = {0u, 1u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x80000000u};
        const std::size_t i = rng() % (bytes.size() - 3);
        std::memcpy(bytes.data() + i, &extremes[rng() % 5], 4);
      }
  }
  return bytes;
}

TEST(Mutation, DamagedFilesFailCleanlyOrRead) {
  const auto dir = test::ScratchDir();
  const auto seeds = SeedFiles(dir);
  std::mt19937_64 rng(20240601);
  int failures = 0;
  int reads = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto& [extension, bytes] = seeds[static_cast<std::size_t>(trial) % seeds.size()];
    const auto path = test::WriteBytes(dir / ("m" + extension), Mutate(bytes, rng));
    try {
      const CloudReadResult r = ReadCloudFile(path);
      r.cloud.CheckConsistent();
      EXPECT_LE(r.cloud.size(), r.points_in_file);
      ++reads;
    } catch (const Error& e) {
      ASSERT_EQ(e.kind(), ErrorKind::kInput) << e.what();
      const std::string message = e.what();
      ASSERT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
      ASSERT_EQ(message.find('\n'), std::string::npos) << message;
      ++failures;
    }
  }
  // Both outcomes occur: the damage is neither always harmless nor always fatal.
  EXPECT_GT(failures, 50);
  EXPECT_GT(reads, 50);
}

}  // namespace
}  // namespace landmarker
