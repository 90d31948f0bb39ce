#include "agpush/pipeline/model/plan_evaluation.h"

#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/model/training.h"
#include "agpush/sim/catalogue.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

// Two boxes pushed along random lines: small enough to generate and train
// in a few seconds, varied enough for all four outcomes.
Scenario TwoBoxes(std::uint64_t seed) {
  return ParseScenario("name: two_boxes\nseed: " + std::to_string(seed) + "\ncatalogue: " +
                           test::SourcePath("assets/objects.yaml") +
                           "\nsamples:\n"
                           "  - {object: biscuit_box, pose: upright, pushes: {random: 40}}\n"
                           "  - {object: cookie_pack, pose: flat, pushes: {random: 40}}\n",
                       "two_boxes.yaml", ".");
}

struct Fixture {
  Model model;
};

const Fixture& Trained() {
  static const Fixture* f = [] {
    GenerateOptions g;
    g.out_dir = test::MakeScratchDir() + "/data";
    g.write_depth = false;
    GenerateDataset(TwoBoxes(1), g);
    TrainOptions o;
    o.descriptor = "agsf";
    o.forest.trees = 40;
    return new Fixture{TrainModel(g.out_dir, o)};
  }();
  return *f;
}

PlanEvalOptions Quick(int jobs) {
  PlanEvalOptions o;
  o.trials = 3;
  o.seed = 2;
  o.plan = PlanOptions::ForCandidates(20);
  o.jobs = jobs;
  return o;
}

TEST(PlanEvalScenes, SpreadOverTheMatchingSamplesInOrder) {
  const Scenario s = TwoBoxes(2);
  const sim::Catalogue catalogue = sim::LoadCatalogue(s.catalogue);
  EXPECT_EQ(PlanEvalScenes(s, catalogue, 4, {}), (std::vector<std::int64_t>{0, 20, 40, 60}));
  // Samples 40..79 are the cookie pack's.
  EXPECT_EQ(PlanEvalScenes(s, catalogue, 4, {"cookie_pack"}), (std::vector<std::int64_t>{40, 50, 60, 70}));
  EXPECT_EQ(PlanEvalScenes(s, catalogue, 80, {}).back(), 79);
  EXPECT_THROW_MESSAGE(PlanEvalScenes(s, catalogue, 41, {"biscuit_box"}), std::invalid_argument,
                       "plan-eval: scenario 'two_boxes' has 40 samples of biscuit_box, fewer than the 41 trials "
                       "asked for");
}

// Every candidate's outcome is the simulator's for its own line in the
// trial's settled scene; planned is the goal's argmax, random a seeded pick;
// the result does not depend on the thread count.
TEST(RunPlanEval, ExecutesEveryCandidateAndChoosesByTheModel) {
  const Fixture& f = Trained();
  const Scenario scenario = TwoBoxes(1);
  const PlanEvalResult one = RunPlanEval(scenario, f.model, "m", Quick(1));
  EXPECT_EQ(one.seed, 2u);
  EXPECT_EQ(one.goals, f.model.header.classes);
  ASSERT_EQ(one.trials.size(), 3u);
  EXPECT_EQ(one.trials[0].scene, 0);
  EXPECT_EQ(one.trials[2].scene, 53);
  EXPECT_EQ(one.trials[2].object, "cookie_pack");

  Scenario seed2 = scenario;
  seed2.seed = 2;
  const sim::Catalogue catalogue = sim::LoadCatalogue(seed2.catalogue);
  const SceneSettings scene = SceneSettingsFor(seed2);
  for (const PlanEvalTrial& t : one.trials) {
    ASSERT_EQ(t.failure, "") << t.trial;
    ASSERT_GE(t.candidates.size(), 10u);
    ASSERT_EQ(t.outcomes.size(), t.candidates.size());
    const SampleSetup setup = SampleSetupFor(seed2, catalogue, t.scene);
    const sim::ObjectModel object = sim::BuildObjectModel(catalogue.Find(setup.object), setup.scale, setup.mass);
    for (std::size_t k : {std::size_t{0}, t.candidates.size() - 1}) {
      const PushCandidate& c = t.candidates[k];
      const sim::ExplicitLine line{c.contact_W, {c.direction_xy.x(), c.direction_xy.y(), 0}};
      const sim::PushOutcome o = sim::SimulatePush(object, sim::WithExplicitLine(setup.push, line), scene.sim);
      EXPECT_EQ(t.outcomes[k], o.status == sim::SampleStatus::kValid ? o.label : sim::Label::kUnknown);
    }
    for (std::size_t g = 0; g < one.goals.size(); ++g) {
      double best = -1;
      for (const PushCandidate& c : t.candidates) best = std::max(best, c.probabilities[static_cast<Eigen::Index>(g)]);
      EXPECT_EQ(t.goals[g].planned_probability, best);
      EXPECT_EQ(t.candidates[static_cast<std::size_t>(t.goals[g].planned)].probabilities[static_cast<Eigen::Index>(g)],
                best);
    }
  }
  const PlanEvalResult two = RunPlanEval(scenario, f.model, "m", Quick(2));
  EXPECT_EQ(FormatPlanEvalTrialsCsv(two), FormatPlanEvalTrialsCsv(one));
}

