// agpush train and predict end to end: a model trained on one dataset
// predicts another; bad input exits 1 naming the problem.
#include "agpush/base/files.h"
#include "pipeline/small_dataset.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush {
namespace {

using test::RunCommand;

std::vector<test::SmallSample> Labelled(int n) {
  std::vector<test::SmallSample> s;
  const char* labels[] = {"topple", "translate", "rotate_left", "rotate_right"};
  for (int i = 0; i < n; ++i) s.push_back({labels[i % 4], 0.15 * (i % 4) + 0.01 * (i / 4), 0.012 * (i % 4 - 1.5), false});
  return s;
}

std::string Agpush(const std::string& args) { return test::AgpushExecutable() + " " + args; }

TEST(ModelCli, TrainThenPredictADatasetACloudAndAPlannedPush) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/train", Labelled(16));
  const pipeline::DatasetLayout test_set = test::WriteSmallDataset(dir + "/test", Labelled(8));
  const auto train = RunCommand(Agpush("train --dataset " + dir + "/train --descriptor agsf --trees 40 --no-cache --out " +
                                       dir + "/m.agmodel"));
  ASSERT_EQ(train.exit_code, 0) << train.err;
  EXPECT_NE(train.err.find("agsf label model on 16 samples"), std::string::npos) << train.err;

  const auto predict = RunCommand(Agpush("predict --model " + dir + "/m.agmodel --dataset " + dir + "/test --no-cache --out " +
                                         dir + "/p.csv"));
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  const auto lines = test::Lines(base::ReadTextFile(dir + "/p.csv", "predictions"));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "id,predicted,p_topple,p_translate,p_rotate_left,p_rotate_right,truth");
  EXPECT_EQ(lines[1].substr(0, 9), "00000000,");
  EXPECT_EQ(lines[1].substr(lines[1].rfind(',')), ",topple");
  EXPECT_NE(predict.err.find("over 8 labelled samples"), std::string::npos) << predict.err;

  // One cloud with its trajectory is the dataset's row for it.
  const auto one = RunCommand(Agpush("predict --model " + dir + "/m.agmodel --cloud " + test_set.Cloud(2).string() +
                                     " --trajectory " + test_set.Trajectory(2).string()));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto one_lines = test::Lines(one.out);
  ASSERT_EQ(one_lines.size(), 2u);
  EXPECT_EQ(one_lines[1].substr(one_lines[1].find(',')), lines[3].substr(lines[3].find(','), one_lines[1].size() - one_lines[1].find(',')));

  // A planned push 5 cm from the cloud is refused, naming the distance rule.
  const auto far = RunCommand(Agpush("predict --model " + dir + "/m.agmodel --cloud " + test_set.Cloud(2).string() +
                                     " --push 0,0,5,0,1"));
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.err.find("more than max_explicit_contact_offset"), std::string::npos) << far.err;

  // A push without a direction, and a cloud too small to describe, for
  // predict and plan alike: exit 1, the file or value named, nothing written.
  const std::string tiny = dir + "/tiny.pcd";
  base::WriteFileAtomically(tiny, "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                  "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0.6 1 0 0 0\nPOINTS 2\nDATA ascii\n0 0.7 0.01\n"
                                  "0.01 0.7 0.02\n");
  const std::string model = " --model " + dir + "/m.agmodel";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"predict" + model + " --cloud " + test_set.Cloud(2).string() + " --push 0,0.7,0.05,0,0 --out " + dir + "/no.csv",
       "the planned direction (0, 0) is not a horizontal direction"},
      {"predict" + model + " --cloud " + tiny + " --push 0,0.7,0.01,0,1 --out " + dir + "/no.csv",
       tiny + ": the cloud has 2 points; describing it needs at least k = 9"},
      {"plan" + model + " --cloud " + tiny + " --goal topple --out " + dir + "/no-plan",
       tiny + ": the cloud has 2 points; describing it needs at least k = 9"},
      {"plan" + model + " --cloud " + test_set.Cloud(2).string() + " --goal roll --out " + dir + "/no-plan",
       "plan: goal 'roll' is not one of the model's classes (topple, translate, rotate_left, rotate_right)"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(Agpush(args));
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/no.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/no-plan"));
}

