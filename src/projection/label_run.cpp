#include "landmarker/projection/label_run.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/dataset/image_size.h"
#include "landmarker/export/coco.h"
#include "landmarker/export/overlay.h"
#include "landmarker/export/yolo.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr std::int64_t kImageIdStride = 1'000'000;
constexpr std::size_t kOverlayBatch = 8;

std::string FrameName(int index) { return fmt::format("{:010d}", index); }

// The mask's polygons in image coordinates (MaskToPolygons works on the crop).
Polygons ImagePolygons(const InstanceMask& inst) {
  Polygons polygons = MaskToPolygons(inst.mask);
  for (auto& p : polygons) {
    for (std::size_t k = 0; k + 1 < p.size(); k += 2) {
      p[k] += inst.box.x;
      p[k + 1] += inst.box.y;
    }
  }
  return polygons;
}

// An overlay waiting to be drawn and encoded (batched so PNG encoding runs in parallel).
struct PendingOverlay {
  fs::path image;
  fs::path output;
  std::vector<InstanceMask> instances;
  std::vector<int> classes;
  std::vector<OverlayPoint> points;
  std::string title;
};

void WriteOverlays(std::vector<PendingOverlay>& batch, const std::vector<std::string>& class_names,
                   const LabelOptions& labels) {
  std::vector<std::string> errors(batch.size());
  std::vector<int> error_kind(batch.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t n = 0; n < batch.size(); ++n) {
    try {
      PendingOverlay& o = batch[n];
      RgbImage image = ReadRgbImage(o.image);
      std::vector<OverlayInstance> instances;
      for (std::size_t i = 0; i < o.instances.size(); ++i) {
        const InstanceMask& inst = o.instances[i];
        instances.push_back({inst.box, &inst.mask, o.classes[i], inst.landmark_id, inst.distance_m,
                             inst.truncated});
      }
      OverlayStyle style;
      style.mask_alpha = labels.overlay_alpha;
      style.max_depth_m = labels.overlay_max_depth_m;
      style.title = o.title;
      DrawOverlay(image, instances, class_names, o.points, style);
      WritePng(o.output, image, labels.png_compression);
    } catch (const Error& e) {
      errors[n] = e.what();
      error_kind[n] = e.exit_code();
    } catch (const std::exception& e) {
      errors[n] = e.what();
      error_kind[n] = 1;
    }
  }
  for (std::size_t n = 0; n < batch.size(); ++n) {
    if (!errors[n].empty()) throw Error(error_kind[n] == 2 ? ErrorKind::kInput : ErrorKind::kIo, errors[n]);
  }
  batch.clear();
}

std::vector<OverlayPoint> DepthPoints(const DepthBuffer& depth) {
  std::vector<OverlayPoint> points;
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const float d = depth.centres[static_cast<std::size_t>(y) * depth.width + x];
      if (d != kNoDepth) points.push_back({static_cast<float>(x), static_cast<float>(y), d});
    }
  }
  return points;
}

void LinkImage(const fs::path& image, const fs::path& link) {
  std::error_code ec;
  fs::create_directories(link.parent_path(), ec);
  fs::remove(link, ec);
  fs::create_symlink(fs::absolute(image), link, ec);
  if (ec) throw IoError(link.string(), fmt::format("cannot link to {}: {}", image.string(), ec.message()));
}

}  // namespace

int LabelRunSummary::frames_processed() const {
  int n = 0;
  for (const auto& c : cameras) n += c.labelled;
  return n;
}

int LabelRunSummary::annotations() const {
  int n = 0;
  for (const auto& c : cameras) n += c.annotations;
  return n;
}

LabelJob MakeLabelJob(const Drive& drive, const std::vector<std::string>& cameras) {
  for (const auto& name : cameras) {
    if (!drive.FindCamera(name)) {
      std::vector<std::string> available;
      for (const auto& c : drive.cameras) available.push_back(c.model.name);
      throw UsageError(fmt::format("--cameras: no camera '{}' in {} (available: {})", name,
                                   drive.source.string(), fmt::join(available, ", ")));
    }
  }
  LabelJob job;
  job.sequence = drive.name;
  job.image_root = drive.root;
  std::set<std::string> selected;
  for (const auto& stream : drive.cameras) {
    if (!cameras.empty() && std::find(cameras.begin(), cameras.end(), stream.model.name) == cameras.end()) {
      continue;
    }
    selected.insert(stream.model.name);
    LabelCamera camera;
    camera.model = stream.model;
    for (const auto& frame : stream.frames) {
      const auto cam_from_map = CamFromMapAt(drive, stream, frame);
      if (!cam_from_map) {
        job.skipped.push_back({stream.model.name, frame.index,
                               "no pose at image time: " + drive.trajectory.WhyNoPose(ExposureTime(stream, frame))});
        continue;
      }
      camera.images.push_back({frame.index, frame.path, ExposureTime(stream, frame), *cam_from_map});
    }
    job.cameras.push_back(std::move(camera));
  }
  for (const auto& s : drive.skipped) {
    if (selected.count(s.stream)) job.skipped.push_back(s);
  }
  return job;
}

