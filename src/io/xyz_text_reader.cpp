// ASCII point lists: one point per line, values separated by whitespace or commas, "#" starts
// a comment. Columns are x y z [intensity] [more...]; a first line of words instead of numbers
// names the columns (so "x,y,z,intensity,label" CSV files map onto channels). Every line must
// have the same number of values. Values are parsed as double so large coordinates keep their
// precision until the origin shift.
#include "io/columns.h"
#include "io/huge_pages.h"
#include "io/readers.h"
#include "io/text_scan.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace landmarker::io_detail {

CloudReadResult ReadXyzText(const MappedFile& file, const std::string& path,
                            const CloudReadOptions& options) {
  const std::string_view text = file.view();
  std::vector<std::string> names;
  std::vector<double> values;
  const std::size_t line_estimate =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::size_t columns = 0;
  std::size_t points = 0;
  std::vector<std::string_view> tokens;
  LineReader lines(text);
  std::string_view line;
  bool first = true;
  while (lines.Next(line)) {
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    SplitFields(line, tokens);
    if (tokens.empty()) continue;
    const std::size_t ln = lines.line_number();
    if (first) {
      first = false;
      const bool words = std::none_of(tokens.begin(), tokens.end(), [](std::string_view t) {
        return ParseDouble(t).has_value();
      });
      if (words) {
        for (auto t : tokens) {
          if (t.empty()) throw InputError(path, fmt::format("line {}: empty column name", ln));
          names.emplace_back(t);
        }
        columns = names.size();
        if (columns < 3) {
          throw InputError(
              path,
              fmt::format("line {}: expected at least 3 columns (x y z), found {}", ln, columns));
        }
        continue;
      }
    }
    if (columns == 0) {
      columns = tokens.size();
      if (columns < 3) {
        throw InputError(path, fmt::format("line {}: expected at least 3 values (x y z), found {}",
                                           ln, columns));
      }
      ReserveHuge(values, line_estimate * columns);
    }
    if (tokens.size() != columns) {
      throw InputError(
          path, fmt::format("line {}: expected {} values, found {}", ln, columns, tokens.size()));
    }
    for (auto t : tokens) {
      const auto v = ParseDouble(t);
      if (!v) throw InputError(path, fmt::format("line {}: {} is not a number", ln, Quote(t)));
      values.push_back(*v);
    }
    if (++points % (1u << 20) == 0) ThrowIfCancelled();
  }
  if (names.empty()) {
    const char* defaults[] = {"x", "y", "z", "intensity"};
    if (columns == 0) columns = 3;  // an empty file: x y z with no points
    for (std::size_t k = 0; k < columns; ++k) {
      names.push_back(k < 4 ? defaults[k] : fmt::format("column_{}", k + 1));
    }
  }
  CloudReadResult result;
  result.format = CloudFormat::kXyzText;
  result.encoding = "ascii";
  result.points_in_file = points;
  result.width = points;
  Records records;
  records.count = points;
  const auto* base = reinterpret_cast<const std::uint8_t*>(values.data());
  for (std::size_t k = 0; k < columns; ++k) {
    result.fields.push_back({names[k], 'F', 8, 1});
    AddFieldColumns(records.columns, names[k], Scalar::kF64, 1, base ? base + 8 * k : nullptr,
                    8 * columns, /*big_endian=*/false);
  }
  AssembleCloud(records, options, path, result);
  return result;
}

}  // namespace landmarker::io_detail
