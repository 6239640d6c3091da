// Fuzzes COCO JSON parsing (ours or anyone's) and mask decoding of every annotation whose image
// is small enough to decode quickly.
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/export/coco.h"

#include <map>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto coco = landmarker::ParseCoco(landmarker::fuzz::Text(data, size), "in.json");
    std::map<std::int64_t, std::pair<int, int>> sizes;
    for (const auto& image : coco.images) sizes[image.id] = {image.width, image.height};
    for (const auto& annotation : coco.annotations) {
      const auto it = sizes.find(annotation.image_id);
      if (it == sizes.end()) continue;
      const auto [w, h] = it->second;
      if (w <= 0 || h <= 0 || static_cast<long long>(w) * h > 1 << 20) continue;
      (void)landmarker::AnnotationMask(annotation, w, h);
    }
    (void)landmarker::CocoToJson(coco);
  } catch (const landmarker::Error&) {
  }
  return 0;
}
