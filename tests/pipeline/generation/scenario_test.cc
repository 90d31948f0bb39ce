#include "agpush/pipeline/generation/scenario.h"

#include "agpush/base/field_count.h"
#include "agpush/base/field_list.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include <algorithm>
#include <map>

namespace agpush::pipeline {
namespace {

const std::string kHeader = "name: t\ncatalogue: " + test::SourcePath("assets/objects.yaml") + "\n";

std::string ErrorOf(const std::string& body) {
  try {
    ParseScenario(kHeader + body, "t.yaml", "/");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, PaperArrangementFollowsTableOne) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/paper.yaml"));
  EXPECT_EQ(s.count(), 134);
  ASSERT_EQ(s.samples.size(), 7u);
  EXPECT_EQ(s.samples[0].object, "cookie_pack");
  // Categories in the paper's order whatever the file's order: left, right, centre.
  EXPECT_EQ(s.samples[0].pushes, (std::vector<std::pair<sim::PushCategory, int>>{
                                     {sim::PushCategory::kLeft, 6}, {sim::PushCategory::kRight, 6}, {sim::PushCategory::kCentre, 6}}));
  EXPECT_EQ(s.catalogue, test::SourcePath("assets/objects.yaml"));
  // The mug's overrides: handle to one side for its high pushes, away otherwise.
  EXPECT_EQ(s.samples[5].ranges.start.yaw_deg.lo, 172);
  EXPECT_EQ(s.samples[6].ranges.start.yaw_deg.lo, 82);
  EXPECT_EQ(s.samples[6].pushes, (std::vector<std::pair<sim::PushCategory, int>>{
                                     {sim::PushCategory::kRight, 5}, {sim::PushCategory::kCentre, 6}}));
  EXPECT_EQ(s.samples[0].ranges.start.yaw_deg.lo, -8);
}

TEST(Scenario, SampleSetupsDependOnlyOnSeedAndIndex) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/paper.yaml"));
  const sim::Catalogue c = sim::LoadCatalogue(s.catalogue);
  const SampleSetup a = SampleSetupFor(s, c, 17), b = SampleSetupFor(s, c, 17);
  EXPECT_EQ(a.object, "cookie_pack");
  EXPECT_EQ(a.push.category, sim::PushCategory::kCentre);
  EXPECT_EQ(SampleSetupFor(s, c, 18).object, "marshmallow_box");
  EXPECT_EQ(SampleSetupFor(s, c, 18).push.category, sim::PushCategory::kTop);
  EXPECT_EQ(SampleSetupFor(s, c, 0).push.category, sim::PushCategory::kLeft);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.push.start_xy, b.push.start_xy);
  EXPECT_EQ(a.push.speed, b.push.speed);
  EXPECT_EQ(a.push.noise_seed, b.push.noise_seed);
  EXPECT_NE(a.push.noise_seed, a.depth_noise_seed);
  for (int i = 0; i < 134; ++i) {
    const SampleSetup x = SampleSetupFor(s, c, i);
    const auto& r = i >= 123 ? s.samples[6].ranges : i >= 120 ? s.samples[5].ranges : s.samples[0].ranges;
    EXPECT_GE(x.push.start_xy.x(), r.start.x.lo);
    EXPECT_LE(x.push.start_xy.x(), r.start.x.hi);
    EXPECT_GE(x.push.start_yaw_deg, r.start.yaw_deg.lo);
    EXPECT_LE(x.push.start_yaw_deg, r.start.yaw_deg.hi);
    EXPECT_GE(x.push.speed, 0.12);
    EXPECT_LE(x.push.speed, 0.18);
    EXPECT_LE(std::abs(x.push.lateral_offset), 0.004);
    EXPECT_EQ(x.mass, c.Find(x.object).mass);  // no mass randomisation in this scenario
  }
  Scenario other = s;
  other.seed = 2;
  EXPECT_NE(SampleSetupFor(other, c, 17).push.start_xy, a.push.start_xy);
  EXPECT_THROW(SampleSetupFor(s, c, 134), std::invalid_argument);
}