void CheckSameMapFrame(const std::string& landmarks_file, const std::optional<GeoPoint>& landmarks_origin,
                       const std::string& map_file, const std::optional<GeoPoint>& map_origin) {
  if (landmarks_origin && map_origin) {
    const double apart = EnuFromGeodetic(*map_origin, *landmarks_origin).norm();
    if (apart > 0.01) {
      throw InputError(landmarks_file,
                       fmt::format("landmarks are in another map frame than {} (origins {:.9f} {:.9f} "
                                   "{:.3f} and {:.9f} {:.9f} {:.3f} are {:.2f} m apart)",
                                   map_file, landmarks_origin->latitude, landmarks_origin->longitude,
                                   landmarks_origin->altitude, map_origin->latitude,
                                   map_origin->longitude, map_origin->altitude, apart));
    }
  } else if (landmarks_origin.has_value() != map_origin.has_value()) {
    LogWarn("{} {} a geodetic origin but {} {}: cannot check that both use the same map frame",
            landmarks_file, landmarks_origin ? "has" : "has no", map_file,
            map_origin ? "has one" : "has none");
  }
}

std::vector<std::string> ClassList(const std::vector<std::string>& configured,
                                   const std::vector<Landmark>& landmarks) {
  std::vector<std::string> names = configured;
  std::set<std::string> extra;
  for (const auto& l : landmarks) {
    if (std::find(names.begin(), names.end(), l.class_name) == names.end()) extra.insert(l.class_name);
  }
  for (const auto& e : extra) {
    LogWarn("landmark class '{}' is not in labels.classes: appended as category {}", e,
            names.size() + 1);
    names.push_back(e);
  }
  return names;
}

