// `landmarker label` on bad input (the cases the bad-input matrix in tests/cli_matrix does not
// cover): an image without a pose is skipped and listed, the rest is labelled; landmarks from
// another map frame stop the run with a message naming both files and no output folder.
#include "sim_cache.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

test::SimDrive Sim() { return test::CachedSimDrive(3, test::FastSimSettings()); }

// (frame, landmark id) -> bbox and area of every annotation of one camera.
std::map<std::pair<int, int>, std::string> Annotations(const fs::path& coco_file) {
  const auto coco = nlohmann::json::parse(std::ifstream(coco_file));
  std::map<std::int64_t, int> frame_of;
  for (const auto& im : coco["images"]) frame_of[im["id"].get<std::int64_t>()] = im["frame"].get<int>();
  std::map<std::pair<int, int>, std::string> out;
  for (const auto& a : coco["annotations"]) {
    out[{frame_of[a["image_id"].get<std::int64_t>()], a["landmark_id"].get<int>()}] =
        a["bbox"].dump() + " " + a["area"].dump();
  }
  return out;
}

class LabelCli : public ::testing::Test {
 protected:
  // The map of the intact drive, built once per process (not below ScratchDir(): each call of
  // it empties the calling test's folder).
  static fs::path Map() {
    static const fs::path map = [] {
      const fs::path m = test::ScratchDir().parent_path() /
                         ("label_cli_map-" + std::to_string(getpid())) / "map.pcd";
      const auto r = test::RunCli({"build-map", "--input", Sim().drive.string(), "--output",
                                   m.string(), "--quiet", "--progress", "none"});
      EXPECT_EQ(r.exit_code, 0) << r.err;
      return m;
    }();
    return map;
  }
  test::CliResult Label(const fs::path& drive, const fs::path& landmarks, const fs::path& out,
                        const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"label", "--input", drive.string(), "--landmarks",
                                     landmarks.string(), "--map", map_.string(), "--output",
                                     out.string(), "--no-overlays", "--progress", "none"};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::RunCli(args);
  }
  // Frames 1-2 labelled alone must come out as they do when all frames are labelled.
  void ExpectFramesOneToTwoAsInAllFrames(const fs::path& landmarks) {
    const auto all = Label(Sim().drive, landmarks, dir_ / "all");
    ASSERT_EQ(all.exit_code, 0) << all.err;
    const auto some = Label(Sim().drive, landmarks, dir_ / "some", {"--frames", "1:2"});
    ASSERT_EQ(some.exit_code, 0) << some.err;
    auto expected = Annotations(dir_ / "all" / "coco" / "image_02.json");
    std::erase_if(expected, [](const auto& kv) { return kv.first.first == 0; });
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(Annotations(dir_ / "some" / "coco" / "image_02.json"), expected);
  }
  void SetUp() override {
    ASSERT_FALSE(Sim().drive.empty());
    map_ = Map();
    dir_ = test::ScratchDir();
  }
  fs::path map_, dir_;
};

TEST_F(LabelCli, ImageWithoutPoseIsSkippedAndListed) {
  // A copy of the drive whose frame 1 has no OXTS record: both cameras' frame 1 have no pose.
  const fs::path date = Sim().drive.parent_path();
  fs::copy(date, dir_ / date.filename(), fs::copy_options::recursive);
  const fs::path drive = dir_ / date.filename() / Sim().drive.filename();
  ASSERT_TRUE(fs::remove(drive / "oxts" / "data" / "0000000001.txt"));
  const fs::path out = dir_ / "labels";
  const auto r = Label(drive, Sim().ground_truth / "landmarks.json", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("image_02 frame 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no OXTS file"), std::string::npos) << r.err;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "run_summary.json"));
  EXPECT_EQ(summary["frames_processed"], 4);
  int listed = 0;
  for (const auto& s : summary["skipped"]) listed += s.dump().find("no OXTS file") != std::string::npos;
  EXPECT_EQ(listed, 2) << summary["skipped"].dump();
  const auto coco = nlohmann::json::parse(std::ifstream(out / "coco" / "image_02.json"));
  ASSERT_EQ(coco["images"].size(), 2u);
  for (const auto& im : coco["images"]) EXPECT_NE(im["frame"], 1);
}

// The simulated HDL-64E's top line is at +2.0 deg and build-map keeps 50 m: the reach estimated
// from the map. A landmark 6 m or more tall reaches at least 4.3 m above the LiDAR (1.73 m up),
// which needs 4.9 deg at 50 m: its top cannot have been seen.
TEST_F(LabelCli, AnnotationsSayWhetherTheLidarSawTheLandmarksTop) {
  const fs::path out = dir_ / "labels";
  const auto r = Label(Sim().drive, Sim().ground_truth / "landmarks.json", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "run_summary.json"));
  ASSERT_TRUE(summary["lidar_reach"].is_object()) << summary.dump();
  EXPECT_NEAR(summary["lidar_reach"]["up_deg"].get<double>(), 2.0, 0.15);
  EXPECT_GT(summary["lidar_reach"]["range_m"].get<double>(), 45.0);
  EXPECT_LE(summary["lidar_reach"]["range_m"].get<double>(), 50.0);
  // unknown: the landmarks the three scans hold no point of (they get no annotation either)
  EXPECT_LT(summary["landmark_tops"]["unknown"].get<int>(), summary["landmarks"].get<int>());
  std::map<int, double> true_height;
  const auto truth = nlohmann::json::parse(std::ifstream(Sim().ground_truth / "landmarks.json"));
  for (const auto& l : truth["landmarks"]) true_height[l["id"].get<int>()] = l["height"].get<double>();
  const auto coco = nlohmann::json::parse(std::ifstream(out / "coco" / "image_02.json"));
  int tall = 0;
  for (const auto& a : coco["annotations"]) {
    ASSERT_TRUE(a.contains("top_seen")) << a.dump();
    if (true_height.at(a["landmark_id"].get<int>()) < 6.0) continue;
    ++tall;
    EXPECT_FALSE(a["top_seen"].get<bool>()) << a["landmark_id"];
  }
  EXPECT_GT(tall, 0);
}

