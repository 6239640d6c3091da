// Fuzzes the timestamp parsers (date-time with nanoseconds, seconds, integer nanoseconds) and
// the timestamps.txt reader.
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/timestamps.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using landmarker::TimestampFormat;
  const std::string text = landmarker::fuzz::Text(data, size);
  for (auto format : {TimestampFormat::kAuto, TimestampFormat::kDateTime,
                      TimestampFormat::kSeconds, TimestampFormat::kNanoseconds}) {
    if (const auto ns = landmarker::ParseTimestamp(text, format)) {
      (void)landmarker::FormatTimestamp(*ns);
    }
  }
  const auto path = landmarker::fuzz::WriteInput(data, size, "timestamps.txt");
  try {
    landmarker::ReadTimestampFile(path);
  } catch (const landmarker::Error&) {
  }
  return 0;
}
