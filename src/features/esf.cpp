// ESF as described by Wohlkinger & Vincze (2011), with the constants of the authors' reference
// implementation (voxel grid of 64^3 over the centroid-centred bounding sphere, 3x3x3 dilation of
// occupied voxels, line classes by the count of occupied voxels on the line, weights per
// histogram). Every loop is bounded by the input size or the attempt budget.
#include "landmarker/features/esf.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace landmarker {
namespace {

constexpr int kGrid = 64;
constexpr int kHalfGrid = kGrid / 2;
constexpr int kBins = kEsfBinsPerHistogram;
constexpr int kMaxAttemptsPerSample = 20;
// Triplets whose squared area (Heron, in voxel units) is at most this are too thin to describe.
constexpr float kMinSquaredArea = 0.001f;

enum LineClass : std::uint8_t { kIn = 0, kOut = 1, kMixed = 2 };

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t HashPoints(const std::vector<Eigen::Vector3f>& points) {
  std::uint64_t h = 0xCBF29CE484222325ull ^ points.size();
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t bits;
      std::memcpy(&bits, &p[k], sizeof bits);
      h = (h ^ bits) * 0x100000001B3ull;
    }
  }
  return h;
}

int Cell(float x) { return std::clamp(static_cast<int>(std::floor(x)) + kHalfGrid, 0, kGrid - 1); }

int Bin(float unit_value) {
  return std::clamp(static_cast<int>(std::lround(unit_value * (kBins - 1))), 0, kBins - 1);
}

class VoxelGrid {
 public:
  VoxelGrid() : occupied_(static_cast<std::size_t>(kGrid) * kGrid * kGrid, 0) {}

  // Marks each point's voxel and its 26 neighbours, as the reference does, so that a sparse
  // surface still reads as a closed surface along a line.
  void AddDilated(const Eigen::Vector3i& c) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const int x = c.x() + dx, y = c.y() + dy, z = c.z() + dz;
          if (x < 0 || y < 0 || z < 0 || x >= kGrid || y >= kGrid || z >= kGrid) continue;
          occupied_[Index(x, y, z)] = 1;
        }
      }
    }
  }
  bool Occupied(int x, int y, int z) const { return occupied_[Index(x, y, z)] != 0; }

 private:
  static std::size_t Index(int x, int y, int z) {
    return (static_cast<std::size_t>(x) * kGrid + y) * kGrid + z;
  }
  std::vector<std::uint8_t> occupied_;
};

struct LineTrace {
  int voxels = 0;    // voxels visited
  int occupied = 0;  // of which occupied
  LineClass line_class = kOut;
  float ratio = 0.0f;  // occupied / visited, for mixed lines
};

// Walks the voxels from `a` towards `b` (the start voxel included, the end voxel not, as in the
// reference; a single voxel when both coincide), rounding each step's position in 32.32 fixed
// point so the walk needs no division per voxel.
LineTrace Trace(const VoxelGrid& grid, const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  const Eigen::Vector3i d = b - a;
  const int n = d.cwiseAbs().maxCoeff();
  LineTrace t;
  if (n == 0) {
    t.voxels = 1;
    t.occupied = grid.Occupied(a.x(), a.y(), a.z()) ? 1 : 0;
  } else {
    constexpr int kShift = 32;
    std::int64_t pos[3], step[3];
    for (int k = 0; k < 3; ++k) {
      pos[k] = (static_cast<std::int64_t>(a[k]) << kShift) + (std::int64_t{1} << (kShift - 1));
      step[k] = (static_cast<std::int64_t>(d[k]) << kShift) / n;
    }
    for (int i = 0; i < n; ++i) {
      t.occupied += grid.Occupied(static_cast<int>(pos[0] >> kShift), static_cast<int>(pos[1] >> kShift),
                                  static_cast<int>(pos[2] >> kShift))
                        ? 1
                        : 0;
      for (int k = 0; k < 3; ++k) pos[k] += step[k];
    }
    t.voxels = n;
  }
  if (t.occupied >= t.voxels - 1) {
    t.line_class = kIn;
  } else if (t.occupied <= 7) {
    t.line_class = kOut;
  } else {
    t.line_class = kMixed;
    t.ratio = static_cast<float>(t.occupied) / static_cast<float>(t.voxels);
  }
  return t;
}

// Folded angle between two unit vectors mapped to [0, 1] (0 = parallel, 1 = perpendicular).
float FoldedAngle(const Eigen::Vector3f& u, const Eigen::Vector3f& v) {
  const float c = std::clamp(std::abs(u.dot(v)), 0.0f, 1.0f);
  return std::acos(c) / static_cast<float>(M_PI / 2.0);
}

bool AllOnOneLine(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& centroid) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>() - centroid;
    cov += q * q.transpose();
  }
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();
  return l[1] <= 1e-12 * l[2];  // ascending: l[2] is the largest
}

struct Triplet {
  float d2[3];
  LineClass d2_class[3];
  float d3;
  LineClass d3_class;
};

}  // namespace

