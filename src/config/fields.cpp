#include "landmarker/config/fields.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace detail {
namespace {

// Collects range and choice violations with dotted keys.
class CheckVisitor : public FieldVisitor {
 public:
  explicit CheckVisitor(std::vector<std::string>& problems, std::string prefix = "")
      : problems_(problems), prefix_(std::move(prefix)) {}

  void Field(std::string_view, bool&, std::string_view) override {}
  void Field(std::string_view key, int& value, std::string_view, Bounds b) override {
    CheckNumber(key, value, b);
  }
  void Field(std::string_view key, std::int64_t& value, std::string_view, Bounds b) override {
    CheckNumber(key, static_cast<double>(value), b);
  }
  void Field(std::string_view key, double& value, std::string_view, Bounds b) override {
    CheckNumber(key, value, b);
  }
  void Field(std::string_view key, std::string& value, std::string_view,
             const std::vector<std::string>& choices) override {
    if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end()) {
      problems_.push_back(fmt::format("{}{}: must be one of {}, got '{}'", prefix_, key,
                                      fmt::join(choices, ", "), value));
    }
  }
  void Field(std::string_view key, std::vector<double>& value, std::string_view, std::size_t size,
             Bounds b) override {
    if (size > 0 && value.size() != size) {
      problems_.push_back(fmt::format("{}{}: must have {} values, has {}", prefix_, key, size, value.size()));
    }
    for (double x : value) CheckNumber(key, x, b);
  }
  void Field(std::string_view, std::vector<std::string>&, std::string_view) override {}
  void Section(std::string_view key, std::string_view,
               const std::function<void(FieldVisitor&)>& body) override {
    CheckVisitor child(problems_, fmt::format("{}{}.", prefix_, key));
    body(child);
  }

 private:
  void CheckNumber(std::string_view key, double value, Bounds b) {
    if (std::isnan(value) || value < b.lo || value > b.hi) {
      problems_.push_back(fmt::format("{}{}: {} is out of range [{}, {}]", prefix_, key, value, b.lo, b.hi));
    }
  }

  std::vector<std::string>& problems_;
  std::string prefix_;
};

}  // namespace

std::vector<std::string> CheckFieldsImpl(const std::function<void(FieldVisitor&)>& visit) {
  std::vector<std::string> problems;
  CheckVisitor visitor(problems);
  visit(visitor);
  return problems;
}

}  // namespace detail
}  // namespace landmarker
