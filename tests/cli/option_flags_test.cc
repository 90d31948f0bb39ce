#include "agpush/option_flags.h"

#include "agpush/pipeline/sweep.h"

#include "agpush/base/option_error.h"
#include "agpush/learning/cross_validation.h"
#include "agpush/pipeline/dataset/sample_picture.h"
#include "agpush/pipeline/evaluation/evaluation.h"
#include "agpush/pipeline/evaluation/feature_table.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/import_real.h"
#include "pipeline/small_dataset.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace agpush::cli {
namespace {

pipeline::GenerateOptions Generate() {
  pipeline::GenerateOptions o;
  o.out_dir = "d";
  return o;
}

// Per field of the table, a call of the library that rejects a bad value of
// it, and what the user is told.
struct Trigger {
  std::function<void()> call;
  std::string expected;
};

std::map<std::string, Trigger> Triggers() {
  std::map<std::string, Trigger> t;
  t["GenerateOptions::out_dir"] = {[] { pipeline::GenerateOptions{}.Validate(); }, "generate: --out is required"};
  t["GenerateOptions::jobs"] = {[] {
                                  auto o = Generate();
                                  o.jobs = -1;
                                  o.Validate();
                                },
                                "generate: --jobs must be >= 0, got -1"};
  t["GenerateOptions::count"] = {[] {
                                   auto o = Generate();
                                   o.count = 0;
                                   o.Validate();
                                 },
                                 "generate: --count must be > 0, got 0"};
  t["GenerateOptions::png_compression"] = {[] {
                                             auto o = Generate();
                                             o.png_compression = 10;
                                             o.Validate();
                                           },
                                           "generate: --png-compression must be in [0, 9], got 10"};
  t["ImportOptions::out_dir"] = {[] { pipeline::ImportOptions{}.Validate(); }, "import-real: --out is required"};
  t["FeatureTableOptions::jobs"] = {[] {
                                      pipeline::FeatureTableOptions o;
                                      o.jobs = -2;
                                      o.Validate();
                                    },
                                    "--jobs must be >= 0, got -2"};
  t["EvaluateOptions::group_by"] = {[] {
                                      const std::string dir = test::MakeScratchDir();
                                      test::WriteSmallDataset(dir, test::FourClassSamples(12));
                                      pipeline::EvaluateOptions o;
                                      o.descriptors = "agsf";
                                      o.protocol = pipeline::Protocol::kGroupedCv;
                                      o.group_by = "colour";
                                      pipeline::EvaluateDataset(dir, o);
                                    },
                                    "--group-by must be object, pose or push_category, got 'colour'"};
  t["CvOptions::importance_kind"] = {[] {
                                       learning::ForestOptions forest;
                                       forest.backend = learning::ForestBackend::kOpenCvRTrees;
                                       learning::CvOptions cv;
                                       cv.importance = learning::ImportanceMode::kFullFit;
                                       cv.importance_kind = learning::ImportanceKind::kImpurity;
                                       learning::CheckImportanceKind(forest, cv);
                                     },
                                     "--importance-kind impurity needs the agpush forest: opencv-rtrees keeps no "
                                     "per-node sample counts"};
  t["SheetOptions::per_label"] = {[] {
                                    pipeline::SheetOptions o;
                                    o.per_label = 0;
                                    o.Validate();
                                  },
                                  "--per-label must be in [1, 200], got 0"};
  t["RunSweep::only_cell"] = {[] {
                                pipeline::Sweep sweep;
                                sweep.axes.push_back({"descriptors", {pipeline::SweepValue{"agsf", std::string("agsf")}}});
                                pipeline::RunSweep(sweep, test::MakeScratchDir(), {}, 7);
                              },
                              "sweep: --cell 7 is out of range: the sweep has 1 cells (0..0)"};
  return t;
}

// A table entry that no library error names would map nothing, silently.
TEST(OptionFlags, EveryEntryNamesAFieldTheLibraryRejects) {
  const std::map<std::string, Trigger> triggers = Triggers();
  for (const OptionFlag& entry : OptionFlags()) {
    const auto trigger = triggers.find(entry.field);
    ASSERT_NE(trigger, triggers.end()) << entry.field << " has no trigger in this test";
    try {
      trigger->second.call();
      ADD_FAILURE() << entry.field << ": the bad value was accepted";
    } catch (const base::OptionError& e) {
      EXPECT_EQ(e.about().Name(), entry.field);
      EXPECT_EQ(ErrorMessageForUser(e), trigger->second.expected) << e.what();
    }
  }
  EXPECT_EQ(triggers.size(), OptionFlags().size()) << "a trigger of a field the table lacks";
}

TEST(OptionFlags, OtherErrorsAreShownAsTheyAre) {
  EXPECT_EQ(ErrorMessageForUser(std::runtime_error("a.csv: cannot open")), "a.csv: cannot open");
  const base::OptionError unmapped({"PushOptions", "speed"}, "must be > 0, got 0");
  EXPECT_EQ(ErrorMessageForUser(unmapped), "PushOptions::speed must be > 0, got 0");
}

}  // namespace
}  // namespace agpush::cli
