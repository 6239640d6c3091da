#include "landmarker/export/merge.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <map>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

fs::path CommonFolder(const std::vector<fs::path>& files) {
  if (files.empty()) return {};
  fs::path common = files.front().parent_path();
  for (const auto& f : files) {
    const fs::path folder = f.parent_path();
    fs::path prefix;
    auto a = common.begin(), b = folder.begin();
    for (; a != common.end() && b != folder.end() && *a == *b; ++a, ++b) prefix /= *a;
    common = prefix;
  }
  return common;
}

}  // namespace

fs::path ResolveImagePath(const fs::path& coco_path, const CocoDataset& dataset, const CocoImage& image) {
  fs::path root = dataset.image_root.empty() ? fs::path() : fs::path(dataset.image_root);
  if (root.is_relative()) root = fs::absolute(coco_path).parent_path() / root;
  return (root / image.file_name).lexically_normal();
}

MergeResult MergeCoco(const std::vector<CocoSource>& sources, const fs::path& output_path) {
  MergeResult result;
  CocoDataset& out = result.dataset;
  out.description = "landmarker merged dataset";

  // Categories by name, in order of first appearance.
  std::map<std::string, int> category_by_name;
  std::vector<std::map<int, int>> category_map(sources.size());
  for (std::size_t s = 0; s < sources.size(); ++s) {
    for (const auto& c : sources[s].dataset.categories) {
      auto [it, added] = category_by_name.emplace(c.name, static_cast<int>(out.categories.size()) + 1);
      if (added) out.categories.push_back({it->second, c.name, c.supercategory});
      category_map[s][c.id] = it->second;
    }
  }

  // Images: absolute paths first, to find the common root and duplicates.
  std::vector<std::vector<fs::path>> absolute(sources.size());
  std::vector<fs::path> all;
  std::map<fs::path, std::size_t> owner;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    for (const auto& im : sources[s].dataset.images) {
      const fs::path p = ResolveImagePath(sources[s].path, sources[s].dataset, im);
      const auto [it, added] = owner.emplace(p, s);
      if (!added) {
        throw InputError(sources[s].path.string(),
                         fmt::format("image {} is also in {}; merge each run once", p.string(),
                                     sources[it->second].path.string()));
      }
      absolute[s].push_back(p);
      all.push_back(p);
    }
  }
  result.common_root = CommonFolder(all);
  const fs::path output_folder = fs::absolute(output_path).parent_path();
  out.image_root = result.common_root.empty() ? "" : result.common_root.lexically_relative(output_folder).string();
  if (out.image_root.empty() && !result.common_root.empty()) out.image_root = ".";

  std::int64_t next_image = 1, next_annotation = 1;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const CocoDataset& d = sources[s].dataset;
    std::map<std::int64_t, std::int64_t> image_map;
    for (std::size_t i = 0; i < d.images.size(); ++i) {
      CocoImage im = d.images[i];
      image_map[im.id] = next_image;
      im.id = next_image++;
      im.file_name = absolute[s][i].lexically_relative(result.common_root).string();
      out.images.push_back(std::move(im));
    }
    for (const auto& a : d.annotations) {
      CocoAnnotation copy = a;
      copy.id = next_annotation++;
      copy.image_id = image_map.at(a.image_id);
      copy.category_id = category_map[s].at(a.category_id);
      out.annotations.push_back(std::move(copy));
    }
  }
  return result;
}

}  // namespace landmarker
