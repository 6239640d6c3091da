// ForestModel storage: one cv::FileStorage YAML file with our metadata beside the RTrees node.
#include "forest_impl.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include <cstdlib>
#include <unistd.h>

namespace landmarker {
namespace fs = std::filesystem;

ForestModel::ForestModel() : impl_(std::make_unique<Impl>()) {}
ForestModel::~ForestModel() = default;
ForestModel::ForestModel(ForestModel&&) noexcept = default;
ForestModel& ForestModel::operator=(ForestModel&&) noexcept = default;

const std::vector<std::string>& ForestModel::class_names() const { return impl_->class_names; }
const std::string& ForestModel::feature_layout() const { return impl_->feature_layout; }
const FeatureOptions& ForestModel::feature_options() const { return impl_->feature_options; }
const ForestOptions& ForestModel::forest_options() const { return impl_->forest_options; }
const TrainingInfo& ForestModel::training_info() const { return impl_->training; }
TrainingInfo& ForestModel::training_info() { return impl_->training; }
bool ForestModel::trained() const { return impl_->forest && impl_->forest->isTrained(); }

namespace {

template <class T>
void WriteSeq(cv::FileStorage& fs, const std::string& key, const std::vector<T>& values) {
  fs << key << "[";
  for (const T& v : values) fs << v;
  fs << "]";
}

// FileStorage refuses to write a string longer than 4096 characters (after escaping), and the
// effective config is longer than that: long strings are stored as a list of pieces.
constexpr std::size_t kStringPiece = 1000;

void WriteLongString(cv::FileStorage& fs, const std::string& key, const std::string& value) {
  fs << key << "[";
  for (std::size_t at = 0; at < value.size(); at += kStringPiece) fs << value.substr(at, kStringPiece);
  fs << "]";
}

// A list of pieces, or one string (models written before the pieces).
std::string ReadLongString(const cv::FileNode& node) {
  if (!node.isSeq()) return node.empty() ? std::string() : static_cast<std::string>(node);
  std::string out;
  for (auto it = node.begin(); it != node.end(); ++it) out += static_cast<std::string>(*it);
  return out;
}

std::vector<std::string> ReadStrings(const cv::FileNode& node) {
  std::vector<std::string> out;
  for (auto it = node.begin(); it != node.end(); ++it) out.push_back(static_cast<std::string>(*it));
  return out;
}

template <class T>
std::vector<T> ReadNumbers(const cv::FileNode& node) {
  std::vector<T> out;
  for (auto it = node.begin(); it != node.end(); ++it) out.push_back(static_cast<T>(static_cast<double>(*it)));
  return out;
}

void Write(cv::FileStorage& fs, const ForestModel::Impl& m) {
  fs << "format" << kForestModelFormat;
  fs << "format_version" << kForestModelFormatVersion;
  fs << "feature_layout" << m.feature_layout;
  WriteSeq(fs, "class_names", m.class_names);
  fs << "feature_options" << "{";
  fs << "esf_samples" << m.feature_options.esf_samples;
  // FileStorage has no 64-bit integers: seeds are stored as decimal strings.
  fs << "esf_seed" << std::to_string(m.feature_options.esf_seed);
  fs << "profile_width" << m.feature_options.profile_width;
  fs << "}";
  const ForestOptions& o = m.forest_options;
  fs << "forest_options" << "{";
  fs << "trees" << o.trees << "max_depth" << o.max_depth << "min_sample_count" << o.min_sample_count
     << "active_vars" << o.active_vars << "balance_classes" << static_cast<int>(o.balance_classes)
     << "seed" << std::to_string(o.seed);
  fs << "}";
  const TrainingInfo& t = m.training;
  fs << "training" << "{";
  fs << "created_by" << t.created_by;
  WriteSeq(fs, "samples_per_class", t.samples_per_class);
  WriteSeq(fs, "sources", t.sources);
  fs << "cv_folds" << t.cv_folds << "cv_accuracy" << t.cv_accuracy;
  WriteSeq(fs, "cv_f1", t.cv_f1);
  WriteLongString(fs, "config", t.config_yaml);
  fs << "}";
  fs << "forest" << "{";
  m.forest->write(fs);
  fs << "}";
}

std::int64_t ParseInt64(const cv::FileNode& node, std::int64_t fallback) {
  if (node.empty()) return fallback;
  if (node.isString()) return std::stoll(static_cast<std::string>(node));
  return static_cast<std::int64_t>(static_cast<double>(node));
}

}  // namespace

void SaveForestModel(const ForestModel& model, const fs::path& path) {
  if (!model.trained()) throw IoError(path.string(), "cannot save an untrained model");
  AtomicFile file(path);
  try {
    // FORMAT_YAML: the temporary's name does not end in .yml; a ".gz" suffix still compresses.
    // OpenCV compresses at zlib level 3 unless a digit follows ".gz" (it opens the name without
    // it): level 9 makes the shipped 200-tree model a fifth smaller.
    std::string name = file.temp_path().string();
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0) name += '9';
    cv::FileStorage fs(name, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw IoError(path.string(), "cannot write the model file");
    Write(fs, model.impl());
    fs.release();
  } catch (const cv::Exception& e) {
    throw IoError(path.string(), fmt::format("writing the model failed: {}", e.msg));
  }
  file.Commit();
}

ForestModel LoadForestModel(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), "model file not found");
  ForestModel model;
  ForestModel::Impl& m = model.impl();
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) throw InputError(path.string(), "cannot read the model file");
    if (fs["format"].empty() || static_cast<std::string>(fs["format"]) != kForestModelFormat) {
      throw InputError(path.string(), "not a landmarker forest model (no 'format: landmarker-forest')");
    }
    const int version = static_cast<int>(fs["format_version"]);
    if (version != kForestModelFormatVersion) {
      throw InputError(path.string(), fmt::format("model format version {} is not supported (this "
                                                  "build reads version {})",
                                                  version, kForestModelFormatVersion));
    }
    m.feature_layout = static_cast<std::string>(fs["feature_layout"]);
    if (m.feature_layout != FeatureLayout()) {
      throw InputError(path.string(),
                       fmt::format("model was trained with feature layout '{}' but this build "
                                   "computes '{}'; retrain it with 'landmarker train'",
                                   m.feature_layout, FeatureLayout()));
    }
    m.class_names = ReadStrings(fs["class_names"]);
    if (m.class_names.size() < 2) throw InputError(path.string(), "model has fewer than 2 class names");
    const cv::FileNode fo = fs["feature_options"];
    m.feature_options.esf_samples = fo["esf_samples"].empty() ? m.feature_options.esf_samples
                                                               : static_cast<int>(fo["esf_samples"]);
    m.feature_options.esf_seed = ParseInt64(fo["esf_seed"], m.feature_options.esf_seed);
    // Models from before the setting measured the profile by RMS.
    if (!fo["profile_width"].empty()) {
      m.feature_options.profile_width = static_cast<std::string>(fo["profile_width"]);
      if (m.feature_options.profile_width != "rms" && m.feature_options.profile_width != "median") {
        throw InputError(path.string(), fmt::format("feature_options.profile_width '{}' is neither "
                                                    "rms nor median",
                                                    m.feature_options.profile_width));
      }
    }
    const cv::FileNode oo = fs["forest_options"];
    if (!oo.empty()) {
      m.forest_options.trees = static_cast<int>(oo["trees"]);
      m.forest_options.max_depth = static_cast<int>(oo["max_depth"]);
      m.forest_options.min_sample_count = static_cast<int>(oo["min_sample_count"]);
      m.forest_options.active_vars = static_cast<int>(oo["active_vars"]);
      m.forest_options.balance_classes = static_cast<int>(oo["balance_classes"]) != 0;
      m.forest_options.seed = ParseInt64(oo["seed"], m.forest_options.seed);
    }
    const cv::FileNode to = fs["training"];
    if (!to.empty()) {
      m.training.created_by = static_cast<std::string>(to["created_by"]);
      m.training.samples_per_class = ReadNumbers<int>(to["samples_per_class"]);
      m.training.sources = ReadStrings(to["sources"]);
      m.training.cv_folds = static_cast<int>(to["cv_folds"]);
      m.training.cv_accuracy = static_cast<double>(to["cv_accuracy"]);
      m.training.cv_f1 = ReadNumbers<double>(to["cv_f1"]);
      m.training.config_yaml = ReadLongString(to["config"]);
    }
    const cv::FileNode forest = fs["forest"];
    if (forest.empty()) throw InputError(path.string(), "model has no 'forest' node");
    m.forest = cv::ml::RTrees::create();
    m.forest->read(forest);
    if (!m.forest->isTrained() || !m.forest->isClassifier()) {
      throw InputError(path.string(), "the 'forest' node is not a trained RTrees classifier");
    }
    if (m.forest->getVarCount() != static_cast<int>(FeatureCount())) {
      throw InputError(path.string(), fmt::format("forest expects {} features, the layout has {}",
                                                  m.forest->getVarCount(), FeatureCount()));
    }
  } catch (const cv::Exception& e) {
    throw InputError(path.string(), fmt::format("not a readable model file: {}", e.msg));
  } catch (const std::invalid_argument&) {
    throw InputError(path.string(), "not a readable model file: bad number");
  } catch (const std::out_of_range&) {
    throw InputError(path.string(), "not a readable model file: number out of range");
  }
  return model;
}

fs::path DefaultForestModelPath() {
  if (const char* env = std::getenv("LANDMARKER_MODEL"); env && *env) return env;
  std::vector<fs::path> folders = {fs::path(LANDMARKER_SOURCE_DIR) / "config" / "models"};
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const fs::path dir = fs::path(exe).parent_path();
    folders.push_back(dir / ".." / "share" / "landmarker" / "models");
    folders.push_back(dir / ".." / "config" / "models");
  }
  std::error_code ec;
  for (const fs::path& folder : folders) {
    for (const char* name : {"default.yml.gz", "default.yml"}) {
      if (fs::is_regular_file(folder / name, ec)) return folder / name;
    }
  }
  return folders.front() / "default.yml.gz";
}

}  // namespace landmarker
