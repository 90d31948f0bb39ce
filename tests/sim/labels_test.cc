#include "agpush/sim/labels.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond Rot(double deg, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()));
}

Eigen::Isometry3d Pose(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

TEST(Labels, NamesRoundTripAndUnknownNamesAreErrors) {
  for (Label l : {Label::kTopple, Label::kTranslate, Label::kRotateLeft, Label::kRotateRight, Label::kRoll,
                  Label::kUnknown})
    EXPECT_EQ(LabelFromString(ToString(l)), l);
  // Every class a dataset can hold, the paper's four first.
  EXPECT_EQ(ClassLabels(), (std::vector<Label>{Label::kTopple, Label::kTranslate, Label::kRotateLeft,
                                               Label::kRotateRight, Label::kRoll}));
  EXPECT_EQ(ClassLabelIndex(Label::kRoll), 4);
  EXPECT_EQ(ToString(Label::kRotateLeft), "rotate_left");
  EXPECT_THROW_MESSAGE(LabelFromString("spin"), std::invalid_argument,
                       "unknown label 'spin' (known: topple, translate, rotate_left, rotate_right, roll, unknown)");
  EXPECT_EQ(ToString(SampleStatus::kValid), "valid");
  EXPECT_EQ(SampleStatusFromString("invalid"), SampleStatus::kInvalid);
  EXPECT_THROW(SampleStatusFromString("ok"), std::invalid_argument);
}

TEST(Labels, PaperOrderIsToppleTranslateLeftRight) {
  const auto& order = PaperLabelOrder();
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0], Label::kTopple);
  EXPECT_EQ(order[1], Label::kTranslate);
  EXPECT_EQ(order[2], Label::kRotateLeft);
  EXPECT_EQ(order[3], Label::kRotateRight);
}