TEST(Scenario, MixtureDrawsObjectsByWeight) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/random.yaml"));
  const sim::Catalogue c = sim::LoadCatalogue(s.catalogue);
  EXPECT_EQ(s.count(), 10000);
  std::map<std::string, int> objects;
  std::map<std::string, int> marshmallow_poses;
  for (int i = 0; i < 5000; ++i) {
    const SampleSetup x = SampleSetupFor(s, c, i);
    ++objects[x.object];
    if (x.object == "marshmallow_box") ++marshmallow_poses[x.pose];
    EXPECT_GE(x.scale, 0.9);
    EXPECT_LE(x.scale, 1.1);
  }
  ASSERT_EQ(objects.size(), 10u);
  // 500 expected each; the binomial σ is 21, so ±100 is a 4.7σ band.
  for (const auto& [name, n] : objects) EXPECT_NEAR(n, 500, 100) << name;
  EXPECT_NEAR(marshmallow_poses["upright"], 2 * marshmallow_poses["side"], 0.35 * marshmallow_poses["upright"]);
}

TEST(Scenario, RandomCategoryComesAfterThePapersAndRoundTrips) {
  const Scenario s = ParseScenario(
      kHeader + "samples:\n  - {object: book, pose: flat, pushes: {random: 2, centre: 1}}\n", "t.yaml", "/");
  EXPECT_EQ(s.samples[0].pushes, (std::vector<std::pair<sim::PushCategory, int>>{
                                     {sim::PushCategory::kCentre, 1}, {sim::PushCategory::kRandom, 2}}));
  EXPECT_NE(ResolvedScenarioYaml(s).find("random: 2"), std::string::npos);
  EXPECT_EQ(ResolvedScenarioYaml(ParseScenario(ResolvedScenarioYaml(s), "resolved", "/")), ResolvedScenarioYaml(s));
  const Scenario mixed = ParseScenario(
      kHeader + "mixture:\n  count: 4\n  objects: [{object: book, poses: {flat: 1}}]\n  categories: {random: 1}\n",
      "t.yaml", "/");
  const sim::Catalogue c = sim::LoadCatalogue(mixed.catalogue);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(SampleSetupFor(mixed, c, i).push.category, sim::PushCategory::kRandom);
}

// Random pushes draw their line from their own stream: the other draws are
// those a centre push of the same sample gets, and the line's are in range.
TEST(Scenario, RandomLinesAreDrawnPerSampleWithinTheirRanges) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/plan.yaml"));
  const sim::Catalogue c = sim::LoadCatalogue(s.catalogue);
  ASSERT_EQ(s.count(), 3000);
  Scenario centre = s;
  for (auto& g : centre.samples) g.pushes[0].first = sim::PushCategory::kCentre;
  double lateral_lo = 1, lateral_hi = 0, height_lo = 1, height_hi = 0, dir_lo = 90, dir_hi = -90;
  for (int i = 0; i < 3000; ++i) {
    const SampleSetup x = SampleSetupFor(s, c, i);
    const SampleSetup y = SampleSetupFor(centre, c, i);
    ASSERT_EQ(x.push.category, sim::PushCategory::kRandom);
    EXPECT_EQ(x.push.start_xy, y.push.start_xy);
    EXPECT_EQ(x.push.speed, y.push.speed);
    EXPECT_EQ(x.push.noise_seed, y.push.noise_seed);
    EXPECT_EQ(x.push.lateral_offset, 0);
    EXPECT_EQ(x.push.vertical_offset, 0);
    EXPECT_NE(x.push.direction_jitter_deg, y.push.direction_jitter_deg);
    lateral_lo = std::min(lateral_lo, x.push.random_lateral_fraction);
    lateral_hi = std::max(lateral_hi, x.push.random_lateral_fraction);
    height_lo = std::min(height_lo, x.push.random_height_fraction);
    height_hi = std::max(height_hi, x.push.random_height_fraction);
    dir_lo = std::min(dir_lo, x.push.direction_jitter_deg);
    dir_hi = std::max(dir_hi, x.push.direction_jitter_deg);
    x.push.Validate();
  }
  // 3 000 uniform draws come within 0.5 % of each end of their range
  // (missing it has probability (0.995)^3000 < 1e-6).
  EXPECT_GE(lateral_lo, 0.0);
  EXPECT_LT(lateral_lo, 0.005);
  EXPECT_LE(lateral_hi, 1.0);
  EXPECT_GT(lateral_hi, 0.995);
  EXPECT_GE(height_lo, 0.1);
  EXPECT_LT(height_lo, 0.104);
  EXPECT_LE(height_hi, 0.9);
  EXPECT_GT(height_hi, 0.896);
  EXPECT_GE(dir_lo, -45.0);
  EXPECT_LT(dir_lo, -44.55);
  EXPECT_LE(dir_hi, 45.0);
  EXPECT_GT(dir_hi, 44.55);
  // Sample 1234 is the same whatever else was drawn before it.
  const SampleSetup a = SampleSetupFor(s, c, 1234), b = SampleSetupFor(s, c, 1234);
  EXPECT_EQ(a.push.random_lateral_fraction, b.push.random_lateral_fraction);
  EXPECT_EQ(a.push.random_height_fraction, b.push.random_height_fraction);
  EXPECT_EQ(a.push.direction_jitter_deg, b.push.direction_jitter_deg);
  EXPECT_EQ(a.object, "biscuit_box");
  EXPECT_EQ(SampleSetupFor(s, c, 2999).object, "coffee_cup");
  EXPECT_EQ(SampleSetupFor(s, c, 2999).push.pose, "upright");
}