// A result put together by hand: the counts and rates of every row.
TEST(SummarisePlanEval, CountsPlannedRandomAndOracleSuccessesPerObject) {
  PlanEvalResult r;
  r.descriptor = "agsf";
  r.goals = {"topple", "translate"};
  auto trial = [](int t, const std::string& object, std::vector<sim::Label> outcomes, int topple, int translate) {
    PlanEvalTrial x;
    x.trial = t;
    x.object = object;
    x.candidates.resize(outcomes.size());
    x.reasons.assign(outcomes.size(), sim::InvalidReason::kNone);
    x.outcomes = std::move(outcomes);
    x.goals = {{topple, 0.5, 0}, {translate, 0.5, 1}};  // random picks candidates 0 and 1
    return x;
  };
  using L = sim::Label;
  r.trials = {trial(0, "book", {L::kTopple, L::kTranslate, L::kRotateLeft}, 0, 2),
              trial(1, "book", {L::kRotateLeft, L::kRotateRight, L::kUnknown}, 0, 0),
              trial(2, "cup", {L::kTranslate, L::kTopple, L::kTranslate}, 0, 2)};
  PlanEvalTrial failed;
  failed.object = "cup";
  failed.failure = "not_settled";
  r.trials.push_back(failed);
  const std::vector<PlanEvalRow> rows = SummarisePlanEval(r);
  ASSERT_EQ(rows.size(), 6u);
  // topple/book: planned candidate 0 topples in trial 0 only; random (0)
  // the same; the oracle has a topple in trial 0 only.
  EXPECT_EQ(rows[0].object, "book");
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_EQ(rows[0].planned, 1);
  EXPECT_EQ(rows[0].random, 1);
  EXPECT_EQ(rows[0].oracle, 1);
  EXPECT_EQ(rows[0].planned_when_oracle, 1);
  // topple/cup: planned 0 translates; the oracle's candidate 1 topples.
  EXPECT_EQ(rows[1].object, "cup");
  EXPECT_EQ(rows[1].planned, 0);
  EXPECT_EQ(rows[1].oracle, 1);
  EXPECT_EQ(rows[2].object, "all");
  EXPECT_EQ(rows[2].trials, 3);  // the failed scene is left out
  EXPECT_EQ(rows[2].planned, 1);
  EXPECT_EQ(rows[2].oracle, 2);
  // translate/all: planned 2, 0, 2 -> rotate_left, rotate_left, translate;
  // random 1 -> translate, rotate_right, topple; oracle in trials 0 and 2.
  EXPECT_EQ(rows[5].goal, "translate");
  EXPECT_EQ(rows[5].planned, 1);
  EXPECT_EQ(rows[5].random, 1);
  EXPECT_EQ(rows[5].oracle, 2);
  EXPECT_EQ(rows[5].planned_when_oracle, 1);
  const std::string csv = FormatPlanEvalCsv(rows);
  // 1 of 3: Wilson's interval (0.0615, 0.7923); 1 of 2: (0.0945, 0.9055).
  EXPECT_NE(csv.find("\ntopple,all,3,0.3333,0.0615,0.7923,0.3333,0.0615,0.7923,0.6667,0.2077,0.9385,2,0.5000,"
                     "0.0945,0.9055\n"),
            std::string::npos)
      << csv;
  // The mean over both goals, for all objects: planned (1/3 + 1/3) / 2.
  EXPECT_NE(csv.find("\nmean,all,6,0.3333,,,0.3333,,,0.6667,,,4,0.5000,,\n"), std::string::npos) << csv;
  const std::string trials = FormatPlanEvalTrialsCsv(r);
  EXPECT_NE(trials.find("\n1,0,book,,3,translate,0,0.5,rotate_left,0,rotate_right,0\n"), std::string::npos) << trials;
  EXPECT_NE(trials.find("\n0,0,cup,not_settled,0,topple,,,,,,\n"), std::string::npos) << trials;
}

TEST(RunPlanEval, RefusesTheTrainingSeedUnseenObjectsAndUnknownGoals) {
  const Fixture& f = Trained();
  PlanEvalOptions o = Quick(1);
  o.seed = 1;
  EXPECT_THROW_MESSAGE(RunPlanEval(TwoBoxes(1), f.model, "m.agmodel", o), std::invalid_argument,
                       "plan-eval: seed 1 is the seed m.agmodel was trained with; plan on scenes it has not seen "
                       "(--seed)");
  const std::string path = test::MakeScratchDir() + "/m.agmodel";
  SaveModel(path, f.model);
  Model partial = LoadModel(path);
  partial.header.objects = {"biscuit_box"};
  o = Quick(1);
  EXPECT_THROW_MESSAGE(RunPlanEval(TwoBoxes(1), partial, "m.agmodel", o), std::invalid_argument,
                       "plan-eval: m.agmodel was never trained on cookie_pack (it knows biscuit_box); pass "
                       "--allow-unseen to plan on them anyway");
  o.objects = {"biscuit_box"};  // only the objects it knows
  o.trials = 1;
  EXPECT_EQ(RunPlanEval(TwoBoxes(1), partial, "m.agmodel", o).trials[0].object, "biscuit_box");
  o = Quick(1);
  o.goals = {"roll"};
  EXPECT_THROW_MESSAGE(RunPlanEval(TwoBoxes(1), f.model, "m", o), std::invalid_argument,
                       testing::HasSubstr("plan: goal 'roll' is not one of the model's classes"));
  o = Quick(1);
  o.objects = {"piano"};
  EXPECT_THROW_MESSAGE(RunPlanEval(TwoBoxes(1), f.model, "m", o), std::invalid_argument, testing::HasSubstr("piano"));
}

}  // namespace
}  // namespace agpush::pipeline
