// `agpush generate`, `merge` and `inspect` end to end on scenarios/smoke.yaml:
// the guarantees of the dataset format, each against byte-identical output.

#include "agpush/base/files.h"
#include "agpush/sim/depth_image.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "e2e/dataset_compare.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

namespace agpush {
namespace {

namespace fs = std::filesystem;
using test::RunCommand;

const std::vector<std::string> kTimestamped = {"dataset.yaml"};

std::string Smoke() { return test::SourcePath("scenarios/smoke.yaml"); }

std::string Generate(const std::string& out, const std::string& extra = "") {
  const auto r = RunCommand(test::AgpushExecutable() + " generate " + Smoke() + " --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.err;
}

// One reference dataset per test process (ctest runs tests of this binary in
// parallel processes, so the folder is named by pid): jobs 1, generated once.
const std::string& Reference() {
  static const std::string dir = [] {
    const std::string d = test::MakeNamedScratchDir("generate-reference-" + std::to_string(::getpid())) + "/smoke";
    Generate(d, "--jobs 1");
    return d;
  }();
  return dir;
}

std::size_t Rows(const std::string& dir) {
  std::ifstream in(dir + "/samples.csv");
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) n += line.empty() ? 0 : 1;
  return n > 0 ? n - 1 : 0;
}

TEST(GenerateCli, SmokeDatasetIsCompleteAndInspects) {
  const std::string ref = Reference();
  const auto rows = pipeline::ReadSamplesCsv(ref + "/samples.csv");
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0].object, "marshmallow_box");
  EXPECT_EQ(rows[0].push_category, sim::PushCategory::kTop);
  EXPECT_EQ(rows[0].label, sim::Label::kTopple);
  EXPECT_EQ(rows[5].object, "book");
  for (const auto& r : rows) {
    EXPECT_TRUE(r.valid()) << r.index << " " << sim::ToString(r.reason);
    EXPECT_GT(r.points, 1000) << r.index;
  }
  const auto inspect = RunCommand(test::AgpushExecutable() + " inspect " + ref);
  EXPECT_EQ(inspect.exit_code, 0) << inspect.out;
  EXPECT_NE(inspect.out.find("marshmallow_box              2       1         1          1       5"), std::string::npos)
      << inspect.out;
  EXPECT_NE(inspect.out.find("dataset OK"), std::string::npos);
  for (const char* kind : {"clouds", "trajectories", "poses", "depth"}) {
    EXPECT_TRUE(fs::is_directory(ref + "/" + kind + "/00000")) << kind;
  }
}

TEST(GenerateCli, TwoJobsGiveTheSameBytes) {
  const std::string out = test::MakeScratchDir() + "/two";
  Generate(out, "--jobs 2");
  EXPECT_EQ(test::FirstDifference(Reference(), out, kTimestamped), "");
}

TEST(GenerateCli, RunningTwiceGivesTheSameBytes) {
  const std::string out = test::MakeScratchDir() + "/again";
  Generate(out, "--jobs 2");
  const std::string again = Generate(out, "--jobs 2");  // a complete folder: nothing to do
  EXPECT_NE(again.find("9 samples in " + out + " (9 already there)"), std::string::npos) << again;
  EXPECT_EQ(test::FirstDifference(Reference(), out, kTimestamped), "");
}

TEST(GenerateCli, FourShardsMergeIntoTheUnshardedDataset) {
  const std::string dir = test::MakeScratchDir();
  std::string shards;
  for (int i = 0; i < 4; ++i) {
    const std::string shard = dir + "/shard" + std::to_string(i);
    Generate(shard, "--jobs 1 --shard " + std::to_string(i) + "/4");
    shards += " " + shard;
  }
  EXPECT_EQ(Rows(dir + "/shard1"), 2u);  // ids 1 and 5
  const auto merge = RunCommand(test::AgpushExecutable() + " merge " + dir + "/merged" + shards);
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(test::FirstDifference(Reference(), dir + "/merged", kTimestamped), "");
  // Merging refuses an incomplete set or a repeated shard, before writing.
  const auto missing = RunCommand(test::AgpushExecutable() + " merge " + dir + "/m2 " + dir + "/shard0 " + dir + "/shard1");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("shard 2/4 is missing"), std::string::npos) << missing.err;
  const auto twice = RunCommand(test::AgpushExecutable() + " merge " + dir + "/m3" + shards + " " + dir + "/shard0");
  EXPECT_NE(twice.err.find("shard 0/4 is given twice"), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(dir + "/m2"));
}

