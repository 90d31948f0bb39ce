#include "agpush/learning/importance.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace agpush::learning {
namespace {

TEST(TopImportances, RanksLargestFirstAndKeepsFeatureOrderOnTies) {
  Eigen::VectorXf importance(5);
  importance << 0.1f, 0.4f, 0.1f, 0.0f, 0.4f;
  const std::vector<std::string> names = {"a", "b", "c", "d", "e"};
  const auto top = TopImportances(importance, names, 3);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_EQ(top[0], std::make_pair(std::string("b"), 0.4f));
  EXPECT_EQ(top[1], std::make_pair(std::string("e"), 0.4f));
  EXPECT_EQ(top[2], std::make_pair(std::string("a"), 0.1f));
  EXPECT_EQ(TopImportances(importance, names).size(), 5u);  // k = 20 > 5 features
  EXPECT_TRUE(TopImportances(importance, names, 0).empty());
}

TEST(TopImportances, RejectsMismatchedNamesNegativeKAndNaN) {
  Eigen::VectorXf importance(2);
  importance << 0.5f, 0.5f;
  EXPECT_THROW(TopImportances(importance, {"a"}, 1), std::invalid_argument);
  EXPECT_THROW(TopImportances(importance, {"a", "b"}, -1), std::invalid_argument);
  importance[1] = std::numeric_limits<float>::quiet_NaN();
  try {
    TopImportances(importance, {"a", "b"}, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "importance: the value of 'b' is not finite");
  }
}

}  // namespace
}  // namespace agpush::learning