TEST_F(LabelCli, FrameSelectionKeepsTheMapFrame) {
  // The drive's own ENU frame starts at its first selected fix; labelling frames 1-2 must still
  // place the landmarks where labelling all frames does (the poses follow the map's origin).
  const fs::path landmarks = Sim().ground_truth / "landmarks.json";
  ExpectFramesOneToTwoAsInAllFrames(landmarks);
}

TEST_F(LabelCli, FrameSelectionKeepsTheFrameOfTheLandmarksWhenTheMapHasNoOrigin) {
  // The map without its map.json: the landmarks' origin gives the frame. Before, the poses
  // started at frame 1's fix and every mask moved (2 px at 55 m on a 40-frame drive).
  const fs::path bare = dir_ / "bare" / "map.pcd";
  fs::create_directories(bare.parent_path());
  fs::copy_file(map_, bare);
  map_ = bare;
  const fs::path landmarks = Sim().ground_truth / "landmarks.json";
  ExpectFramesOneToTwoAsInAllFrames(landmarks);

  // Neither has an origin: the frame is a guess, and the user is told which.
  auto plain = nlohmann::json::parse(std::ifstream(landmarks));
  plain.erase("origin");
  const fs::path no_origin = dir_ / "landmarks.json";
  std::ofstream(no_origin) << plain.dump();
  const auto guessed = Label(Sim().drive, no_origin, dir_ / "guessed", {"--frames", "1:2"});
  ASSERT_EQ(guessed.exit_code, 0) << guessed.err;
  EXPECT_NE(guessed.err.find("first fix of --frames 1:2"), std::string::npos) << guessed.err;
  // Without --frames the frame is a guess as well (the warning used to need --frames).
  const auto all = Label(Sim().drive, no_origin, dir_ / "guessed_all");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_NE(all.err.find("the map frame is taken to start at the drive's first fix"),
            std::string::npos)
      << all.err;
}

TEST_F(LabelCli, LandmarksFromAnotherMapFrameAreRefused) {
  // The same landmarks, but georeferenced 100 m further north: their map frame is another one.
  auto landmarks = nlohmann::json::parse(std::ifstream(Sim().ground_truth / "landmarks.json"));
  ASSERT_TRUE(landmarks.contains("origin"));
  landmarks["origin"]["latitude"] = landmarks["origin"]["latitude"].get<double>() + 0.0009;
  const fs::path moved = dir_ / "landmarks.json";
  std::ofstream(moved) << landmarks.dump();
  const fs::path out = dir_ / "labels";
  const auto r = Label(Sim().drive, moved, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(moved.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another map frame"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("m apart"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LabelCli, CandidatesOfDetectAreDrawnUnderTheirClusterIdsWithNone) {
  // The review step of the semi-automatic loop: label draws detect's candidates.json, the
  // rejected ones as category "none", each under the cluster id clusters.csv uses.
  const fs::path det = dir_ / "detect";
  const auto d = test::RunCli({"detect", "--map", map_.string(), "--output", det.string(),
                               "--quiet", "--progress", "none"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto candidates = nlohmann::json::parse(std::ifstream(det / "candidates.json"));
  std::map<int, std::string> class_of;
  for (const auto& c : candidates["landmarks"]) {
    EXPECT_EQ(c["id"], c["cluster_id"]);
    class_of[c["id"].get<int>()] = c["class"].get<std::string>();
  }
  ASSERT_TRUE(std::any_of(class_of.begin(), class_of.end(), [](const auto& kv) { return kv.second == "none"; }));
  const fs::path out = dir_ / "review";
  const auto r = Label(Sim().drive, det / "candidates.json", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto coco = nlohmann::json::parse(std::ifstream(out / "coco" / "image_02.json"));
  std::map<int, std::string> category;
  for (const auto& c : coco["categories"]) category[c["id"].get<int>()] = c["name"].get<std::string>();
  int none = 0;
  for (const auto& a : coco["annotations"]) {
    const int id = a["landmark_id"].get<int>();
    ASSERT_TRUE(class_of.count(id)) << "annotation of landmark " << id << ", no such candidate";
    EXPECT_EQ(category[a["category_id"].get<int>()], class_of[id]);
    none += class_of[id] == "none";
  }
  EXPECT_GT(none, 0);
}

}  // namespace
}  // namespace landmarker
