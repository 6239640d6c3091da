// landmarker info FILE...: what a point-cloud file holds (format, encoding, fields, point
// counts, world bounds, origin), as text or --json. Every file is tried; a bad one is reported
// as one line on stderr and makes the exit code 2.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace landmarker::cli {
namespace {

std::vector<std::string> ChannelNames(const PointCloud& c) {
  std::vector<std::string> names;
  if (c.has_intensity()) names.push_back("intensity");
  if (c.has_time()) names.push_back("time");
  if (c.has_ring()) names.push_back("ring");
  if (c.has_label()) names.push_back("label");
  if (c.has_rgb()) names.push_back("rgb");
  if (c.has_source()) names.push_back("source");
  for (const auto& e : c.extra) names.push_back(e.name);
  return names;
}

std::string FieldText(const FileField& f) {
  if (f.list) return fmt::format("{} list of {} {}", f.name, f.type, f.size);
  return fmt::format("{} {} {} {}", f.name, f.type, f.size, f.count);
}

std::string Text(const std::string& file, const CloudReadResult& r) {
  std::string t = fmt::format("{}\n", file);
  t += fmt::format("  format     {}, {}\n", FormatName(r.format), r.encoding);
  t += "  fields     (name type size count)\n";
  for (const auto& f : r.fields) t += fmt::format("             {}\n", FieldText(f));
  t += fmt::format("  points     {} in file, {} valid, {} NaN/Inf dropped{}\n", r.points_in_file,
                   r.cloud.size(), r.invalid_points, r.cloud.empty() ? " (empty cloud)" : "");
  if (r.height > 1) t += fmt::format("  organised  {} x {} (width x height)\n", r.width, r.height);
  const auto channels = ChannelNames(r.cloud);
  t += fmt::format("  channels   {}\n",
                   channels.empty() ? "none" : fmt::format("{}", fmt::join(channels, " ")));
  if (r.cloud.empty()) {
    t += "  bounds     none\n";
  } else {
    for (int k = 0; k < 3; ++k) {
      t += fmt::format("  bounds {}   {:.3f} .. {:.3f}  (extent {:.3f}) m\n", "xyz"[k],
                       r.bounds_min[k], r.bounds_max[k], r.bounds_max[k] - r.bounds_min[k]);
    }
  }
  if (r.cloud.origin != Eigen::Vector3d::Zero()) {
    t += fmt::format("  origin     {} {} {}{}\n", r.cloud.origin.x(), r.cloud.origin.y(),
                     r.cloud.origin.z(),
                     r.shifted ? " (points shifted: coordinates were large)" : " (from the file)");
  }
  return t;
}

nlohmann::json Json(const std::string& file, const CloudReadResult& r) {
  using nlohmann::json;
  json fields = json::array();
  for (const auto& f : r.fields) {
    fields.push_back({{"name", f.name},
                      {"type", std::string(1, f.type)},
                      {"size", f.size},
                      {"count", f.count},
                      {"list", f.list}});
  }
  json j = {{"file", file},
            {"format", FormatName(r.format)},
            {"encoding", r.encoding},
            {"fields", fields},
            {"points_in_file", r.points_in_file},
            {"valid_points", r.cloud.size()},
            {"invalid_points", r.invalid_points},
            {"width", r.width},
            {"height", r.height},
            {"channels", ChannelNames(r.cloud)},
            {"origin", {r.cloud.origin.x(), r.cloud.origin.y(), r.cloud.origin.z()}},
            {"shifted", r.shifted}};
  if (r.cloud.empty()) {
    j["bounds"] = nullptr;
  } else {
    j["bounds"] = {{"min", {r.bounds_min.x(), r.bounds_min.y(), r.bounds_min.z()}},
                   {"max", {r.bounds_max.x(), r.bounds_max.y(), r.bounds_max.z()}}};
  }
  return j;
}

int RunInfo(Invocation& invocation) {
  const bool as_json = invocation.Has("--json");
  const CloudReadOptions options = invocation.config().io;
  nlohmann::json all = nlohmann::json::array();
  int exit_code = 0;
  for (const std::string& file : invocation.positional()) {
    try {
      const CloudReadResult r = ReadCloudFile(file, options);
      if (as_json) {
        all.push_back(Json(file, r));
      } else {
        std::fputs(Text(file, r).c_str(), stdout);
      }
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kInput) throw;
      std::fprintf(stderr, "landmarker info: error: %s\n", e.what());
      if (as_json) all.push_back({{"file", file}, {"error", e.what()}});
      exit_code = e.exit_code();
    }
  }
  if (as_json) std::printf("%s\n", all.dump(2).c_str());
  return exit_code;
}

const bool kRegistered = Register({
    .name = "info",
    .summary = "describe point-cloud files (format, fields, counts, bounds, NaN count)",
    .description =
        "Reads each FILE (PCD, PLY, KITTI/nuScenes .bin, XYZ text, LAS) as the pipeline would\n"
        "and prints its format and encoding, the fields as stored (name type size count), the\n"
        "points in the file, the valid points and the NaN/Inf points dropped, the bounds in\n"
        "world coordinates and the origin when coordinates were shifted. A file with zero\n"
        "points is reported, not refused. Unreadable or malformed files give one line on\n"
        "stderr each and exit code 2 (the other files are still described).",
    .options = {{"--json", "", "machine-readable output: a JSON array, one object per file"}},
    .positional = "FILE...",
    .min_positional = 1,
    .max_positional = 1000000,
    .run = RunInfo,
});

}  // namespace
}  // namespace landmarker::cli
