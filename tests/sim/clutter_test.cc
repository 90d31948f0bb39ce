#include "agpush/sim/clutter.h"

#include "sim/catalogue_models.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::sim {
namespace {

const ObjectModel& Model(const std::string& name) { return test::RepoModel(test::SourcePath("assets/objects.yaml"), name); }

PushSetup BoxAt(double x, double y) {
  PushSetup s;
  s.pose = "upright";
  s.category = PushCategory::kCentre;
  s.start_xy = {x, y};
  return s;
}

// The biscuit box (0.16 × 0.07 m footprint) upright at (0, 0.7) and
// marshmallow boxes (0.11 × 0.075 m) beside and behind it: each placed by
// hand from the footprints.
TEST(PlaceDistractors, GapsBetweenFootprintsAndFrontsNeverNearerTheCamera) {
  const ObjectModel& box = Model("biscuit_box");
  const ObjectModel& other = Model("marshmallow_box");
  const std::vector<DistractorDraw> draws = {{"marshmallow_box", "upright", DistractorSide::kLeft, 0.03, 0},
                                             {"marshmallow_box", "upright", DistractorSide::kLeft, 0.02, 0},
                                             {"marshmallow_box", "upright", DistractorSide::kRight, 0.05, 0},
                                             {"marshmallow_box", "upright", DistractorSide::kBehind, 0.04, 0}};
  const std::vector<Distractor> placed = PlaceDistractors(box, BoxAt(0, 0.7), draws, {&other, &other, &other, &other});
  ASSERT_EQ(placed.size(), 4u);
  // Left: its right edge 3 cm left of x = -0.08, its front on the box's (y = 0.665).
  EXPECT_NEAR(placed[0].start_xy.x(), -0.08 - 0.03 - 0.055, 1e-8);
  EXPECT_NEAR(placed[0].start_xy.y(), 0.665 + 0.0375, 1e-8);
  // The second on the left stands 2 cm beyond the first.
  EXPECT_NEAR(placed[1].start_xy.x(), -0.165 - 0.055 - 0.02 - 0.055, 1e-8);
  EXPECT_NEAR(placed[2].start_xy.x(), 0.08 + 0.05 + 0.055, 1e-8);
  EXPECT_NEAR(placed[2].start_xy.y(), 0.7025, 1e-8);
  // Behind: centred on x, 4 cm behind the box's back (y = 0.735).
  EXPECT_NEAR(placed[3].start_xy.x(), 0, 1e-8);
  EXPECT_NEAR(placed[3].start_xy.y(), 0.735 + 0.04 + 0.0375, 1e-8);
  const Footprint f = StartFootprint(box, "upright", {0, 0.7}, 0);
  for (const Distractor& d : placed) {
    EXPECT_EQ(d.model, &other);
    EXPECT_GE(StartFootprint(other, d.pose, d.start_xy, d.start_yaw_deg).min.y(), f.min.y() - 1e-9);
  }
  // A turned distractor keeps its gap: its footprint is the rotated hull's box.
  const std::vector<Distractor> turned =
      PlaceDistractors(box, BoxAt(0, 0.7), {{"marshmallow_box", "upright", DistractorSide::kRight, 0.03, 90}}, {&other});
  EXPECT_NEAR(StartFootprint(other, "upright", turned[0].start_xy, 90).min.x(), 0.08 + 0.03, 1e-8);
  EXPECT_THROW_MESSAGE(PlaceDistractors(box, BoxAt(0, 0.7), draws, {&other}), std::invalid_argument,
                       "PlaceDistractors: 4 draws but 1 models");
}

// A distractor is physical for the pushed object, never for the fingertip.
TEST(SimulatePush, DistractorsBlockTheObjectButNotTheFingertip) {
  const ObjectModel& box = Model("biscuit_box");
  const ObjectModel& other = Model("marshmallow_box");
  const PushSetup centre = BoxAt(0, 0.7);
  const SimOptions options;
  const PushOutcome free = SimulatePush(box, centre, options);
  const std::vector<Distractor> behind =
      PlaceDistractors(box, centre, {{"marshmallow_box", "upright", DistractorSide::kBehind, 0.02, 0}}, {&other});
  const PushOutcome blocked = SimulatePush(box, centre, options, behind);
  ASSERT_EQ(blocked.distractors_settled.size(), 1u);
  EXPECT_NEAR(blocked.distractors_settled[0].translation().y(), behind[0].start_xy.y(), 0.002);  // settled in place
  // Pushed 12 cm into a box 2 cm behind it, the biscuit box shoves it on
  // by most of the 10 cm left.
  EXPECT_EQ(free.label, Label::kTranslate);
  ASSERT_EQ(blocked.distractors_final.size(), 1u);
  const double shoved = blocked.distractors_final[0].translation().y() - blocked.distractors_settled[0].translation().y();
  EXPECT_GT(shoved, 0.05) << "free forward " << free.forward_m << ", blocked " << blocked.forward_m;
  // A line beside the box, straight through a distractor on the right: the
  // fingertip passes through it and never touches the box.
  const std::vector<Distractor> right =
      PlaceDistractors(box, centre, {{"marshmallow_box", "upright", DistractorSide::kRight, 0.03, 0}}, {&other});
  PushSetup beside = centre;
  beside.category = PushCategory::kNone;
  beside.line = ExplicitLine{Eigen::Vector3d(right[0].start_xy.x(), 0.6, 0.05), Eigen::Vector3d::UnitY()};
  const PushOutcome through = SimulatePush(box, beside, options, right);
  EXPECT_EQ(ToString(through.reason), "no_contact");
  EXPECT_NEAR(through.distractors_settled[0].translation().x(), right[0].start_xy.x(), 0.002);
}

}  // namespace
}  // namespace agpush::sim
