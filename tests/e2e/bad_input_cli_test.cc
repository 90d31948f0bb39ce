// The README's bad-input table, one test per class: what agpush says, its
// exit code, and what stays on disk. Each runs the real CLI.

#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "e2e/dataset_compare.h"
#include "pipeline/small_dataset.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush {
namespace {

namespace fs = std::filesystem;
using test::RunCommand;

std::string Agpush(const std::string& args) { return test::AgpushExecutable() + " " + args; }

// Runs agpush; expects exit code 1 and `message` in its stderr.
void ExpectError(const std::string& args, const std::string& message) {
  const auto r = RunCommand(Agpush(args));
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.err;
}

std::string RealCloud() { return test::TestDataPath("real/dataset/clouds/00000/00000000.pcd"); }
std::string RealTrajectory() { return test::TestDataPath("real/dataset/trajectories/00000/00000000.csv"); }
std::string Describe(const std::string& cloud, const std::string& trajectory) {
  return "describe --descriptors agvfh --cloud " + cloud + " --trajectory " + trajectory;
}

TEST(BadInput, TruncatedPcd) {
  const std::string dir = test::MakeScratchDir();
  const std::string pcd = base::ReadTextFile(RealCloud(), "pcd");
  base::WriteFileAtomically(dir + "/cut.pcd", pcd.substr(0, 3000));
  ExpectError(Describe(dir + "/cut.pcd", RealTrajectory()), dir + "/cut.pcd: truncated: the compressed block has ");
}

TEST(BadInput, NanPoints) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/nan.pcd",
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0.1 0.2 0.3\n0.1 nan 0.3\n");
  ExpectError(Describe(dir + "/nan.pcd", RealTrajectory()),
              dir + "/nan.pcd: point 1 is not finite (NaN or Inf); segmented object clouds must be dense");
}

TEST(BadInput, EmptyCloud) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/empty.pcd",
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  ExpectError(Describe(dir + "/empty.pcd", RealTrajectory()), dir + "/empty.pcd: the cloud is empty");
}

TEST(BadInput, TrajectoryThatNeverReachesTheObject) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/far.csv", "t,x,y,z\n0,5,5,0.05\n1,5,6,0.05\n");
  ExpectError(Describe(RealCloud(), dir + "/far.csv"),
              "push: the trajectory never reaches the cloud (closest approach ");
}

TEST(BadInput, TrajectoryWithFewerThanTwoSamples) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/one.csv", "t,x,y,z\n0,0,0.6,0.05\n");
  ExpectError(Describe(RealCloud(), dir + "/one.csv"), dir + "/one.csv: the trajectory has 1 sample(s); a push needs at least 2");
}

TEST(BadInput, UnknownDescriptor) {
  ExpectError("describe --descriptors agvfx --cloud " + RealCloud() + " --trajectory " + RealTrajectory(),
              "unknown descriptor 'agvfx' (see `agpush describe --list`)");
}

// A box of w × d × h metres as OBJ (base centre at the origin); `open`
// leaves its top off.
std::string BoxObj(double w, double d, double h, bool open = false) {
  std::string obj;
  for (int i = 0; i < 8; ++i) {
    obj += "v " + std::to_string((i & 1 ? 0.5 : -0.5) * w) + " " + std::to_string((i & 2 ? 0.5 : -0.5) * d) + " " +
           std::to_string(i & 4 ? h : 0.0) + "\n";
  }
  obj += "f 1 3 4\nf 1 4 2\nf 1 2 6\nf 1 6 5\nf 2 4 8\nf 2 8 6\nf 4 3 7\nf 4 7 8\nf 3 1 5\nf 3 5 7\n";
  if (!open) obj += "f 5 6 8\nf 5 8 7\n";
  return obj;
}

