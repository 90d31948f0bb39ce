#include "agpush/pipeline/catalogue/catalogue_check.h"

#include "agpush/pipeline/catalogue/urdf_object.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

// A handful of the committed household objects, one of each shape family;
// tests/bench/catalogue_check runs all 73 (README, "Household objects").
TEST(CatalogueCheck, CommittedHouseholdObjectsWork) {
  const sim::Catalogue catalogue = sim::LoadCatalogue(test::SourcePath("assets/household.yaml"));
  for (const std::string object : {"sugar_box", "green_cup", "plastic_banana", "book_1", "round_plate_1"}) {
    const std::string full = ReadUrdfObject(test::SharedDataPath("household/" + object + "/model.urdf")).visual.path;
    const auto checks = CheckCatalogueObject(catalogue, object, full);
    ASSERT_FALSE(checks.empty()) << object;
    for (const auto& c : checks) {
      EXPECT_TRUE(c.problems.empty()) << object << " " << c.pose << ": " << c.problems.front();
      EXPECT_LT(c.tilt_deg, 2) << object << " " << c.pose;
      EXPECT_GE(c.points, 500) << object << " " << c.pose;
      EXPECT_GE(c.valid_pushes, 1) << object << " " << c.pose;
      EXPECT_LE(c.simplified_distance, 0.002) << object << " " << c.pose;
    }
  }
}

}  // namespace
}  // namespace agpush::pipeline
