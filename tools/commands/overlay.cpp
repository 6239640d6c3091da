// landmarker overlay: overlay images of any COCO file, to check a dataset by eye.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/export/coco_overlay.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace landmarker::cli {
namespace {

int RunOverlay(Invocation& invocation) {
  const std::filesystem::path coco_path = invocation.Require("--coco");
  const std::filesystem::path output = invocation.Require("--output");
  CocoOverlayOptions options;
  if (auto root = invocation.Get("--image-root")) options.image_root = *root;
  if (auto filter = invocation.Get("--filter")) options.filter = *filter;
  options.max_images = static_cast<int>(invocation.GetInt("--max-images", 0));
  if (options.max_images < 0) throw UsageError("--max-images must be >= 0");
  const CocoDataset coco = ReadCoco(coco_path);
  // A relative image root is relative to the COCO file (as the simulator writes it).
  if (options.image_root.empty() && std::filesystem::path(coco.image_root).is_relative()) {
    options.image_root = coco_path.parent_path() / coco.image_root;
  }
  const CocoOverlayResult result = WriteCocoOverlays(coco, output, options);
  LogInfo("{}: {} overlays -> {}{}", coco_path.string(), result.written, output.string(),
          result.missing_images.empty() ? "" : fmt::format(" ({} images unreadable)", result.missing_images.size()));
  nlohmann::ordered_json out = {{"output", output.string()},
                                {"written", result.written},
                                {"unreadable_images", result.missing_images}};
  std::fputs((out.dump() + "\n").c_str(), stdout);
  return result.missing_images.empty() ? 0 : 1;
}

const bool kRegistered = Register({
    .name = "overlay",
    .summary = "overlay images of any COCO file (masks, boxes, classes) to check it by eye",
    .description =
        "Decodes every annotation (polygons or RLE) of FILE and draws it on its image: translucent\n"
        "class-coloured masks, boxes, class and landmark id, and a legend. Writes\n"
        "DIR/<file_name with / as _>.png. Works on landmarker's own COCO files, the simulator's\n"
        "ground truth (ground_truth/coco_image_02.json) and merged datasets. Exit code 1 when an\n"
        "image could not be read (the others are still written).",
    .options = {{"--coco", "FILE", "COCO instance-segmentation file (required)"},
                {"--output", "DIR", "folder for the PNGs (required)"},
                {"--image-root", "DIR", "folder file_name is relative to (default: info.image_root; relative to FILE)"},
                {"--filter", "TEXT", "only images whose file_name contains TEXT"},
                {"--max-images", "N", "at most N images (default: all)"}},
    .run = RunOverlay,
});

}  // namespace
}  // namespace landmarker::cli
