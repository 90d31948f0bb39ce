// The README's bad-input table, one test per class: what agpush says, its
// exit code, and what stays on disk. Each runs the real CLI.

#include "agpush/base/files.h"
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

}  // namespace
}  // namespace agpush
