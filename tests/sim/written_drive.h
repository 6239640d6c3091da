#pragma once
// Test-side reading of a simulated drive from its files alone (calibration, OXTS, timestamps,
// scans, labels), written independently of the simulator's code so that consistency tests
// check the files, not the generator's memory.

#include "landmarker/core/atomic_file.h"
#include "landmarker/geo/geodetic.h"

#include <Eigen/Geometry>
#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace landmarker::sim::test_files {

namespace fs = std::filesystem;

inline std::map<std::string, std::vector<double>> ReadKeyValues(const fs::path& path) {
  std::map<std::string, std::vector<double>> out;
  std::istringstream lines(ReadFileToString(path));
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream values(line.substr(colon + 1));
    std::vector<double> v;
    double x = 0;
    while (values >> x) v.push_back(x);
    if (values.fail() && !values.eof()) v.clear();
    if (!v.empty()) out[line.substr(0, colon)] = v;
  }
  return out;
}

inline Eigen::Affine3d Rt(const std::vector<double>& r, const std::vector<double>& t) {
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  for (int i = 0; i < 9; ++i) a.linear()(i / 3, i % 3) = r[static_cast<std::size_t>(i)];
  a.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return a;
}

/// Parses "YYYY-MM-DD HH:MM:SS.fffffffff" into ns of the day plus a day number (enough to order
/// and subtract stamps of one drive).
inline std::int64_t ParseStamp(const std::string& line) {
  int y, mo, d, h, mi, s;
  char frac[16] = {};
  EXPECT_EQ(std::sscanf(line.c_str(), "%d-%d-%d %d:%d:%d.%9s", &y, &mo, &d, &h, &mi, &s, frac), 7) << line;
  EXPECT_EQ(std::strlen(frac), 9u) << line;
  // Monotone, not calendar-exact; counted from 2000 so that the ns fit in int64 (UBSan found
  // the overflow of counting from year 0).
  const std::int64_t days = (y - 2000) * 400LL + mo * 31LL + d;
  return ((days * 24 + h) * 60 + mi) * 60000000000LL + s * 1000000000LL + std::atoll(frac);
}

inline std::vector<std::int64_t> ReadStamps(const fs::path& path) {
  std::vector<std::int64_t> out;
  std::istringstream lines(ReadFileToString(path));
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) out.push_back(ParseStamp(line));
  }
  return out;
}

struct WrittenCalibration {
  Eigen::Matrix3d rect00;
  Eigen::Matrix<double, 3, 4> projection[4];
  Eigen::Affine3d cam0_from_velo;
  Eigen::Affine3d velo_from_imu;
  int width = 0, height = 0;
};

inline WrittenCalibration ReadCalibration(const fs::path& date_folder) {
  WrittenCalibration c;
  const auto cam = ReadKeyValues(date_folder / "calib_cam_to_cam.txt");
  const auto velo = ReadKeyValues(date_folder / "calib_velo_to_cam.txt");
  const auto imu = ReadKeyValues(date_folder / "calib_imu_to_velo.txt");
  for (int i = 0; i < 9; ++i) c.rect00(i / 3, i % 3) = cam.at("R_rect_00")[static_cast<std::size_t>(i)];
  for (int k = 0; k < 4; ++k) {
    const auto& p = cam.at("P_rect_0" + std::to_string(k));
    for (int i = 0; i < 12; ++i) c.projection[k](i / 4, i % 4) = p[static_cast<std::size_t>(i)];
  }
  c.width = static_cast<int>(cam.at("S_rect_02")[0]);
  c.height = static_cast<int>(cam.at("S_rect_02")[1]);
  c.cam0_from_velo = Rt(velo.at("R"), velo.at("T"));
  c.velo_from_imu = Rt(imu.at("R"), imu.at("T"));
  return c;
}

/// map_from_imu of every OXTS file: position in the ENU plane at the first fix, attitude
/// Rz(yaw) Ry(pitch) Rx(roll) in the fix's own level frame rotated into the map's axes.
inline std::vector<Eigen::Isometry3d> ReadOxtsPoses(const fs::path& drive, int frames, GeoPoint* origin) {
  std::vector<Eigen::Isometry3d> poses;
  GeoPoint first;
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%010d.txt", i);
    std::istringstream in(ReadFileToString(drive / "oxts" / "data" / name));
    std::vector<double> v;
    double x = 0;
    while (in >> x) v.push_back(x);
    EXPECT_EQ(v.size(), 30u) << name;
    const GeoPoint fix{v[0], v[1], v[2]};
    if (i == 0) first = fix;
    const GeographicLib::LocalCartesian frame(first.latitude, first.longitude, first.altitude);
    Eigen::Vector3d t;
    std::vector<double> m(9);
    frame.Forward(fix.latitude, fix.longitude, fix.altitude, t.x(), t.y(), t.z(), m);
    Eigen::Matrix3d map_from_level;
    for (int k = 0; k < 9; ++k) map_from_level(k / 3, k % 3) = m[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = map_from_level * r;
    pose.translation() = t;
    poses.push_back(pose);
  }
  if (origin) *origin = first;
  return poses;
}

template <class T>
std::vector<T> ReadBinary(const fs::path& path) {
  const std::string bytes = ReadFileToString(path);
  EXPECT_EQ(bytes.size() % sizeof(T), 0u) << path;
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

/// Linear position / slerp attitude between the two samples around t (extrapolating at the ends).
inline Eigen::Isometry3d PoseAt(const std::vector<Eigen::Isometry3d>& poses,
                                const std::vector<std::int64_t>& stamps, std::int64_t t) {
  std::size_t i = 0;
  while (i + 2 < stamps.size() && t > stamps[i + 1]) ++i;
  const double f = static_cast<double>(t - stamps[i]) / static_cast<double>(stamps[i + 1] - stamps[i]);
  const Eigen::Quaterniond qa(poses[i].linear()), qb(poses[i + 1].linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  // Slerp does not extrapolate; rotate by the fraction of the relative rotation instead.
  const Eigen::AngleAxisd delta(qa.inverse() * qb);
  out.linear() = (qa * Eigen::Quaterniond(Eigen::AngleAxisd(f * delta.angle(), delta.axis()))).toRotationMatrix();
  out.translation() = poses[i].translation() + f * (poses[i + 1].translation() - poses[i].translation());
  return out;
}

}  // namespace landmarker::sim::test_files