// A scenario of one push of `thing`, whose mesh is `obj` (written unless empty).
std::string ThingScenario(const std::string& dir, const std::string& obj) {
  if (!obj.empty()) base::WriteFileAtomically(dir + "/thing.obj", obj);
  base::WriteFileAtomically(dir + "/objects.yaml",
                            "objects:\n  - name: thing\n    visual_mesh: thing.obj\n    mass: 0.2\n    friction: 0.3\n"
                            "    restitution: 0.1\n    poses:\n      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}\n");
  base::WriteFileAtomically(dir + "/s.yaml", "name: thing\ncatalogue: objects.yaml\nsamples:\n"
                                             "  - {object: thing, pose: upright, pushes: {centre: 1}}\n");
  return dir + "/s.yaml";
}

TEST(BadInput, MissingMeshFile) {
  const std::string dir = test::MakeScratchDir();
  ExpectError("generate " + ThingScenario(dir, "") + " --out " + dir + "/out",
              "s.yaml:2: catalogue: " + dir + "/objects.yaml: object 'thing': visual_mesh: no such mesh file '" + dir +
                  "/thing.obj'");
  EXPECT_FALSE(fs::exists(dir + "/out"));  // found when the scenario loads
}

TEST(BadInput, ZeroVolumeMesh) {
  const std::string dir = test::MakeScratchDir();
  ExpectError("generate " + ThingScenario(dir, BoxObj(0.1, 0.1, 0.0)) + " --out " + dir + "/out",
              dir + "/thing.obj: the mesh has zero volume");
  EXPECT_EQ(test::Lines(base::ReadTextFile(dir + "/out/samples.csv", "samples")).size(), 1u);  // the header only
}

TEST(BadInput, MeshInMillimetres) {
  const std::string dir = test::MakeScratchDir();
  ExpectError("generate " + ThingScenario(dir, BoxObj(60, 60, 200)) + " --out " + dir + "/out",
              dir + "/thing.obj: the mesh is 200 m across at mesh_scale 1; that looks like millimetres: set "
                    "mesh_scale: 0.001 for object 'thing' in the catalogue");
  EXPECT_EQ(test::Lines(base::ReadTextFile(dir + "/out/samples.csv", "samples")).size(), 1u);  // the header only
}