TEST(Scenario, ResolvedYamlRoundTrips) {
  for (const char* name : {"paper", "plan", "random", "smoke"}) {
    const Scenario s = LoadScenario(test::SourcePath(std::string("scenarios/") + name + ".yaml"));
    const Scenario back = ParseScenario(ResolvedScenarioYaml(s), "resolved", "/");
    EXPECT_EQ(ResolvedScenarioYaml(back), ResolvedScenarioYaml(s)) << name;
    EXPECT_EQ(ScenarioHash(back), ScenarioHash(s)) << name;
  }
  Scenario s = LoadScenario(test::SourcePath("scenarios/smoke.yaml"));
  const std::string hash = ScenarioHash(s);
  s.seed += 1;
  EXPECT_NE(ScenarioHash(s), hash);
}

// Roll is opt-in: the round scenario enables it and writes it into the
// resolved YAML; the paper's resolved YAML has no trace of it.
// The field lists write the resolved YAML as the hand-written writer did:
// the paper scenario's hash is the one its datasets carry (a changed hash
// would refuse to resume them).
TEST(Scenario, FieldListsKeepTheResolvedText) {
  EXPECT_EQ(ScenarioHash(LoadScenario(test::SourcePath("scenarios/paper.yaml"))), "e1fd72c7044a201f");
  EXPECT_EQ(base::VisitedFieldCount<StartRanges>(), static_cast<int>(base::FieldCount<StartRanges>()));
  EXPECT_EQ(base::VisitedFieldCount<PushRanges>(), static_cast<int>(base::FieldCount<PushRanges>()));
  EXPECT_EQ(base::VisitedFieldCount<Randomisation>(), static_cast<int>(base::FieldCount<Randomisation>()));
  EXPECT_EQ(base::VisitedFieldCount<CameraSettings>(), static_cast<int>(base::FieldCount<CameraSettings>()));
  EXPECT_EQ(base::VisitedFieldCount<sim::CameraIntrinsics>(), static_cast<int>(base::FieldCount<sim::CameraIntrinsics>()));
  EXPECT_EQ(base::VisitedFieldCount<sim::NoiseOptions>(), static_cast<int>(base::FieldCount<sim::NoiseOptions>()));
}

