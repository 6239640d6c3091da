#include "landmarker/sim/kitti_calibration.h"

#include <Eigen/SVD>
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace landmarker::sim {
namespace {

// KITTI 2011_09_26 (calib_cam_to_cam.txt etc.), as published.
const char* const kUnrectified[4][5] = {
    {"1.392000e+03 5.120000e+02",
     "9.842439e+02 0.000000e+00 6.900000e+02 0.000000e+00 9.808141e+02 2.331966e+02 0.000000e+00 0.000000e+00 1.000000e+00",
     "-3.728755e-01 2.037299e-01 2.219027e-03 1.383707e-03 -7.233722e-02",
     "1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00",
     "2.573699e-16 -1.059758e-16 1.614870e-16"},
    {"1.392000e+03 5.120000e+02",
     "9.895267e+02 0.000000e+00 7.020000e+02 0.000000e+00 9.878386e+02 2.455590e+02 0.000000e+00 0.000000e+00 1.000000e+00",
     "-3.644661e-01 1.790019e-01 1.148107e-03 -6.298563e-04 -5.314062e-02",
     "9.993513e-01 1.860866e-02 -3.083487e-02 -1.887662e-02 9.997863e-01 -8.421873e-03 3.067156e-02 8.998467e-03 9.994890e-01",
     "-5.370000e-01 4.822061e-03 -1.252488e-02"},
    {"1.392000e+03 5.120000e+02",
     "9.597910e+02 0.000000e+00 6.960217e+02 0.000000e+00 9.569251e+02 2.241806e+02 0.000000e+00 0.000000e+00 1.000000e+00",
     "-3.691481e-01 1.968681e-01 1.353473e-03 5.677587e-04 -6.770705e-02",
     "9.999758e-01 -5.267463e-03 -4.552439e-03 5.251945e-03 9.999804e-01 -3.413835e-03 4.570332e-03 3.389843e-03 9.999838e-01",
     "5.956621e-02 2.900141e-04 2.577209e-03"},
    {"1.392000e+03 5.120000e+02",
     "9.037596e+02 0.000000e+00 6.957519e+02 0.000000e+00 9.019653e+02 2.242509e+02 0.000000e+00 0.000000e+00 1.000000e+00",
     "-3.639558e-01 1.788651e-01 6.029694e-04 -3.922424e-04 -5.382460e-02",
     "9.995599e-01 1.699522e-02 -2.431313e-02 -1.704422e-02 9.998531e-01 -1.809756e-03 2.427880e-02 2.223358e-03 9.997028e-01",
     "-4.731050e-01 5.551470e-03 -5.250882e-03"}};

const double kRectRotation[4][9] = {
    {9.999239e-01, 9.837760e-03, -7.445048e-03, -9.869795e-03, 9.999421e-01, -4.278459e-03,
     7.402527e-03, 4.351614e-03, 9.999631e-01},
    {9.996878e-01, -8.976826e-03, 2.331651e-02, 8.876121e-03, 9.999508e-01, 4.418952e-03,
     -2.335503e-02, -4.210612e-03, 9.997184e-01},
    {9.998817e-01, 1.511453e-02, -2.841595e-03, -1.511724e-02, 9.998853e-01, -9.338510e-04,
     2.827154e-03, 9.766976e-04, 9.999955e-01},
    {9.998321e-01, -7.193136e-03, 1.685599e-02, 7.232804e-03, 9.999712e-01, -2.293585e-03,
     -1.683901e-02, 2.415116e-03, 9.998553e-01}};

const double kProjection[4][12] = {
    {7.215377e+02, 0, 6.095593e+02, 0, 0, 7.215377e+02, 1.728540e+02, 0, 0, 0, 1, 0},
    {7.215377e+02, 0, 6.095593e+02, -3.875744e+02, 0, 7.215377e+02, 1.728540e+02, 0, 0, 0, 1, 0},
    {7.215377e+02, 0, 6.095593e+02, 4.485728e+01, 0, 7.215377e+02, 1.728540e+02, 2.163791e-01, 0, 0,
     1, 2.745884e-03},
    {7.215377e+02, 0, 6.095593e+02, -3.395242e+02, 0, 7.215377e+02, 1.728540e+02, 2.199936e+00, 0, 0,
     1, 2.729905e-03}};

const double kVeloToCamR[9] = {7.533745e-03, -9.999714e-01, -6.166020e-04, 1.480249e-02, 7.280733e-04,
                               -9.998902e-01, 9.998621e-01, 7.523790e-03, 1.480755e-02};
const double kVeloToCamT[3] = {-4.069766e-03, -7.631618e-02, -2.717806e-01};
const double kImuToVeloR[9] = {9.999976e-01, 7.553071e-04, -2.035826e-03, -7.854027e-04, 9.998898e-01,
                               -1.482298e-02, 2.024406e-03, 1.482454e-02, 9.998881e-01};
const double kImuToVeloT[3] = {-8.086759e-01, 3.195559e-01, -7.997231e-01};

Eigen::Matrix3d RowMajor3(const double* v) {
  Eigen::Matrix3d m;
  m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  return m;
}

// The published rotations are rounded to 7 digits; make them exact rotations.
Eigen::Matrix3d Orthonormal(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

std::string Numbers(const double* v, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += fmt::format("{}{:.12e}", i ? " " : "", v[i]);
  return out;
}
std::string Numbers(const Eigen::Matrix3d& m) {
  double v[9];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v[3 * r + c] = m(r, c);
  }
  return Numbers(v, 9);
}
std::string Numbers(const Eigen::Matrix<double, 3, 4>& m) {
  double v[12];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) v[4 * r + c] = m(r, c);
  }
  return Numbers(v, 12);
}

