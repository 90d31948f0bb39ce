// Crash anywhere, then the same command again: agpush's folders are always
// valid or resumable, and the rerun's result is byte-identical to an
// uninterrupted run (dataset.yaml's creation time and the `seconds` columns
// aside). The crashes are reproducible: AGPUSH_CRASH_AFTER_WRITES=N makes
// the process kill itself with SIGKILL right after its N-th file write or
// rename (base/files.h). Real kill -9 at random moments is in
// generate_cli_test.cc.

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "e2e/dataset_compare.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace agpush {
namespace {

namespace fs = std::filesystem;
using test::RunCommand;

std::string Agpush() { return test::AgpushExecutable(); }

// Runs `command` with the crash point N and checks that it was reached
// (killed by SIGKILL: status 137). The command is not the shell's last, so
// the shell that reports "Killed" is the one whose stderr is captured.
void CrashAt(long n, const std::string& command) {
  const auto r = RunCommand("AGPUSH_CRASH_AFTER_WRITES=" + std::to_string(n) + " " + command + "; echo $?");
  EXPECT_EQ(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1), "137\n") << "crash point " << n << ": " << command;
}

void MustSucceed(const std::string& command) {
  const auto r = RunCommand(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
}

// Per-sample files are written through a temporary file and a rename (two
// writes each); every sample also writes its pending row (two) and appends
// it (one). A lower bound on a run's writes, so every point below is inside.
long GenerateWrites(const std::string& dataset) {
  const auto files = test::ListFiles(dataset, {"dataset.yaml", "samples.csv"});
  const auto rows = test::Lines(base::ReadTextFile(dataset + "/samples.csv", "samples")).size() - 1;
  return 2 * static_cast<long>(files.size()) + 3 * static_cast<long>(rows);
}

// Ten points spread over [1, total].
std::vector<long> Spread(long total) {
  std::vector<long> points;
  for (long k = 0; k < 10; ++k) points.push_back(1 + k * (total - 1) / 9);
  return points;
}

// A results folder compared as its CSVs without their `seconds` column. A
// feature cache is keyed by the files' modification times, so a sweep's
// regenerated datasets cache under other names: the cache is left out.
std::string StripSeconds(const std::string& csv) {
  std::string out;
  int seconds = -1;
  for (const auto& line : test::Lines(csv)) {
    auto f = base::SplitCsvLine(line);
    if (seconds < 0) {
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (f[i] == "seconds") seconds = static_cast<int>(i);
      }
    }
    if (seconds >= 0 && seconds < static_cast<int>(f.size())) f.erase(f.begin() + seconds);
    for (const auto& v : f) out += v + ",";
    out += "\n";
  }
  return out;
}

std::string FirstCsvDifference(const std::string& a, const std::string& b) {
  auto files_a = test::ListFiles(a), files_b = test::ListFiles(b);
  for (auto* files : {&files_a, &files_b}) {
    files->erase(std::remove_if(files->begin(), files->end(),
                                [](const std::string& f) { return f.rfind(".feature-cache/", 0) == 0; }),
                 files->end());
  }
  if (files_a != files_b) return "the file lists differ";
  for (const auto& f : files_a) {
    if (fs::path(f).extension() != ".csv") continue;
    if (StripSeconds(base::ReadTextFile(a + "/" + f, "csv")) != StripSeconds(base::ReadTextFile(b + "/" + f, "csv"))) {
      return f;
    }
  }
  return "";
}

TEST(CrashResume, GenerateCompletesFromAnyWrite) {
  const std::string dir = test::MakeScratchDir();
  const std::string command = Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") + " --jobs 1 --out ";
  MustSucceed(command + dir + "/reference");
  for (const long n : Spread(GenerateWrites(dir + "/reference"))) {
    const std::string out = dir + "/crash" + std::to_string(n);
    CrashAt(n, command + out);
    MustSucceed(command + out);
    EXPECT_EQ(test::FirstDifference(dir + "/reference", out, {"dataset.yaml"}), "") << "crash after write " << n;
  }
}

