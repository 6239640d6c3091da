// bench_label_accuracy: scores a `landmarker label` output against the simulator's exact
// ground truth (ground_truth/instances/<camera>/*.png): mean mask IoU and box IoU of matched
// instances, the share of our annotations without a true counterpart, and the recall of true
// instances with >= 200 pixels. Two views of the truth are reported:
//   all        the rendered instance masks as they are;
//   observed   only the pixels whose surface point the map observed (a map point within
//              --reach m of the ray's hit, found by re-casting the simulated scene), i.e. what
//              labelling from this map can know; parts the LiDAR never saw (the HDL-64E looks
//              2 deg up at most, so crowns and pole tops above ~4 m are not in the map) are
//              ignored on both sides.
//
// usage: bench_label_accuracy --sim SIM_DIR --labels LABEL_DIR [--map MAP] [--match id|iou]
//                             [--reach 0.15] [--seed 1] [--dump DIR] [--dump-landmark ID]
//                             [--worst N] [--edges 1] [--by-landmark 1]
// --dump DIR writes one diagnostic image per frame (observed truth green, ignored truth grey,
// ours red); --dump-landmark ID restricts it to one landmark and marks that landmark's map points
// blue (a labelled --map: what a mask can be made from).
// --edges 1 adds, per size bin of the observed truth, where matched masks differ: signed edge
// offsets, missed/extra pixels split into lateral ones and ones above/below our mask, and the
// 1-D box IoU in x and y.
// --by-landmark 1 lists, per landmark of ours, its annotations, how many matched a true
// instance (observed part), their mean mask and box IoU and the true landmarks they matched,
// then each unmatched annotation with the true ids under its pixels, and how many of those lie
// mostly on one true landmark: with detected landmarks and --match iou (IoU >= 0.5) it tells
// false detections from poor masks.
//        bench_label_accuracy --labelled-map DRIVE OUT.pcd
// The second form accumulates the drive's scans with their per-point labels (SemanticKITTI,
// landmark id in the high 16 bits) into a map (first point per 5 cm voxel), so that labelling
// can take each landmark's exact points (projection.landmark_points = labels) and the
// projection step is measured apart from how well a rule finds the landmark's points.
#include "landmarker/core/cell_key.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/export/coco.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/projection/mask_eval.h"
#include "landmarker/sim/ground_truth.h"
#include "landmarker/sim/scene.h"
#include "landmarker/sim/scene_options.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

using namespace landmarker;
namespace fs = std::filesystem;

namespace {

// The map's points by voxel: "is there a map point within `reach` of p".
class MapOccupancy {
 public:
  MapOccupancy(const PointCloud& map, double reach) : reach_(reach), origin_(map.origin) {
    for (const auto& p : map.points) cells_[CellKeyOf(Eigen::Vector3d(p.cast<double>()), reach_)].push_back(p);
  }
  bool Near(const Eigen::Vector3d& p_local) const {
    const std::int64_t x = CellOf(p_local.x(), reach_), y = CellOf(p_local.y(), reach_),
                       z = CellOf(p_local.z(), reach_);
    const Eigen::Vector3f q = p_local.cast<float>();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(CellKey(x + dx, y + dy, z + dz));
          if (it == cells_.end()) continue;
          for (const auto& m : it->second) {
            if ((m - q).squaredNorm() <= reach_ * reach_) return true;
          }
        }
      }
    }
    return false;
  }
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  double reach_;
  Eigen::Vector3d origin_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3f>> cells_;
};

void Print(const std::string& what, const MaskEvalTotals& t) {
  std::printf("%-24s ours %5d truth %5d matched %5d  mask IoU %.3f  box IoU %.3f  unmatched %.1f%%  "
              "recall(>=200px) %.3f (%d/%d)\n",
              what.c_str(), t.ours, t.truth, t.matched, t.mean_mask_iou(), t.mean_box_iou(),
              100.0 * t.unmatched_fraction(), t.recall_large(), t.truth_large_found, t.truth_large);
}


