#include "agpush/sim/push_simulation.h"

#include "sim/catalogue_models.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <thread>

namespace agpush::sim {
namespace {

const ObjectModel& Model(const std::string& name) { return test::RepoModel(test::SourcePath("assets/objects.yaml"), name); }

PushSetup MakeSetup(const std::string& pose, PushCategory category, double yaw_deg = 0) {
  PushSetup s;
  s.pose = pose;
  s.category = category;
  s.start_yaw_deg = yaw_deg;
  return s;
}

std::string Describe(const PushOutcome& o) {
  return ToString(o.status) + " " + ToString(o.reason) + " " + ToString(o.label) + " forward " + std::to_string(o.forward_m) +
         " yaw " + std::to_string(o.yaw_change_deg) + " tilt " + std::to_string(o.tilt_deg);
}

// Every recorded number, bit for bit.
void ExpectIdentical(const PushOutcome& a, const PushOutcome& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.fingertip.size(), b.fingertip.size());
  for (std::size_t i = 0; i < a.fingertip.size(); ++i) {
    EXPECT_EQ(a.fingertip[i].t, b.fingertip[i].t);
    EXPECT_EQ(a.fingertip[i].p_WF, b.fingertip[i].p_WF);
  }
  ASSERT_EQ(a.object_poses.size(), b.object_poses.size());
  for (std::size_t i = 0; i < a.object_poses.size(); ++i) {
    EXPECT_EQ(a.object_poses[i].t, b.object_poses[i].t);
    EXPECT_EQ(a.object_poses[i].p_WO, b.object_poses[i].p_WO);
    EXPECT_EQ(a.object_poses[i].q_WO.coeffs(), b.object_poses[i].q_WO.coeffs());
  }
  EXPECT_EQ(a.contact_true_W, b.contact_true_W);
  EXPECT_EQ(a.X_WO_settled.matrix(), b.X_WO_settled.matrix());
  EXPECT_EQ(a.X_WO_final.matrix(), b.X_WO_final.matrix());
  EXPECT_EQ(a.yaw_change_deg, b.yaw_change_deg);
  EXPECT_EQ(a.tilt_deg, b.tilt_deg);
  EXPECT_EQ(a.travel_m, b.travel_m);
}

TEST(PushCategory, NamesRoundTrip) {
  for (PushCategory c : AllPushCategories()) EXPECT_EQ(PushCategoryFromString(ToString(c)), c);
  EXPECT_EQ(ToString(PushCategory::kCentre), "centre");
  EXPECT_EQ(ToString(PushCategory::kRandom), "random");
  EXPECT_EQ(PushCategoryFromString("random"), PushCategory::kRandom);
  // The paper's five, without random.
  EXPECT_EQ(PushCategoryNames(), (std::vector<std::string>{"top", "bottom", "left", "right", "centre"}));
  EXPECT_THROW_MESSAGE(PushCategoryFromString("middle"), std::invalid_argument,
                       "unknown push category 'middle' (known: top, bottom, left, right, centre, random)");
}

// The biscuit box upright at yaw 0, settled at start_xy (0, 0.7): an
// axis-aligned box whose camera-facing face is the plane y = y0.
struct UprightBox {
  const ObjectModel& model = Model("biscuit_box");
  const PoseGeometry& pose = model.FindPose("upright");
  double y0 = 0.7 + pose.box_min.y();
  double height = pose.box_max.z() - pose.box_min.z();
};

PushSetup LineSetup(const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W) {
  PushSetup s = MakeSetup("upright", PushCategory::kNone);
  s.start_xy = Eigen::Vector2d(0, 0.7);
  s.line = ExplicitLine{p_W, n_W};
  return s;
}

TEST(PushSimulation, ExplicitLineIsTheFingertipPath) {
  const UprightBox box;
  const SimOptions options;
  const double r = options.fingertip_radius;
  // Head-on through a point of the front face, 4 cm up: the fingertip's
  // centre stays on x = 0.01, z = 0.04 and touches the face at that point.
  const Eigen::Vector3d p(0.01, box.y0, 0.04);
  PushOutcome o = SimulatePush(box.model, LineSetup(p, Eigen::Vector3d::UnitY()), options);
  ASSERT_EQ(o.status, SampleStatus::kValid) << Describe(o);
  EXPECT_EQ(o.push_direction_W, Eigen::Vector3d::UnitY());
  EXPECT_EQ(o.target_W, p);
  EXPECT_NEAR(o.contact_true_W.x(), 0.01, 0.003);
  EXPECT_NEAR(o.contact_true_W.y(), box.y0, 0.003);
  EXPECT_NEAR(o.contact_true_W.z(), 0.04, 0.003);
  for (const auto& f : o.fingertip_true) {
    EXPECT_EQ(f.p_WF.x(), 0.01);
    EXPECT_EQ(f.p_WF.z(), 0.04);
  }
  // It starts with its front approach_distance (0.03) short of the face.
  EXPECT_NEAR(o.fingertip_true.front().p_WF.y(), box.y0 - r - 0.03, 0.001);
  // Pushed at 0.15 m/s, it touches after the 3 cm approach: 0.2 s.
  EXPECT_NEAR(o.contact_time, 0.03 / 0.15, 0.02);

  // 30° to the left through the same face point: the sphere, centred r in
  // front of the face when it touches, meets it r·tan 30° to the right of p.
  const double a = 30 * 3.14159265358979323846 / 180;
  const Eigen::Vector3d n(-std::sin(a), std::cos(a), 0);
  o = SimulatePush(box.model, LineSetup(p, n), options);
  ASSERT_TRUE(o.has_contact) << Describe(o);
  EXPECT_EQ(o.push_direction_W, n);
  EXPECT_NEAR(o.contact_true_W.x(), 0.01 + r * std::tan(a), 0.003);
  EXPECT_NEAR(o.contact_true_W.y(), box.y0, 0.003);
  EXPECT_NEAR(o.contact_true_W.z(), 0.04, 0.003);
  for (const auto& f : o.fingertip_true) {
    EXPECT_NEAR((f.p_WF - p).cross(n).norm(), 0, 1e-12);  // on the line
  }
}

TEST(PushSimulation, ExplicitLineBesideTheObjectIsNoContactAndLowLinesAreLifted) {
  const UprightBox box;
  const SimOptions options;
  PushOutcome o = SimulatePush(box.model, LineSetup({box.pose.box_max.x() + 0.05, box.y0, 0.04}, Eigen::Vector3d::UnitY()),
                               options);
  EXPECT_EQ(ToString(o.reason), "no_contact");
  EXPECT_EQ(o.status, SampleStatus::kInvalid);
  EXPECT_FALSE(o.has_contact);
  // Past the box's far side plus the fingertip: y0 + depth + r.
  const double depth = box.pose.box_max.y() - box.pose.box_min.y();
  EXPECT_NEAR(o.fingertip_true.back().p_WF.y(), box.y0 + depth + options.fingertip_radius, 0.003);
  // A line on the table is raised to radius + min_clearance = 0.012.
  o = SimulatePush(box.model, LineSetup({0, box.y0, 0}, Eigen::Vector3d::UnitY()), options);
  EXPECT_EQ(o.target_W, Eigen::Vector3d(0, box.y0, 0.012));
  EXPECT_NEAR(o.contact_true_W.z(), 0.012, 0.003);
  EXPECT_EQ(o.label, Label::kTranslate) << Describe(o);
}

TEST(PushSimulation, SettleObjectIsTheSettledSceneOfEveryPushFromIt) {
  const UprightBox box;
  const SimOptions options;
  PushSetup setup = MakeSetup("upright", PushCategory::kCentre, 7);
  setup.start_xy = Eigen::Vector2d(0.02, 0.72);
  const SettledObject settled = SettleObject(box.model, setup, options);
  ASSERT_EQ(settled.reason, InvalidReason::kNone);
  // Upright on its base: centre of mass at -box_min.z above the table, yaw 7°.
  EXPECT_NEAR(settled.X_WO_settled.translation().z(), -box.pose.box_min.z(), 0.002);
  EXPECT_NEAR(settled.X_WO_settled.translation().x(), 0.02, 0.002);
  // Bit for bit the scene a category push and an explicit line start from.
  EXPECT_EQ(SimulatePush(box.model, setup, options).X_WO_settled.matrix(), settled.X_WO_settled.matrix());
  setup.lateral_offset = 0.004;
  setup.direction_jitter_deg = 3;
  const PushSetup line =
      WithExplicitLine(setup, ExplicitLine{Eigen::Vector3d(0.03, 0.7, 0.05), Eigen::Vector3d(-0.6, 0.8, 0)});
  EXPECT_EQ(line.category, PushCategory::kNone);
  EXPECT_EQ(line.lateral_offset, 0);
  EXPECT_EQ(line.direction_jitter_deg, 0);
  EXPECT_EQ(line.start_yaw_deg, 7);
  EXPECT_EQ(line.line->point_W, Eigen::Vector3d(0.03, 0.7, 0.05));
  EXPECT_EQ(SimulatePush(box.model, line, options).X_WO_settled.matrix(), settled.X_WO_settled.matrix());
  setup.start_xy = Eigen::Vector2d(0, 3);
  EXPECT_THROW_MESSAGE(SettleObject(box.model, setup, options), std::invalid_argument,
                       "push setup: start_xy (0, 3) is off the table");
}

TEST(PushSimulation, RandomLineCrossesTheObjectAtItsFractions) {
  const UprightBox box;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = box.pose.pose.q_OP.toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(0, 0.7, -box.pose.box_min.z());
  const double x0 = box.pose.box_min.x(), x1 = box.pose.box_max.x(), y0 = box.y0,
               y1 = 0.7 + box.pose.box_max.y();
  PushSetup s = MakeSetup("upright", PushCategory::kRandom);
  s.random_lateral_fraction = 0.25;
  s.random_height_fraction = 0.5;
  ExplicitLine line = RandomPushLine(box.model, X_WO, s);
  EXPECT_EQ(line.direction_W, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(line.point_W.x(), x0 + 0.25 * (x1 - x0), 1e-9);
  EXPECT_NEAR(line.point_W.y(), y0, 1e-9);
  EXPECT_NEAR(line.point_W.z(), 0.5 * box.height, 1e-9);
  // Turned 45° right, from its left end: the line through the corner
  // (x0, y1), entering the box's extent along n at the corner (x0, y0).
  s.direction_jitter_deg = -45;
  s.random_lateral_fraction = 0;
  s.random_height_fraction = 0.1;
  line = RandomPushLine(box.model, X_WO, s);
  EXPECT_NEAR(line.direction_W.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(line.direction_W.y(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(line.point_W.x(), x0 + 0.5 * (y0 - y1), 1e-9);
  EXPECT_NEAR(line.point_W.y(), 0.5 * (y0 + y1), 1e-9);
  EXPECT_NEAR(line.point_W.z(), 0.1 * box.height, 1e-9);

  // Simulated: the line is resolved on the settled pose and pushed like an
  // explicit one; low and central, the box slides.
  s = MakeSetup("upright", PushCategory::kRandom);
  s.start_xy = Eigen::Vector2d(0, 0.7);
  s.random_lateral_fraction = 0.5;
  s.random_height_fraction = 0.2;
  const PushOutcome o = SimulatePush(box.model, s, SimOptions{});
  ASSERT_EQ(o.status, SampleStatus::kValid) << Describe(o);
  EXPECT_EQ(o.label, Label::kTranslate);
  EXPECT_EQ(o.target_W, RandomPushLine(box.model, o.X_WO_settled, s).point_W);
  EXPECT_NEAR(o.contact_true_W.x(), 0.5 * (x0 + x1), 0.003);
  EXPECT_NEAR(o.contact_true_W.y(), y0, 0.003);
  EXPECT_NEAR(o.contact_true_W.z(), 0.2 * box.height, 0.003);
}

TEST(PushSimulation, BadLinesAndFractionsAreErrorsNamingTheField) {
  const UprightBox box;
  auto error = [&](const PushSetup& s) {
    try {
      SimulatePush(box.model, s, SimOptions{});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const Eigen::Vector3d p(0, box.y0, 0.04);
  EXPECT_EQ(error(LineSetup(p, Eigen::Vector3d::Zero())), "push line: direction_W must have length 1, got 0");
  EXPECT_EQ(error(LineSetup(p, Eigen::Vector3d(0, 0.6, 0.8))),
            "push line: direction_W must be horizontal (z == 0), got 0.8");
  EXPECT_EQ(error(LineSetup(p, Eigen::Vector3d(0, 2, 0))), "push line: direction_W must have length 1, got 2");
  EXPECT_EQ(error(LineSetup(Eigen::Vector3d(0, NAN, 0.04), Eigen::Vector3d::UnitY())),
            "push line: point_W must be finite");
  PushSetup s = LineSetup(p, Eigen::Vector3d::UnitY());
  s.category = PushCategory::kCentre;
  EXPECT_EQ(error(s), "push setup: category must be none with an explicit line, got 'centre'");
  s = LineSetup(p, Eigen::Vector3d::UnitY());
  s.direction_jitter_deg = 5;
  EXPECT_EQ(error(s), "push setup: direction_jitter_deg must be 0 with an explicit line, got 5");
  s = LineSetup(p, Eigen::Vector3d::UnitY());
  s.line.reset();
  EXPECT_EQ(error(s), "push setup: category must be one of top, bottom, left, right, centre, random (or set line)");
  s = MakeSetup("upright", PushCategory::kRandom);
  s.random_height_fraction = 1.5;
  EXPECT_EQ(error(s), "push setup: random_height_fraction must be in [0, 1], got 1.5");
  s.random_height_fraction = 0.5;
  s.random_lateral_fraction = -0.1;
  EXPECT_EQ(error(s), "push setup: random_lateral_fraction must be in [0, 1], got -0.1");
}

// The tall boxes of Table I, upright: pushed high they topple, low in the
// centre they slide, off-centre they turn away from the pushed side.
TEST(PushSimulation, TallUprightBoxesToppleTranslateAndRotate) {
  const SimOptions options;
  for (const char* name : {"marshmallow_box", "biscuit_box"}) {
    const ObjectModel& m = Model(name);
    const PushOutcome top = SimulatePush(m, MakeSetup("upright", PushCategory::kTop), options);
    EXPECT_EQ(top.label, Label::kTopple) << name << ": " << Describe(top);
    EXPECT_NEAR(top.tilt_deg, 90, 5) << name;  // lies on its back
    const PushOutcome bottom = SimulatePush(m, MakeSetup("upright", PushCategory::kBottom), options);
    EXPECT_EQ(bottom.label, Label::kTranslate) << name << ": " << Describe(bottom);
    EXPECT_GT(bottom.forward_m, 0.10) << name;  // about the 0.12 m pushed past contact
    EXPECT_LT(bottom.forward_m, 0.13) << name;
    EXPECT_LT(bottom.tilt_deg, 1) << name;
    const PushOutcome right = SimulatePush(m, MakeSetup("upright", PushCategory::kRight), options);
    EXPECT_EQ(right.label, Label::kRotateLeft) << name << ": " << Describe(right);
    EXPECT_GT(right.yaw_change_deg, 15) << name;
    const PushOutcome left = SimulatePush(m, MakeSetup("upright", PushCategory::kLeft), options);
    EXPECT_EQ(left.label, Label::kRotateRight) << name << ": " << Describe(left);
    EXPECT_LT(left.yaw_change_deg, -15) << name;
    for (const PushOutcome* o : {&top, &bottom, &right, &left}) {
      EXPECT_EQ(o->status, SampleStatus::kValid);
      EXPECT_EQ(o->reason, InvalidReason::kNone);
    }
  }
}

// A rocker: half a cylinder (radius 5 cm, 10 cm long along x) lying on its
// curved side with its flat face up, so that its centre of mass sits 2.1 cm
// below the axis and any tilt short of 90° rights it again.
ObjectModel Rocker() {
  constexpr double kR = 0.05, kL = 0.1;
  constexpr int kArc = 24;
  TriangleMesh mesh;
  for (double x : {-kL / 2, kL / 2}) {
    for (int i = 0; i <= kArc; ++i) {
      const double a = M_PI + M_PI * i / kArc;  // from (y = -r, z = r) down to z = 0 and up to (y = r, z = r)
      mesh.vertices.push_back({x, kR * std::cos(a), kR + kR * std::sin(a)});
    }
  }
  const int n = kArc + 1;
  for (int i = 1; i + 1 < n; ++i) {  // end caps, fanned from the first arc point
    mesh.triangles.push_back({0, i + 1, i});
    mesh.triangles.push_back({n, n + i, n + i + 1});
  }
  for (int i = 0; i + 1 < n; ++i) {  // the curved side
    mesh.triangles.push_back({i, i + 1, n + i + 1});
    mesh.triangles.push_back({i, n + i + 1, n + i});
  }
  mesh.triangles.push_back({n - 1, 0, n});  // the flat top
  mesh.triangles.push_back({n - 1, n, 2 * n - 1});
  ObjectSpec spec;
  spec.name = "rocker";
  spec.mass = 0.3;
  spec.friction = 0.5;
  spec.restitution = 0.1;
  spec.rolling_friction = 0.001;
  RestingPose rocking;
  rocking.name = "rocking";
  spec.poses = {rocking};
  ObjectMeshes meshes;
  meshes.collision_parts = {mesh};
  meshes.visual = mesh;
  return BuildObjectModel(spec, meshes, 1.0, spec.mass);
}

// Pushed high across its axis, the rocker rocks far past 45° and falls back
// onto its curved side: no topple, whatever the peak (the old rule counted
// any instant past 45°).
TEST(PushSimulation, ARockerThatRocksFarAndFallsBackIsNoTopple) {
  const ObjectModel rocker = Rocker();
  PushSetup s = MakeSetup("rocking", PushCategory::kNone);
  s.start_xy = Eigen::Vector2d(0, 0.7);
  s.line = ExplicitLine{Eigen::Vector3d(0, 0.65, 0.045), Eigen::Vector3d::UnitY()};
  s.distance_past_contact = 0.05;
  SimOptions options;
  PushOutcome o = SimulatePush(rocker, s, options);
  EXPECT_GT(o.max_tilt_deg, 55) << Describe(o);  // past the old 45° rule
  EXPECT_LT(o.tilt_deg, 5) << Describe(o);       // back on its curved side
  // Neither turned nor moved 2 cm: no rule applies, whatever the rocking.
  EXPECT_EQ(ToString(o.reason), "no_effect") << Describe(o);
  EXPECT_EQ(o.label, Label::kUnknown);
  // Rocking to and fro is no roll either: its net horizontal turn is its rest tilt.
  EXPECT_NEAR(o.roll_deg, o.tilt_deg, 1.0);
  options.labels.classes.push_back(Label::kRoll);
  o = SimulatePush(rocker, s, options);
  EXPECT_EQ(ToString(o.reason), "no_effect") << Describe(o);
}

// A lying cylinder pushed at its middle rolls away; with roll among the
// classes that is a roll, otherwise a topple (it rests on another facet). An
// upright one pushed high tips over, which is never a roll: its centre of
// mass drops.
TEST(PushSimulation, ALyingCylinderRollsAndAToppledOneDoesNot) {
  const ObjectModel& cylinder = Model("cylinder");
  SimOptions paper, round;
  round.labels.classes.push_back(Label::kRoll);
  PushSetup lying = MakeSetup("lying", PushCategory::kCentre);
  PushOutcome o = SimulatePush(cylinder, lying, round);
  ASSERT_EQ(o.label, Label::kRoll) << Describe(o);
  // It turned about its axis (x) by more than 90°, as far as it rolled:
  // travel / radius, give or take the sliding at the start.
  EXPECT_GT(o.roll_deg, 90);
  EXPECT_NEAR(o.roll_deg, o.travel_m / 0.033 * 180 / M_PI, 0.25 * o.roll_deg);
  EXPECT_LT(o.max_height_change_m, 0.005);
  EXPECT_EQ(SimulatePush(cylinder, lying, paper).label, Label::kTopple);
  const PushOutcome tipped = SimulatePush(cylinder, MakeSetup("upright", PushCategory::kTop), round);
  EXPECT_EQ(tipped.label, Label::kTopple) << Describe(tipped);
  EXPECT_GT(tipped.max_height_change_m, 0.01);
}

TEST(PushSimulation, FlatBookNeverTopples) {
  const SimOptions options;
  const ObjectModel& book = Model("book");
  for (PushCategory c : AllPushCategories()) {
    for (double yaw : {0.0, 35.0, -60.0}) {
      for (double jitter : {-10.0, 0.0, 10.0}) {
        PushSetup s = MakeSetup("flat", c, yaw);
        s.direction_jitter_deg = jitter;
        s.vertical_offset = c == PushCategory::kTop ? 0.005 : 0.0;
        const PushOutcome o = SimulatePush(book, s, options);
        EXPECT_NE(o.label, Label::kTopple) << ToString(c) << " yaw " << yaw << ": " << Describe(o);
        EXPECT_LT(o.max_tilt_deg, 10) << ToString(c) << " yaw " << yaw;
        EXPECT_TRUE(o.has_contact);
      }
    }
  }
}

TEST(PushSimulation, ConcaveCupRestsUprightAndStable) {
  const ObjectModel& cup = Model("coffee_cup");
  SimOptions options;
  // A long approach: the cup stands alone for a second before the fingertip arrives.
  PushSetup s = MakeSetup("upright", PushCategory::kBottom, 70);
  s.approach_distance = 0.15;
  const PushOutcome o = SimulatePush(cup, s, options);
  ASSERT_EQ(o.status, SampleStatus::kValid) << Describe(o);
  // Upright: on its base, centre of mass at its computed height, untilted.
  EXPECT_LT(TiltDeg(Eigen::Quaterniond::Identity(), Eigen::Quaterniond(o.X_WO_settled.linear())), 0.5);
  EXPECT_NEAR(o.X_WO_settled.translation().z(), -cup.FindPose("upright").box_min.z(), 5e-4);
  // Stable: it did not move while the fingertip approached (contact came after 1 s).
  ASSERT_GT(o.contact_time, 1.0);
  for (const auto& p : o.object_poses) {
    if (p.t >= o.contact_time - 0.05) break;
    EXPECT_LT((p.p_WO - o.X_WO_settled.translation()).norm(), 1e-4) << "t " << p.t;
  }
  // Pushed low, it slides and turns but ends upright on its base again.
  EXPECT_NE(o.label, Label::kTopple) << Describe(o);
  EXPECT_LT(o.tilt_deg, 1);
  EXPECT_NEAR(o.X_WO_final.translation().z(), o.X_WO_settled.translation().z(), 5e-4);
}

// Pushed at 85 % of its height the mug tips over its Ø 6 cm foot: quasi-
// statically it tips when 0.5 m g (h − 0.225 · 0.071 m) > m g · 0.029 m, i.e.
// h > 7.4 cm, and the top push lands at 8.1 cm (friction 0.45 at the table,
// 0.5 × 0.45 at the fingertip). Whether it falls over depends on its handle.
TEST(PushSimulation, MugPushedHighTipsOverItsFootUnlessItsHandleCatchesIt) {
  const ObjectModel& cup = Model("coffee_cup");
  const SimOptions options;
  // Handle to one side: it falls onto its side.
  const PushOutcome side = SimulatePush(cup, MakeSetup("upright", PushCategory::kTop, 180), options);
  ASSERT_EQ(side.status, SampleStatus::kValid) << Describe(side);
  EXPECT_EQ(side.label, Label::kTopple) << Describe(side);
  EXPECT_NEAR(side.tilt_deg, 90, 2);
  // Handle away from the pusher: it tilts until the handle's lower end meets
  // the table (about 30° about the foot's edge) and falls back upright.
  const PushOutcome away = SimulatePush(cup, MakeSetup("upright", PushCategory::kTop, 90), options);
  ASSERT_EQ(away.status, SampleStatus::kValid) << Describe(away);
  EXPECT_NE(away.label, Label::kTopple) << Describe(away);
  EXPECT_GT(away.max_tilt_deg, 25);
  EXPECT_LT(away.max_tilt_deg, 35);
  EXPECT_LT(away.tilt_deg, 1);
  // Pushed at half height (4.75 cm < 7.4 cm) it only slides.
  const PushOutcome centre = SimulatePush(cup, MakeSetup("upright", PushCategory::kCentre, 180), options);
  EXPECT_LT(centre.max_tilt_deg, 2) << Describe(centre);
}

TEST(PushSimulation, YcbMustardBottleLoadsAndCanBePushed) {
  const ObjectModel& mustard = Model("ycb_mustard_bottle");
  const PushOutcome o = SimulatePush(mustard, MakeSetup("upright", PushCategory::kBottom), SimOptions{});
  EXPECT_EQ(o.status, SampleStatus::kValid) << Describe(o);
  EXPECT_TRUE(o.has_contact);
  EXPECT_EQ(o.label, Label::kTranslate) << Describe(o);
  EXPECT_GT(o.forward_m, 0.08);
}

TEST(PushSimulation, TrajectoriesAre60HzAlongTheLineAndContactIsOnTheVisibleFace) {
  const ObjectModel& box = Model("biscuit_box");
  const PushSetup s = MakeSetup("upright", PushCategory::kCentre);
  const PushOutcome o = SimulatePush(box, s, SimOptions{});
  ASSERT_TRUE(o.has_contact);
  ASSERT_GT(o.fingertip.size(), 10u);
  // Settled box: 0.16 wide, 0.07 deep, 0.19 tall, centred at (0, 0.7).
  EXPECT_NEAR(o.X_WO_settled.translation().x(), 0, 1e-3);
  EXPECT_NEAR(o.X_WO_settled.translation().y(), 0.7, 1e-3);
  const double face_y = o.X_WO_settled.translation().y() - 0.035;
  EXPECT_NEAR(o.target_W.y(), face_y, 1e-3);
  EXPECT_NEAR(o.target_W.z(), 0.5 * 0.19, 1e-3);
  // The fingertip starts 3 cm (plus its radius) in front of the face and
  // moves at 0.15 m/s: 2.5 mm per 1/60 s sample.
  EXPECT_NEAR(o.fingertip[0].p_WF.y(), face_y - 0.03 - 0.01, 1e-3);
  for (std::size_t i = 0; i < o.fingertip.size(); ++i) {
    EXPECT_NEAR(o.fingertip[i].t, static_cast<double>(i) / 60.0, 1e-12);
    EXPECT_NEAR(o.fingertip[i].p_WF.y() - o.fingertip[0].p_WF.y(), 0.15 * o.fingertip[i].t, 1e-12);
    EXPECT_EQ(o.fingertip[i].p_WF.x(), o.fingertip[0].p_WF.x());
    EXPECT_EQ(o.fingertip[i].p_WF, o.fingertip_true[i].p_WF);  // no tracker noise by default
  }
  // First contact when the sphere reaches the face, 0.03 m / 0.15 m/s = 0.2 s in.
  EXPECT_NEAR(o.contact_time, 0.2, 2.0 / 240);
  EXPECT_NEAR(o.contact_true_W.y(), face_y, 1e-3);
  EXPECT_NEAR(o.contact_true_W.x(), o.target_W.x(), 1e-3);
  EXPECT_NEAR(o.contact_true_W.z(), o.target_W.z(), 1e-3);
  // The push ends 0.12 m past the contact, 0.03 m after the start.
  EXPECT_NEAR(o.fingertip_true.back().p_WF.y() - o.fingertip_true.front().p_WF.y(), 0.03 + 0.12, 1.0 / 60 * 0.15);
  // Object poses share the clock and run until it settled again.
  EXPECT_EQ(o.object_poses.front().t, 0);
  EXPECT_GT(o.object_poses.back().t, o.fingertip.back().t);
  EXPECT_EQ(o.object_poses.front().p_WO, o.X_WO_settled.translation());
  EXPECT_NEAR((o.object_poses.back().p_WO - o.X_WO_final.translation()).norm(), 0, 1e-3);
  EXPECT_TRUE(o.displacement_W.isApprox(o.X_WO_final.translation() - o.X_WO_settled.translation()));
  EXPECT_NEAR(o.travel_m, o.displacement_W.head<2>().norm(), 0.01);
}

TEST(PushSimulation, JitteredDirectionAndOffsetsMoveTheLine) {
  const ObjectModel& box = Model("biscuit_box");
  PushSetup s = MakeSetup("upright", PushCategory::kBottom);
  s.direction_jitter_deg = 10;
  s.lateral_offset = 0.01;
  s.vertical_offset = 0.005;
  const PushOutcome o = SimulatePush(box, s, SimOptions{});
  const double a = 10 * 3.14159265358979323846 / 180;
  EXPECT_TRUE(o.push_direction_W.isApprox(Eigen::Vector3d(-std::sin(a), std::cos(a), 0), 1e-12));
  EXPECT_NEAR(o.target_W.x(), 0.01, 1e-3);
  EXPECT_NEAR(o.target_W.z(), 0.15 * 0.19 + 0.005, 1e-3);
  const Eigen::Vector3d step = o.fingertip.back().p_WF - o.fingertip.front().p_WF;
  EXPECT_TRUE(step.normalized().isApprox(o.push_direction_W, 1e-9));
}

TEST(PushSimulation, TrackerNoiseIsSeededAndOffset) {
  const ObjectModel& box = Model("biscuit_box");
  PushSetup s = MakeSetup("upright", PushCategory::kBottom);
  s.tracker.position_stddev = 0.002;
  s.tracker.sensor_offset_W = Eigen::Vector3d(0.0, -0.01, 0.02);
  s.noise_seed = 7;
  const PushOutcome a = SimulatePush(box, s, SimOptions{});
  const PushOutcome b = SimulatePush(box, s, SimOptions{});
  ExpectIdentical(a, b);
  s.noise_seed = 8;
  const PushOutcome c = SimulatePush(box, s, SimOptions{});
  // The noise does not touch the physics, only what is recorded.
  EXPECT_EQ(a.X_WO_final.matrix(), c.X_WO_final.matrix());
  ASSERT_EQ(a.fingertip.size(), c.fingertip.size());
  EXPECT_NE(a.fingertip[5].p_WF, c.fingertip[5].p_WF);
  // Residuals: mean ≈ the offset, spread ≈ the jitter.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < a.fingertip.size(); ++i) mean += a.fingertip[i].p_WF - a.fingertip_true[i].p_WF;
  mean /= static_cast<double>(a.fingertip.size());
  const double n = static_cast<double>(a.fingertip.size());
  EXPECT_TRUE((mean - s.tracker.sensor_offset_W).cwiseAbs().maxCoeff() < 4 * 0.002 / std::sqrt(n)) << mean.transpose();
  double var = 0;
  for (std::size_t i = 0; i < a.fingertip.size(); ++i)
    var += (a.fingertip[i].p_WF - a.fingertip_true[i].p_WF - s.tracker.sensor_offset_W).squaredNorm();
  var /= 3 * n;
  EXPECT_NEAR(std::sqrt(var), 0.002, 0.0005);
}

TEST(PushSimulation, SameSetupGivesBitIdenticalOutcomesInAnyOrderAndThread) {
  const ObjectModel& cup = Model("coffee_cup");
  const ObjectModel& box = Model("marshmallow_box");
  PushSetup s1 = MakeSetup("upright", PushCategory::kRight, 20);
  s1.direction_jitter_deg = 3;
  s1.tracker.position_stddev = 0.001;
  s1.noise_seed = 42;
  const PushSetup s2 = MakeSetup("upright", PushCategory::kTop, -15);
  const SimOptions options;
  const PushOutcome first = SimulatePush(cup, s1, options);
  const PushOutcome other = SimulatePush(box, s2, options);
  const PushOutcome again = SimulatePush(cup, s1, options);
  ExpectIdentical(first, again);
  // Two threads on the same model at once, then the other order.
  PushOutcome t1, t2;
  std::thread a([&] { t1 = SimulatePush(cup, s1, options); });
  std::thread b([&] { t2 = SimulatePush(box, s2, options); });
  a.join();
  b.join();
  ExpectIdentical(first, t1);
  ExpectIdentical(other, t2);
  std::vector<PushOutcome> parallel(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < parallel.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = SimulatePush(cup, s1, options); });
  for (auto& t : threads) t.join();
  for (const auto& p : parallel) ExpectIdentical(first, p);
}

TEST(PushSimulation, InvalidOutcomesCarryTheirReason) {
  const ObjectModel& box = Model("biscuit_box");
  SimOptions options;
  // Aimed beside the object.
  PushSetup miss = MakeSetup("upright", PushCategory::kCentre);
  miss.lateral_offset = 0.2;
  PushOutcome o = SimulatePush(box, miss, options);
  EXPECT_EQ(ToString(o.reason), "no_contact");
  EXPECT_EQ(o.status, SampleStatus::kInvalid);
  EXPECT_EQ(o.label, Label::kUnknown);
  EXPECT_FALSE(o.has_contact);
  // A touch too short to move it 2 cm.
  PushSetup nudge = MakeSetup("upright", PushCategory::kBottom);
  nudge.distance_past_contact = 0.005;
  o = SimulatePush(box, nudge, options);
  EXPECT_EQ(ToString(o.reason), "no_effect") << Describe(o);
  EXPECT_TRUE(o.has_contact);
  // Pushed over the far edge of the table.
  PushSetup edge = MakeSetup("upright", PushCategory::kBottom);
  edge.start_xy = Eigen::Vector2d(0, options.table_max_xy.y() - 0.05);
  o = SimulatePush(box, edge, options);
  EXPECT_EQ(ToString(o.reason), "left_table") << Describe(o);
  // No time to settle.
  SimOptions hurried;
  hurried.max_settle_time = 0.05;
  o = SimulatePush(box, MakeSetup("upright", PushCategory::kBottom), hurried);
  EXPECT_EQ(ToString(o.reason), "not_settled");
  // Less time after the push than the 0.1 s stillness window.
  hurried = SimOptions{};
  hurried.max_post_push_time = 0.05;
  o = SimulatePush(box, MakeSetup("upright", PushCategory::kTop), hurried);
  EXPECT_EQ(ToString(o.reason), "not_settled");
  // Anything faster than a slow push counts as impossibly fast.
  SimOptions strict;
  strict.blow_up_speed = 0.05;
  o = SimulatePush(box, MakeSetup("upright", PushCategory::kBottom), strict);
  EXPECT_EQ(ToString(o.reason), "blow_up");
}

TEST(PushSimulation, BadSetupAndOptionsAreErrors) {
  const ObjectModel& box = Model("biscuit_box");
  PushSetup s = MakeSetup("lying", PushCategory::kCentre);
  EXPECT_THROW_MESSAGE(SimulatePush(box, s, SimOptions{}), std::invalid_argument,
                       "object 'biscuit_box': unknown pose 'lying' (known: upright, side, flat)");
  s = MakeSetup("upright", PushCategory::kCentre);
  s.speed = 0;
  EXPECT_THROW_MESSAGE(SimulatePush(box, s, SimOptions{}), std::invalid_argument,
                       "push setup: speed must be in (0, 2] m/s, got 0");
  s = MakeSetup("upright", PushCategory::kCentre);
  s.start_xy = Eigen::Vector2d(2, 0.7);
  EXPECT_THROW(SimulatePush(box, s, SimOptions{}), std::invalid_argument);
  s = MakeSetup("upright", PushCategory::kCentre);
  s.friction = -0.1;
  EXPECT_THROW(SimulatePush(box, s, SimOptions{}), std::invalid_argument);
  SimOptions o;
  o.record_rate_hz = 70;  // 240 / 70 is not whole
  EXPECT_THROW_MESSAGE(SimulatePush(box, MakeSetup("upright", PushCategory::kCentre), o), std::invalid_argument,
                       "sim options: record_rate_hz must divide the step rate 1/time_step, got 70");
  o = SimOptions{};
  o.labels.rest_face_tilt_deg = 200;
  EXPECT_THROW(SimulatePush(box, MakeSetup("upright", PushCategory::kCentre), o), std::invalid_argument);
}

TEST(PushSimulation, FrictionOverrideChangesTheOutcome) {
  const ObjectModel& box = Model("biscuit_box");
  // Low friction: the box slides instead of toppling when pushed at its top.
  PushSetup s = MakeSetup("upright", PushCategory::kTop);
  s.friction = 0.05;
  const PushOutcome o = SimulatePush(box, s, SimOptions{});
  EXPECT_EQ(o.label, Label::kTranslate) << Describe(o);
}

}  // namespace
}  // namespace agpush::sim
