// Every real cloud under ../shared/data read by us and by an independent reader: PCL for PCD
// and PLY (every field of every point compared), the raw float32 records for KITTI/nuScenes
// .bin, and iostream parsing for the DALES .xyz files.
#include "io_test_helpers.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <fstream>
#include <map>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> FilesUnder(const fs::path& dir, const std::vector<std::string>& extensions) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

double PclValue(const pcl::PCLPointCloud2& pc, std::size_t point, const pcl::PCLPointField& f) {
  const std::uint8_t* p = pc.data.data() + point * pc.point_step + f.offset;
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return static_cast<double>(v);
  };
  switch (f.datatype) {
    case pcl::PCLPointField::INT8:
      return load(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return load(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return load(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return load(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return load(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return load(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32:
      return load(float{});
    case pcl::PCLPointField::FLOAT64:
      return load(double{});
    default:
      ADD_FAILURE() << "unexpected PCL datatype " << int{f.datatype};
      return 0;
  }
}

/// Our value of the field called `name` for point i (nullopt when we have no such channel).
std::optional<double> OurValue(const PointCloud& c, const std::string& name, std::size_t i) {
  if (name == "x") return c.points[i].x();
  if (name == "y") return c.points[i].y();
  if (name == "z") return c.points[i].z();
  if (name == "intensity" && c.has_intensity()) return c.intensity[i];
  if ((name == "timestamp" || name == "time" || name == "t") && c.has_time()) return c.time[i];
  if ((name == "ring" || name == "laser_number") && c.has_ring()) return c.ring[i];
  if (name == "label" && c.has_label()) return c.label[i];
  for (const auto& e : c.extra) {
    if (e.name == name) return e.values[i];
  }
  return std::nullopt;
}

/// Compares every field of every finite PCL point with ours (same order, NaN points skipped).
void ExpectSameAsPcl(const fs::path& path, const pcl::PCLPointCloud2& pc) {
  SCOPED_TRACE(path.string());
  const CloudReadResult r = ReadCloudFile(path);
  ASSERT_EQ(r.points_in_file, static_cast<std::uint64_t>(pc.width) * pc.height);
  EXPECT_EQ(r.cloud.origin, Eigen::Vector3d::Zero());
  std::map<std::string, const pcl::PCLPointField*> fields;
  for (const auto& f : pc.fields) fields.emplace(f.name, &f);  // first of a repeated name
  ASSERT_TRUE(fields.count("x") && fields.count("y") && fields.count("z"));
  std::size_t ours = 0;
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < r.points_in_file; ++i) {
    const double x = PclValue(pc, i, *fields["x"]);
    const double y = PclValue(pc, i, *fields["y"]);
    const double z = PclValue(pc, i, *fields["z"]);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
    ASSERT_LT(ours, r.cloud.size());
    for (const auto& [name, field] : fields) {
      if (field->count != 1) continue;
      const auto mine = OurValue(r.cloud, name, ours);
      ASSERT_TRUE(mine.has_value()) << "we have no channel for field " << name;
      const double theirs = PclValue(pc, i, *field);
      const bool same = name == "x" || name == "y" || name == "z" || name == "intensity"
                            ? static_cast<float>(theirs) == static_cast<float>(*mine)
                            : theirs == *mine || static_cast<float>(theirs) == *mine;
      if (!same && ++mismatches < 5) {
        ADD_FAILURE() << "point " << i << " field " << name << ": PCL " << theirs << ", ours "
                      << *mine;
      }
    }
    ++ours;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(ours, r.cloud.size());
  EXPECT_EQ(r.invalid_points, r.points_in_file - ours);
}

TEST(RealData, EveryPcdAgreesWithPcl) {
  LANDMARKER_REQUIRE_DATA(dir, "pcd_formats");
  auto files = FilesUnder(dir, {".pcd"});
  files.push_back(test::DataPath("pjlab_manual/0.pcd"));
  ASSERT_GE(files.size(), 10u);
  for (const auto& path : files) {
    pcl::PCLPointCloud2 pc;
    ASSERT_EQ(pcl::io::loadPCDFile(path.string(), pc), 0) << path;
    ExpectSameAsPcl(path, pc);
  }
}

TEST(RealData, EveryPlyAgreesWithPcl) {
  LANDMARKER_REQUIRE_DATA(dir, "pcd_formats");
  const auto files = FilesUnder(dir, {".ply"});
  ASSERT_GE(files.size(), 1u);
  for (const auto& path : files) {
    pcl::PCLPointCloud2 pc;
    pcl::PLYReader reader;
    ASSERT_EQ(reader.read(path.string(), pc), 0) << path;
    ExpectSameAsPcl(path, pc);
  }
}

TEST(RealData, EncodingsAndLayoutsAreWhatTheHeadersSay) {
  LANDMARKER_REQUIRE_DATA(dir, "pcd_formats");
  const auto compressed = ReadCloudFile(dir / "pjlab_lidar2imu/2021-10-26-16-21-29-468.pcd");
  EXPECT_EQ(compressed.encoding, "binary_compressed");
  EXPECT_EQ(compressed.points_in_file, 80787u);
  EXPECT_TRUE(compressed.cloud.has_ring());
  EXPECT_TRUE(compressed.cloud.has_time());
  const auto sad = ReadCloudFile(dir / "sad_book/first.pcd");
  EXPECT_EQ(sad.points_in_file, 24475u);
  EXPECT_EQ(sad.fields.size(), 9u);
  EXPECT_TRUE(sad.cloud.has_ring());
  ASSERT_EQ(sad.cloud.extra.size(), 4u);  // height intensity_vi range type
  const auto ascii = ReadCloudFile(test::DataPath("pjlab_manual/0.pcd"));
  EXPECT_EQ(ascii.encoding, "ascii");
  EXPECT_EQ(ascii.points_in_file, 78238u);
}

/// Reads float32 records straight from the file.
std::vector<float> RawFloats(const fs::path& path) {
  const std::string bytes = test::ReadBytes(path);
  std::vector<float> v(bytes.size() / 4);
  std::memcpy(v.data(), bytes.data(), v.size() * 4);
  return v;
}

void ExpectSameAsRawBin(const fs::path& path, int floats_per_point) {
  SCOPED_TRACE(path.string());
  const auto raw = RawFloats(path);
  const std::size_t n = fs::file_size(path) / (4 * static_cast<std::size_t>(floats_per_point));
  const CloudReadResult r = ReadCloudFile(path);
  ASSERT_EQ(r.points_in_file, n);
  ASSERT_EQ(r.cloud.size() + r.invalid_points, n);
  ASSERT_EQ(r.invalid_points, 0u);  // these scans have no NaN records
  for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, n / 997)) {
    const float* rec = raw.data() + i * static_cast<std::size_t>(floats_per_point);
    ASSERT_EQ(r.cloud.points[i], Eigen::Vector3f(rec[0], rec[1], rec[2])) << "point " << i;
    ASSERT_EQ(r.cloud.intensity[i], rec[3]);
    if (floats_per_point == 5) {
      ASSERT_EQ(r.cloud.ring[i], static_cast<std::uint16_t>(rec[4]));
    }
  }
}

TEST(RealData, KittiBinScansMatchTheirRecords) {
  LANDMARKER_REQUIRE_DATA(dir, "kitti_raw");
  std::vector<fs::path> files = FilesUnder(dir, {".bin"});
  for (const char* other : {"semantickitti_seq07", "kitti_object"}) {
    for (const auto& f : FilesUnder(test::DataPath(other), {".bin"})) files.push_back(f);
  }
  ASSERT_GE(files.size(), 17u);
  for (const auto& path : files) ExpectSameAsRawBin(path, 4);
}

TEST(RealData, NuscenesPcdBinHasFiveFloatsPerPoint) {
  LANDMARKER_REQUIRE_DATA(dir, "nuscenes_sample");
  const auto files = FilesUnder(dir, {".bin"});
  ASSERT_EQ(files.size(), 1u);
  ExpectSameAsRawBin(files[0], 5);
  const auto r = ReadCloudFile(files[0]);
  // An HDL-32E: rings 0..31; with four floats per record the "rings" would be coordinates.
  EXPECT_LE(*std::max_element(r.cloud.ring.begin(), r.cloud.ring.end()), 31);
}

TEST(RealData, DalesXyzFilesMatchIostreamParsing) {
  LANDMARKER_REQUIRE_DATA(dir, "dales_objects");
  const auto files = FilesUnder(dir, {".xyz"});
  ASSERT_GE(files.size(), 300u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    std::ifstream in(path);
    std::vector<Eigen::Vector3d> reference;
    double x, y, z;
    while (in >> x >> y >> z) reference.emplace_back(x, y, z);
    const CloudReadResult r = ReadCloudFile(path);
    ASSERT_EQ(r.cloud.size(), reference.size());
    for (std::size_t i = 0; i < reference.size(); ++i) {
      const Eigen::Vector3f expected = (reference[i] - r.cloud.origin).cast<float>();
      ASSERT_EQ(r.cloud.points[i], expected) << "point " << i;
    }
  }
}

}  // namespace
}  // namespace landmarker