TEST(ModelCli, BadInputExitsOneNamingTheProblem) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/data", Labelled(8));
  std::filesystem::create_directories(dir);
  base::WriteFileAtomically(dir + "/junk.agmodel", "not a model\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"train --dataset " + dir + "/data --out " + dir + "/m", "missing required --descriptor"},
      {"train --dataset " + dir + "/data --descriptor agsf --target speed --out " + dir + "/m",
       "unknown regression target 'speed'"},
      {"predict --dataset " + dir + "/data", "missing required --model"},
      {"predict --model " + dir + "/junk.agmodel --dataset " + dir + "/data", "junk.agmodel: not an agpush model file"},
      {"predict --model " + dir + "/junk.agmodel", "give --dataset, or --cloud"},
      {"predict --model " + dir + "/junk.agmodel --cloud c.pcd --trajectory t.csv --push 0,0,0,0,1",
       "--cloud needs exactly one of --trajectory and --push"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(Agpush(args));
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/m"));
}

// plan-eval closes the loop on a generated dataset; every refusal exits 1
// naming the problem and writes nothing.
TEST(ModelCli, PlanEvalReportsEveryGoalAndRefusesWhatItCannotEvaluate) {
  const std::string dir = test::MakeScratchDir();
  const std::string scenario = dir + "/two_boxes.yaml";
  base::WriteFileAtomically(scenario, "name: two_boxes\nseed: 1\ncatalogue: " + test::SourcePath("assets/objects.yaml") +
                                          "\nsamples:\n"
                                          "  - {object: biscuit_box, pose: upright, pushes: {random: 40}}\n"
                                          "  - {object: cookie_pack, pose: flat, pushes: {random: 40}}\n");
  ASSERT_EQ(RunCommand(Agpush("generate " + scenario + " --no-depth --out " + dir + "/data")).exit_code, 0);
  const std::string train = "train --dataset " + dir + "/data --descriptor agsf --trees 40 --no-cache ";
  ASSERT_EQ(RunCommand(Agpush(train + "--out " + dir + "/m.agmodel")).exit_code, 0);
  ASSERT_EQ(RunCommand(Agpush(train + "--exclude-object cookie_pack --out " + dir + "/box.agmodel")).exit_code, 0);
  ASSERT_EQ(RunCommand(Agpush(train + "--target forward_m --out " + dir + "/forward.agmodel")).exit_code, 0);

  const std::string eval = "plan-eval " + scenario + " --trials 2 --candidates 20 ";
  const auto ok = RunCommand(Agpush(eval + "--model " + dir + "/m.agmodel --goal all --seed 2 --out " + dir + "/pe"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto lines = test::Lines(base::ReadTextFile(dir + "/pe/plan-eval.csv", "plan-eval"));
  EXPECT_EQ(lines[0], "goal,object,trials,planned,planned_lo,planned_hi,random,random_lo,random_hi,oracle,oracle_lo,"
                      "oracle_hi,oracle_trials,planned_given_oracle,planned_given_oracle_lo,planned_given_oracle_hi");
  // Per goal: biscuit_box, cookie_pack, all; then a mean row per object.
  ASSERT_EQ(lines.size(), 1u + 4 * 3 + 3);
  EXPECT_EQ(lines[3].substr(0, 15), "topple,all,2,0.");
  EXPECT_EQ(lines.back().substr(0, 11), "mean,all,8,");
  EXPECT_EQ(test::Lines(base::ReadTextFile(dir + "/pe/plan-eval-trials.csv", "trials")).size(), 1u + 2 * 4);
  EXPECT_EQ(base::ReadTextFile(dir + "/pe/plan-eval.png", "png").substr(1, 3), "PNG");
  EXPECT_NE(ok.out.find("rotate_right"), std::string::npos) << ok.out;

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--model " + dir + "/m.agmodel --goal all", "seed 1 is the seed " + dir + "/m.agmodel was trained with"},
      {"--model " + dir + "/m.agmodel --goal roll --seed 2", "goal 'roll' is not one of the model's classes"},
      {"--model " + dir + "/box.agmodel --goal all --seed 2", "was never trained on cookie_pack (it knows biscuit_box)"},
      {"--model " + dir + "/forward.agmodel --goal all --seed 2", "a regression model (forward_m) cannot plan"},
      {"--model " + dir + "/m.agmodel --goal all --seed 2 --trials 81", "has 80 samples, fewer than the 81 trials"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(Agpush(eval + args + " --out " + dir + "/refused"));
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/refused"));
}

}  // namespace
}  // namespace agpush
