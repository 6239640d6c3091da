#include "yaml_apply.h"

#include "landmarker/core/edit_distance.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <vector>

namespace landmarker {
namespace {

// Lists every dotted key, for suggestions that may point into another section.
class PathCollector : public FieldVisitor {
 public:
  explicit PathCollector(std::vector<std::string>& paths, std::string prefix = "")
      : paths_(paths), prefix_(std::move(prefix)) {}
  void Field(std::string_view k, bool&, std::string_view) override { Add(k); }
  void Field(std::string_view k, int&, std::string_view, Bounds) override { Add(k); }
  void Field(std::string_view k, std::int64_t&, std::string_view, Bounds) override { Add(k); }
  void Field(std::string_view k, double&, std::string_view, Bounds) override { Add(k); }
  void Field(std::string_view k, std::string&, std::string_view,
             const std::vector<std::string>&) override {
    Add(k);
  }
  void Field(std::string_view k, std::vector<double>&, std::string_view, std::size_t,
             Bounds) override {
    Add(k);
  }
  void Field(std::string_view k, std::vector<std::string>&, std::string_view) override { Add(k); }
  void Section(std::string_view k, std::string_view,
               const std::function<void(FieldVisitor&)>& body) override {
    Add(k);
    PathCollector child(paths_, fmt::format("{}{}.", prefix_, k));
    body(child);
  }

 private:
  void Add(std::string_view k) { paths_.push_back(fmt::format("{}{}", prefix_, k)); }
  std::vector<std::string>& paths_;
  std::string prefix_;
};

std::string FormatBounds(Bounds b) {
  auto num = [](double x) {
    if (std::isinf(x)) return std::string(x < 0 ? "-inf" : "inf");
    return fmt::format("{}", x);
  };
  return fmt::format("[{}, {}]", num(b.lo), num(b.hi));
}

std::string Suggest(const std::string& wrong, const std::vector<std::string>& all_paths) {
  const std::string leaf =
      wrong.substr(wrong.rfind('.') == std::string::npos ? 0 : wrong.rfind('.') + 1);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& path : all_paths) {
    std::size_t d = EditDistance(wrong, path);
    const std::string path_leaf =
        path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
    if (path_leaf == leaf) d = std::min<std::size_t>(d, 1);  // same key in another section
    if (d < best_distance) {
      best_distance = d;
      best = path;
    }
  }
  // Only suggest when the guess is plausibly a typo of the same thing.
  if (best.empty() || best_distance > std::max<std::size_t>(3, wrong.size() / 3)) return "";
  return fmt::format(" (did you mean '{}'?)", best);
}

class YamlApplier : public FieldVisitor {
 public:
  YamlApplier(const YAML::Node& node, std::string prefix, const std::string& source,
              const std::vector<std::string>& all_paths)
      : node_(node), prefix_(std::move(prefix)), source_(source), all_paths_(all_paths) {}

