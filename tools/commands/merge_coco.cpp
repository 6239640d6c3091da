// landmarker merge-coco: one COCO dataset from the per-camera / per-drive files of many runs.
#include "cli.h"

#include "landmarker/core/log.h"
#include "landmarker/export/merge.h"

namespace landmarker::cli {
namespace {

int RunMergeCoco(Invocation& invocation) {
  const std::filesystem::path output = invocation.Require("--output");
  std::vector<CocoSource> sources;
  for (const auto& input : invocation.positional()) sources.push_back({input, ReadCoco(input)});
  const MergeResult merged = MergeCoco(sources, output);
  WriteCoco(output, merged.dataset);
  LogInfo("merged {} files: {} images, {} annotations, {} categories -> {} (image root {})",
          sources.size(), merged.dataset.images.size(), merged.dataset.annotations.size(),
          merged.dataset.categories.size(), output.string(), merged.common_root.string());
  return 0;
}

const bool kRegistered = Register({
    .name = "merge-coco",
    .summary = "merge COCO files of many runs into one dataset with unique ids",
    .description =
        "Image and annotation ids are renumbered from 1, categories are merged by name, and\n"
        "file_name becomes relative to the common folder of all images (info.image_root, relative\n"
        "to the output file). Inputs that contain the same image are refused.",
    .options = {{"--output", "FILE", "the merged COCO file to write (required)"}},
    .positional = "COCO.json...",
    .min_positional = 1,
    .max_positional = 100000,
    .run = RunMergeCoco,
});

}  // namespace
}  // namespace landmarker::cli