// Where matched masks differ (--edges): per pair of our mask and the observed truth of the same
// landmark, the signed offsets (ours - truth, px) of the left/right edges in rows both cover and
// of the top/bottom rows, and the split of the errors into lateral ones (rows both cover) and
// vertical ones (rows only one side covers). Positive left offset = our left edge further right.
struct EdgeStats {
  int pairs = 0;
  double left = 0, right = 0, top = 0, bottom = 0, iou_x = 0, iou_y = 0;
  long long rows = 0;
  long long fn_above = 0, fn_below = 0, fn_lateral = 0, fn_vertical = 0;
  long long fp_lateral = 0, fp_vertical = 0, truth_px = 0;
  double Percent(long long px) const { return 100.0 * static_cast<double>(px) / truth_px; }
  void Print(const char* what) const {
    if (!pairs) return;
    std::printf("  edges %-14s %4d pairs: left %+.2f right %+.2f (px/row), top %+.2f bottom %+.2f "
                "(rows); missed %.1f%% lateral + %.1f%% vertical (%.1f%% above, %.1f%% below), "
                "extra %.1f%% lateral + %.1f%% vertical (of truth px); box 1-D IoU x %.3f y %.3f\n",
                what, pairs, rows ? left / rows : 0, rows ? right / rows : 0, top / pairs,
                bottom / pairs, Percent(fn_lateral), Percent(fn_vertical), Percent(fn_above),
                Percent(fn_below), Percent(fp_lateral), Percent(fp_vertical), iou_x / pairs,
                iou_y / pairs);
  }
};

void AddEdges(const std::vector<EvalInstance>& ours, const std::vector<std::uint16_t>& truth,
              const std::vector<std::uint8_t>& ignore, int w, int h, std::vector<EdgeStats>& bins,
              const std::vector<int>& edges) {
  for (const auto& e : ours) {
    std::vector<int> tl(h, w), tr(h, -1), ol(h, w), orr(h, -1);
    std::vector<int> trow(h, 0), orow(h, 0);
    long long tp = 0;
    std::vector<std::uint8_t> mine(static_cast<std::size_t>(w) * h, 0);
    for (int y = 0; y < e.box.h; ++y) {
      for (int x = 0; x < e.box.w; ++x) {
        if (!e.mask.at(x, y)) continue;
        const int ix = e.box.x + x, iy = e.box.y + y;
        const std::size_t p = static_cast<std::size_t>(iy) * w + ix;
        if (ignore[p]) continue;
        mine[p] = 1;
        ol[iy] = std::min(ol[iy], ix);
        orr[iy] = std::max(orr[iy], ix);
        ++orow[iy];
      }
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        if (truth[p] != e.id || ignore[p]) continue;
        ++tp;
        tl[y] = std::min(tl[y], x);
        tr[y] = std::max(tr[y], x);
        ++trow[y];
      }
    }
    if (tp == 0) continue;
    std::size_t b = 0;
    while (b + 2 < edges.size() && tp >= edges[b + 1]) ++b;
    EdgeStats& s = bins[b];
    ++s.pairs;
    s.truth_px += tp;
    int ttop = h, tbot = -1, otop = h, obot = -1;
    for (int y = 0; y < h; ++y) {
      if (trow[y]) { ttop = std::min(ttop, y); tbot = y; }
      if (orow[y]) { otop = std::min(otop, y); obot = y; }
      if (trow[y] && orow[y]) {
        s.left += ol[y] - tl[y];
        s.right += orr[y] - tr[y];
        ++s.rows;
      }
    }
    if (obot >= 0) {
      s.top += otop - ttop;
      s.bottom += obot - tbot;
      int oleft = w, oright = -1, tleft = w, tright = -1;
      for (int y = 0; y < h; ++y) {
        if (orow[y]) { oleft = std::min(oleft, ol[y]); oright = std::max(oright, orr[y]); }
        if (trow[y]) { tleft = std::min(tleft, tl[y]); tright = std::max(tright, tr[y]); }
      }
      const auto iou1 = [](int a0, int a1, int b0, int b1) {
        const int inter = std::max(0, std::min(a1, b1) - std::max(a0, b0) + 1);
        return static_cast<double>(inter) / (std::max(a1, b1) - std::min(a0, b0) + 1);
      };
      s.iou_x += iou1(oleft, oright, tleft, tright);
      s.iou_y += iou1(otop, obot, ttop, tbot);
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        const bool t = truth[p] == e.id && !ignore[p];
        if (t && !mine[p]) (orow[y] ? s.fn_lateral : s.fn_vertical)++;
        if (t && !mine[p] && !orow[y] && (obot < 0 || y < otop)) ++s.fn_above;
        if (t && !mine[p] && !orow[y] && obot >= 0 && y > obot) ++s.fn_below;
        if (!t && mine[p]) (trow[y] ? s.fp_lateral : s.fp_vertical)++;
      }
    }
  }
}

}  // namespace

