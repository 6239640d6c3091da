// bench_label: labelling speed on a synthetic street of ~1M map points and ~100 landmarks
// (60 poles, 40 trees, parked cars, facades, ground), seen by a KITTI-like camera (1242 x 375)
// driving down the street. Reports the time per stage and frames per second per camera, for
// LabelFrame alone and with the COCO polygon/RLE conversion (PNG encoding is not included).
//
// usage: bench_label [--frames N] [--method hull|points] [--shape concave|convex]
//                    [--thin-part-radius M]  (projection.thin_part_radius_m; 0 = no thin parts)
//                    [--top-extension F] [--point-extent F]  (projection.top_extension, point_extent)
//                    [--stem-silhouette 0|1]  (projection.stem_silhouette)
//                    [--stem-points-margin M]  (projection.stem_points_margin_m; < 0 = off)
#include "landmarker/export/polygon.h"
#include "landmarker/export/rle.h"
#include "landmarker/projection/frame_labeller.h"

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

using namespace landmarker;

namespace {

struct Street {
  PointCloud map;
  LandmarkSet landmarks;
};

// Points on a jittered grid over a parametric patch: p(s, t) for s in [0, S], t in [0, T].
template <class F>
void Patch(double S, double T, double spacing, std::mt19937_64& rng, std::uint32_t label, F&& at,
           PointCloud& out) {
  std::uniform_real_distribution<double> jitter(-0.3 * spacing, 0.3 * spacing);
  for (double s = 0.5 * spacing; s < S; s += spacing) {
    for (double t = 0.5 * spacing; t < T; t += spacing) {
      out.points.push_back(at(s + jitter(rng), t + jitter(rng)).template cast<float>());
      out.label.push_back(label << 16);
    }
  }
}

Street MakeStreet(double length) {
  Street st;
  std::mt19937_64 rng(42);
  auto& map = st.map;
  // Ground and facades.
  Patch(length, 26.0, 0.15, rng, 0, [](double s, double t) { return Eigen::Vector3d(s, t - 13.0, 0.0); }, map);
  for (double side : {-13.0, 13.0}) {
    Patch(length, 10.0, 0.2, rng, 0, [&](double s, double t) { return Eigen::Vector3d(s, side, t); }, map);
  }
  // Parked cars: boxes 4 x 1.8 x 1.5 along both kerbs.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 40; ++c) {
    const double x = 5.0 + c * (length - 10.0) / 40.0 + 3.0 * unit(rng);
    const double y = (c % 2 ? 1 : -1) * 6.5;
    const double x0 = x, y0 = y - 0.9, z1 = 1.5;
    Patch(4.0, z1, 0.1, rng, 0, [&](double s, double t) { return Eigen::Vector3d(x0 + s, y0, t); }, map);
    Patch(4.0, z1, 0.1, rng, 0, [&](double s, double t) { return Eigen::Vector3d(x0 + s, y0 + 1.8, t); }, map);
    Patch(1.8, z1, 0.1, rng, 0, [&](double s, double t) { return Eigen::Vector3d(x0, y0 + s, t); }, map);
    Patch(1.8, z1, 0.1, rng, 0, [&](double s, double t) { return Eigen::Vector3d(x0 + 4.0, y0 + s, t); }, map);
    Patch(4.0, 1.8, 0.1, rng, 0, [&](double s, double t) { return Eigen::Vector3d(x0 + s, y0 + t, z1); }, map);
  }
  // Landmarks: poles and trees alternating along both sides.
  int id = 1;
  for (int k = 0; k < 100; ++k) {
    const double x = 4.0 + k * (length - 8.0) / 100.0;
    const double y = (k % 2 ? 1 : -1) * (8.0 + 1.5 * unit(rng));
    Landmark l;
    l.id = id++;
    l.base = {x, y, 0.0};
    const bool tree = k % 5 >= 3;  // 60 poles, 40 trees
    const auto label = static_cast<std::uint32_t>(l.id);
    if (!tree) {
      const double r = 0.1, h = 6.0;
      Patch(2 * M_PI * r, h, 0.05, rng, label, [&](double s, double z) {
        return Eigen::Vector3d(x + r * std::cos(s / r), y + r * std::sin(s / r), z);
      }, map);
      l.class_name = "pole";
      l.height = h;
      l.diameter = 2 * r;
    } else {
      const double rt = 0.2, ht = 3.0, rc = 2.2, zc = 4.8;
      Patch(2 * M_PI * rt, ht, 0.06, rng, label, [&](double s, double z) {
        return Eigen::Vector3d(x + rt * std::cos(s / rt), y + rt * std::sin(s / rt), z);
      }, map);
      Patch(2 * M_PI, M_PI, 0.07, rng, label, [&](double a, double b) {
        return Eigen::Vector3d(x + rc * std::sin(b) * std::cos(a), y + rc * std::sin(b) * std::sin(a),
                               zc + rc * std::cos(b));
      }, map);
      l.class_name = "tree";
      l.height = zc + rc;
      l.diameter = 2 * rc;
    }
    l.centroid = l.base + Eigen::Vector3d(0, 0, 0.5 * l.height);
    st.landmarks.landmarks.push_back(l);
  }
  return st;
}

