#pragma once
// How an options struct describes its fields to the configuration system. Each options struct
// has `void Visit(FieldVisitor& v)` listing every field once with its YAML key, a doc string
// (meaning and unit) and its allowed range; loading YAML, printing the effective config,
// validating values and documenting config/default.yaml all walk that one list, so the YAML and
// the C++ structs cannot drift apart.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace landmarker {

/// Closed interval of allowed values for a number.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};
inline constexpr Bounds kAnyValue{};
inline constexpr Bounds kNonNegative{0.0, std::numeric_limits<double>::infinity()};
inline constexpr Bounds kPositive{1e-12, std::numeric_limits<double>::infinity()};
inline constexpr Bounds kUnit{0.0, 1.0};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void Field(std::string_view key, bool& value, std::string_view doc) = 0;
  virtual void Field(std::string_view key, int& value, std::string_view doc, Bounds bounds) = 0;
  virtual void Field(std::string_view key, std::int64_t& value, std::string_view doc,
                     Bounds bounds) = 0;
  virtual void Field(std::string_view key, double& value, std::string_view doc, Bounds bounds) = 0;
  /// A string; if `choices` is not empty the value must be one of them.
  virtual void Field(std::string_view key, std::string& value, std::string_view doc,
                     const std::vector<std::string>& choices = {}) = 0;
  /// A list of numbers; `size` > 0 fixes its length.
  virtual void Field(std::string_view key, std::vector<double>& value, std::string_view doc,
                     std::size_t size, Bounds bounds) = 0;
  virtual void Field(std::string_view key, std::vector<std::string>& value,
                     std::string_view doc) = 0;
  /// A nested section; `body` visits its fields.
  virtual void Section(std::string_view key, std::string_view doc,
                       const std::function<void(FieldVisitor&)>& body) = 0;
};

/// Range and choice violations of an options struct, one message per bad field ("key: problem").
/// Options structs call this from Check() and add cross-field rules of their own.
template <class Options>
std::vector<std::string> CheckFields(Options& options);

namespace detail {
std::vector<std::string> CheckFieldsImpl(const std::function<void(FieldVisitor&)>& visit);
}

template <class Options>
std::vector<std::string> CheckFields(Options& options) {
  return detail::CheckFieldsImpl([&](FieldVisitor& v) { options.Visit(v); });
}

}  // namespace landmarker
