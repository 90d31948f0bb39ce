#include "agpush/pipeline/model/push_input.h"

#include "agpush/pipeline/evaluation/describe_sample.h"
#include "pipeline/small_dataset.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

// Sample 1 of a small dataset, read back from its files as `predict
// --dataset` reads it.
struct Sample {
  features::ObjectCloud cloud;
  features::Trajectory trajectory;
  Sample() {
    const DatasetLayout layout = test::WriteSmallDataset(test::MakeScratchDir(), test::FourClassSamples(4));
    cloud = features::LoadObjectCloud(layout.Cloud(1).string());
    trajectory = features::LoadTrajectoryCsv(layout.Trajectory(1).string());
  }
};

void ExpectSamePush(const features::PushAction& a, const features::PushAction& b) {
  EXPECT_EQ(a.p_Wc, b.p_Wc);
  EXPECT_EQ(a.n_W, b.n_W);
  EXPECT_EQ(a.contact_sample, b.contact_sample);
  EXPECT_EQ(a.X_WA.matrix(), b.X_WA.matrix());
}

// The push-independent part: the same points, normals and curvatures.
void ExpectSameCloudPart(const features::DescriptorInput& a, const features::DescriptorInput& b) {
  ASSERT_EQ(a.cloud.points->size(), b.cloud.points->size());
  for (std::size_t i = 0; i < a.cloud.points->size(); ++i) {
    EXPECT_EQ((*a.cloud.points)[i].getVector3fMap(), (*b.cloud.points)[i].getVector3fMap()) << i;
    EXPECT_EQ((*a.normals)[i].getNormalVector3fMap(), (*b.normals)[i].getNormalVector3fMap()) << i;
  }
  EXPECT_EQ(a.cloud.X_WC.matrix(), b.cloud.X_WC.matrix());
  EXPECT_EQ(a.curvature, b.curvature);
  EXPECT_EQ(a.centroid_W, b.centroid_W);
}

void ExpectSameInput(const features::DescriptorInput& a, const features::DescriptorInput& b) {
  ExpectSameCloudPart(a, b);
  ExpectSamePush(a.push, b.push);
  EXPECT_EQ(a.p_A, b.p_A);
  EXPECT_EQ(a.n_A, b.n_A);
}

// By brute force: the cloud point nearest p_W.
Eigen::Vector3d NearestPoint(const features::ObjectCloud& cloud, const Eigen::Vector3d& p_W) {
  Eigen::Vector3d best = Eigen::Vector3d::Constant(std::nan(""));
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& point : *cloud.points) {
    const Eigen::Vector3d q = point.getVector3fMap().cast<double>();
    if ((q - p_W).norm() < best_distance) {
      best_distance = (q - p_W).norm();
      best = q;
    }
  }
  return best;
}

TEST(PreparePushInput, ARecordedPushGivesTheInputOfTheDatasetPath) {
  const Sample s;
  const features::DescriptorOptions options;
  const features::DescriptorInput input = PreparePushInput(s.cloud, s.trajectory, std::nullopt, options);
  ExpectSameInput(input,
                  features::PrepareDescriptorInput(s.cloud, s.trajectory, std::nullopt, options.normals, options.push));
  // And so the values DescribeSample stores for the sample.
  const auto specs = features::ParseDescriptorList("agosf-3");
  const auto stored = DescribeSample(s.cloud, s.trajectory, specs, options);
  ASSERT_EQ(stored[0].failure, "");
  EXPECT_EQ(features::ComputeDescriptor(input, specs[0], options),
            Eigen::Map<const Eigen::VectorXf>(stored[0].values.data(), specs[0].dims));
}

TEST(PreparePushInput, AnExplicitContactIsTheContactPoint) {
  const Sample s;
  const features::DescriptorInput estimated = PreparePushInput(s.cloud, s.trajectory, std::nullopt, {});
  const Eigen::Vector3d contact = estimated.push.p_Wc + Eigen::Vector3d(0.005, 0, 0);  // within 2 cm of the cloud
  const features::DescriptorInput input = PreparePushInput(s.cloud, s.trajectory, contact, {});
  EXPECT_EQ(input.push.p_Wc, contact);  // not snapped to a cloud point
  EXPECT_EQ(input.push.X_WA.translation(), contact);
  ExpectSameCloudPart(input, estimated);
}

// Planned along the recorded push from near its contact: the same cloud
// part, the contact on the nearest cloud point, the push exactly horizontal.
TEST(PreparePushInput, APlannedPushSnapsItsContactAndPushesAlongItsDirection) {
  const Sample s;
  const features::DescriptorOptions options;
  const features::DescriptorInput recorded = PreparePushInput(s.cloud, s.trajectory, std::nullopt, options);
  PlannedPush planned;
  planned.contact_W = recorded.push.p_Wc + Eigen::Vector3d(0.001, 0, 0);  // 1 mm off the cloud point
  planned.direction_xy = 2.0 * recorded.push.n_W.head<2>();                // not unit: only the direction counts
  const features::DescriptorInput input = PreparePushInput(s.cloud, planned, options);
  ExpectSameCloudPart(input, recorded);
  EXPECT_EQ(input.push.p_Wc, NearestPoint(s.cloud, planned.contact_W));
  EXPECT_EQ(input.push.contact_sample, 0u);
  const Eigen::Vector2d unit = recorded.push.n_W.head<2>().normalized();
  EXPECT_NEAR(input.push.n_W.x(), unit.x(), 1e-12);
  EXPECT_NEAR(input.push.n_W.y(), unit.y(), 1e-12);
  EXPECT_EQ(input.push.n_W.z(), 0.0);
  ASSERT_EQ(input.p_A.cols(), recorded.p_A.cols());
  for (Eigen::Index i = 0; i < input.p_A.cols(); ++i) {
    const Eigen::Vector3d p_W = (*s.cloud.points)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
    EXPECT_LT((input.p_A.col(i).cast<double>() - input.push.X_WA.inverse() * p_W).norm(), 1e-6) << i;
  }
}

TEST(PreparePushInput, APlannedContactFarFromTheCloudIsAnError) {
  const Sample s;
  PlannedPush planned;
  planned.contact_W = Eigen::Vector3d(5, 5, 5);
  planned.direction_xy = Eigen::Vector2d::UnitY();
  EXPECT_THROW(PreparePushInput(s.cloud, planned, {}), std::invalid_argument);
  planned.contact_W = (*s.cloud.points)[0].getVector3fMap().cast<double>();
  planned.direction_xy = Eigen::Vector2d::Zero();
  EXPECT_THROW(PreparePushInput(s.cloud, planned, {}), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::pipeline