// The tar layout with stored features: a member appended to a pack counts
// as a write, and so do finishing a pack and each feature file; every crash
// point resumes to the same packs and matrices.
TEST(CrashResume, GenerateTarCompletesFromAnyWrite) {
  const std::string dir = test::MakeScratchDir();
  const std::string command = Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") +
                              " --layout tar --pack-size 2 --features agsf --jobs 1 --out ";
  MustSucceed(command + dir + "/reference");
  long members = 0;
  for (const auto& pack : test::ListFiles(dir + "/reference/packs")) {
    members += static_cast<long>(test::Lines(RunCommand("tar -tf " + dir + "/reference/packs/" + pack).out).size()) + 1;
  }
  const long rows = static_cast<long>(test::Lines(base::ReadTextFile(dir + "/reference/samples.csv", "samples")).size()) - 1;
  ASSERT_EQ(members, 9 * 4 + 5);
  // Per pack: failed.csv, the matrix and the ids, each through a rename.
  const long feature_writes = 5 * 3 * 2;
  for (const long n : Spread(members + rows + feature_writes)) {
    const std::string out = dir + "/crash" + std::to_string(n);
    CrashAt(n, command + out);
    MustSucceed(command + out);
    EXPECT_EQ(test::FirstDifference(dir + "/reference", out, {"dataset.yaml"}), "") << "crash after write " << n;
  }
}

TEST(CrashResume, MergeRestartsFromAnyWrite) {
  const std::string dir = test::MakeScratchDir();
  const std::string generate = Agpush() + " generate " + test::SourcePath("scenarios/smoke.yaml") + " --jobs 1";
  MustSucceed(generate + " --shard 0/2 --out " + dir + "/s0");
  MustSucceed(generate + " --shard 1/2 --out " + dir + "/s1");
  const std::string merge = Agpush() + " merge ";
  MustSucceed(merge + dir + "/reference " + dir + "/s0 " + dir + "/s1");
  // The marker (2), one link per file, samples.csv (2), dataset.yaml (2).
  const long total = 6 + static_cast<long>(test::ListFiles(dir + "/reference", {"dataset.yaml", "samples.csv"}).size());
  for (const long n : {1L, 2L, 3L, total / 2, total - 3, total - 2, total - 1, total}) {
    const std::string out = dir + "/crash" + std::to_string(n);
    CrashAt(n, merge + out + " " + dir + "/s0 " + dir + "/s1");
    MustSucceed(merge + out + " " + dir + "/s0 " + dir + "/s1");
    EXPECT_EQ(test::FirstDifference(dir + "/reference", out, {"dataset.yaml"}), "") << "crash after write " << n;
    EXPECT_FALSE(fs::exists(out + "/.merge-in-progress"));
  }
}

// The crash points of evaluate begin inside its feature-cache writes (the
// first 2 × descriptors writes), then run through the results.
TEST(CrashResume, EvaluateCompletesFromAnyWrite) {
  const std::string dir = test::MakeScratchDir();
  const std::string evaluate = Agpush() + " evaluate --dataset " + test::TestDataPath("real/dataset") +
                               " --descriptors agvfh,agosf-2 --trials 2 --folds 2 --trees 20 --importance none --jobs 1";
  MustSucceed(evaluate + " --cache " + dir + "/reference-cache --out " + dir + "/reference");
  const long total = 4 + 2 * static_cast<long>(test::ListFiles(dir + "/reference").size());
  for (const long n : {1L, 2L, 3L, 4L, 5L, 6L, total / 2, total - 2}) {
    const std::string args = " --cache " + dir + "/cache" + std::to_string(n) + " --out " + dir + "/crash" + std::to_string(n);
    CrashAt(n, evaluate + args);
    MustSucceed(evaluate + args);
    EXPECT_EQ(FirstCsvDifference(dir + "/reference", dir + "/crash" + std::to_string(n)), "") << "crash after write " << n;
    EXPECT_EQ(test::FirstDifference(dir + "/reference-cache", dir + "/cache" + std::to_string(n), {}), "") << n;
  }
}

TEST(CrashResume, SweepCompletesFromAnyWrite) {
  const std::string dir = test::MakeScratchDir();
  const std::string sweep = dir + "/sweep.yaml";
  base::WriteFileAtomically(sweep, "name: crash\nscenario: " + test::SourcePath("scenarios/smoke.yaml") +
                                       "\nevaluate: {trials: 2, folds: 2, trees: 10, seed: 3, importance: none}\n"
                                       "grid:\n  descriptors: [agsf, agosf-1]\n");
  const std::string command = Agpush() + " sweep " + sweep + " --jobs 1 --out ";
  MustSucceed(command + dir + "/reference");
  const long total = static_cast<long>(test::ListFiles(dir + "/reference").size());  // each file is at least one write
  for (const long n : {1L, 5L, 20L, total / 2, total}) {
    const std::string out = dir + "/crash" + std::to_string(n);
    CrashAt(n, command + out);
    MustSucceed(command + out);
    EXPECT_EQ(FirstCsvDifference(dir + "/reference", out), "") << "crash after write " << n;
  }
}

}  // namespace
}  // namespace agpush