// "key: numbers" lines -> values (the same reading every KITTI reader does).
std::map<std::string, std::vector<double>> ParseKeyValues(const std::string& text) {
  std::map<std::string, std::vector<double>> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream values(line.substr(colon + 1));
    std::vector<double> v;
    for (std::string token; values >> token;) {
      try {
        v.push_back(std::stod(token));
      } catch (const std::exception&) {
        v.clear();
        break;
      }
    }
    if (!v.empty()) out[line.substr(0, colon)] = v;
  }
  return out;
}

Eigen::Matrix3d Matrix3(const std::vector<double>& v) { return RowMajor3(v.data()); }

Eigen::Isometry3d Isometry(const std::vector<double>& r, const std::vector<double>& t) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = Matrix3(r);
  iso.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return iso;
}

}  // namespace

Eigen::Isometry3d SimCalibration::VeloFromRect() const {
  Eigen::Isometry3d rect_from_cam0_iso = Eigen::Isometry3d::Identity();
  rect_from_cam0_iso.linear() = rect_from_cam0;
  return (rect_from_cam0_iso * cam0_from_velo).inverse();
}

SimCalibration MakeSimCalibration(double image_scale, const std::string& calib_time) {
  const int width = static_cast<int>(std::lround(1242 * image_scale));
  const int height = static_cast<int>(std::lround(375 * image_scale));
  // Pixel centres at integers: u' + 0.5 = sx (u + 0.5), per axis.
  const double sx = width / 1242.0, sy = height / 375.0;
  Eigen::Matrix3d scale;
  scale << sx, 0, 0.5 * (sx - 1), 0, sy, 0.5 * (sy - 1), 0, 0, 1;

  std::string cam = fmt::format("calib_time: {}\ncorner_dist: 9.950000e-02\n", calib_time);
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix<double, 3, 4> p;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) p(r, c) = kProjection[i][4 * r + c];
    }
    p = scale * p;
    const Eigen::Matrix3d rect = Orthonormal(RowMajor3(kRectRotation[i]));
    const double size[2] = {static_cast<double>(width), static_cast<double>(height)};
    cam += fmt::format("S_{0:02d}: {1}\nK_{0:02d}: {2}\nD_{0:02d}: {3}\nR_{0:02d}: {4}\nT_{0:02d}: {5}\n",
                       i, kUnrectified[i][0], kUnrectified[i][1], kUnrectified[i][2], kUnrectified[i][3],
                       kUnrectified[i][4]);
    cam += fmt::format("S_rect_{0:02d}: {1}\nR_rect_{0:02d}: {2}\nP_rect_{0:02d}: {3}\n", i,
                       Numbers(size, 2), Numbers(rect), Numbers(p));
  }
  const std::string velo =
      fmt::format("calib_time: {}\nR: {}\nT: {}\ndelta_f: 0.000000e+00 0.000000e+00\n"
                  "delta_c: 0.000000e+00 0.000000e+00\n",
                  calib_time, Numbers(Orthonormal(RowMajor3(kVeloToCamR))), Numbers(kVeloToCamT, 3));
  const std::string imu = fmt::format("calib_time: {}\nR: {}\nT: {}\n", calib_time,
                                      Numbers(Orthonormal(RowMajor3(kImuToVeloR))),
                                      Numbers(kImuToVeloT, 3));

  // Parse the texts back: the simulator uses exactly what the files say.
  SimCalibration calib;
  calib.cam_to_cam_text = cam;
  calib.velo_to_cam_text = velo;
  calib.imu_to_velo_text = imu;
  const auto c = ParseKeyValues(cam);
  const auto v = ParseKeyValues(velo);
  const auto m = ParseKeyValues(imu);
  calib.width = static_cast<int>(c.at("S_rect_02")[0]);
  calib.height = static_cast<int>(c.at("S_rect_02")[1]);
  calib.rect_from_cam0 = Matrix3(c.at("R_rect_00"));
  for (int i = 0; i < 4; ++i) {
    const auto& p = c.at(fmt::format("P_rect_{:02d}", i));
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 4; ++col) calib.projection[static_cast<std::size_t>(i)](r, col) = p[static_cast<std::size_t>(4 * r + col)];
    }
  }
  calib.cam0_from_velo = Isometry(v.at("R"), v.at("T"));
  calib.velo_from_imu = Isometry(m.at("R"), m.at("T"));
  return calib;
}

}  // namespace landmarker::sim