LabelRunSummary LabelDrive(const LabelJob& job, const MapIndex& map, const LandmarkScene& scene,
                           const fs::path& output, const ProjectionOptions& projection,
                           const LabelOptions& labels) {
  const auto run_start = Clock::now();
  LabelRunSummary summary;
  summary.class_names = ClassList(labels.classes, scene.landmarks);
  summary.skipped = job.skipped;
  summary.point_source = scene.source;
  summary.landmarks = static_cast<int>(scene.landmarks.size());
  for (std::size_t k = 0; k < scene.landmarks.size(); ++k) {
    const int seen = k < scene.top_seen.size() ? scene.top_seen[k] : -1;
    ++(seen == 1 ? summary.tops_seen : seen == 0 ? summary.tops_unseen : summary.tops_unknown);
  }
  summary.map_points = map.size();
  std::map<std::string, int> class_index;
  for (std::size_t i = 0; i < summary.class_names.size(); ++i) class_index[summary.class_names[i]] = static_cast<int>(i);
  std::vector<int> landmark_class(scene.landmarks.size());
  for (std::size_t k = 0; k < scene.landmarks.size(); ++k) landmark_class[k] = class_index.at(scene.landmarks[k].class_name);

  const MaskFormat format = labels.mask_format == "rle" ? MaskFormat::kRle : MaskFormat::kPolygon;
  const fs::path image_root = fs::absolute(job.image_root);
  double depth_s = 0, landmarks_s = 0, overlaps_s = 0, encode_s = 0, overlay_s = 0, write_s = 0;
  std::int64_t next_annotation = 1;
  std::size_t total_images = 0;
  for (const auto& c : job.cameras) total_images += c.images.size();
  Progress progress("label", total_images);

  for (std::size_t ci = 0; ci < job.cameras.size(); ++ci) {
    const LabelCamera& camera = job.cameras[ci];
    const std::string& name = camera.model.name;
    CameraSummary cs;
    cs.name = name;
    cs.images = static_cast<int>(camera.images.size());
    cs.per_class.assign(summary.class_names.size(), 0);
    CocoDataset coco;
    coco.description = fmt::format("landmarker labels of {} {}", job.sequence, name);
    coco.image_root = image_root.string();
    for (std::size_t i = 0; i < summary.class_names.size(); ++i) {
      coco.categories.push_back({static_cast<int>(i) + 1, summary.class_names[i], "landmark"});
    }
    std::vector<PendingOverlay> overlays;

    for (const LabelImage& image : camera.images) {
      ThrowIfCancelled();
      progress.Add();
      if (!fs::exists(image.path)) {
        summary.skipped.push_back({name, image.index, "image file missing: " + image.path.string()});
        continue;
      }
      ImageSize size;
      try {
        size = ReadImageSize(image.path);
      } catch (const Error& e) {
        summary.skipped.push_back({name, image.index, std::string("unreadable image: ") + e.what()});
        continue;
      }
      if (size.width != camera.model.width || size.height != camera.model.height) {
        summary.skipped.push_back(
            {name, image.index,
             fmt::format("image is {}x{} but the calibration says {}x{}", size.width, size.height,
                         camera.model.width, camera.model.height)});
        continue;
      }
      const bool want_points = labels.overlays && labels.overlay_points;
      FrameLabels frame = LabelFrame({map, scene, camera.model, image.cam_from_map, want_points}, projection);
      depth_s += frame.timings.depth_ms * 1e-3;
      landmarks_s += frame.timings.landmarks_ms * 1e-3;
      overlaps_s += frame.timings.overlap_ms * 1e-3;
      summary.drops.not_in_image += frame.drops.not_in_image;
      summary.drops.hidden += frame.drops.hidden;
      summary.drops.small += frame.drops.small;
      ++cs.labelled;

      auto start = Clock::now();
      CocoImage ci_image;
      ci_image.id = static_cast<std::int64_t>(ci + 1) * kImageIdStride + image.index;
      ci_image.file_name = fs::relative(fs::absolute(image.path), image_root).generic_string();
      ci_image.width = camera.model.width;
      ci_image.height = camera.model.height;
      ci_image.sequence = job.sequence;
      ci_image.frame = image.index;
      ci_image.camera = name;
      ci_image.timestamp_ns = image.stamp_ns;
      coco.images.push_back(ci_image);
      std::string yolo_text;
      std::vector<int> classes;
      for (const InstanceMask& inst : frame.instances) {
        const Landmark& l = scene.landmarks[static_cast<std::size_t>(inst.landmark_index)];
        const int cls = landmark_class[static_cast<std::size_t>(inst.landmark_index)];
        classes.push_back(cls);
        CocoAnnotation a;
        a.id = next_annotation++;
        a.image_id = ci_image.id;
        a.category_id = cls + 1;
        a.bbox = inst.box;
        a.area = inst.area;
        Polygons polygons;
        if (format == MaskFormat::kRle) {
          a.rle = EncodeRleOfCrop(inst.mask, inst.box.x, inst.box.y, camera.model.width, camera.model.height);
        } else {
          a.polygons = ImagePolygons(inst);
        }
        if (labels.yolo) {
          yolo_text += YoloSegmentLine(cls, format == MaskFormat::kRle ? ImagePolygons(inst) : a.polygons,
                                       camera.model.width, camera.model.height) + "\n";
        }
        a.landmark_id = l.id;
        a.score = l.score;
        a.distance_m = inst.distance_m;
        a.visible_fraction = inst.visible_fraction;
        a.truncated = inst.truncated;
        const std::size_t k = static_cast<std::size_t>(inst.landmark_index);
        if (k < scene.top_seen.size() && scene.top_seen[k] >= 0) a.top_seen = scene.top_seen[k] == 1;
        coco.annotations.push_back(std::move(a));
        ++cs.annotations;
        ++cs.per_class[static_cast<std::size_t>(cls)];
      }
      encode_s += SecondsSince(start);

      start = Clock::now();
      if (labels.yolo) {
        const std::string stem = image.path.stem().string();
        WriteFileAtomic(output / "yolo" / "labels" / name / (stem + ".txt"), yolo_text);
        LinkImage(image.path, output / "yolo" / "images" / name / image.path.filename());
      }
      write_s += SecondsSince(start);
      if (labels.overlays) {
        PendingOverlay o;
        o.image = image.path;
        o.output = output / "overlays" / name / (FrameName(image.index) + ".png");
        o.instances = std::move(frame.instances);
        o.classes = std::move(classes);
        if (want_points) o.points = DepthPoints(frame.depth);
        o.title = fmt::format("{} frame {}", name, image.index);
        overlays.push_back(std::move(o));
        if (overlays.size() >= kOverlayBatch) {
          start = Clock::now();
          WriteOverlays(overlays, summary.class_names, labels);
          overlay_s += SecondsSince(start);
        }
      }
    }
    auto start = Clock::now();
    WriteOverlays(overlays, summary.class_names, labels);
    overlay_s += SecondsSince(start);
    start = Clock::now();
    cs.coco = fs::path("coco") / (name + ".json");
    WriteCoco(output / cs.coco, coco);
    write_s += SecondsSince(start);
    LogInfo("{}: {} of {} images labelled, {} annotations -> {}", name, cs.labelled, cs.images,
            cs.annotations, (output / cs.coco).string());
    summary.cameras.push_back(std::move(cs));
  }
  progress.Finish();
  if (labels.yolo) {
    std::vector<std::string> dirs;
    for (const auto& c : summary.cameras) dirs.push_back("images/" + c.name);
    WriteFileAtomic(output / "yolo" / "data.yaml",
                    YoloDataYaml(fs::absolute(output / "yolo"), dirs, summary.class_names));
  }
  summary.seconds = {{"depth_buffer", depth_s}, {"landmark_masks", landmarks_s},
                     {"overlaps", overlaps_s},  {"coco_encoding", encode_s},
                     {"overlays", overlay_s},   {"writing", write_s},
                     {"labelling_total", SecondsSince(run_start)}};
  return summary;
}

