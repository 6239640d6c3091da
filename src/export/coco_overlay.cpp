#include "landmarker/export/coco_overlay.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/export/overlay.h"

#include <algorithm>
#include <map>

namespace landmarker {

namespace {

// The box.w x box.h crop of a full-image mask that DrawOverlay expects.
BinaryMask Crop(const BinaryMask& full, const PixelBox& box) {
  BinaryMask crop(box.w, box.h);
  for (int y = 0; y < box.h; ++y) {
    for (int x = 0; x < box.w; ++x) crop.set(x, y, full.at(box.x + x, box.y + y));
  }
  return crop;
}

}  // namespace

CocoOverlayResult WriteCocoOverlays(const CocoDataset& coco, const std::filesystem::path& output,
                                    const CocoOverlayOptions& options) {
  const std::filesystem::path root =
      options.image_root.empty() ? std::filesystem::path(coco.image_root) : options.image_root;
  std::vector<std::string> class_names;
  std::map<int, int> class_of_category;  // category id -> 0-based class index
  for (const auto& c : coco.categories) {
    class_of_category[c.id] = static_cast<int>(class_names.size());
    class_names.push_back(c.name);
  }
  std::map<std::int64_t, std::vector<const CocoAnnotation*>> by_image;
  for (const auto& a : coco.annotations) by_image[a.image_id].push_back(&a);

  CocoOverlayResult result;
  for (const auto& image : coco.images) {
    if (options.max_images > 0 && result.written >= options.max_images) break;
    if (!options.filter.empty() && image.file_name.find(options.filter) == std::string::npos) continue;
    ThrowIfCancelled();
    RgbImage rgb;
    if (!std::filesystem::is_regular_file(root / image.file_name)) {
      LogWarn("{}: no such image", (root / image.file_name).string());
      result.missing_images.push_back(image.file_name);
      continue;
    }
    try {
      rgb = ReadRgbImage(root / image.file_name);
    } catch (const Error& e) {
      LogWarn("{}", e.what());
      result.missing_images.push_back(image.file_name);
      continue;
    }
    if (rgb.width != image.width || rgb.height != image.height) {
      LogWarn("{}: image is {}x{}, the COCO file says {}x{}: skipped", (root / image.file_name).string(),
              rgb.width, rgb.height, image.width, image.height);
      result.missing_images.push_back(image.file_name);
      continue;
    }
    std::vector<BinaryMask> masks;
    std::vector<OverlayInstance> instances;
    const auto& annotations = by_image[image.id];
    masks.reserve(annotations.size());
    for (const CocoAnnotation* a : annotations) {
      const BinaryMask full = AnnotationMask(*a, image.width, image.height);
      const PixelBox box = full.Box();
      if (box.empty()) continue;
      masks.push_back(Crop(full, box));
      OverlayInstance instance;
      instance.box = box;
      instance.class_index = class_of_category.count(a->category_id) ? class_of_category[a->category_id] : 0;
      instance.landmark_id = a->landmark_id;
      instance.distance_m = a->distance_m;
      instance.truncated = a->truncated;
      instances.push_back(instance);
    }
    for (std::size_t i = 0; i < instances.size(); ++i) instances[i].mask = &masks[i];
    OverlayStyle style;
    style.title = image.camera.empty() ? image.file_name
                                       : image.camera + " frame " + std::to_string(image.frame);
    DrawOverlay(rgb, instances, class_names, {}, style);
    std::string name = image.file_name;
    std::replace(name.begin(), name.end(), '/', '_');
    const auto dot = name.rfind('.');
    if (dot != std::string::npos) name.resize(dot);
    WritePng(output / (name + ".png"), rgb);
    ++result.written;
  }
  return result;
}

}  // namespace landmarker
