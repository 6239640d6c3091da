// Single-object cloud folders: DALES naming (class by file index) and class-per-subfolder.
#include "samples_internal.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace landmarker {
namespace fs = std::filesystem;

namespace {

LabelledObject ReadObject(const fs::path& file, const std::string& class_name) {
  LabelledObject o;
  o.cloud = ReadCloud(file);
  o.class_name = class_name;
  o.group = file.string();
  o.source = file.string();
  return o;
}

bool AllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

std::vector<LabelledObject> LoadDalesSamples(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "dales: expected a folder of NNN.xyz files");
  std::vector<LabelledObject> objects;
  int skipped = 0;
  for (const fs::path& file : CloudFilesIn(dir)) {
    const std::string stem = file.stem().string();
    const std::string class_name = AllDigits(stem) ? DalesClass(std::stoi(stem)) : "";
    if (class_name.empty()) {
      ++skipped;
      continue;
    }
    objects.push_back(ReadObject(file, class_name));
  }
  if (skipped > 0) LogWarn("{}: {} files without a DALES index 000-499 skipped", dir.string(), skipped);
  LogInfo("{}: {} DALES objects", dir.string(), objects.size());
  return objects;
}

std::vector<LabelledObject> LoadObjectFolderSamples(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "objects: expected a folder of class folders");
  std::vector<fs::path> class_dirs;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory()) class_dirs.push_back(entry.path());
  }
  std::sort(class_dirs.begin(), class_dirs.end());
  std::vector<LabelledObject> objects;
  for (const fs::path& class_dir : class_dirs) {
    std::string class_name = class_dir.filename().string();
    std::transform(class_name.begin(), class_name.end(), class_name.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    const std::vector<fs::path> files = CloudFilesIn(class_dir);
    for (const fs::path& file : files) objects.push_back(ReadObject(file, class_name));
    LogInfo("{}: {} objects of class '{}'", class_dir.string(), files.size(), class_name);
  }
  return objects;
}

}  // namespace landmarker