TEST(Labels, TiltAndYawOfKnownRotations) {
  const Eigen::Quaterniond start = Rot(90, Eigen::Vector3d::UnitX());  // e.g. a box on its side
  // A pure yaw of +30° leaves the up axis alone.
  EXPECT_NEAR(TiltDeg(start, Rot(30, Eigen::Vector3d::UnitZ()) * start), 0.0, 1e-9);
  EXPECT_NEAR(YawChangeDeg(start, Rot(30, Eigen::Vector3d::UnitZ()) * start), 30.0, 1e-9);
  EXPECT_NEAR(YawChangeDeg(start, Rot(-170, Eigen::Vector3d::UnitZ()) * start), -170.0, 1e-9);
  // 190° wraps to −170°.
  EXPECT_NEAR(YawChangeDeg(start, Rot(190, Eigen::Vector3d::UnitZ()) * start), -170.0, 1e-9);
  // Tipping forward about +x by 90° (a topple along +y) tilts by 90° and twists not at all.
  const Eigen::Quaterniond tipped = Rot(-90, Eigen::Vector3d::UnitX()) * start;
  EXPECT_NEAR(TiltDeg(start, tipped), 90.0, 1e-9);
  EXPECT_NEAR(YawChangeDeg(start, tipped), 0.0, 1e-9);
  // Tilt 40° about x after yawing 20°: swing–twist recovers both.
  const Eigen::Quaterniond both = Rot(40, Eigen::Vector3d::UnitX()) * Rot(20, Eigen::Vector3d::UnitZ()) * start;
  EXPECT_NEAR(TiltDeg(start, both), 40.0, 1e-9);
  // twist of Rx(40) Rz(20) about z: 2 atan2(qz, qw) with q = (cos20 cos10, sin20 cos10, sin20 sin10... )
  const Eigen::Quaterniond rel = Rot(40, Eigen::Vector3d::UnitX()) * Rot(20, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(YawChangeDeg(start, both), 2.0 * std::atan2(rel.z(), rel.w()) * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(TiltDeg(start, Rot(180, Eigen::Vector3d::UnitY()) * start), 180.0, 1e-9);
  EXPECT_EQ(YawChangeDeg(start, Rot(180, Eigen::Vector3d::UnitY()) * start), 0.0);
}

// The horizontal turn is the rotation vector's x and y, in degrees.
TEST(Labels, HorizontalTurnIsTheRotationVectorsHorizontalPart) {
  const Eigen::Quaterniond start = Rot(30, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(HorizontalTurnDeg(start, Rot(50, Eigen::Vector3d::UnitZ()) * start).norm(), 0, 1e-9);
  EXPECT_TRUE(HorizontalTurnDeg(start, Rot(40, Eigen::Vector3d::UnitX()) * start).isApprox(Eigen::Vector2d(40, 0)));
  EXPECT_TRUE(HorizontalTurnDeg(start, Rot(-120, Eigen::Vector3d::UnitY()) * start).isApprox(Eigen::Vector2d(0, -120)));
  const Eigen::Vector2d diagonal = HorizontalTurnDeg(start, Rot(70, Eigen::Vector3d(1, 1, 0)) * start);
  EXPECT_TRUE(diagonal.isApprox(Eigen::Vector2d(70, 70) / std::sqrt(2.0)));
}

TEST(Labels, MeasureMotionFromTwoPoses) {
  const Eigen::Isometry3d a = Pose(Eigen::Quaterniond::Identity(), {0.1, 0.5, 0.05});
  const Eigen::Isometry3d b = Pose(Rot(25, Eigen::Vector3d::UnitZ()), {0.13, 0.54, 0.05});
  // Push direction 30° counter-clockwise from +y.
  const Eigen::Vector3d n(-std::sin(kPi / 6), std::cos(kPi / 6), 0);
  const Motion m = MeasureMotion(a, b, n);
  EXPECT_TRUE(m.displacement_W.isApprox(Eigen::Vector3d(0.03, 0.04, 0)));
  EXPECT_NEAR(m.forward_m, -0.03 * 0.5 + 0.04 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(m.travel_m, 0.05, 1e-12);
  EXPECT_NEAR(m.yaw_change_deg, 25, 1e-9);
  EXPECT_NEAR(m.tilt_deg, 0, 1e-9);
  EXPECT_NEAR(m.roll_deg, 0, 1e-9);
  EXPECT_EQ(m.max_height_change_m, 0);
  EXPECT_THROW(MeasureMotion(a, b, Eigen::Vector3d::UnitZ()), std::invalid_argument);
}

TEST(Labels, RulesInOrderWithDefaultThresholds) {
  const LabelThresholds t;
  Motion m;
  m.forward_m = 0.05;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kTranslate);
  EXPECT_EQ(LabelMotion(m, t).status, SampleStatus::kValid);
  EXPECT_EQ(ToString(LabelMotion(m, t).reason), "");
  m.yaw_change_deg = 15;  // the threshold itself counts
  EXPECT_EQ(LabelMotion(m, t).label, Label::kRotateLeft);
  m.yaw_change_deg = -16;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kRotateRight);
  m.yaw_change_deg = 14.9;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kTranslate);
  // A tilt at rest past 20° is another face: topple, before any rotation.
  m.yaw_change_deg = 40;
  m.tilt_deg = 20.5;
  m.max_tilt_deg = 20.5;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kTopple);
  // Rocking far past 45° and falling back onto the same face is no topple:
  // the yaw and translation decide, as for any push.
  m.tilt_deg = 1;
  m.max_tilt_deg = 70;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kRotateLeft);
  m.tilt_deg = 19.9;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kRotateLeft);
  // A roll is a topple (another face) unless roll is one of the classes.
  m.tilt_deg = 90;
  m.roll_deg = 300;
  m.max_height_change_m = 0.002;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kTopple);
  LabelThresholds with_roll = t;
  with_roll.classes.push_back(Label::kRoll);
  EXPECT_EQ(LabelMotion(m, with_roll).label, Label::kRoll);
  // Roll is checked first, and needs both the turn and the steady height.
  m.roll_deg = 89;
  EXPECT_EQ(LabelMotion(m, with_roll).label, Label::kTopple);
  m.roll_deg = 90;
  EXPECT_EQ(LabelMotion(m, with_roll).label, Label::kRoll);
  m.max_height_change_m = 0.0051;  // a box tipping over drops its centre of mass
  EXPECT_EQ(LabelMotion(m, with_roll).label, Label::kTopple);
  // A full roll back onto the start face, with roll off: no tilt, so yaw decides.
  m.tilt_deg = 0.5;
  m.max_height_change_m = 0.001;
  m.roll_deg = 360;
  EXPECT_EQ(LabelMotion(m, t).label, Label::kRotateLeft);
  EXPECT_EQ(LabelMotion(m, with_roll).label, Label::kRoll);
  // Under 2 cm forward, no rotation, no topple: no_effect.
  Motion still;
  still.forward_m = 0.0199;
  still.yaw_change_deg = 10;
  const LabelResult r = LabelMotion(still, t);
  EXPECT_EQ(r.status, SampleStatus::kInvalid);
  EXPECT_EQ(ToString(r.reason), "no_effect");
  EXPECT_EQ(r.label, Label::kUnknown);
  // Moving backwards or sideways is not a forward translation.
  still.forward_m = -0.05;
  EXPECT_EQ(ToString(LabelMotion(still, t).reason), "no_effect");
}

TEST(Labels, ThresholdsAreValidated) {
  LabelThresholds t;
  t.rotate_yaw_deg = 0;
  EXPECT_THROW_MESSAGE(t.Validate(), std::invalid_argument,
                       "label thresholds: rotate_yaw_deg must be in (0, 180), got 0");
  t = LabelThresholds{};
  t.rest_face_tilt_deg = 180;
  EXPECT_THROW_MESSAGE(t.Validate(), std::invalid_argument,
                       "label thresholds: rest_face_tilt_deg must be in (0, 180), got 180");
  t = LabelThresholds{};
  t.classes = {Label::kTopple, Label::kTranslate, Label::kRotateLeft};
  EXPECT_THROW_MESSAGE(t.Validate(), std::invalid_argument,
                       "label thresholds: classes must hold topple, translate, rotate_left and rotate_right (and may "
                       "add roll); rotate_right is missing");
  t.classes = {Label::kTopple, Label::kTranslate, Label::kRotateLeft, Label::kRotateRight, Label::kRoll, Label::kRoll};
  EXPECT_THROW_MESSAGE(t.Validate(), std::invalid_argument,
                       "label thresholds: classes may hold only topple, translate, rotate_left, rotate_right and "
                       "roll, each once; got roll at 4");
  t = LabelThresholds{};
  t.roll_height_tolerance = 0;
  EXPECT_THROW_MESSAGE(t.Validate(), std::invalid_argument,
                       "label thresholds: roll_height_tolerance must be > 0, got 0");
  t = LabelThresholds{};
  t.min_translation = -0.01;
  EXPECT_THROW(LabelMotion(Motion{}, t), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::sim