CameraModel KittiCamera() {
  CameraModel c;
  c.name = "image_02";
  c.width = 1242;
  c.height = 375;
  c.K << 721.5, 0, 609.6, 0, 721.5, 172.9, 0, 0, 1;
  return c;
}

Eigen::Isometry3d CameraAt(double x) {
  Eigen::Matrix3d map_from_cam;
  map_from_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = map_from_cam;
  pose.translation() = Eigen::Vector3d(x, -2.0, 1.65);
  return pose.inverse();
}

// CPU time of the whole process [ms]: with OMP_NUM_THREADS=1 on a busy machine this is the
// work done, unlike wall time.
double CpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double Ms(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 100;
  ProjectionOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--method")) options.mask_method = argv[i + 1];
    if (!std::strcmp(argv[i], "--shape")) options.hull_shape = argv[i + 1];
    if (!std::strcmp(argv[i], "--thin-part-radius")) options.thin_part_radius_m = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--top-extension")) options.top_extension = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--point-extent")) options.point_extent = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--stem-silhouette")) options.stem_silhouette = std::atoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--stem-points-margin")) options.stem_points_margin_m = std::atof(argv[i + 1]);
  }
  const double length = 400.0;
  auto t = std::chrono::steady_clock::now();
  const Street street = MakeStreet(length);
  std::printf("street: %zu map points, %zu landmarks (generated in %.0f ms)\n", street.map.size(),
              street.landmarks.landmarks.size(), Ms(t));
  t = std::chrono::steady_clock::now();
  const MapIndex index = BuildMapIndex(street.map, options);
  const double index_ms = Ms(t);
  t = std::chrono::steady_clock::now();
  const LandmarkScene scene = BuildLandmarkScene(street.landmarks, street.map, index, nullptr, options);
  std::printf("index: %zu cells, median footprint %.3f m, %.0f ms; landmark points (%s) %.0f ms\n",
              index.cells.size(), index.median_footprint, index_ms, scene.source.c_str(), Ms(t));
  std::printf("threads: %d, mask method %s/%s\n", omp_get_max_threads(), options.mask_method.c_str(),
              options.hull_shape.c_str());

  const CameraModel camera = KittiCamera();
  double depth_ms = 0, vis_ms = 0, masks_ms = 0, total_ms = 0, polygon_ms = 0, rle_ms = 0;
  double cpu_ms = 0;
  std::size_t instances = 0, tested = 0, drawn = 0;
  for (int f = 0; f < frames; ++f) {
    const double x = 10.0 + (length - 20.0) * f / std::max(1, frames - 1);
    t = std::chrono::steady_clock::now();
    const double cpu0 = CpuMs();
    const FrameLabels labels = LabelFrame({index, scene, camera, CameraAt(x)}, options);
    cpu_ms += CpuMs() - cpu0;
    total_ms += Ms(t);
    depth_ms += labels.timings.depth_ms;
    vis_ms += labels.timings.landmarks_ms;
    masks_ms += labels.timings.overlap_ms;
    instances += labels.instances.size();
    tested += labels.depth_stats.points_tested;
    drawn += labels.depth_stats.points_drawn;
    t = std::chrono::steady_clock::now();
    std::size_t vertices = 0;
    for (const auto& inst : labels.instances) {
      for (const auto& p : MaskToPolygons(inst.mask)) vertices += p.size();
    }
    polygon_ms += Ms(t);
    t = std::chrono::steady_clock::now();
    for (const auto& inst : labels.instances) {
      volatile std::size_t n = RleToString(EncodeRle(inst.FullMask(camera.width, camera.height))).size();
      (void)n;
    }
    rle_ms += Ms(t);
    (void)vertices;
  }
  const double n = frames;
  std::printf("per frame: depth %.2f ms, landmarks %.2f ms, overlaps %.2f ms, LabelFrame %.2f ms\n",
              depth_ms / n, vis_ms / n, masks_ms / n, total_ms / n);
  std::printf("per frame: %.1f instances, %.0f points tested, %.0f drawn\n", instances / n,
              tested / n, drawn / n);
  std::printf("COCO conversion per frame: polygons %.2f ms, RLE (full-image masks) %.2f ms\n",
              polygon_ms / n, rle_ms / n);
  std::printf("frames/s per camera: %.1f (LabelFrame), %.1f (with polygons)\n", 1000.0 * n / total_ms,
              1000.0 * n / (total_ms + polygon_ms));
  std::printf("CPU time per frame (all threads): %.2f ms\n", cpu_ms / n);
  return 0;
}