int MakeLabelledMap(const fs::path& drive_path, const fs::path& out) {
  const Drive drive = OpenDrive(drive_path);
  PointCloud map;
  std::unordered_set<std::uint64_t> taken;
  const double voxel = 0.05;
  for (const ScanFrame& scan : drive.scans) {
    const PointCloud cloud = LoadScan(drive, scan);
    const auto map_from_lidar = MapFromLidarAt(drive, scan.stamp_ns);
    if (!cloud.has_label() || !map_from_lidar) continue;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.points[i].norm() > 50.0f || cloud.points[i].norm() < 3.0f) continue;
      const double dt = cloud.has_time() ? cloud.time[i] : 0.0;
      const auto pose = MapFromLidarAt(drive, scan.stamp_ns + static_cast<std::int64_t>(dt * 1e9));
      const Eigen::Vector3d p = (pose ? *pose : *map_from_lidar) * (cloud.origin + cloud.points[i].cast<double>());
      if (!taken.insert(CellKeyOf(p, voxel)).second) continue;
      map.points.push_back(p.cast<float>());
      map.label.push_back(cloud.label[i]);
      map.source.push_back(static_cast<std::uint32_t>(scan.index));
    }
  }
  WriteCloud(out, map);
  std::printf("labelled map: %zu points from %zu scans -> %s\n", map.size(), drive.scans.size(), out.c_str());
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--labelled-map") {
    try {
      return MakeLabelledMap(argv[2], argv[3]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_label_accuracy: %s\n", e.what());
      return 1;
    }
  }
  fs::path sim_dir, labels_dir, map_path, dump_dir;
  MaskEvalOptions options;
  double reach = 0.15;
  std::int64_t seed = 1;
  int worst = 0;  // print this many matched pairs with the lowest observed mask IoU
  int dump_landmark = -1;  // --dump-landmark: dump only this landmark's truth and masks
  bool show_edges = false;
  bool by_landmark = false;
  int unmatched_seen = 0, unmatched_on_truth = 0;  // --by-landmark: ours without a match
  const std::vector<int> edge_bins = {0, 200, 800, 1 << 30};
  std::vector<EdgeStats> edge_stats(edge_bins.size() - 1);
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--sim") sim_dir = value;
    if (key == "--labels") labels_dir = value;
    if (key == "--map") map_path = value;
    if (key == "--match") options.match_by_id = value == "id";
    if (key == "--reach") reach = std::stod(value);
    if (key == "--seed") seed = std::stoll(value);
    if (key == "--dump") dump_dir = value;
    if (key == "--dump-landmark") dump_landmark = std::stoi(value);
    if (key == "--worst") worst = std::stoi(value);
    if (key == "--edges") show_edges = value == "1";
    if (key == "--by-landmark") by_landmark = value == "1";
  }
  if (sim_dir.empty() || labels_dir.empty()) {
    std::fprintf(stderr, "usage: bench_label_accuracy --sim DIR --labels DIR [--map MAP] [--match id|iou]\n");
    return 2;
  }
  try {
    const LandmarkSet truth_landmarks = ReadLandmarksJson(sim_dir / "ground_truth" / "landmarks.json");
    std::set<int> observed_ids;
    for (const auto& l : truth_landmarks.landmarks) observed_ids.insert(l.id);

    // Observability: the scene re-generated, the drive for camera poses, the map's voxels.
    std::optional<sim::SimScene> scene;
    std::optional<MapOccupancy> occupancy;
    std::optional<Drive> drive;
    PointCloud labelled_map;
    Eigen::Isometry3d world_from_map = Eigen::Isometry3d::Identity();
    if (!map_path.empty()) {
      scene.emplace(sim::GenerateScene(sim::LoadSceneOptions(sim_dir / "ground_truth" / "scene.yaml"),
                                       static_cast<std::uint64_t>(seed)));
      scene->BuildIndex();
      labelled_map = ReadCloud(map_path);
      occupancy.emplace(labelled_map, reach);
      world_from_map = sim::MapFromWorld(scene->origin, *truth_landmarks.origin).inverse();
      for (const auto& date : fs::directory_iterator(sim_dir)) {
        if (!date.is_directory() || date.path().filename() == "ground_truth") continue;
        for (const auto& d : fs::directory_iterator(date.path())) {
          if (d.is_directory() && d.path().filename().string().ends_with("_sync")) drive.emplace(OpenDrive(d.path()));
        }
      }
      if (!drive) throw std::runtime_error("no drive folder in " + sim_dir.string());
    }

    MaskEvalTotals all_total, observed_total;
    std::vector<MatchedPair> observed_pairs;
    std::map<int, int> annotations_of;  // our landmark id -> annotations (observed view)
    std::vector<std::string> pair_where;  // "camera frame" of each observed pair
    for (const auto& entry : fs::directory_iterator(labels_dir / "coco")) {
      if (entry.path().extension() != ".json") continue;
      const std::string camera = entry.path().stem().string();
      const CocoDataset coco = ReadCoco(entry.path());
      std::map<std::int64_t, std::vector<EvalInstance>> by_image;
      for (const auto& a : coco.annotations) {
        const CocoImage* im = nullptr;
        for (const auto& i : coco.images) {
          if (i.id == a.image_id) im = &i;
        }
        const BinaryMask full = AnnotationMask(a, im->width, im->height);
        EvalInstance e;
        e.id = a.landmark_id;
        e.box = full.Box();
        e.mask = BinaryMask(e.box.w, e.box.h);
        for (int y = 0; y < e.box.h; ++y) {
          for (int x = 0; x < e.box.w; ++x) e.mask.set(x, y, full.at(e.box.x + x, e.box.y + y));
        }
        by_image[a.image_id].push_back(std::move(e));
      }
      const CameraStream* stream = drive ? drive->FindCamera(camera) : nullptr;
      MaskEvalTotals cam_all, cam_observed;
      for (const auto& im : coco.images) {
        int w = 0, h = 0;
        const auto truth = ReadInstanceImage(
            sim_dir / "ground_truth" / "instances" / camera / fmt::format("{:010d}.png", im.frame), w, h);
        const auto& ours = by_image[im.id];
        cam_all.Add(EvaluateInstances(ours, truth, w, h, observed_ids, {}, options));
        if (!scene || !stream) continue;
        const ImageFrame* frame = nullptr;
        for (const auto& f : stream->frames) {
          if (f.index == im.frame) frame = &f;
        }
        const auto cam_from_map = CamFromMapAt(*drive, *stream, *frame);
        const Eigen::Isometry3d map_from_cam = cam_from_map->inverse();
        const Eigen::Matrix3d K_inv = stream->model.K.inverse();
        std::vector<std::uint8_t> ignore(truth.size(), 0);
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * w + x;
            if (truth[p] == 0) continue;
            const Eigen::Vector3d d_map = (map_from_cam.linear() * (K_inv * Eigen::Vector3d(x, y, 1))).normalized();
            sim::Ray ray;
            ray.origin = world_from_map * map_from_cam.translation();
            ray.direction = world_from_map.linear() * d_map;
            const sim::RayHit hit = scene->Cast(ray, 0.05, 500.0);
            if (!hit.hit()) {
              ignore[p] = 1;
              continue;
            }
            const Eigen::Vector3d hit_map = map_from_cam.translation() + hit.t * d_map;
            if (!occupancy->Near(hit_map - occupancy->origin())) ignore[p] = 1;
          }
        }
        const std::size_t pairs_before = observed_pairs.size();
        const MaskEvalTotals frame_totals =
            EvaluateInstances(ours, truth, w, h, observed_ids, ignore, options, &observed_pairs);
        cam_observed.Add(frame_totals);
        for (const auto& e : ours) ++annotations_of[e.id];
        if (by_landmark && frame_totals.ours_unmatched > 0) {
          // Which of ours went unmatched, with the truth ids under them.
          std::set<int> matched;
          for (std::size_t k = pairs_before; k < observed_pairs.size(); ++k) matched.insert(observed_pairs[k].id);
          for (const auto& e : ours) {
            if (matched.count(e.id)) continue;
            std::map<int, int> under;
            int own = 0;
            for (int y = 0; y < e.box.h; ++y) {
              for (int x = 0; x < e.box.w; ++x) {
                if (!e.mask.at(x, y)) continue;
                const std::size_t p = static_cast<std::size_t>(e.box.y + y) * w + (e.box.x + x);
                if (ignore[p]) continue;
                ++own;
                ++under[truth[p]];
              }
            }
            if (own == 0) continue;
            std::string ids;
            int most = 0;
            for (const auto& [id, n] : under) {
              ids += fmt::format(" {}:{}", id, n);
              if (id != 0) most = std::max(most, n);
            }
            ++unmatched_seen;
            if (2 * most >= own) ++unmatched_on_truth;
            std::printf("  unmatched: %s %d landmark %d, %d px outside the ignore mask; truth ids under it%s\n",
                        camera.c_str(), im.frame, e.id, own, ids.c_str());
          }
        }
        pair_where.resize(observed_pairs.size(), fmt::format("{} {}", camera, im.frame));
        if (show_edges) AddEdges(ours, truth, ignore, w, h, edge_stats, edge_bins);
        if (!dump_dir.empty()) {
          // Diagnostic: observed truth green, ignored truth grey, ours red (yellow = both).
          cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
          for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
              const std::size_t p = static_cast<std::size_t>(y) * w + x;
              if (truth[p] && observed_ids.count(truth[p]) &&
                  (dump_landmark < 0 || truth[p] == dump_landmark)) {
                img.at<cv::Vec3b>(y, x) = ignore[p] ? cv::Vec3b(90, 90, 90) : cv::Vec3b(0, 200, 0);
              }
            }
          }
          for (const auto& e : ours) {
            if (dump_landmark >= 0 && e.id != dump_landmark) continue;
            for (int y = 0; y < e.box.h; ++y) {
              for (int x = 0; x < e.box.w; ++x) {
                if (e.mask.at(x, y)) img.at<cv::Vec3b>(e.box.y + y, e.box.x + x)[2] = 255;
              }
            }
          }
          if (dump_landmark >= 0 && labelled_map.has_label()) {
            // The landmark's own map points, as blue dots (they show what a mask can be made from).
            for (std::size_t i = 0; i < labelled_map.size(); ++i) {
              if (static_cast<int>(labelled_map.label[i] >> 16) != dump_landmark) continue;
              const Eigen::Vector3d pc = *cam_from_map * (labelled_map.points[i].cast<double>() + labelled_map.origin);
              if (pc.z() <= 0.1) continue;
              const Eigen::Vector3d uv = stream->model.K * (pc / pc.z());
              const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
              if (u >= 0 && v >= 0 && u < w && v < h) img.at<cv::Vec3b>(v, u)[0] = 255;
            }
          }
          fs::create_directories(dump_dir);
          cv::imwrite((dump_dir / fmt::format("{}_{:010d}.png", camera, im.frame)).string(), img);
        }
      }
      Print(camera + " all", cam_all);
      if (scene) Print(camera + " observed", cam_observed);
      all_total.Add(cam_all);
      observed_total.Add(cam_observed);
    }
    Print("total all", all_total);
    if (scene) {
      Print("total observed", observed_total);
      // Mean IoU by the size of the observed true mask.
      const std::vector<int> edges = {0, 50, 100, 200, 400, 800, 1600, 3200, 1 << 30};
      for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
        double mask = 0, box = 0;
        int n = 0;
        for (const auto& p : observed_pairs) {
          if (p.truth_pixels < edges[b] || p.truth_pixels >= edges[b + 1]) continue;
          mask += p.mask_iou;
          box += p.box_iou;
          ++n;
        }
        if (n) std::printf("  observed truth %5d..%-5d px: %4d pairs, mask IoU %.3f, box IoU %.3f\n", edges[b],
                           edges[b + 1] - 1, n, mask / n, box / n);
      }
      if (show_edges) {
        edge_stats[0].Print("<200 px");
        edge_stats[1].Print("200..799 px");
        edge_stats[2].Print(">=800 px");
      }
      if (by_landmark) {
        struct Tally {
          int matched = 0;
          double iou = 0;
          double box_iou = 0;
          double left = 0, right = 0, top = 0, bottom = 0;  // summed box side offsets, ours - truth [px]
          std::map<int, int> truth_ids;
        };
        std::map<int, Tally> tally;
        for (const auto& p : observed_pairs) {
          Tally& t = tally[p.id];
          ++t.matched;
          t.iou += p.mask_iou;
          t.box_iou += p.box_iou;
          t.left += p.our_box.x - p.truth_box.x;
          t.right += (p.our_box.x + p.our_box.w) - (p.truth_box.x + p.truth_box.w);
          t.top += p.our_box.y - p.truth_box.y;
          t.bottom += (p.our_box.y + p.our_box.h) - (p.truth_box.y + p.truth_box.h);
          ++t.truth_ids[p.truth_id];
        }
        for (const auto& [id, count] : annotations_of) {
          const Tally& t = tally[id];
          std::string matched_ids;
          for (const auto& [truth_id, n] : t.truth_ids) matched_ids += fmt::format(" {}x{}", truth_id, n);
          const double n = std::max(t.matched, 1);
          std::printf("  landmark %d: %d annotations, %d matched (mask IoU %.3f, box IoU %.3f; box sides ours - "
                      "truth: left %+.1f right %+.1f top %+.1f bottom %+.1f px), %d unmatched; truth%s\n",
                      id, count, t.matched, t.iou / n, t.box_iou / n, t.left / n, t.right / n, t.top / n,
                      t.bottom / n, count - t.matched, matched_ids.empty() ? " none" : matched_ids.c_str());
        }
      }
      if (by_landmark) {
        std::printf("  unmatched annotations with at least half their pixels on one true landmark: %d of %d\n",
                    unmatched_on_truth, unmatched_seen);
      }
      std::vector<std::size_t> order(observed_pairs.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return observed_pairs[a].mask_iou < observed_pairs[b].mask_iou; });
      for (int k = 0; k < worst && k < static_cast<int>(order.size()); ++k) {
        const MatchedPair& p = observed_pairs[order[k]];
        std::printf("  worst: %s landmark %d: truth %d px, ours %d px, mask IoU %.3f, box IoU %.3f\n",
                    pair_where[order[k]].c_str(), p.id, p.truth_pixels, p.our_pixels, p.mask_iou, p.box_iou);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_label_accuracy: %s\n", e.what());
    return 1;
  }
  return 0;
}
