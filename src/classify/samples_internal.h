#pragma once
// Loaders behind LoadSamples, one per spec kind.

#include "landmarker/classify/training_samples.h"

#include <filesystem>
#include <vector>

namespace landmarker {

std::vector<LabelledObject> LoadDalesSamples(const std::filesystem::path& dir);
std::vector<LabelledObject> LoadObjectFolderSamples(const std::filesystem::path& dir);
std::vector<LabelledObject> LoadScanSamples(const std::filesystem::path& dir,
                                            const SampleOptions& options,
                                            const ScanClusterSource& scan_source,
                                            bool label_instances);
std::vector<LabelledObject> LoadClusterCsvSamples(const std::filesystem::path& csv);
std::vector<LabelledObject> LoadMapSamples(const std::filesystem::path& map_file,
                                           const SampleOptions& options,
                                           const ScanClusterSource& source);

/// Regular files directly in `dir` whose extension a cloud reader handles, sorted by name.
std::vector<std::filesystem::path> CloudFilesIn(const std::filesystem::path& dir);

/// The same cell key for the same place: "prefix:ix:iy" of the xy position in `cell` metres.
std::string CellGroup(const std::string& prefix, double x, double y, double cell);

}  // namespace landmarker