// kill -9 at several moments, then the same command again: nothing lost,
// nothing duplicated, nothing truncated.
TEST(GenerateCli, KilledRunsResumeToTheSameBytes) {
  for (const std::size_t kill_after : {0u, 2u, 5u}) {
    const std::string out = test::MakeScratchDir() + "/killed" + std::to_string(kill_after);
    const int pid = test::SpawnCommand({test::AgpushExecutable(), "generate", Smoke(), "--out", out, "--jobs", "2"});
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (Rows(out) < kill_after && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    const auto end = test::WaitForProcess(pid);
    EXPECT_TRUE(end.signal == SIGKILL || end.exit_code == 0);
    Generate(out, "--jobs 2");
    EXPECT_EQ(test::FirstDifference(Reference(), out, kTimestamped), "") << "killed after " << kill_after << " rows";
  }
}

// Ten times the samples must not grow the peak memory beyond a small
// constant: rows stream through a bounded reorder buffer.
TEST(GenerateCli, PeakMemoryDoesNotGrowWithTheSampleCount) {
  const std::string dir = test::MakeScratchDir();
  auto peak_kb = [&](int count) {
    const int pid = test::SpawnCommand({test::AgpushExecutable(), "generate", test::SourcePath("scenarios/random.yaml"),
                                        "--out", dir + "/n" + std::to_string(count), "--count", std::to_string(count),
                                        "--jobs", "2", "--no-depth"});
    const auto end = test::WaitForProcess(pid);
    EXPECT_EQ(end.exit_code, 0);
    return end.max_rss_kb;
  };
  const long small = peak_kb(12), large = peak_kb(120);
  EXPECT_EQ(Rows(dir + "/n120"), 120u);
  EXPECT_LT(large - small, 30 * 1024) << small << " kB vs " << large << " kB";
}

TEST(GenerateCli, NoDepthSkipsTheImagesOnly) {
  const std::string out = test::MakeScratchDir() + "/nodepth";
  Generate(out, "--no-depth --jobs 2");
  EXPECT_FALSE(fs::exists(out + "/depth"));
  std::vector<std::string> ignore = kTimestamped;
  for (const auto& f : test::ListFiles(Reference()))
    if (f.rfind("depth/", 0) == 0) ignore.push_back(f);
  EXPECT_EQ(test::FirstDifference(Reference(), out, ignore), "");
}

TEST(GenerateCli, BadInputIsAClearErrorAndKeepsWhatWasWritten) {
  const std::string agpush = test::AgpushExecutable();
  const std::string dir = test::MakeScratchDir();
  auto error = [&](const std::string& args) {
    const auto r = RunCommand(agpush + " generate " + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    return r.err;
  };
  EXPECT_NE(error("/nonexistent/s.yaml --out " + dir + "/a").find("agpush: error: /nonexistent/s.yaml: no such scenario file"),
            std::string::npos);
  const std::string bad = dir + "/bad.yaml";
  const std::string header = "name: bad\ncatalogue: " + test::SourcePath("assets/objects.yaml") + "\n";
  std::ofstream(bad) << header << "samples:\n  - {object: sofa, pose: flat, pushes: {centre: 1}}\n";
  EXPECT_NE(error(bad + " --out " + dir + "/a").find("bad.yaml:4: samples[0]: unknown object 'sofa'"), std::string::npos);
  std::ofstream(bad) << header << "samples:\n  - {object: book, pose: flat, pushes: {centre: 1}}\nlight: on\n";
  EXPECT_NE(error(bad + " --out " + dir + "/a").find("bad.yaml:5: unknown key 'light'"), std::string::npos);
  EXPECT_NE(error(Smoke() + " --out " + dir + "/a --shard 4/4").find("--shard 4/4 is out of range"), std::string::npos);
  std::ofstream(dir + "/file") << "x";
  EXPECT_NE(error(Smoke() + " --out " + dir + "/file/sub").find("cannot create the output directory"), std::string::npos);

  // A dataset folder of another seed is refused, and left as it was.
  const std::string other = dir + "/other";
  Generate(other, "--count 2");
  const std::string csv = base::ReadTextFile(other + "/samples.csv", "samples");
  EXPECT_NE(error(Smoke() + " --out " + other + " --seed 8").find("holds another dataset (seed 7 vs 8)"), std::string::npos);
  EXPECT_EQ(base::ReadTextFile(other + "/samples.csv", "samples"), csv);

  // A full disk (a 150 kB file-size limit): a clear error, and the rows
  // already written stay valid; rerunning without the limit completes it.
  const std::string full = dir + "/full";
  const auto r = RunCommand("ulimit -f 150; " + agpush + " generate " + Smoke() + " --out " + full + " --jobs 1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  const auto partial = pipeline::ReadSamplesCsv(full + "/samples.csv");
  EXPECT_LT(partial.size(), 9u);
  for (std::size_t k = 0; k < partial.size(); ++k) EXPECT_EQ(partial[k].index, static_cast<std::int64_t>(k));
  Generate(full, "--jobs 1");
  EXPECT_EQ(test::FirstDifference(Reference(), full, kTimestamped), "");
}

// dataset.yaml records the depth PNGs' encoder and level; resuming with
// another level would mix PNG bytes, so it is refused and nothing changes.
TEST(GenerateCli, ResumeRefusesAnotherPngLevel) {
  const std::string dir = test::MakeScratchDir() + "/d";
  Generate(dir, "--count 1");
  const std::string meta = base::ReadTextFile(dir + "/dataset.yaml", "dataset");
  EXPECT_NE(meta.find("depth_png: {encoder: " + sim::DepthPngEncoderName() + ", level: 1}"), std::string::npos) << meta;
  const auto r = RunCommand(test::AgpushExecutable() + " generate " + Smoke() + " --out " + dir +
                            " --count 1 --png-compression 6");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("holds another dataset (depth PNG encoder " + sim::DepthPngEncoderName() + " level 1 vs " +
                       sim::DepthPngEncoderName() + " level 6)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(base::ReadTextFile(dir + "/dataset.yaml", "dataset"), meta);
}

// Procedural boxes and cylinders: the dimensions come from each sample's own
// stream, so 1 and 2 jobs and two shards merged give the same bytes, and
// samples.csv gains the dimension columns only here.
TEST(GenerateCli, ProceduralShapesAreDeterministicAndRecordTheirSize) {
  const std::string dir = test::MakeScratchDir();
  const std::string generate = test::AgpushExecutable() + " generate " + test::SourcePath("scenarios/procedural.yaml") +
                               " --count 6 --no-depth --out ";
  ASSERT_EQ(RunCommand(generate + dir + "/one --jobs 1").exit_code, 0);
  ASSERT_EQ(RunCommand(generate + dir + "/two --jobs 2").exit_code, 0);
  EXPECT_EQ(test::FirstDifference(dir + "/one", dir + "/two", kTimestamped), "");
  ASSERT_EQ(RunCommand(generate + dir + "/s0 --shard 0/2").exit_code, 0);
  ASSERT_EQ(RunCommand(generate + dir + "/s1 --shard 1/2").exit_code, 0);
  ASSERT_EQ(RunCommand(test::AgpushExecutable() + " merge " + dir + "/merged " + dir + "/s0 " + dir + "/s1").exit_code, 0);
  EXPECT_EQ(test::FirstDifference(dir + "/one", dir + "/merged", kTimestamped), "");
  const auto rows = pipeline::ReadSamplesCsv(dir + "/one/samples.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    SCOPED_TRACE(row.object);
    if (row.object == "random_box") {
      for (double d : {row.dim_x, row.dim_y, row.dim_z}) {
        EXPECT_GE(d, 0.04);
        EXPECT_LE(d, 0.25);
      }
      // Mass is the drawn density (150-800 kg/m^3) times the drawn volume.
      const double density = row.mass / (row.dim_x * row.dim_y * row.dim_z);
      EXPECT_GE(density, 150);
      EXPECT_LE(density, 800);
    } else {
      EXPECT_GE(row.dim_x, 0.02);
      EXPECT_LE(row.dim_x, 0.06);
      EXPECT_TRUE(std::isnan(row.dim_z));
    }
  }
  EXPECT_EQ(RunCommand(test::AgpushExecutable() + " inspect " + dir + "/one").exit_code, 0);
  // Every other dataset keeps its header.
  EXPECT_EQ(base::ReadTextFile(Reference() + "/samples.csv", "samples").find("dim_x"), std::string::npos);
}

}  // namespace
}  // namespace agpush
