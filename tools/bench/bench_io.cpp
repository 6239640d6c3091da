// bench_io: points per second of every cloud reader (and writer) on generated files, with PCL's
// loadPCDFile / PLYReader side by side. Files are written to a temporary folder (page cache hot,
// so this measures the parser, not the disk) and removed at the end.
//
// usage: bench_io [--points N] [--text-points N] [--repeats R] [--dir DIR] [--reuse-memory]
//
// --reuse-memory keeps freed memory in the process (glibc: no mmap, no trim), so the repeated
// reads write into pages that are already mapped: the parser's own speed. Without it every read
// gets fresh pages from the kernel, which is how a one-shot command runs (and on a VM the
// first touch of fresh memory can cost more than the parsing).
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"

#include <fcntl.h>
#include <malloc.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using landmarker::PointCloud;

struct Timing {
  double wall = 1e300;  ///< best wall-clock time [s]
  double cpu = 1e300;   ///< best process CPU time (user + system) [s]: stable on a busy machine
};

double CpuNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Timing Seconds(const std::function<void()>& f, int repeats) {
  Timing best;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuNow();
    f();
    best.cpu = std::min(best.cpu, CpuNow() - c0);
    best.wall = std::min(
        best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void Report(const char* what, std::size_t points, const fs::path& file, Timing t) {
  const double mb = static_cast<double>(fs::file_size(file)) / 1e6;
  std::printf(
      "%-42s %9zu pts %7.1f MB | wall %7.3f s %7.1f Mpts/s %6.0f MB/s | cpu %7.3f s %7.1f Mpts/s\n",
      what, points, mb, t.wall, static_cast<double>(points) / t.wall / 1e6, mb / t.wall, t.cpu,
      static_cast<double>(points) / t.cpu / 1e6);
}

PointCloud MakeCloud(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> xy(-80.0f, 80.0f), z(-3.0f, 20.0f), i(0.0f, 1.0f);
  PointCloud c;
  c.points.resize(n);
  c.intensity.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    c.points[k] = Eigen::Vector3f(xy(rng), xy(rng), z(rng));
    c.intensity[k] = i(rng);
  }
  return c;
}

/// LAS 1.2 point format 1 (28-byte records), written by hand: we have no LAS writer.
void WriteLas(const fs::path& path, const PointCloud& c) {
  std::string h(227, '\0');
  auto set = [&](std::size_t at, auto v) { std::memcpy(h.data() + at, &v, sizeof(v)); };
  std::memcpy(h.data(), "LASF", 4);
  h[24] = 1;
  h[25] = 2;
  set(94, std::uint16_t{227});
  set(96, std::uint32_t{227});
  h[104] = 1;
  set(105, std::uint16_t{28});
  set(107, static_cast<std::uint32_t>(c.size()));
  for (int k = 0; k < 3; ++k) {
    set(131 + 8 * static_cast<std::size_t>(k), 0.001);
    set(155 + 8 * static_cast<std::size_t>(k), k == 0 ? 500000.0 : k == 1 ? 5400000.0 : 0.0);
  }
  std::ofstream out(path, std::ios::binary);
  out.write(h.data(), static_cast<std::streamsize>(h.size()));
  std::vector<char> rec(28 * 65536);
  for (std::size_t begin = 0; begin < c.size(); begin += 65536) {
    const std::size_t m = std::min<std::size_t>(65536, c.size() - begin);
    for (std::size_t i = 0; i < m; ++i) {
      char* r = rec.data() + 28 * i;
      std::memset(r, 0, 28);
      for (int k = 0; k < 3; ++k) {
        const auto v = static_cast<std::int32_t>(std::lround(c.points[begin + i][k] * 1000.0));
        std::memcpy(r + 4 * k, &v, 4);
      }
      const auto intensity = static_cast<std::uint16_t>(c.intensity[begin + i] * 65535.0f);
      std::memcpy(r + 12, &intensity, 2);
      r[15] = 2;
      const double t = static_cast<double>(begin + i) * 1e-6;
      std::memcpy(r + 20, &t, 8);
    }
    out.write(rec.data(), static_cast<std::streamsize>(28 * m));
  }
}

/// Reference for "memory speed": map the file and read every byte (no parsing, no output).
std::uint64_t TouchMapped(const fs::path& path) {
  const int fd = open(path.c_str(), O_RDONLY);
  const std::size_t n = fs::file_size(path);
  void* p = mmap(nullptr, n, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  close(fd);
  std::uint64_t sum = 0;
  const auto* bytes = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i + 8 <= n; i += 8) {
    std::uint64_t v;
    std::memcpy(&v, bytes + i, 8);
    sum += v;
  }
  munmap(p, n);
  return sum;
}

/// Reference: map the file and copy it into fresh memory (what any reader must at least do).
std::size_t CopyMapped(const fs::path& path) {
  const int fd = open(path.c_str(), O_RDONLY);
  const std::size_t n = fs::file_size(path);
  void* p = mmap(nullptr, n, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  close(fd);
  std::vector<char> copy(n);
  std::memcpy(copy.data(), p, n);
  munmap(p, n);
  return copy.size() + static_cast<std::size_t>(copy[n / 2]);
}

void WriteXyz(const fs::path& path, const PointCloud& c) {
  std::ofstream out(path);
  char line[128];
  for (std::size_t i = 0; i < c.size(); ++i) {
    const int n = std::snprintf(line, sizeof(line), "%.4f %.4f %.4f %.3f\n", c.points[i].x(),
                                c.points[i].y(), c.points[i].z(), c.intensity[i]);
    out.write(line, n);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t points = 10'000'000;
  std::size_t text_points = 2'000'000;
  int repeats = 3;
  fs::path dir = fs::temp_directory_path() / ("landmarker_bench_io-" + std::to_string(getpid()));
  bool reuse_memory = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--reuse-memory") {
      reuse_memory = true;
    } else if (a == "--points" && has_value) {
      points = std::stoull(argv[++i]);
    } else if (a == "--text-points" && has_value) {
      text_points = std::stoull(argv[++i]);
    } else if (a == "--repeats" && has_value) {
      repeats = std::stoi(argv[++i]);
    } else if (a == "--dir" && has_value) {
      dir = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: bench_io [--points N] [--text-points N] [--repeats R] [--dir DIR] "
                   "[--reuse-memory]\n");
      return 2;
    }
  }
  landmarker::SetLogLevel(landmarker::LogLevel::kWarn);
  if (reuse_memory) {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
  fs::create_directories(dir);
  std::printf("bench_io: %zu points (text formats %zu), best of %d, %s memory, files in %s\n\n",
              points, text_points, repeats, reuse_memory ? "reused" : "fresh",
              dir.string().c_str());

  const PointCloud cloud = MakeCloud(points, 1);
  const PointCloud small = MakeCloud(text_points, 2);
  const fs::path pcd = dir / "cloud.pcd", pcdc = dir / "cloud_compressed.pcd",
                 bin = dir / "cloud.bin", ply = dir / "cloud.ply", las = dir / "cloud.las",
                 xyz = dir / "cloud.xyz", pcda = dir / "cloud_ascii.pcd";
  landmarker::CloudWriteOptions binary, compressed, ascii;
  compressed.pcd_encoding = "binary_compressed";
  ascii.pcd_encoding = "ascii";

  std::printf("writers\n");
  Report("write PCD binary", points, pcd, Seconds([&] { WriteCloud(pcd, cloud, binary); }, 1));
  Report("write PCD binary_compressed", points, pcdc,
         Seconds([&] { WriteCloud(pcdc, cloud, compressed); }, 1));
  Report("write KITTI .bin", points, bin, Seconds([&] { WriteCloud(bin, cloud); }, 1));
  Report("write PLY binary_little_endian", points, ply,
         Seconds([&] { WriteCloud(ply, cloud); }, 1));
  Report("write PCD ascii", text_points, pcda, Seconds([&] { WriteCloud(pcda, small, ascii); }, 1));
  WriteLas(las, cloud);
  WriteXyz(xyz, small);

  std::printf("\nreference (no parsing)\n");
  {
    std::uint64_t sink = 0;
    Report("mmap + read every byte of the binary PCD", points, pcd,
           Seconds([&] { sink += TouchMapped(pcd); }, repeats));
    Report("mmap + memcpy into fresh memory", points, pcd,
           Seconds([&] { sink += CopyMapped(pcd); }, repeats));
    if (sink == 42) std::printf(" ");
  }

  std::printf("\nreaders\n");
  auto ours = [&](const char* what, const fs::path& f, std::size_t n) {
    std::size_t got = 0;
    const Timing s = Seconds([&] { got = landmarker::ReadCloud(f).size(); }, repeats);
    if (got != n) std::printf("!! %s read %zu points, expected %zu\n", what, got, n);
    Report(what, n, f, s);
  };
  ours("landmarker PCD binary (x y z intensity)", pcd, points);
  {
    pcl::PointCloud<pcl::PointXYZI> pc;
    Report("PCL loadPCDFile binary (PointXYZI)", points, pcd,
           Seconds([&] { pcl::io::loadPCDFile(pcd.string(), pc); }, repeats));
  }
  ours("landmarker PCD binary_compressed", pcdc, points);
  {
    pcl::PointCloud<pcl::PointXYZI> pc;
    Report("PCL loadPCDFile binary_compressed", points, pcdc,
           Seconds([&] { pcl::io::loadPCDFile(pcdc.string(), pc); }, repeats));
  }
  ours("landmarker KITTI .bin", bin, points);
  ours("landmarker PLY binary_little_endian", ply, points);
  {
    pcl::PointCloud<pcl::PointXYZI> pc;
    pcl::PLYReader reader;
    Report("PCL PLYReader binary_little_endian", points, ply,
           Seconds([&] { reader.read(ply.string(), pc); }, 1));
  }
  ours("landmarker LAS 1.2 format 1 (shifted)", las, points);
  ours("landmarker PCD ascii", pcda, text_points);
  {
    pcl::PointCloud<pcl::PointXYZI> pc;
    Report("PCL loadPCDFile ascii", text_points, pcda,
           Seconds([&] { pcl::io::loadPCDFile(pcda.string(), pc); }, 1));
  }
  ours("landmarker XYZ text", xyz, text_points);

  fs::remove_all(dir);
  return 0;
}