// An open surface is accepted: collision and mass use the convex hull of each
// piece, and the renderer draws what there is (the open top faces away from
// the camera's view of the sides). The push is simulated like any other.
TEST(BadInput, OpenMeshIsAcceptedThroughItsHull) {
  const std::string dir = test::MakeScratchDir();
  const auto r = RunCommand(Agpush("generate " + ThingScenario(dir, BoxObj(0.06, 0.06, 0.2, true)) + " --out " + dir +
                                   "/out --no-depth"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = base::ReadTextFile(dir + "/out/samples.csv", "samples");
  EXPECT_NE(csv.find("\n00000000,thing,upright,"), std::string::npos) << csv;
}

TEST(BadInput, OneClassDatasetToEvaluate) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/data", {{"topple"}, {"topple", 0.1}, {"topple", 0.2}, {"topple", 0.3}});
  ExpectError("evaluate --dataset " + dir + "/data --descriptors agsf --trials 1 --folds 2 --no-cache --out " + dir + "/out",
              dir + "/data/samples.csv: only one class (topple) among the valid samples; evaluation needs at least two "
                    "classes");
  EXPECT_FALSE(fs::exists(dir + "/out/results.csv"));
}

TEST(BadInput, MergeOfShardsWithDifferentSeeds) {
  const std::string dir = test::MakeScratchDir();
  const std::string smoke = test::SourcePath("scenarios/smoke.yaml");
  ASSERT_EQ(RunCommand(Agpush("generate " + smoke + " --count 2 --shard 0/2 --out " + dir + "/a")).exit_code, 0);
  ASSERT_EQ(RunCommand(Agpush("generate " + smoke + " --count 2 --shard 1/2 --seed 8 --out " + dir + "/b")).exit_code, 0);
  ExpectError("merge " + dir + "/m " + dir + "/a " + dir + "/b", "are shards of different datasets (seed 8 vs 7)");
  EXPECT_FALSE(fs::exists(dir + "/m"));
}

TEST(BadInput, ModelOfAnotherDescriptorBuild) {
  const std::string dir = test::MakeScratchDir();
  std::string model = base::ReadTextFile(test::SourcePath("tests/fuzz/seeds/model_file/agvfh-agpush.agmodel"), "model");
  const std::string key = "descriptor_fingerprint: ";
  model.replace(model.find(key) + key.size(), 19, "v0-0000000000000000");
  // As an older build would have written it: with a checksum of its own header.
  const std::size_t checksum = model.find("header_checksum: ") + 17;
  model.replace(checksum, 16, base::ContentHash(model.substr(0, checksum - 17)));
  base::WriteFileAtomically(dir + "/old.agmodel", model);
  ExpectError("predict --model " + dir + "/old.agmodel --cloud " + RealCloud() + " --trajectory " + RealTrajectory() +
                  " --out " + dir + "/p.csv",
              "old.agmodel: its agvfh features were computed with descriptor fingerprint v0-0000000000000000");
  EXPECT_FALSE(fs::exists(dir + "/p.csv"));
}

// A full disk (a file-size limit): a clear error naming the file; what was
// there before stays as it was.
TEST(BadInput, DiskFullDuringEvaluate) {
  const std::string dir = test::MakeScratchDir();
  fs::create_directories(dir + "/out");
  base::WriteFileAtomically(dir + "/out/results.csv", "an earlier result\n");
  const auto r = RunCommand("ulimit -f 8; " + Agpush("evaluate --dataset " + test::TestDataPath("real/dataset") +
                                                     " --descriptors agvfh --trials 1 --folds 2 --trees 10 --no-cache "
                                                     "--importance none --out " + dir + "/out"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write: File too large"), std::string::npos) << r.err;
  EXPECT_EQ(base::ReadTextFile(dir + "/out/results.csv", "results"), "an earlier result\n");
}

TEST(BadInput, DiskFullDuringMerge) {
  const std::string dir = test::MakeScratchDir();
  const std::string smoke = test::SourcePath("scenarios/smoke.yaml");
  ASSERT_EQ(RunCommand(Agpush("generate " + smoke + " --count 4 --shard 0/2 --out " + dir + "/a")).exit_code, 0);
  ASSERT_EQ(RunCommand(Agpush("generate " + smoke + " --count 4 --shard 1/2 --out " + dir + "/b")).exit_code, 0);
  // Hard links need no space: copies (another file system) do. /dev/shm is
  // a tmpfs on Linux, so the merge there copies, under the size limit.
  const std::string out = "/dev/shm/agpush-merge-" + std::to_string(::getpid());
  fs::remove_all(out);
  const auto r = RunCommand("ulimit -f 100; " + Agpush("merge " + out + " " + dir + "/a " + dir + "/b"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // libstdc++'s copy_file reports the refused write as EIO or EFBIG.
  EXPECT_EQ(r.err.rfind("agpush: error: " + out + "/", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(": cannot write: "), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out + "/.merge-in-progress"));  // the rerun restarts it
  ASSERT_EQ(RunCommand(Agpush("merge " + out + " " + dir + "/a " + dir + "/b")).exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/.merge-in-progress"));
  ASSERT_EQ(RunCommand(Agpush("generate " + smoke + " --count 4 --out " + dir + "/whole")).exit_code, 0);
  EXPECT_EQ(test::FirstDifference(dir + "/whole", out, {"dataset.yaml"}), "");
  fs::remove_all(out);
}

// --- Bad input, second round (issue 25) ---

std::string Bytes(const std::string& path) { return base::ReadTextFile(path, "test input"); }

// A model file of this build (the fuzz seed, a version-3 file) copied to `dir`.
std::string CopyModel(const std::string& dir) {
  const std::string model = dir + "/m.agmodel";
  fs::copy_file(test::SourcePath("tests/fuzz/seeds/model_file/agvfh-agpush.agmodel"), model);
  return model;
}

TEST(BadInput, OutputThatIsAnInputIsRefused) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/data", {{"topple"}, {"translate", 0.1}, {"topple", 0.2}, {"translate", 0.3}});
  const std::string samples = Bytes(dir + "/data/samples.csv");
  ExpectError("train --dataset " + dir + "/data --descriptor agsf --trees 5 --no-cache --out " + dir + "/data/samples.csv",
              "train: --out " + dir + "/data/samples.csv lies inside the --dataset dataset " + dir + "/data; ");
  // Inside the dataset, though no file of it, is refused too: only generate
  // and merge write there.
  ExpectError("train --dataset " + dir + "/data --descriptor agsf --no-cache --out " + dir + "/data/m.agmodel",
              "train: --out " + dir + "/data/m.agmodel lies inside the --dataset dataset " + dir + "/data; only generate and "
              "merge write into a dataset folder");
  EXPECT_EQ(Bytes(dir + "/data/samples.csv"), samples);
  EXPECT_FALSE(fs::exists(dir + "/data/m.agmodel"));

  const std::string model = CopyModel(dir);
  const std::string model_bytes = Bytes(model);
  ExpectError("predict --model " + model + " --cloud " + RealCloud() + " --trajectory " + RealTrajectory() + " --out " + model,
              "predict: --out " + model + " is the --model input " + model);
  EXPECT_EQ(Bytes(model), model_bytes);

  // Through `..` and a symbolic link.
  fs::copy_file(RealCloud(), dir + "/c.pcd");
  fs::create_directories(dir + "/sub");
  fs::create_symlink(dir + "/c.pcd", dir + "/link.pcd");
  const std::string cloud = Bytes(dir + "/c.pcd");
  ExpectError(Describe(dir + "/c.pcd", RealTrajectory()) + " --out " + dir + "/sub/../link.pcd",
              "describe: --out " + dir + "/sub/../link.pcd is the --cloud input " + dir + "/c.pcd");
  EXPECT_EQ(Bytes(dir + "/c.pcd"), cloud);

  ExpectError("evaluate --dataset " + dir + "/data --descriptors agsf --no-cache --out " + dir + "/data/results",
              "evaluate: --out " + dir + "/data/results lies inside the --dataset dataset " + dir + "/data");
  ExpectError("show " + dir + "/data --id 0 --out " + dir + "/data/samples.csv", "show: --out ");
  EXPECT_EQ(Bytes(dir + "/data/samples.csv"), samples);
}

TEST(BadInput, MergeIntoOneOfItsShardsIsRefused) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/a", {{"topple"}, {"translate", 0.1}}, 0, 2);
  test::WriteSmallDataset(dir + "/out/b", {{"topple"}, {"translate", 0.1}}, 1, 2);
  const std::string samples = Bytes(dir + "/a/samples.csv");
  ExpectError("merge " + dir + "/a " + dir + "/a " + dir + "/out/b", "merge: OUT " + dir + "/a is the SHARD_DIR input");
  ExpectError("merge " + dir + "/out " + dir + "/a " + dir + "/out/b",
              "merge: the SHARD_DIR " + dir + "/out/b lies inside OUT " + dir + "/out, which merge may empty");
  EXPECT_EQ(Bytes(dir + "/a/samples.csv"), samples);
  EXPECT_TRUE(fs::exists(dir + "/out/b/samples.csv"));
  ExpectError("merge " + dir + "/m", "merge: no SHARD_DIR given (usage: agpush merge OUT SHARD_DIR...)");
}

TEST(BadInput, SeedsAndCountsAreCheckedIntegers) {
  const std::string dir = test::MakeScratchDir();
  const std::string generate = "generate " + test::SourcePath("scenarios/smoke.yaml") + " --count 1 --out " + dir + "/out";
  ExpectError(generate + " --seed -1", "generate: --seed: '-1' is out of range [0, 18446744073709551615]");
  ExpectError(generate + " --seed 18446744073709551616",
              "generate: --seed: '18446744073709551616' is out of range [0, 18446744073709551615]");
  ExpectError(generate + " --seed 1.5", "generate: --seed: '1.5' is not an integer");
  ExpectError(generate + " --seed 0x10", "generate: --seed: '0x10' is not an integer");
  ExpectError(generate + " --jobs 99999999999", "generate: --jobs: '99999999999' is out of range [0, 2147483647]");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  ExpectError("evaluate --dataset " + test::TestDataPath("real/dataset") + " --trees 3000000 --out " + dir + "/e",
              "evaluate: --trees: '3000000' is out of range [1, 100000]");
  base::WriteFileAtomically(dir + "/s.yaml", "name: s\nseed: -1\ncatalogue: " + test::SourcePath("assets/objects.yaml") +
                                                 "\nsamples:\n  - {object: book, pose: flat, pushes: {centre: 1}}\n");
  ExpectError("generate " + dir + "/s.yaml --out " + dir + "/out",
              dir + "/s.yaml:2: the scenario: seed: '-1' is out of range [0, 18446744073709551615]");
}

TEST(BadInput, LayoutPackSizeAndFeaturesAreChecked) {
  const std::string dir = test::MakeScratchDir();
  const std::string generate = "generate " + test::SourcePath("scenarios/smoke.yaml") + " --count 1 --out " + dir + "/out";
  ExpectError(generate + " --layout zip", "generate: --layout: unknown layout 'zip' (known: files, tar)");
  ExpectError(generate + " --layout tar --pack-size 0", "generate: --pack-size: '0' is out of range [1, 100000]");
  ExpectError(generate + " --pack-size 10", "generate: the pack size (--pack-size) applies to the tar layout only");
  ExpectError(generate + " --features agsf,nosuch", "generate: --features: unknown descriptor 'nosuch'");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  ExpectError("convert " + test::TestDataPath("real/dataset") + " --layout rar --out " + dir + "/c",
              "convert: --layout: unknown layout 'rar' (known: files, tar)");
  EXPECT_FALSE(fs::exists(dir + "/c"));
}

TEST(BadInput, CountsHaveDocumentedBounds) {
  const std::string dir = test::MakeScratchDir();
  const std::string model = CopyModel(dir);
  ExpectError("plan --model " + model + " --cloud " + RealCloud() + " --goal topple --candidates 1000000000 --out " + dir + "/p",
              "plan: --candidates: '1000000000' is out of range [1, 100000]");
  ExpectError("show " + test::TestDataPath("real/dataset") + " --sheet --per-label 100000 --out " + dir + "/s.png",
              "show: --per-label: '100000' is out of range [1, 200]");
  ExpectError("paper --seeds 1000 --out " + dir + "/paper", "paper: --seeds: '1000' is out of range [1, 100]");
  base::WriteFileAtomically(dir + "/sweep.yaml", "name: s\nscenario: " + test::SourcePath("scenarios/smoke.yaml") +
                                                     "\nevaluate: {trees: 1000000}\ngrid: {descriptors: [agsf]}\n");
  ExpectError("sweep " + dir + "/sweep.yaml --cells", "sweep.yaml:3: evaluate: trees: '1000000' is out of range [1, 100000]");
  EXPECT_FALSE(fs::exists(dir + "/p"));
}

// A version-3 header is covered by its checksum: an edited class name or
// class order is refused, not predicted with.
TEST(BadInput, EditedModelHeader) {
  const std::string dir = test::MakeScratchDir();
  const std::string model = CopyModel(dir);
  std::string bytes = Bytes(model);
  const std::size_t classes = bytes.find("\nclasses: ") + 10;
  ASSERT_EQ(bytes.compare(classes, 6, "topple"), 0) << bytes.substr(0, 300);
  bytes[classes] = 'T';
  base::WriteFileAtomically(dir + "/edited.agmodel", bytes);
  ExpectError("predict --model " + dir + "/edited.agmodel --cloud " + RealCloud() + " --trajectory " + RealTrajectory() +
                  " --out " + dir + "/p.csv",
              dir + "/edited.agmodel: corrupt model header: header_checksum is ");
  EXPECT_FALSE(fs::exists(dir + "/p.csv"));
}

// A version-2 file (before the checksum) still loads, with a warning.
TEST(BadInput, VersionTwoModelLoadsWithAWarning) {
  const std::string dir = test::MakeScratchDir();
  std::string bytes = Bytes(CopyModel(dir));
  bytes.replace(0, 15, "agpush-model: 2");
  const std::size_t checksum = bytes.find("header_checksum: ");
  bytes.erase(checksum, bytes.find('\n', checksum) + 1 - checksum);
  base::WriteFileAtomically(dir + "/v2.agmodel", bytes);
  const auto r = RunCommand(Agpush("predict --model " + dir + "/v2.agmodel --cloud " + RealCloud() + " --trajectory " +
                                   RealTrajectory()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("agpush: warning: " + dir + "/v2.agmodel: model header version 2 has no checksum"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.rfind("id,predicted,", 0), 0u) << r.out;
}

std::string AsciiPcd(const std::string& viewpoint, const std::vector<std::string>& points) {
  std::string pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                    std::to_string(points.size()) + "\nHEIGHT 1\nVIEWPOINT " + viewpoint + "\nPOINTS " +
                    std::to_string(points.size()) + "\nDATA ascii\n";
  for (const std::string& p : points) pcd += p + "\n";
  return pcd;
}

TEST(BadInput, HugeCoordinates) {
  const std::string dir = test::MakeScratchDir();
  const std::string huge = test::SourcePath("tests/fuzz/regressions/pcd/huge-coordinates.pcd");
  ExpectError(Describe(huge, RealTrajectory()),
              huge + ": point 0 (-7.38226164e+37, 2.56073108e+38, 2.06068044e+38) lies beyond 10000 m of the table "
                     "frame's origin");
  ExpectError("predict --model " + CopyModel(dir) + " --cloud " + huge + " --push 0,0,0,0,1", huge + ": point 0 ");
}

TEST(BadInput, NonFiniteOrZeroViewpoint) {
  const std::string dir = test::MakeScratchDir();
  std::vector<std::string> points;
  for (int i = 0; i < 12; ++i) points.push_back("0." + std::to_string(10 + i) + " 0.6 0.0" + std::to_string(i));
  base::WriteFileAtomically(dir + "/nan.pcd", AsciiPcd("nan 0 0 1 0 0 0", points));
  ExpectError(Describe(dir + "/nan.pcd", RealTrajectory()),
              dir + "/nan.pcd:8: VIEWPOINT nan 0 0 1 0 0 0 is not finite (NaN or Inf)");
  base::WriteFileAtomically(dir + "/zero.pcd", AsciiPcd("0 0 1 0 0 0 0", points));
  ExpectError(Describe(dir + "/zero.pcd", RealTrajectory()),
              dir + "/zero.pcd: VIEWPOINT 0 0 1 0 0 0 0: the quaternion qw qx qy qz has norm 0; it must be a unit "
                    "quaternion");
}

TEST(BadInput, DegenerateNeighbourhoodNamesTheFileAndWhy) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/same.pcd", AsciiPcd("0 0 1 1 0 0 0", std::vector<std::string>(12, "0.1 0.6 0.05")));
  ExpectError(Describe(dir + "/same.pcd", RealTrajectory()),
              dir + "/same.pcd: normals: point 0 has a degenerate 9-neighbourhood: its neighbours coincide (duplicate "
                    "points); no normal exists");
}

TEST(BadInput, EvaluateChecksItsOutputFolderFirst) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/file", "x");
  ExpectError("evaluate --dataset " + test::TestDataPath("real/dataset") + " --descriptors agsf --no-cache --out " + dir +
                  "/file/out",
              "evaluate: --out " + dir + "/file/out: cannot create the folder: Not a directory");
}

TEST(BadInput, FoldsLargerThanAClassNameTheClass) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/data", {{"topple"}, {"translate", 0.1}, {"topple", 0.2}, {"translate", 0.3}, {"topple", 0.4}});
  ExpectError("evaluate --dataset " + dir + "/data --descriptors agsf --trials 1 --folds 3 --no-cache --out " + dir + "/out",
              dir + "/data/samples.csv: class translate has 2 valid samples, fewer than the 3 folds");
}

// Resume checks that each committed row has its files and simulates the
// samples that lost some again, byte-identical.
TEST(BadInput, ResumeRestoresDeletedFiles) {
  const std::string dir = test::MakeScratchDir();
  const std::string generate = "generate " + test::SourcePath("scenarios/smoke.yaml") + " --count 3 --out " + dir + "/d";
  ASSERT_EQ(RunCommand(Agpush(generate)).exit_code, 0);
  const std::string cloud = dir + "/d/clouds/00000/00000001.pcd", depth = dir + "/d/depth/00000/00000002.png";
  const std::string trajectory = dir + "/d/trajectories/00000/00000000.csv";
  const std::string cloud_bytes = Bytes(cloud), depth_bytes = Bytes(depth), trajectory_bytes = Bytes(trajectory);
  fs::remove(cloud);
  fs::remove(depth);
  fs::remove(trajectory);
  const auto r = RunCommand(Agpush(generate));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(3 already there, of which 3 had lost files, now restored)"), std::string::npos) << r.err;
  EXPECT_EQ(Bytes(cloud), cloud_bytes);
  EXPECT_EQ(Bytes(depth), depth_bytes);
  EXPECT_EQ(Bytes(trajectory), trajectory_bytes);
  EXPECT_EQ(RunCommand(Agpush("inspect " + dir + "/d")).exit_code, 0);
}

// dataset.yaml against the rows: inspect reports each disagreement, and
// train and evaluate refuse the dataset with the same words.
TEST(BadInput, DatasetRecordThatDisagreesWithItsRows) {
  const std::string dir = test::MakeScratchDir();
  ASSERT_EQ(RunCommand(Agpush("generate " + test::SourcePath("scenarios/smoke.yaml") + " --count 3 --no-depth --out " +
                              dir + "/d")).exit_code, 0);
  const std::string yaml = Bytes(dir + "/d/dataset.yaml");
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string edited = yaml;
    const std::size_t at = edited.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    edited.replace(at, from.size(), to);
    base::WriteFileAtomically(dir + "/d/dataset.yaml", edited);
  };
  edit("\ncount: 3\n", "\ncount: 4\n");
  const auto r = RunCommand(Agpush("inspect " + dir + "/d"));
  EXPECT_EQ(r.exit_code, 1);
  const std::string rows = dir + "/d/samples.csv: 3 rows, but a complete dataset holds 4 rows (dataset.yaml: count 4)";
  EXPECT_NE(r.out.find(rows), std::string::npos) << r.out;
  ExpectError("train --dataset " + dir + "/d --descriptor agsf --no-cache --out " + dir + "/m.agmodel", rows);
  EXPECT_FALSE(fs::exists(dir + "/m.agmodel"));

  edit("rotate_yaw_deg: ", "rotate_yaw_deg: 1");
  ExpectError("evaluate --dataset " + dir + "/d --descriptors agsf --no-cache --out " + dir + "/e",
              dir + "/d/dataset.yaml: scenario_hash is ");
  base::WriteFileAtomically(dir + "/d/dataset.yaml", yaml);
  EXPECT_EQ(RunCommand(Agpush("inspect " + dir + "/d")).exit_code, 0);

  base::WriteFileAtomically(dir + "/d/cameras.csv", "id,width,height,fx,fy,cx,cy\n0,640,480,-1,570,320,240\n");
  const auto c = RunCommand(Agpush("inspect " + dir + "/d"));
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.out.find(dir + "/d/cameras.csv:2: focal lengths must be positive"), std::string::npos) << c.out;
}

TEST(BadInput, SamplesCsvHeaderNamesTheColumn) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/data", {{"topple"}, {"translate", 0.1}});
  std::string csv = Bytes(dir + "/data/samples.csv");
  const std::size_t at = csv.find(",mass,");
  csv.erase(at, 5);
  base::WriteFileAtomically(dir + "/data/samples.csv", csv);
  const std::string missing = dir + "/data/samples.csv:1: not a samples.csv header: missing column 'mass'";
  const auto r = RunCommand(Agpush("inspect " + dir + "/data"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(missing), std::string::npos) << r.out;
  ExpectError("train --dataset " + dir + "/data --descriptor agsf --no-cache --out " + dir + "/m.agmodel", missing);
  csv.insert(at, ",mass,weight");
  base::WriteFileAtomically(dir + "/data/samples.csv", csv);
  ExpectError("train --dataset " + dir + "/data --descriptor agsf --no-cache --out " + dir + "/m.agmodel",
              "not a samples.csv header: unexpected column 'weight'");
}

TEST(BadInput, FolderWhereAFileIsExpected) {
  const std::string dir = test::MakeScratchDir();
  fs::create_directories(dir + "/t.csv");
  ExpectError(Describe(RealCloud(), dir + "/t.csv"), dir + "/t.csv: is a folder, expected a trajectory file");
}

// A feature cache that cannot be used is a warning: the command computes
// what it would have held and ends as without a cache.
TEST(BadInput, UnusableCacheIsAWarning) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/cache", "a file, not a folder");
  const auto r = RunCommand(Agpush("evaluate --dataset " + test::TestDataPath("real/dataset") +
                                   " --descriptors agsf --trials 1 --folds 2 --trees 5 --importance none --cache " + dir +
                                   "/cache --out " + dir + "/out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("agpush: warning: feature cache " + dir + "/cache/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; going on without it"), std::string::npos) << r.err;
  EXPECT_EQ(Bytes(dir + "/cache"), "a file, not a folder");
  const auto plain = RunCommand(Agpush("evaluate --dataset " + test::TestDataPath("real/dataset") +
                                       " --descriptors agsf --trials 1 --folds 2 --trees 5 --importance none --no-cache "
                                       "--out " + dir + "/plain"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  // report.md records the time it was written; results.csv the seconds taken.
  EXPECT_EQ(test::FirstDifference(dir + "/plain", dir + "/out", {"results.csv", "report.md"}), "");
}

// catalogue import: an object that cannot be imported is skipped with its
// reason naming the file; with none imported the command fails and an
// earlier catalogue stays as it was.
TEST(BadInput, CatalogueImportOfBadUrdfs) {
  const std::string dir = test::MakeScratchDir();
  fs::create_directories(dir + "/empty");
  ExpectError("catalogue import " + dir + "/empty --out " + dir + "/c.yaml",
              dir + "/empty: no *.urdf file in the folder or its subfolders");
  fs::create_directories(dir + "/in/junk");
  base::WriteFileAtomically(dir + "/in/junk/model.urdf", "not XML");
  fs::create_directories(dir + "/in/ghost");
  base::WriteFileAtomically(dir + "/in/ghost/model.urdf",
                            "<robot name=\"model.urdf\"><link name=\"l\"><visual><geometry><mesh filename=\"gone.obj\"/>"
                            "</geometry></visual></link></robot>\n");
  fs::create_directories(dir + "/in/bare");
  base::WriteFileAtomically(dir + "/in/bare/model.urdf", "<robot name=\"model.urdf\"><link name=\"l\"/></robot>\n");
  base::WriteFileAtomically(dir + "/c.yaml", "an earlier catalogue\n");
  const auto r = RunCommand(Agpush("catalogue import " + dir + "/in --out " + dir + "/c.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("agpush: error: catalogue import: no object imported (3 skipped)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped junk: " + dir + "/in/junk/model.urdf: not a URDF (urdfdom: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped ghost: " + dir + "/in/ghost/model.urdf: no usable mesh: gone.obj is missing"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped bare: " + dir + "/in/bare/model.urdf: no link with a mesh (1 links)"), std::string::npos)
      << r.err;
  EXPECT_EQ(Bytes(dir + "/c.yaml"), "an earlier catalogue\n");
}

}  // namespace
}  // namespace agpush