  void Field(std::string_view key, bool& value, std::string_view) override {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    bool parsed = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, parsed))
      Fail(key, n, "must be true or false");
    value = parsed;
  }
  void Field(std::string_view key, int& value, std::string_view, Bounds b) override {
    std::int64_t v = value;
    ApplyInteger(key, v, b);
    value = static_cast<int>(v);
  }
  void Field(std::string_view key, std::int64_t& value, std::string_view, Bounds b) override {
    ApplyInteger(key, value, b);
  }
  void Field(std::string_view key, double& value, std::string_view, Bounds b) override {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    value = ParseNumber(key, n, b);
  }
  void Field(std::string_view key, std::string& value, std::string_view,
             const std::vector<std::string>& choices) override {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    if (!n.IsScalar()) Fail(key, n, "must be a string");
    const std::string s = n.Scalar();
    if (!choices.empty() && std::find(choices.begin(), choices.end(), s) == choices.end()) {
      Fail(key, n, fmt::format("must be one of {}", fmt::join(choices, ", ")));
    }
    value = s;
  }
  void Field(std::string_view key, std::vector<double>& value, std::string_view, std::size_t size,
             Bounds b) override {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    if (!n.IsSequence())
      Fail(key, n,
           size ? fmt::format("must be a list of {} numbers", size) : "must be a list of numbers");
    if (size > 0 && n.size() != size)
      Fail(key, n, fmt::format("must have exactly {} values", size));
    std::vector<double> parsed;
    for (const auto& item : n) parsed.push_back(ParseNumber(key, item, b));
    value = std::move(parsed);
  }
  void Field(std::string_view key, std::vector<std::string>& value, std::string_view) override {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    std::vector<std::string> parsed;
    if (n.IsScalar()) {
      parsed.push_back(n.Scalar());
    } else if (n.IsSequence()) {
      for (const auto& item : n) {
        if (!item.IsScalar()) Fail(key, n, "must be a list of strings");
        parsed.push_back(item.Scalar());
      }
    } else if (!n.IsNull()) {
      Fail(key, n, "must be a list of strings");
    }
    value = std::move(parsed);
  }
  void Section(std::string_view key, std::string_view,
               const std::function<void(FieldVisitor&)>& body) override {
    const auto taken = Take(key);
    if (!taken || taken->IsNull()) return;
    const YAML::Node& n = *taken;
    if (!n.IsMap()) Fail(key, n, "must be a section (a map of keys)");
    YamlApplier child(n, fmt::format("{}{}.", prefix_, key), source_, all_paths_);
    body(child);
    child.RejectUnknown();
  }

  void RejectUnknown() const {
    if (!node_.IsMap()) return;
    for (const auto& item : node_) {
      // A YAML key may be a map or a list ("? {a: 1}: 2"); ours are plain names.
      if (!item.first.IsScalar()) {
        throw ConfigError(fmt::format(
            "{}: a key {}is not a plain name (got {})", source_,
            prefix_.empty() ? "" : fmt::format("in '{}' ", prefix_.substr(0, prefix_.size() - 1)),
            item.first.IsSequence() ? "a list"
            : item.first.IsMap()    ? "a map"
                                    : "nothing"));
      }
      const std::string key = item.first.Scalar();
      if (known_.count(key)) continue;
      const std::string full = prefix_ + key;
      throw ConfigError(
          fmt::format("{}: unknown key '{}'{}", source_, full, Suggest(full, all_paths_)));
    }
  }

 private:
  // Returns nothing when the key is absent (a default YAML::Node would be a defined null).
  std::optional<YAML::Node> Take(std::string_view key) {
    known_.insert(std::string(key));
    if (!node_.IsMap()) return std::nullopt;
    // Const lookup: yaml-cpp's non-const operator[] inserts the key as a side effect.
    const YAML::Node& node = node_;
    const YAML::Node n = node[std::string(key)];
    if (!n.IsDefined()) return std::nullopt;
    return n;
  }

  [[noreturn]] void Fail(std::string_view key, const YAML::Node& n, const std::string& what) const {
    std::string got = n.IsScalar() ? n.Scalar()
                                   : (n.IsSequence() ? "a list"
                                      : n.IsMap()    ? "a map"
                                                     : "nothing");
    throw ConfigError(fmt::format("{}: '{}{}' {}, got '{}'", source_, prefix_, key, what, got));
  }

  double ParseNumber(std::string_view key, const YAML::Node& n, Bounds b) const {
    double x = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, x) || std::isnan(x)) {
      Fail(key, n, fmt::format("must be a number in {}", FormatBounds(b)));
    }
    if (x < b.lo || x > b.hi) Fail(key, n, fmt::format("is out of range {}", FormatBounds(b)));
    return x;
  }

  void ApplyInteger(std::string_view key, std::int64_t& value, Bounds b) {
    const auto taken = Take(key);
    if (!taken) return;
    const YAML::Node& n = *taken;
    const double x = ParseNumber(key, n, b);
    std::int64_t i = 0;
    if (x != std::floor(x) || !YAML::convert<std::int64_t>::decode(n, i)) {
      Fail(key, n, fmt::format("must be an integer in {}", FormatBounds(b)));
    }
    value = i;
  }

  YAML::Node node_;
  std::string prefix_;
  const std::string& source_;
  const std::vector<std::string>& all_paths_;
  std::set<std::string> known_;
};

}  // namespace

void ApplyYamlTree(const YAML::Node& root, const std::string& source,
                   const std::function<void(FieldVisitor&)>& visit) {
  if (!root.IsDefined() || root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap())
    throw ConfigError(fmt::format("{}: the top level must be a map of sections", source));
  std::vector<std::string> all_paths;
  PathCollector collector(all_paths);
  visit(collector);
  YamlApplier applier(root, "", source, all_paths);
  try {
    visit(applier);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: {}", source, e.what()));
  }
  applier.RejectUnknown();
}

}  // namespace landmarker