std::string RunSummaryJson(const LabelRunSummary& s) {
  nlohmann::ordered_json j;
  j["frames_processed"] = s.frames_processed();
  j["frames_skipped"] = s.skipped.size();
  j["annotations"] = s.annotations();
  nlohmann::ordered_json per_class = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < s.class_names.size(); ++i) {
    int n = 0;
    for (const auto& c : s.cameras) n += c.per_class.empty() ? 0 : c.per_class[i];
    per_class[s.class_names[i]] = n;
  }
  j["annotations_per_class"] = per_class;
  j["classes"] = s.class_names;
  j["landmarks"] = s.landmarks;
  j["landmark_points"] = s.point_source;
  j["landmark_tops"] = {{"seen", s.tops_seen}, {"unseen", s.tops_unseen}, {"unknown", s.tops_unknown}};
  if (s.lidar_reach) {
    j["lidar_reach"] = {{"up_deg", std::round(s.lidar_reach->up_rad * 180.0 / M_PI * 1000.0) / 1000.0},
                        {"range_m", std::round(s.lidar_reach->range_m * 1000.0) / 1000.0}};
  } else {
    j["lidar_reach"] = nullptr;
  }
  j["map_points"] = s.map_points;
  nlohmann::ordered_json cameras = nlohmann::ordered_json::array();
  for (const auto& c : s.cameras) {
    nlohmann::ordered_json cj;
    cj["name"] = c.name;
    cj["images"] = c.images;
    cj["labelled"] = c.labelled;
    cj["annotations"] = c.annotations;
    nlohmann::ordered_json pc = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < s.class_names.size() && i < c.per_class.size(); ++i) {
      pc[s.class_names[i]] = c.per_class[i];
    }
    cj["annotations_per_class"] = pc;
    cj["coco"] = c.coco.generic_string();
    cameras.push_back(std::move(cj));
  }
  j["cameras"] = std::move(cameras);
  j["landmarks_not_annotated"] = {{"no_point_in_image", s.drops.not_in_image},
                                  {"hidden", s.drops.hidden},
                                  {"too_small", s.drops.small}};
  j["skipped_summary"] = SummarizeSkipped(s.skipped);
  nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
  for (const auto& f : s.skipped) skipped.push_back({{"stream", f.stream}, {"frame", f.index}, {"reason", f.reason}});
  j["skipped"] = std::move(skipped);
  nlohmann::ordered_json seconds = nlohmann::ordered_json::object();
  for (const auto& [stage, t] : s.seconds) seconds[stage] = t;
  j["seconds"] = std::move(seconds);
  return j.dump(2) + "\n";
}

void WriteRunSummary(const fs::path& output, const LabelRunSummary& summary) {
  WriteFileAtomic(output / "run_summary.json", RunSummaryJson(summary));
}

}  // namespace landmarker
