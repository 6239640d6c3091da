#include "landmarker/batch/batch.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/export/coco.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <thread>

namespace landmarker {
namespace {
namespace fs = std::filesystem;

// A stand-in for `landmarker run`: writes a one-image COCO file, fails for drives named broken*,
// and sleeps as long as the drive's `sleep` file says (to test interruption).
constexpr const char* kFakeRun = R"SH(#!/bin/bash
set -e
while [[ $# -gt 0 ]]; do
  case "$1" in --input) IN="$2"; shift 2;; --output) OUT="$2"; shift 2;; *) shift;; esac
done
trap 'echo "interrupted" >&2; exit 1' TERM
case "$(basename "$IN")" in broken*) echo "$IN/calib.txt: missing key P_rect_02" >&2; exit 2;; esac
mkdir -p "$OUT/coco"
if [[ -f "$IN/sleep" ]]; then sleep "$(cat "$IN/sleep")" & wait $!; fi
NAME=$(basename "$IN")
cat > "$OUT/coco/image_02.json" <<JSON
{"info":{"image_root":"../../../drives/$NAME"},"licenses":[],"categories":[{"id":1,"name":"pole"}],
 "images":[{"id":1,"file_name":"image_02/0.png","width":4,"height":2}],
 "annotations":[{"id":1,"image_id":1,"category_id":1,"bbox":[0,0,1,1],"area":1,"iscrowd":0,
                 "segmentation":{"size":[2,4],"counts":"017"}}]}
JSON
echo "$NAME" > "$OUT/landmarks.json"
)SH";

struct Fixture {
  fs::path dir, exe;
  std::vector<DriveEntry> manifest;
};

Fixture MakeDrives(const std::vector<std::string>& names) {
  Fixture f;
  f.dir = test::ScratchDir();
  f.exe = f.dir / "fake_run.sh";
  WriteFileAtomic(f.exe, kFakeRun);
  chmod(f.exe.c_str(), 0755);
  for (const auto& n : names) {
    fs::create_directories(f.dir / "drives" / n);
    WriteFileAtomic(f.dir / "drives" / n / "scan.bin", n);
    f.manifest.push_back({n, f.dir / "drives" / n, {}, ""});
  }
  return f;
}

BatchOptions Options(const Fixture& f, int jobs = 2) {
  BatchOptions o;
  o.output = f.dir / "out";
  o.jobs = jobs;
  o.landmarker_exe = f.exe;
  o.config_text = "a: 1\n";
  return o;
}

std::size_t CountPartials(const fs::path& out) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(out)) n += e.path().filename().string().find(".partial-") != std::string::npos;
  return n;
}

TEST(Batch, FailingDriveDoesNotStopTheOthers) {
  const Fixture f = MakeDrives({"d1", "d2", "broken_drive", "d3"});
  const BatchResult r = RunBatch(f.manifest, Options(f));
  ASSERT_EQ(r.drives.size(), 4u);
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.drives[2].status, DriveStatus::kFailed);
  EXPECT_NE(r.drives[2].error.find("missing key P_rect_02"), std::string::npos) << r.drives[2].error;
  for (int i : {0, 1, 3}) {
    EXPECT_EQ(r.drives[i].status, DriveStatus::kDone);
    EXPECT_TRUE(fs::exists(f.dir / "out" / r.drives[i].name / "DONE"));
  }
  EXPECT_FALSE(fs::exists(f.dir / "out/broken_drive"));
  EXPECT_EQ(CountPartials(f.dir / "out"), 0u);
  ASSERT_FALSE(r.merged_coco.empty());
  const CocoDataset merged = ReadCoco(r.merged_coco);
  EXPECT_EQ(merged.images.size(), 3u);
  EXPECT_EQ(merged.annotations.size(), 3u);
}

TEST(Batch, RerunSkipsFinishedAndRedoesChangedDrives) {
  const Fixture f = MakeDrives({"d1", "d2"});
  ASSERT_EQ(RunBatch(f.manifest, Options(f)).failed, 0u);
  BatchResult again = RunBatch(f.manifest, Options(f));
  EXPECT_EQ(again.drives[0].status, DriveStatus::kSkipped);
  EXPECT_EQ(again.drives[1].status, DriveStatus::kSkipped);
  // A changed input file and a changed configuration are both noticed.
  WriteFileAtomic(f.dir / "drives/d2/scan.bin", "changed content");
  again = RunBatch(f.manifest, Options(f));
  EXPECT_EQ(again.drives[0].status, DriveStatus::kSkipped);
  EXPECT_EQ(again.drives[1].status, DriveStatus::kDone);
  BatchOptions other = Options(f);
  other.config_text = "a: 2\n";
  again = RunBatch(f.manifest, other);
  EXPECT_EQ(again.drives[0].status, DriveStatus::kDone);
  EXPECT_EQ(again.drives[1].status, DriveStatus::kDone);
}

TEST(Batch, ShardsTogetherDoEveryDriveOnce) {
  const Fixture f = MakeDrives({"a", "b", "c", "d", "e"});
  std::size_t done = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    BatchOptions o = Options(f, 1);
    o.shard = {i, 3};
    for (const auto& d : RunBatch(f.manifest, o).drives) done += d.status == DriveStatus::kDone;
  }
  EXPECT_EQ(done, 5u);
  for (const auto& d : f.manifest) EXPECT_TRUE(fs::exists(f.dir / "out" / d.name / "DONE")) << d.name;
}

TEST(Batch, InterruptedBatchLeavesNoPartialOutputAndResumes) {
  Fixture f = MakeDrives({"fast", "slow1", "slow2"});
  WriteFileAtomic(f.dir / "drives/slow1/sleep", "30");
  WriteFileAtomic(f.dir / "drives/slow2/sleep", "30");
  ResetCancel();
  std::thread canceller([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    RequestCancel();
  });
  const BatchResult r = RunBatch(f.manifest, Options(f, 2));
  canceller.join();
  ResetCancel();
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.drives[0].status, DriveStatus::kDone);
  EXPECT_EQ(r.drives[1].status, DriveStatus::kCancelled);
  EXPECT_FALSE(fs::exists(f.dir / "out/slow1"));
  EXPECT_FALSE(fs::exists(f.dir / "out/slow2"));
  EXPECT_EQ(CountPartials(f.dir / "out"), 0u);
  EXPECT_TRUE(r.merged_coco.empty());

  fs::remove(f.dir / "drives/slow1/sleep");
  fs::remove(f.dir / "drives/slow2/sleep");
  const BatchResult resumed = RunBatch(f.manifest, Options(f, 2));
  EXPECT_EQ(resumed.drives[0].status, DriveStatus::kSkipped);
  EXPECT_EQ(resumed.drives[1].status, DriveStatus::kDone);
  EXPECT_EQ(resumed.drives[2].status, DriveStatus::kDone);
  EXPECT_EQ(ReadCoco(resumed.merged_coco).images.size(), 3u);
}

}  // namespace
}  // namespace landmarker