// Every NoiseOptions field is a `noise:` key; a field set away from its
// default appears in the resolved YAML (and so in the hash), the others stay
// out, and the resolved text reads back to the same options.
TEST(Scenario, EveryNoiseParameterIsSettable) {
  const std::string groups = "name: t\nsamples:\n  - {object: book, pose: flat, pushes: {centre: 2}}\n";
  const Scenario plain = ParseScenario(groups, "t.yaml", "/");
  const Scenario s = ParseScenario(groups + "noise: {model: gaussian, baseline: 0.08, edge_window_px: 3, "
                                   "axial_sigma_z0: 0.5, distortion_length_px: 24}\n",
                                   "t.yaml", "/");
  EXPECT_EQ(s.noise.model, sim::NoiseModel::kGaussian);
  EXPECT_EQ(s.noise.baseline, 0.08);
  EXPECT_EQ(s.noise.edge_window_px, 3);
  EXPECT_EQ(s.noise.axial_sigma_z0, 0.5);
  EXPECT_EQ(s.noise.distortion_length_px, 24);
  EXPECT_EQ(s.noise.disparity_step_px, sim::NoiseOptions{}.disparity_step_px);
  const std::string yaml = ResolvedScenarioYaml(s);
  EXPECT_NE(yaml.find("noise:\n  model: gaussian\n  scale: 1\n  axial_sigma_z0: 0.5\n  baseline: 0.08\n  "
                      "distortion_length_px: 24\n  edge_window_px: 3\n"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(ResolvedScenarioYaml(plain).find("baseline"), std::string::npos);
  const Scenario back = ParseScenario(yaml, "r", "/");
  EXPECT_EQ(base::FingerprintText(back.noise), base::FingerprintText(s.noise));
  EXPECT_EQ(ScenarioHash(back), ScenarioHash(s));
  EXPECT_NE(ScenarioHash(s), ScenarioHash(plain));
  EXPECT_EQ(SceneSettingsFor(s).noise.edge_window_px, 3);
}

TEST(Scenario, RollIsAClassOnlyWhereAScenarioAsksForIt) {
  const Scenario round = LoadScenario(test::SourcePath("scenarios/round.yaml"));
  EXPECT_TRUE(round.labels.rolls());
  EXPECT_EQ(round.labels.roll_deg, 90);
  const std::string yaml = ResolvedScenarioYaml(round);
  EXPECT_NE(yaml.find("  classes:\n    - topple\n    - translate\n    - rotate_left\n    - rotate_right\n    - roll\n"
                      "  roll_deg: 90\n  roll_height_tolerance: 0.005\n"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(ParseScenario(yaml, "resolved", ".").labels.classes, round.labels.classes);
  const Scenario paper = LoadScenario(test::SourcePath("scenarios/paper.yaml"));
  EXPECT_FALSE(paper.labels.rolls());
  EXPECT_EQ(ResolvedScenarioYaml(paper).find("roll"), std::string::npos);
}

// Clutter draws from its own stream: every pushed object, pose, start and
// push of the clutter scenario is the paper's, and scenarios without
// distractors have no trace of them in their resolved YAML.
TEST(Scenario, ClutterAddsDistractorsAndChangesNothingElse) {
  const Scenario paper = LoadScenario(test::SourcePath("scenarios/paper.yaml"));
  const Scenario clutter = LoadScenario(test::SourcePath("scenarios/clutter.yaml"));
  const sim::Catalogue catalogue = sim::LoadCatalogue(paper.catalogue);
  ASSERT_EQ(clutter.count(), paper.count());
  std::set<std::size_t> counts;
  for (std::int64_t i = 0; i < paper.count(); ++i) {
    const SampleSetup a = SampleSetupFor(paper, catalogue, i), b = SampleSetupFor(clutter, catalogue, i);
    EXPECT_EQ(a.object, b.object);
    EXPECT_EQ(a.push.start_xy, b.push.start_xy);
    EXPECT_EQ(a.push.speed, b.push.speed);
    EXPECT_EQ(a.depth_noise_seed, b.depth_noise_seed);
    EXPECT_TRUE(a.distractors.empty());
    ASSERT_GE(b.distractors.size(), 1u);
    ASSERT_LE(b.distractors.size(), 3u);
    counts.insert(b.distractors.size());
    for (const sim::DistractorDraw& d : b.distractors) {
      EXPECT_GE(d.gap, 0.025);
      EXPECT_LE(d.gap, 0.08);
      EXPECT_EQ(d.pose, catalogue.Find(d.object).poses.front().name);
    }
  }
  EXPECT_EQ(counts.size(), 3u);  // 1, 2 and 3 all occur
  EXPECT_EQ(ResolvedScenarioYaml(paper).find("distractors"), std::string::npos);
  const std::string resolved = ResolvedScenarioYaml(clutter);
  EXPECT_NE(resolved.find("distractors:"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("count: [1, 3]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("objects: [ycb_cracker_box, ycb_gelatin_box, "), std::string::npos) << resolved;
  EXPECT_EQ(ParseScenario(ResolvedScenarioYaml(clutter), "r", ".").samples[0].ranges.distractors.count_hi, 3);
  const std::string groups = "samples:\n  - {object: book, pose: flat, pushes: {centre: 2}}\n";
  EXPECT_EQ(ErrorOf(groups + "distractors: {count: [1, 2]}\n"),
            "t.yaml:5: distractors: objects must name the distractors to draw from");
  EXPECT_EQ(ErrorOf(groups + "distractors: {count: [0, 9], objects: [book]}\n"),
            "t.yaml:5: distractors: count must be whole numbers in 0..8");
  EXPECT_NE(ErrorOf(groups + "distractors: {count: 1, objects: [sofa]}\n").find("t.yaml:5: distractors: unknown object 'sofa'"),
            std::string::npos);
}

TEST(Scenario, BadFilesAreErrorsNamingLineAndKey) {
  const std::string groups = "samples:\n  - {object: book, pose: flat, pushes: {centre: 2}}\n";
  EXPECT_EQ(ErrorOf(groups + "colour: red\n"),
            "t.yaml:5: unknown key 'colour' in the scenario (allowed: name, description, seed, catalogue, samples, mixture, "
            "start, push, physics, labels, randomisation, camera, noise, distractors)");
  EXPECT_EQ(ErrorOf("samples:\n  - {object: sofa, pose: flat, pushes: {centre: 2}}\n"),
            "t.yaml:4: samples[0]: unknown object 'sofa' (known: book, marshmallow_box, cookie_pack, biscuit_box, "
            "yoghurt_bottle, coffee_cup, ycb_cracker_box, ycb_gelatin_box, ycb_mustard_bottle, ycb_tomato_soup_can, "
            "cylinder, ball)");
  EXPECT_EQ(ErrorOf("samples:\n  - {object: book, pose: upright, pushes: {centre: 2}}\n"),
            "t.yaml:4: samples[0]: object 'book': unknown pose 'upright' (known: flat)");
  EXPECT_NE(ErrorOf("samples:\n  - {object: book, pose: flat, pushes: {middle: 2}}\n").find("t.yaml:4: samples[0]: pushes:"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(groups + "start: {x: [0.1, -0.1]}\n"), "t.yaml:5: start: x must have lo <= hi, got [0.1, -0.1]");
  EXPECT_EQ(ErrorOf(groups + "push: {speed: [0, 0.2]}\n"), "t.yaml:5: push: speed must be > 0, got 0");
  EXPECT_EQ(ErrorOf(groups + "physics: {time_step: 0.007}\n"),
            "t.yaml:5: physics: time_step must divide 1/60 s (the 60 Hz recording), got 0.007");
  // The model's name is checked once, by sim::NoiseModelFromString.
  EXPECT_EQ(ErrorOf(groups + "noise: {model: kinect-v2}\n"),
            "t.yaml:5: noise: noise model: unknown name 'kinect-v2' (expected none, gaussian or kinect-v1)");
  EXPECT_EQ(ErrorOf(groups + "noise: {edge_dropout_probability: 2}\n"),
            "t.yaml:5: noise: noise options: edge_dropout_probability must be in [0, 1], got 2");
  EXPECT_EQ(ErrorOf(groups + "camera: {intrinsics: {fx: 0}}\n"),
            "t.yaml:5: camera: intrinsics: camera intrinsics: fx must be finite and > 0, got 0");
  EXPECT_EQ(ErrorOf(groups + "mixture: {count: 3}\n"), "t.yaml:1: the scenario needs exactly one of 'samples' and 'mixture'");
  EXPECT_EQ(ErrorOf("samples:\n  - {object: book, pose: flat, pushes: {centre: 0}}\n"),
            "t.yaml:1: the scenario generates no sample");
  EXPECT_EQ(ErrorOf(groups + "seed: -3\n"), "t.yaml:5: the scenario: seed: '-3' is out of range [0, 18446744073709551615]");
  EXPECT_EQ(ErrorOf(groups + "labels: {topple_tilt_deg: 45}\n"), std::string("t.yaml:5: ") + kRetiredToppleTilt);
  EXPECT_EQ(ErrorOf(groups + "labels: {classes: [topple, translate, rotate_left, rotate_right, spin]}\n"),
            "t.yaml:5: labels: classes: unknown label 'spin' (known: topple, translate, rotate_left, rotate_right, "
            "roll, unknown)");
  EXPECT_EQ(ErrorOf(groups + "labels: {classes: [topple, roll]}\n"),
            "t.yaml:5: labels: label thresholds: classes must hold topple, translate, rotate_left and rotate_right "
            "(and may add roll); translate is missing");
  EXPECT_THROW_MESSAGE(LoadScenario("/nonexistent/scenario.yaml"), std::runtime_error,
                       "/nonexistent/scenario.yaml: no such scenario file");
}

// A pose the catalogue marks unusable (the segmentation cannot see it) is
// never sampled: naming it is an error with the catalogue's reason.
TEST(Scenario, UnusablePosesAreRefusedWithTheirReason) {
  const std::string dir = test::MakeScratchDir();
  std::filesystem::copy_file(test::SourcePath("assets/meshes/book.obj"), dir + "/book.obj");
  base::WriteFileAtomically(dir + "/objects.yaml",
                            "objects:\n  - name: slab\n    visual_mesh: book.obj\n    mass: 0.5\n    friction: 0.3\n"
                            "    poses:\n      - {name: flat, rpy_deg: [0, 0, 0], can_topple: false}\n"
                            "      - {name: edge, rpy_deg: [90, 0, 0], can_topple: true, usable: false, reason: rocks}\n");
  const std::string header = "name: t\ncatalogue: " + dir + "/objects.yaml\n";
  EXPECT_THROW_MESSAGE(ParseScenario(header + "samples:\n  - {object: slab, pose: edge, pushes: {centre: 1}}\n", "t.yaml", "/"),
                       std::invalid_argument,
                       "t.yaml:4: samples[0]: object 'slab': pose 'edge' is marked unusable in the catalogue (rocks)");
  const Scenario ok = ParseScenario(header + "samples:\n  - {object: slab, pose: flat, pushes: {centre: 1}}\n", "t.yaml", "/");
  EXPECT_EQ(ok.samples.at(0).pose, "flat");
}

// A procedural object's size and density come from the sample's own stream
// and cover their ranges; everything else is drawn as for a mesh object.
TEST(Scenario, ProceduralDimensionsCoverTheirRanges) {
  const Scenario s = LoadScenario(test::SourcePath("scenarios/procedural.yaml"));
  const sim::Catalogue catalogue = sim::LoadCatalogue(s.catalogue);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1), hi = Eigen::Vector3d::Zero();
  for (std::int64_t i = 0; i < 300; ++i) {
    const SampleSetup a = SampleSetupFor(s, catalogue, i);
    ASSERT_TRUE(a.dims.has_value());
    // It depends on (scenario, seed, i) only (a cylinder's NaN third aside).
    const Eigen::Vector3d again = *SampleSetupFor(s, catalogue, i).dims;
    EXPECT_EQ(again.head<2>(), a.dims->head<2>());
    EXPECT_TRUE(again.z() == a.dims->z() || (std::isnan(again.z()) && std::isnan(a.dims->z())));
    if (a.object != "random_box") {
      EXPECT_TRUE(std::isnan(a.dims->z()));
      continue;
    }
    lo = lo.cwiseMin(*a.dims);
    hi = hi.cwiseMax(*a.dims);
    const double density = a.mass / a.dims->prod();
    EXPECT_GE(density, 150);
    EXPECT_LE(density, 800);
  }
  EXPECT_LT(lo.maxCoeff(), 0.05);  // about 200 boxes: each side comes within 1 cm of its bounds
  EXPECT_GT(hi.minCoeff(), 0.24);
  EXPECT_GE(lo.minCoeff(), 0.04);
  EXPECT_LE(hi.maxCoeff(), 0.25);
  EXPECT_TRUE(UsesProceduralObjects(s, catalogue));
  EXPECT_FALSE(UsesProceduralObjects(LoadScenario(test::SourcePath("scenarios/random.yaml")),
                                     sim::LoadCatalogue(test::SourcePath("assets/objects.yaml"))));
}

}  // namespace
}  // namespace agpush::pipeline
