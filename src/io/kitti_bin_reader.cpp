// KITTI velodyne .bin: headerless little-endian float32 records x y z reflectance. nuScenes
// names its LIDAR_TOP sweeps *.pcd.bin and stores five floats (x y z intensity ring); both
// sizes divide many files, so the caller picks 5 from the name, not from the size.
#include "io/columns.h"
#include "io/readers.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

namespace landmarker::io_detail {

CloudReadResult ReadKittiBin(const MappedFile& file, const std::string& path,
                             const CloudReadOptions& options, int floats_per_point) {
  const std::size_t record = 4 * static_cast<std::size_t>(floats_per_point);
  const bool nuscenes = floats_per_point == 5;
  if (file.size() % record != 0) {
    throw InputError(path,
                     fmt::format("size {} bytes is not a multiple of {} ({})", file.size(), record,
                                 nuscenes ? "nuScenes .pcd.bin: float32 x y z intensity ring"
                                          : "KITTI .bin: float32 x y z intensity"));
  }
  CloudReadResult result;
  result.format = CloudFormat::kKittiBin;
  result.encoding = nuscenes ? "float32 x5 (nuScenes .pcd.bin)" : "float32 x4";
  result.points_in_file = file.size() / record;
  result.width = result.points_in_file;
  const char* names[] = {"x", "y", "z", "intensity", "ring"};
  Records records;
  records.count = result.points_in_file;
  for (int k = 0; k < floats_per_point; ++k) {
    result.fields.push_back({names[k], 'F', 4, 1});
    AddFieldColumns(records.columns, names[k], Scalar::kF32, 1,
                    file.data() + 4 * static_cast<std::size_t>(k), record, /*big_endian=*/false);
  }
  AssembleCloud(records, options, path, result);
  return result;
}

}  // namespace landmarker::io_detail
