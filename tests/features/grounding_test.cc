#include "agpush/features/grounding.h"

#include "features/synthetic_clouds.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

TEST(Grounding, OriginsOfTheTwoVariants) {
  const DescriptorInput in = test::GridPushInput();
  EXPECT_EQ(GroundingOrigin_A(in, Grounding::kAction), Eigen::Vector3f::Zero());
  // The grid's centroid (0, 0.74, 0.04) seen from the contact (0, 0.71, 0.01).
  EXPECT_TRUE(GroundingOrigin_A(in, Grounding::kCentroid).isApprox(Eigen::Vector3f(0, 0.03f, 0.03f), 1e-5f));
}

}  // namespace
}  // namespace agpush::features
