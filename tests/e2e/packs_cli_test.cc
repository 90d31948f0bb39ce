// The tar layout end to end on scenarios/smoke.yaml (9 samples) with packs
// of 2 samples, so that a run has five packs, the last one short: the same
// guarantees as the files layout, each against byte-identical output, and
// every reader giving the files layout's results.

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "e2e/dataset_compare.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <unistd.h>

namespace agpush {
namespace {

namespace fs = std::filesystem;
using test::RunCommand;

const std::vector<std::string> kTimestamped = {"dataset.yaml"};

std::string Agpush() { return test::AgpushExecutable(); }

std::string Generate(const std::string& out, const std::string& extra = "") {
  const auto r = RunCommand(Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") +
                            " --layout tar --pack-size 2 --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.err;
}

// One tar reference (jobs 1) and one files-layout run per test process.
const std::string& Reference() {
  static const std::string dir = [] {
    const std::string d = test::MakeNamedScratchDir("packs-reference-" + std::to_string(::getpid()));
    Generate(d + "/tar", "--jobs 1");
    const auto r = RunCommand(Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") + " --jobs 2 --out " +
                              d + "/files");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}
std::string Tar() { return Reference() + "/tar"; }
std::string Files() { return Reference() + "/files"; }

TEST(PacksCli, PacksHoldTheFilesLayoutsBytesInIdOrder) {
  EXPECT_EQ(test::ListFiles(Tar(), kTimestamped),
            (std::vector<std::string>{"packs/00000.tar", "packs/00001.tar", "packs/00002.tar", "packs/00003.tar",
                                      "packs/00004.tar", "samples.csv"}));
  EXPECT_EQ(base::ReadTextFile(Tar() + "/samples.csv", "s"), base::ReadTextFile(Files() + "/samples.csv", "s"));
  // GNU tar lists and extracts them: every member is the file of the same
  // sample in the files layout.
  EXPECT_EQ(RunCommand("tar -tf " + Tar() + "/packs/00004.tar").out,
            "00000008.cloud.pcd\n00000008.depth.png\n00000008.trajectory.csv\n00000008.poses.csv\n");
  const std::string x = test::MakeScratchDir();
  for (int p = 0; p < 5; ++p) {
    ASSERT_EQ(RunCommand("tar -xf " + Tar() + "/packs/0000" + std::to_string(p) + ".tar -C " + x).exit_code, 0);
  }
  std::size_t members = 0;
  for (const auto& f : test::ListFiles(x)) {
    const std::string id = f.substr(0, 8), kind = f.substr(9);
    const std::string file = kind == "cloud.pcd"        ? "clouds/00000/" + id + ".pcd"
                             : kind == "depth.png"      ? "depth/00000/" + id + ".png"
                             : kind == "trajectory.csv" ? "trajectories/00000/" + id + ".csv"
                                                        : "poses/00000/" + id + ".csv";
    EXPECT_EQ(base::ReadTextFile(x + "/" + f, "m"), base::ReadTextFile(Files() + "/" + file, "f")) << f;
    ++members;
  }
  EXPECT_EQ(members, test::ListFiles(Files(), {"dataset.yaml", "samples.csv"}).size());
  const std::string meta = base::ReadTextFile(Tar() + "/dataset.yaml", "d");
  EXPECT_NE(meta.find("layout: tar\npack_size: 2\nshard: {index: 0, count: 1, by: packs}\n"), std::string::npos) << meta;
}

TEST(PacksCli, TwoJobsAndARerunGiveTheSameBytes) {
  const std::string out = test::MakeScratchDir() + "/two";
  Generate(out, "--jobs 2");
  EXPECT_EQ(test::FirstDifference(Tar(), out, kTimestamped), "");
  const std::string again = Generate(out, "--jobs 2");
  EXPECT_NE(again.find("9 samples in " + out + " (9 already there)"), std::string::npos) << again;
  EXPECT_EQ(test::FirstDifference(Tar(), out, kTimestamped), "");
}

// Shards by packs: shard 0/2 holds packs 0, 2 and 4 (ids 0, 1, 4, 5, 8), and
// the merge links whole packs into the unsharded bytes.
TEST(PacksCli, ShardsHoldWholePacksAndMergeIntoTheUnshardedDataset) {
  const std::string dir = test::MakeScratchDir();
  Generate(dir + "/s0", "--shard 0/2");
  Generate(dir + "/s1", "--shard 1/2");
  EXPECT_EQ(test::ListFiles(dir + "/s0", {"dataset.yaml", "samples.csv"}),
            (std::vector<std::string>{"packs/00000.tar", "packs/00002.tar", "packs/00004.tar"}));
  std::string ids;
  for (const auto& line : test::Lines(base::ReadTextFile(dir + "/s0/samples.csv", "s"))) ids += line.substr(0, 8) + " ";
  EXPECT_EQ(ids, "id,objec 00000000 00000001 00000004 00000005 00000008 ");
  EXPECT_EQ(RunCommand(Agpush() + " inspect " + dir + "/s1").exit_code, 0);
  const auto merge = RunCommand(Agpush() + " merge " + dir + "/merged " + dir + "/s1 " + dir + "/s0");
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(test::FirstDifference(Tar(), dir + "/merged", kTimestamped), "");
  EXPECT_EQ(fs::hard_link_count(dir + "/merged/packs/00002.tar"), 2u);
}

// kill -9 at several moments, then the same command: packs cut back to
// their committed samples and continued, to the same bytes.
TEST(PacksCli, KilledRunsResumeToTheSameBytes) {
  for (const int kill_after_ms : {30, 120, 300}) {
    const std::string out = test::MakeScratchDir() + "/killed" + std::to_string(kill_after_ms);
    const int pid = test::SpawnCommand({Agpush(), "generate", test::SourcePath("scenarios/smoke.yaml"), "--out", out,
                                        "--layout", "tar", "--pack-size", "2", "--jobs", "2"});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
    ::kill(pid, SIGKILL);
    test::WaitForProcess(pid);
    Generate(out, "--jobs 2");
    EXPECT_EQ(test::FirstDifference(Tar(), out, kTimestamped), "") << "killed after " << kill_after_ms << " ms";
  }
}

// Ten times the samples (and packs) must not grow the peak memory beyond a
// small constant: members wait in the bounded reorder buffer, a pack is
// written as it fills, stored features hold one pack of rows.
TEST(PacksCli, PeakMemoryDoesNotGrowWithTheSampleCount) {
  const std::string dir = test::MakeScratchDir();
  auto peak_kb = [&](int count) {
    const int pid = test::SpawnCommand({Agpush(), "generate", test::SourcePath("scenarios/random.yaml"), "--out",
                                        dir + "/n" + std::to_string(count), "--count", std::to_string(count), "--jobs",
                                        "2", "--layout", "tar", "--pack-size", "10", "--features", "agsf"});
    const auto end = test::WaitForProcess(pid);
    EXPECT_EQ(end.exit_code, 0);
    return end.max_rss_kb;
  };
  const long small = peak_kb(12), large = peak_kb(120);
  EXPECT_EQ(test::ListFiles(dir + "/n120/packs").size(), 12u);
  EXPECT_LT(large - small, 30 * 1024) << small << " kB vs " << large << " kB";
}

// A committed sample whose pack was damaged or lost is simulated again and
// its pack rewritten, to the same bytes.
TEST(PacksCli, ResumeRebuildsADamagedOrLostPack) {
  const std::string out = test::MakeScratchDir() + "/d";
  Generate(out);
  const std::string pack1 = out + "/packs/00001.tar";
  const std::string bytes = base::ReadTextFile(pack1, "p");
  base::WriteFileAtomically(pack1, bytes.substr(0, bytes.size() / 2));
  fs::remove(out + "/packs/00003.tar");
  const std::string err = Generate(out);
  EXPECT_NE(err.find("9 already there, of which 4 had lost files, now restored"), std::string::npos) << err;
  EXPECT_EQ(test::FirstDifference(Tar(), out, kTimestamped), "");
}

TEST(PacksCli, ConvertBothWaysIsLossless) {
  const std::string dir = test::MakeScratchDir();
  auto convert = [&](const std::string& from, const std::string& layout, const std::string& to, const std::string& extra) {
    const auto r = RunCommand(Agpush() + " convert " + from + " --layout " + layout + " --out " + to + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  convert(Files(), "tar", dir + "/tar", " --pack-size 2");
  EXPECT_EQ(test::FirstDifference(Tar(), dir + "/tar", kTimestamped), "");
  convert(Tar(), "files", dir + "/files", "");
  EXPECT_EQ(test::FirstDifference(Files(), dir + "/files", kTimestamped), "");
  const auto again = RunCommand(Agpush() + " convert " + Tar() + " --layout tar --out " + dir + "/x");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("convert: " + Tar() + " already has the tar layout"), std::string::npos) << again.err;
}

// evaluate reads the packs in place: the same results, confusion and
// importance files as from the files layout (results.csv without seconds).
TEST(PacksCli, EvaluateOnPacksGivesTheFilesLayoutsResults) {
  const std::string dir = test::MakeScratchDir();
  for (const std::string& d : {Tar(), Files()}) {
    const auto r = RunCommand(Agpush() + " evaluate --dataset " + d +
                              " --descriptors agsf,vfh-contact+action --trials 2 --folds 2 --trees 20 --jobs 2 --out " +
                              dir + "/" + fs::path(d).filename().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto results = [](const std::string& file) {
    std::string out;
    for (const auto& line : test::Lines(base::ReadTextFile(file, "r"))) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(results(dir + "/tar/results.csv"), results(dir + "/files/results.csv"));
  EXPECT_EQ(test::FirstDifference(dir + "/tar", dir + "/files", {"results.csv", "report.md"}), "");
  // show and inspect read them too.
  EXPECT_EQ(RunCommand(Agpush() + " inspect " + Tar()).exit_code, 0);
  const auto show = RunCommand(Agpush() + " show " + Tar() + " --id 3 --out " + dir + "/s.png");
  EXPECT_EQ(show.exit_code, 0) << show.err;
}

// A truncated pack, a missing member and a pack of another dataset: each a
// clear error naming the pack, from inspect and from the readers.
TEST(PacksCli, DamagedPacksAreErrorsNamingThePack) {
  const std::string dir = test::MakeScratchDir();
  ASSERT_EQ(RunCommand("cp -r " + Tar() + " " + dir + "/cut").exit_code, 0);
  const std::string pack2 = dir + "/cut/packs/00002.tar";
  const std::string bytes = base::ReadTextFile(pack2, "p");
  base::WriteFileAtomically(pack2, bytes.substr(0, bytes.size() - 3000));
  auto inspect = RunCommand(Agpush() + " inspect " + dir + "/cut");
  EXPECT_EQ(inspect.exit_code, 1);
  EXPECT_NE(inspect.out.find(pack2 + ":00000005.poses.csv: missing (sample 00000005); the pack is truncated inside a member"),
            std::string::npos)
      << inspect.out;
  const std::string lacks = pack2 + ": lacks member 00000005.poses.csv (sample 00000005 is in samples.csv)";
  EXPECT_NE(inspect.out.find(lacks), std::string::npos) << inspect.out;
  const auto train = RunCommand(Agpush() + " train --dataset " + dir + "/cut --descriptor agsf --out " + dir + "/m.agmodel");
  EXPECT_EQ(train.exit_code, 1);
  EXPECT_NE(train.err.find(lacks), std::string::npos) << train.err;

  // Pack 1 of another seed's dataset: its members' point counts disagree
  // with samples.csv.
  Generate(dir + "/other", "--seed 99");
  ASSERT_EQ(RunCommand("cp -r " + Tar() + " " + dir + "/mixed").exit_code, 0);
  fs::copy_file(dir + "/other/packs/00001.tar", dir + "/mixed/packs/00001.tar", fs::copy_options::overwrite_existing);
  inspect = RunCommand(Agpush() + " inspect " + dir + "/mixed");
  EXPECT_EQ(inspect.exit_code, 1);
  EXPECT_NE(inspect.out.find(dir + "/mixed/packs/00001.tar:00000002.cloud.pcd: "), std::string::npos) << inspect.out;
  EXPECT_NE(inspect.out.find(" points, samples.csv says "), std::string::npos) << inspect.out;
}

// generate --features: the stored matrices follow the dataset's guarantees
// (jobs, shards of both layouts merged, kill -9 and resume), evaluate uses
// them with the results of computing them afterwards, and a resume with
// other descriptors is refused.
TEST(PacksCli, StoredFeaturesKeepEveryGuaranteeAndEvaluateUsesThem) {
  const std::string dir = test::MakeScratchDir();
  const std::string features = " --features agsf,vfh-contact+action";
  Generate(dir + "/ref", "--jobs 1" + features);
  EXPECT_EQ(test::ListFiles(dir + "/ref/features/agsf"),
            (std::vector<std::string>{"00000.ids.npy", "00000.npy", "00001.ids.npy", "00001.npy", "00002.ids.npy",
                                      "00002.npy", "00003.ids.npy", "00003.npy", "00004.ids.npy", "00004.npy",
                                      "failed.csv", "names.txt"}));
  std::vector<std::string> feature_files = kTimestamped;
  for (const auto& f : test::ListFiles(dir + "/ref/features")) feature_files.push_back("features/" + f);
  EXPECT_EQ(test::FirstDifference(Tar(), dir + "/ref", feature_files), "");
  Generate(dir + "/two", "--jobs 2" + features);
  EXPECT_EQ(test::FirstDifference(dir + "/ref", dir + "/two", kTimestamped), "");
  Generate(dir + "/s0", "--shard 0/2" + features);
  Generate(dir + "/s1", "--shard 1/2" + features);
  ASSERT_EQ(RunCommand(Agpush() + " merge " + dir + "/merged " + dir + "/s0 " + dir + "/s1").exit_code, 0);
  EXPECT_EQ(test::FirstDifference(dir + "/ref", dir + "/merged", kTimestamped), "");
  // Files-layout shards hold every other id: their feature packs are partial
  // and the merge interleaves them.
  const std::string files = Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") + features + " --out ";
  for (const std::string& shard : {std::string(" --shard 0/2"), std::string(" --shard 1/2"), std::string()}) {
    ASSERT_EQ(RunCommand(files + dir + "/files" + (shard.empty() ? "" : shard.substr(9, 1)) + shard).exit_code, 0);
  }
  ASSERT_EQ(RunCommand(Agpush() + " merge " + dir + "/files-merged " + dir + "/files0 " + dir + "/files1").exit_code, 0);
  EXPECT_EQ(test::FirstDifference(dir + "/files", dir + "/files-merged", kTimestamped), "");
  for (const int kill_after_ms : {60, 250}) {
    const std::string out = dir + "/killed" + std::to_string(kill_after_ms);
    const int pid = test::SpawnCommand({Agpush(), "generate", test::SourcePath("scenarios/smoke.yaml"), "--out", out,
                                        "--layout", "tar", "--pack-size", "2", "--jobs", "2", "--features",
                                        "agsf,vfh-contact+action"});
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
    ::kill(pid, SIGKILL);
    test::WaitForProcess(pid);
    Generate(out, "--jobs 2" + features);
    EXPECT_EQ(test::FirstDifference(dir + "/ref", out, kTimestamped), "") << "killed after " << kill_after_ms << " ms";
  }
  const auto other = RunCommand(Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") +
                                " --layout tar --pack-size 2 --features agsf --out " + dir + "/ref");
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("holds another dataset (features agsf,vfh-contact+action (options v1-"), std::string::npos)
      << other.err;
  // evaluate reads the stored matrices: the results of computing them.
  for (const std::string& d : {dir + "/ref", Tar()}) {
    const auto r = RunCommand(Agpush() + " evaluate --dataset " + d +
                              " --descriptors agsf,vfh-contact+action --trials 2 --folds 2 --trees 20 --no-cache --out " +
                              dir + "/eval-" + fs::path(d).filename().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(test::FirstDifference(dir + "/eval-ref", dir + "/eval-tar", {"results.csv", "report.md"}), "");
  // A matrix that lost a row is an error naming the file.
  const std::string m = dir + "/ref/features/agsf/00001.npy";
  std::string bytes = base::ReadTextFile(m, "npy");
  bytes.resize(bytes.size() - 35 * 4);
  base::WriteFileAtomically(m, bytes);
  const std::string why = m + ": not an .npy file agpush reads: its shape needs 280 bytes of data, it has 140";
  const auto broken = RunCommand(Agpush() + " train --dataset " + dir + "/ref --descriptor agsf --out " + dir + "/m.agmodel");
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find(why), std::string::npos) << broken.err;
  const auto inspect = RunCommand(Agpush() + " inspect " + dir + "/ref");
  EXPECT_EQ(inspect.exit_code, 1);
  EXPECT_NE(inspect.out.find(why), std::string::npos) << inspect.out;
}

}  // namespace
}  // namespace agpush
