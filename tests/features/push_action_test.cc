#include "agpush/features/push_action.h"

#include "agpush/features/neighbour_search.h"

#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace agpush::features {
namespace {

struct Scene {
  ObjectCloud cloud;
  NeighbourSearch tree;
};

std::unique_ptr<Scene> MakeScene(const ObjectCloud& cloud) {
  auto s = std::make_unique<Scene>();
  s->cloud = cloud;
  s->tree.setInputCloud(cloud.points);
  return s;
}

// A 10 × 10 × 20 cm box whose front face is the plane y = 0.7.
std::unique_ptr<Scene> BoxScene() {
  return MakeScene(MakeObjectCloud(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.1, 0.2}, 0.005),
                                   test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1})));
}

std::string ErrorOf(const Scene& s, const Trajectory& t, std::optional<Eigen::Vector3d> contact = std::nullopt,
                    const PushActionOptions& options = {}) {
  try {
    EstimatePushAction(s.cloud, s.tree, t, contact, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PushAction, MilkContactIsTheNearestPointToTheFirstSampleWithinReach) {
  const auto s = MakeScene(LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")));
  const Trajectory t = LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv"));
  const PushAction push = EstimatePushAction(s->cloud, s->tree, t, std::nullopt, {});

  // Brute force, in double: the first sample within 1.5 cm, then its nearest point.
  std::size_t first = t.size();
  int nearest = -1;
  for (std::size_t i = 0; i < t.size() && first == t.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < s->cloud.points->size(); ++j) {
      const double d = ((*s->cloud.points)[j].getVector3fMap().cast<double>() - t[i].p_WF).norm();
      if (d < best) {
        best = d;
        nearest = static_cast<int>(j);
      }
    }
    if (best < 0.015) first = i;
  }
  ASSERT_LT(first, t.size());
  EXPECT_EQ(push.contact_sample, first);
  EXPECT_EQ(push.p_Wc, (*s->cloud.points)[static_cast<std::size_t>(nearest)].getVector3fMap().cast<double>());
  // The push is a straight line along +y.
  EXPECT_NEAR(push.n_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(push.n_W.y(), 1.0, 1e-12);
  EXPECT_NEAR(push.n_W.z(), 0.0, 1e-12);
  EXPECT_TRUE(push.X_WA.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_EQ(push.X_WA.translation(), push.p_Wc);
}

TEST(PushAction, PrincipalDirectionOfAJitteredDiagonalPush) {
  const auto s = BoxScene();
  // Along (1, 2, 0)/√5 into the front face, with a zig-zag of ±1 mm across.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, 0).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d(2, -1, 0).normalized();
  Trajectory t;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(-0.04, 0.62, 0.1) + dir * (0.004 * i) + across * (i % 2 ? 1e-3 : -1e-3);
    t.push_back({i / 60.0, p});
  }
  const PushAction push = EstimatePushAction(s->cloud, s->tree, t, std::nullopt, {});
  EXPECT_LT((push.n_W - dir).norm(), 1e-3);
  // Action frame: y along the horizontal push, z up, x = y × z.
  EXPECT_LT((push.X_WA.linear().col(1) - dir).norm(), 1e-3);
  EXPECT_EQ(push.X_WA.linear().col(2), Eigen::Vector3d::UnitZ());
  EXPECT_LT((push.X_WA.linear().col(0) - Eigen::Vector3d(2, -1, 0).normalized()).norm(), 1e-3);
}

TEST(PushAction, ExplicitContactIsUsedAsGiven) {
  const auto s = BoxScene();
  const Trajectory t = test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.0025, 60);
  const Eigen::Vector3d contact(0.001, 0.701, 0.1);
  const PushAction push = EstimatePushAction(s->cloud, s->tree, t, contact, {});
  EXPECT_EQ(push.p_Wc, contact);
  EXPECT_EQ(push.contact_sample, 40u);  // 0.6 + 40 × 0.0025 = 0.7, nearest to the contact
}

// A planned push snaps its contact onto the cloud and takes the direction as
// given: here 3 mm in front of the box's front face (a sample at x = 0,
// z = 0.1 on the 5 mm grid), pushed diagonally.
TEST(PlannedPushAction, SnapsTheContactAndTakesTheDirection) {
  const auto s = BoxScene();
  const PushAction push = PlannedPushAction(s->cloud, s->tree, {0.0004, 0.697, 0.1}, {1, 1}, {});
  EXPECT_NEAR(push.p_Wc.x(), 0.0, 1e-6);
  EXPECT_NEAR(push.p_Wc.y(), 0.7, 1e-6);
  EXPECT_NEAR(push.p_Wc.z(), 0.1, 1e-6);
  EXPECT_NEAR(push.n_W.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(push.n_W.y(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(push.n_W.z(), 0.0);
  EXPECT_TRUE(push.X_WA.isApprox(MakeActionFrame(push.p_Wc, push.n_W)));
  try {
    PlannedPushAction(s->cloud, s->tree, {0, 0.65, 0.1}, {0, 1}, {});
    ADD_FAILURE() << "5 cm from the cloud was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more than max_explicit_contact_offset = 0.02 m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PlannedPushAction(s->cloud, s->tree, {0, 0.7, 0.1}, {0, 0}, {}), std::invalid_argument);
}

TEST(PushAction, RejectsBadPushesWithAReason) {
  const auto s = BoxScene();
  const auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  const std::string never = ErrorOf(*s, test::StraightPush({0, 0.3, 0.1}, {0, 1, 0}, 0.001, 50));
  EXPECT_TRUE(has(never, "push: the trajectory never reaches the cloud (closest approach 0.35")) << never;
  EXPECT_TRUE(has(never, "contact_distance 0.015 m)")) << never;
  // Contact at sample 35 (y = 0.6853, 1.47 cm from the face at y = 0.7).
  const std::string short_push = ErrorOf(*s, test::StraightPush({0, 0.6503, 0.1}, {0, 1, 0}, 0.001, 39));
  EXPECT_TRUE(has(short_push, "push: the fingertip moves only 0.003")) << short_push;
  EXPECT_TRUE(has(short_push, "less than min_motion_after_contact = 0.005 m (push too short)")) << short_push;
  EXPECT_EQ(ErrorOf(*s, test::StraightPush({0, 0.6503, 0.1}, {0, 1, 0}, 0.001, 36)),
            "push: fewer than 2 trajectory samples from the contact on (sample 35 of 36)");
  const std::string vertical = ErrorOf(*s, test::StraightPush({0, 0.75, 0.3}, {0.1, 0.2, -1}, 0.002, 60));
  EXPECT_TRUE(has(vertical, "is too vertical: its horizontal part 0.2")) << vertical;
  EXPECT_TRUE(has(vertical, "below min_horizontal = 0.5")) << vertical;
  const std::string far = ErrorOf(*s, test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.0025, 60), Eigen::Vector3d(0, 0.65, 0.1));
  EXPECT_TRUE(has(far, "push: the given contact (0, 0.65, 0.1) is 0.05")) << far;
  EXPECT_TRUE(has(far, "m from the cloud, more than max_explicit_contact_offset = 0.02 m")) << far;
  PushActionOptions bad;
  bad.contact_distance = 0;
  EXPECT_EQ(ErrorOf(*s, test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.0025, 60), std::nullopt, bad),
            "push options: contact_distance must be > 0, got 0");
}

TEST(MakeActionFrame, RejectsAVerticalPush) {
  EXPECT_THROW(MakeActionFrame(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::features
