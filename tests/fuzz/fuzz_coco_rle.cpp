// Fuzzes the compressed COCO RLE string decoder: the first two bytes are the mask height and
// width (0-255), the rest is the counts string. A decoded RLE must re-encode to the same mask.
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/export/rle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int height = data[0];
  const int width = data[1];
  try {
    const auto rle =
        landmarker::RleFromString(landmarker::fuzz::Text(data + 2, size - 2), height, width);
    const auto mask = landmarker::DecodeRle(rle);
    const auto again = landmarker::DecodeRle(landmarker::EncodeRle(mask));
    if (again.pixels != mask.pixels) __builtin_trap();
    (void)landmarker::RleArea(rle);
    (void)landmarker::RleBox(rle);
    (void)landmarker::RleToString(rle);
  } catch (const landmarker::Error&) {
  }
  return 0;
}
