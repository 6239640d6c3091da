#include "yaml_print.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace landmarker {
namespace {

std::string Number(double x) {
  if (std::isinf(x)) return x < 0 ? "-.inf" : ".inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

class YamlPrinter : public FieldVisitor {
 public:
  YamlPrinter(std::ostringstream& out, bool comments, int depth)
      : out_(out), comments_(comments), depth_(depth) {}

  void Field(std::string_view k, bool& v, std::string_view doc) override {
    Line(k, doc, v ? "true" : "false");
  }
  void Field(std::string_view k, int& v, std::string_view doc, Bounds) override {
    Line(k, doc, std::to_string(v));
  }
  void Field(std::string_view k, std::int64_t& v, std::string_view doc, Bounds) override {
    Line(k, doc, std::to_string(v));
  }
  void Field(std::string_view k, double& v, std::string_view doc, Bounds) override {
    Line(k, doc, Number(v));
  }
  void Field(std::string_view k, std::string& v, std::string_view doc,
             const std::vector<std::string>& choices) override {
    std::string d(doc);
    if (!choices.empty()) d += fmt::format(" (one of: {})", fmt::join(choices, ", "));
    Line(k, d, Quote(v));
  }
  void Field(std::string_view k, std::vector<double>& v, std::string_view doc, std::size_t,
             Bounds) override {
    std::vector<std::string> items;
    for (double x : v) items.push_back(Number(x));
    Line(k, doc, fmt::format("[{}]", fmt::join(items, ", ")));
  }
  void Field(std::string_view k, std::vector<std::string>& v, std::string_view doc) override {
    std::vector<std::string> items;
    for (const auto& s : v) items.push_back(Quote(s));
    Line(k, doc, fmt::format("[{}]", fmt::join(items, ", ")));
  }
  void Section(std::string_view k, std::string_view doc,
               const std::function<void(FieldVisitor&)>& body) override {
    if (comments_ && depth_ == 0) out_ << "\n";
    Comment(doc);
    out_ << Indent() << k << ":\n";
    YamlPrinter child(out_, comments_, depth_ + 1);
    body(child);
  }

 private:
  std::string Indent() const { return std::string(static_cast<std::size_t>(depth_) * 2, ' '); }
  void Comment(std::string_view doc) {
    if (!comments_ || doc.empty()) return;
    std::istringstream lines{std::string(doc)};
    for (std::string line; std::getline(lines, line);) out_ << Indent() << "# " << line << "\n";
  }
  void Line(std::string_view k, std::string_view doc, const std::string& value) {
    Comment(doc);
    out_ << Indent() << k << ": " << value << "\n";
  }

  std::ostringstream& out_;
  bool comments_;
  int depth_;
};

}  // namespace

std::string PrintYaml(const std::function<void(FieldVisitor&)>& visit, bool comments,
                      const std::string& header) {
  std::ostringstream out;
  if (comments) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  YamlPrinter printer(out, comments, 0);
  visit(printer);
  return out.str();
}

}  // namespace landmarker
