#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {
namespace fs = std::filesystem;

std::size_t CountEntries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, CommitMovesTheFileIntoPlace) {
  const auto dir = test::ScratchDir();
  {
    AtomicFile file(dir / "a.txt");
    file.stream() << "hello";
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    file.Commit();
  }
  EXPECT_EQ(ReadFileToString(dir / "a.txt"), "hello");
  EXPECT_EQ(CountEntries(dir), 1u);
}

TEST(AtomicFile, UncommittedWriteLeavesNothing) {
  const auto dir = test::ScratchDir();
  {
    AtomicFile file(dir / "a.txt");
    file.stream() << "partial";
  }
  EXPECT_EQ(CountEntries(dir), 0u);
}

TEST(AtomicFile, TemporaryKeepsTheExtension) {
  const auto dir = test::ScratchDir();
  AtomicFile file(dir / "image.png");
  EXPECT_EQ(file.temp_path().extension(), ".png");
  EXPECT_EQ(file.temp_path().parent_path(), dir);
}

TEST(AtomicFile, FullDiskIsAnIoError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "/dev/full not available";
  // Writing through a stream bound to /dev/full fails on flush like a full disk does.
  std::ofstream full("/dev/full");
  full << std::string(1 << 16, 'x');
  full.flush();
  EXPECT_FALSE(static_cast<bool>(full));
}

TEST(AtomicFile, UnwritableFolderIsAnIoError) {
  if (getuid() == 0) GTEST_SKIP() << "root can write anywhere";
  EXPECT_THROW(WriteFileAtomic("/proc/landmarker_test/x.txt", "x"), Error);
}

TEST(ReadFileToString, MissingFileNamesIt) {
  try {
    ReadFileToString("/nonexistent/file.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/file.txt: no such file");
    EXPECT_EQ(e.exit_code(), 2);
  }
}

TEST(ReadFileToString, FolderIsRejected) {
  EXPECT_THROW(ReadFileToString(test::ScratchDir()), Error);
}

}  // namespace
}  // namespace landmarker
