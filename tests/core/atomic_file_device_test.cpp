// AtomicFile on targets that are not regular files: devices are written in place (renaming a
// temporary over /dev/full would replace the device node, and as root it succeeds), folders are
// refused. Tested through symlinks in a scratch folder so that a regression can only ever replace
// the link, never a real device.

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace landmarker {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFileDevice, DevNullIsWrittenInPlace) {
  if (!fs::exists("/dev/null")) GTEST_SKIP();
  const fs::path dir = test::ScratchDir();
  const fs::path link = dir / "out.pcd";
  fs::create_symlink("/dev/null", link);
  WriteFileAtomic(link, "some bytes");
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced by a regular file";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "a temporary file was left";
}

TEST(AtomicFileDevice, DevFullFailsWithAnIoError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP();
  const fs::path dir = test::ScratchDir();
  const fs::path link = dir / "out.json";
  fs::create_symlink("/dev/full", link);
  try {
    WriteFileAtomic(link, std::string(1 << 16, 'x'));
    ADD_FAILURE() << "writing to /dev/full succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_EQ(std::string(e.what()).rfind(link.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFileDevice, AFolderTargetIsRefused) {
  const fs::path dir = test::ScratchDir();
  fs::create_directories(dir / "out.txt");
  EXPECT_THROW(WriteFileAtomic(dir / "out.txt", "x"), Error);
  EXPECT_TRUE(fs::is_directory(dir / "out.txt"));
}

}  // namespace
}  // namespace landmarker
