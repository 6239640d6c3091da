// COCO validity of what `landmarker label` writes, checked with an independent reader: the JSON
// is read with nlohmann (not our ReadCoco), compressed RLE strings are decoded with a separate
// implementation of pycocotools' rleFrString, polygons are rasterised the way pycocotools does,
// and every annotation must decode to exactly its stated area and bbox. On a small simulated
// drive labelled with its ground-truth landmarks, in both mask formats.
#include "pycoco_raster.h"
#include "sim_cache.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fstream>
#include <map>
#include <set>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

test::SimDrive Drive() { return test::CachedSimDrive(3, test::FastSimSettings()); }

// Tight box [x, y, w, h] and pixel count of a mask, computed here (not with BinaryMask::Box).
std::vector<std::int64_t> BoxAndArea(const BinaryMask& m, std::int64_t& area) {
  std::int64_t x0 = m.width, y0 = m.height, x1 = -1, y1 = -1;
  area = 0;
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (!m.pixels[static_cast<std::size_t>(y) * m.width + x]) continue;
      ++area;
      x0 = std::min<std::int64_t>(x0, x);
      y0 = std::min<std::int64_t>(y0, y);
      x1 = std::max<std::int64_t>(x1, x);
      y1 = std::max<std::int64_t>(y1, y);
    }
  }
  if (area == 0) return {0, 0, 0, 0};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

class LabelOutput : public ::testing::TestWithParam<const char*> {
 protected:
  static fs::path Map() {
    static const fs::path map = [] {
      // Not below ScratchDir(): each call of it empties the calling test's folder.
      const fs::path m = test::ScratchDir().parent_path() /
                         ("label_output_map-" + std::to_string(getpid())) / "map.pcd";
      const auto r = test::RunCli({"build-map", "--input", Drive().drive.string(), "--output",
                                   m.string(), "--quiet", "--progress", "none"});
      EXPECT_EQ(r.exit_code, 0) << r.err;
      return m;
    }();
    return map;
  }
};

TEST_P(LabelOutput, EveryAnnotationDecodesToItsAreaAndBox) {
  const std::string format = GetParam();
  const auto sim = Drive();
  ASSERT_FALSE(sim.drive.empty());
  const fs::path map = Map();
  const fs::path out = test::ScratchDir() / "labels";
  const auto r = test::RunCli({"label", "--input", sim.drive.string(), "--landmarks",
                               (sim.ground_truth / "landmarks.json").string(), "--map", map.string(),
                               "--output", out.string(), "--mask-format", format, "--no-overlays",
                               "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  int checked = 0;
  for (const char* camera : {"image_02", "image_03"}) {
    SCOPED_TRACE(camera);
    const auto coco = nlohmann::json::parse(std::ifstream(out / "coco" / (std::string(camera) + ".json")));
    for (const char* key : {"info", "licenses", "images", "annotations", "categories"}) {
      ASSERT_TRUE(coco.contains(key)) << key;
    }
    const fs::path root = coco["info"]["image_root"].get<std::string>();
    std::set<int> categories;
    for (std::size_t i = 0; i < coco["categories"].size(); ++i) {
      EXPECT_EQ(coco["categories"][i]["id"].get<int>(), static_cast<int>(i) + 1);  // 1-based, dense
      categories.insert(coco["categories"][i]["id"].get<int>());
    }
    std::map<std::int64_t, std::pair<int, int>> size_of_image;
    for (const auto& im : coco["images"]) {
      const auto id = im["id"].get<std::int64_t>();
      EXPECT_GE(id, 1);
      EXPECT_TRUE(size_of_image.emplace(id, std::pair{im["width"].get<int>(), im["height"].get<int>()}).second)
          << "duplicate image id " << id;
      EXPECT_TRUE(fs::exists(root / im["file_name"].get<std::string>())) << im["file_name"];
      EXPECT_EQ(im["camera"], camera);
    }
    EXPECT_EQ(size_of_image.size(), 3u);
    std::set<std::int64_t> annotation_ids;
    for (const auto& a : coco["annotations"]) {
      const auto id = a["id"].get<std::int64_t>();
      SCOPED_TRACE("annotation " + std::to_string(id));
      EXPECT_GE(id, 1);
      EXPECT_TRUE(annotation_ids.insert(id).second) << "duplicate annotation id";
      ASSERT_TRUE(size_of_image.count(a["image_id"].get<std::int64_t>()));
      EXPECT_TRUE(categories.count(a["category_id"].get<int>()));
      EXPECT_EQ(a["iscrowd"].get<int>(), 0);
      const auto [w, h] = size_of_image[a["image_id"].get<std::int64_t>()];
      BinaryMask mask;
      const auto& seg = a["segmentation"];
      if (format == "rle") {
        ASSERT_TRUE(seg.is_object());
        ASSERT_EQ(seg["size"], nlohmann::json::array({h, w}));
        const auto decoded = test::PycocoDecodeRle(seg["counts"].get<std::string>(), h, w);
        ASSERT_TRUE(decoded.has_value()) << "malformed RLE";
        mask = *decoded;
      } else {
        ASSERT_TRUE(seg.is_array());
        ASSERT_FALSE(seg.empty());
        std::vector<std::vector<double>> polygons;
        for (const auto& p : seg) {
          ASSERT_GE(p.size(), 6u);  // pycocotools needs >= 3 points
          ASSERT_EQ(p.size() % 2, 0u);
          polygons.push_back(p.get<std::vector<double>>());
        }
        mask = test::PycocoRasterizeAll(polygons, h, w);
      }
      std::int64_t area = 0;
      const auto box = BoxAndArea(mask, area);
      EXPECT_GT(area, 0);
      EXPECT_EQ(a["area"].get<std::int64_t>(), area);
      EXPECT_EQ(a["bbox"].get<std::vector<std::int64_t>>(), box);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);  // the drive has landmarks in view: an empty output would pass vacuously
}

INSTANTIATE_TEST_SUITE_P(Formats, LabelOutput, ::testing::Values("rle", "polygon"));

}  // namespace
}  // namespace landmarker