EsfResult ComputeEsf(const std::vector<Eigen::Vector3f>& points, const EsfOptions& options) {
  EsfResult result;
  const std::size_t n = points.size();
  if (n < 3 || options.samples <= 0) return result;

  // Centre on the centroid and scale the bounding sphere to the grid's half size.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p.cast<double>();
  centroid /= static_cast<double>(n);
  double max_distance = 0.0;
  for (const auto& p : points) max_distance = std::max(max_distance, (p.cast<double>() - centroid).norm());
  if (!(max_distance > 0.0) || !std::isfinite(max_distance)) return result;
  if (AllOnOneLine(points, centroid)) return result;
  const double scale = kHalfGrid / max_distance;

  std::vector<Eigen::Vector3f> local(n);
  std::vector<Eigen::Vector3i> cells(n);
  VoxelGrid grid;
  for (std::size_t i = 0; i < n; ++i) {
    local[i] = ((points[i].cast<double>() - centroid) * scale).cast<float>();
    cells[i] = Eigen::Vector3i(Cell(local[i].x()), Cell(local[i].y()), Cell(local[i].z()));
    grid.AddDilated(cells[i]);
  }

  std::uint64_t seed = options.seed;
  if (options.seed_from_content) seed ^= HashPoints(points);
  std::mt19937_64 rng(SplitMix64(seed));

  float a3[3][kBins] = {};  // angle histograms per triplet class, weighted by opposite line length
  float mixed_ratio[kBins] = {};
  std::vector<Triplet> triplets;
  triplets.reserve(static_cast<std::size_t>(options.samples));
  const long long max_attempts = static_cast<long long>(options.samples) * kMaxAttemptsPerSample;
  long long attempts = 0;
  while (static_cast<int>(triplets.size()) < options.samples && attempts < max_attempts) {
    ++attempts;
    const std::size_t i1 = rng() % n, i2 = rng() % n, i3 = rng() % n;
    if (i1 == i2 || i1 == i3 || i2 == i3) continue;
    const Eigen::Vector3f& p1 = local[i1];
    const Eigen::Vector3f& p2 = local[i2];
    const Eigen::Vector3f& p3 = local[i3];
    const Eigen::Vector3f v21 = p2 - p1, v31 = p3 - p1, v23 = p2 - p3;
    const float a = v21.norm(), b = v31.norm(), c = v23.norm();
    const float s = 0.5f * (a + b + c);
    const float squared_area = s * (s - a) * (s - b) * (s - c);
    if (!(squared_area > kMinSquaredArea)) continue;

    // Folded angles at p1, p3 and p2; each is weighted by the voxel length of the opposite side.
    const int th1 = Bin(FoldedAngle(v21 / a, v31 / b));
    const int th2 = Bin(FoldedAngle(v23 / c, v31 / b));
    const int th3 = Bin(FoldedAngle(v23 / c, v21 / a));

    const LineTrace l12 = Trace(grid, cells[i1], cells[i2]);
    const LineTrace l13 = Trace(grid, cells[i1], cells[i3]);
    const LineTrace l23 = Trace(grid, cells[i2], cells[i3]);
    Triplet t;
    t.d2[0] = a, t.d2[1] = b, t.d2[2] = c;
    t.d2_class[0] = l12.line_class, t.d2_class[1] = l13.line_class, t.d2_class[2] = l23.line_class;
    for (const LineTrace* l : {&l12, &l13, &l23}) {
      if (l->line_class == kMixed) mixed_ratio[Bin(l->ratio)] += 1.0f;
    }
    t.d3 = std::sqrt(std::sqrt(squared_area));

    const int occupied = l12.occupied + l13.occupied + l23.occupied;
    const int voxels = l12.voxels + l13.voxels + l23.voxels;
    if (occupied <= 21) {
      t.d3_class = kOut;
    } else if (voxels - occupied < 4) {
      t.d3_class = kIn;
    } else {
      t.d3_class = kMixed;
    }
    float* angle_hist = a3[t.d3_class];
    angle_hist[th1] += static_cast<float>(l23.voxels) / 32.0f;
    angle_hist[th2] += static_cast<float>(l12.voxels) / 32.0f;
    angle_hist[th3] += static_cast<float>(l13.voxels) / 32.0f;
    triplets.push_back(t);
  }
  result.attempts = static_cast<int>(attempts);
  result.triplets = static_cast<int>(triplets.size());
  if (triplets.empty()) return result;

  float max_d2 = 0.0f, max_d3 = 0.0f;
  for (const Triplet& t : triplets) {
    max_d2 = std::max({max_d2, t.d2[0], t.d2[1], t.d2[2]});
    max_d3 = std::max(max_d3, t.d3);
  }
  float d2[3][kBins] = {};
  float d3[3][kBins] = {};
  for (const Triplet& t : triplets) {
    for (int k = 0; k < 3; ++k) d2[t.d2_class[k]][Bin(t.d2[k] / max_d2)] += 1.0f;
    d3[t.d3_class][Bin(t.d3 / max_d3)] += 1.0f;
  }

  // Reference order and weights: A3 in/out/mixed, D3 in/out/mixed, D2 in/out/mixed, ratio.
  const float* parts[kEsfHistograms] = {a3[kIn], a3[kOut], a3[kMixed], d3[kIn],    d3[kOut],
                                        d3[kMixed], d2[kIn], d2[kOut], d2[kMixed], mixed_ratio};
  constexpr float kWeights[kEsfHistograms] = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f,
                                              1.0f, 0.5f, 2.0f, 2.0f, 1.0f};
  double sum = 0.0;
  for (int h = 0; h < kEsfHistograms; ++h) {
    for (int i = 0; i < kBins; ++i) {
      const float v = parts[h][i] * kWeights[h];
      result.histogram[static_cast<std::size_t>(h * kBins + i)] = v;
      sum += v;
    }
  }
  if (sum > 0.0) {
    for (float& v : result.histogram) v = static_cast<float>(v / sum);
    result.valid = true;
  }
  return result;
}

}  // namespace landmarker
