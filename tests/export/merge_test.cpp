#include "landmarker/core/error.h"
#include "landmarker/export/merge.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {
namespace fs = std::filesystem;

CocoDataset DriveRun(const std::string& drive, std::vector<std::string> classes, int images) {
  CocoDataset d;
  d.image_root = "../../" + drive;  // coco/ sits in the run folder beside the drives folder
  for (std::size_t c = 0; c < classes.size(); ++c) d.categories.push_back({int(c) + 1, classes[c], "landmark"});
  for (int i = 0; i < images; ++i) {
    d.images.push_back({i + 1, "image_02/data/" + std::to_string(i) + ".png", 8, 4, drive, i, "image_02", i});
    BinaryMask m(8, 4);
    m.set(i % 8, 1);
    CocoAnnotation a;
    a.id = i + 1;
    a.image_id = i + 1;
    a.category_id = static_cast<int>(classes.size());  // the last class
    SetAnnotationMask(a, m, MaskFormat::kRle);
    d.annotations.push_back(a);
  }
  return d;
}

TEST(MergeCoco, RenumbersIdsAndMergesCategoriesByName) {
  const fs::path dir = test::ScratchDir();
  std::vector<CocoSource> sources = {{dir / "out/a/coco/image_02.json", DriveRun("drives/a", {"pole", "tree"}, 2)},
                                     {dir / "out/b/coco/image_02.json", DriveRun("drives/b", {"tree"}, 3)}};
  const MergeResult r = MergeCoco(sources, dir / "merged/all.json");
  ASSERT_EQ(r.dataset.images.size(), 5u);
  ASSERT_EQ(r.dataset.annotations.size(), 5u);
  ASSERT_EQ(r.dataset.categories.size(), 2u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(r.dataset.images[i].id, static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(r.dataset.annotations[i].id, static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(r.dataset.annotations[i].image_id, r.dataset.images[i].id);
    // every annotation was "tree" in its own file; tree has id 2 in the merged list
    EXPECT_EQ(r.dataset.annotations[i].category_id, 2);
  }
  // Paths: both drives live under out/drives, so that is the common root.
  EXPECT_EQ(r.common_root, (dir / "out/drives").lexically_normal());
  EXPECT_EQ(r.dataset.images[0].file_name, "a/image_02/data/0.png");
  EXPECT_EQ(r.dataset.images[4].file_name, "b/image_02/data/2.png");
  EXPECT_EQ(r.dataset.image_root, "../out/drives");
  // The merged file resolves to the same absolute images.
  EXPECT_EQ(ResolveImagePath(dir / "merged/all.json", r.dataset, r.dataset.images[4]),
            ResolveImagePath(sources[1].path, sources[1].dataset, sources[1].dataset.images[2]));
}

TEST(MergeCoco, SameImageTwiceIsRefused) {
  const fs::path dir = test::ScratchDir();
  std::vector<CocoSource> sources = {{dir / "a.json", DriveRun("d", {"pole"}, 1)}, {dir / "b.json", DriveRun("d", {"pole"}, 1)}};
  try {
    MergeCoco(sources, dir / "m.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("b.json"), std::string::npos);
  }
}

TEST(MergeCoco, CliWritesTheMergedFile) {
  const fs::path dir = test::ScratchDir();
  WriteCoco(dir / "r1/coco.json", DriveRun("drive1", {"pole"}, 2));
  WriteCoco(dir / "r2/coco.json", DriveRun("drive2", {"pole", "tree"}, 1));
  const auto result = test::RunCli({"merge-coco", (dir / "r1/coco.json").string(), (dir / "r2/coco.json").string(),
                                    "--output", (dir / "merged.json").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const CocoDataset merged = ReadCoco(dir / "merged.json");
  EXPECT_EQ(merged.images.size(), 3u);
  EXPECT_EQ(merged.categories.size(), 2u);
  const auto bad = test::RunCli({"merge-coco", (dir / "missing.json").string(), "--output", (dir / "m2.json").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "m2.json"));
}

}  // namespace
}  // namespace landmarker
