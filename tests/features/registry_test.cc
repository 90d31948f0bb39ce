#include "agpush/features/registry.h"

#include "agpush/base/field_count.h"

#include "agpush/features/action_features.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <vector>

namespace agpush::features {
namespace {

TEST(Registry, DimensionsOfEveryFamily) {
  const std::vector<std::pair<std::string, int>> expected = {
      {"pfh-centroid", 125}, {"pfh-contact", 125}, {"gfpfh", 16}, {"grsd", 21}, {"vfh-origin", 308},
      {"vfh-contact", 308},  {"agvfh", 308},       {"agsf", 35},  {"non-agsf", 35}, {"omsegi-2", 72},
      {"omsegi-3", 584},     {"agosf-1", 8},       {"agosf-2", 72}, {"agosf-3", 584}, {"agosf-4", 4680},
      {"non-agosf-5", 37448}, {"action", 6},
      {"vfh-contact+action", 314}, {"pfh-centroid+action", 131}, {"gfpfh+action", 22}, {"grsd+action", 27},
      {"non-agsf+action", 41}, {"non-agosf-3+action", 590}};
  for (const auto& [name, dims] : expected) {
    const DescriptorSpec s = ParseDescriptorName(name);
    EXPECT_EQ(s.dims, dims) << name;
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(FeatureNames(s).size(), static_cast<std::size_t>(dims)) << name;
  }
  EXPECT_EQ(ParseDescriptorName("agosf-03").name, "agosf-3");
}

TEST(Registry, PaperExpandsToTableTwoInOrder) {
  const auto specs = ParseDescriptorList("paper");
  ASSERT_EQ(specs.size(), 17u);
  EXPECT_EQ(specs[0].name, "pfh-centroid+action");
  EXPECT_EQ(specs[8].name, "agvfh");
  EXPECT_EQ(specs[16].name, "agosf-3");
  const auto mixed = ParseDescriptorList("agosf-4, agvfh,paper,agosf-4");
  ASSERT_EQ(mixed.size(), 18u);
  EXPECT_EQ(mixed[0].name, "agosf-4");
  EXPECT_EQ(mixed[1].name, "agvfh");
  EXPECT_EQ(mixed[2].name, "pfh-centroid+action");
  EXPECT_EQ(mixed[17].name, "agosf-3");
}

TEST(Registry, UnknownNamesAreErrorsThatNameThem) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"fpfh", "unknown descriptor 'fpfh' (see `agpush describe --list`)"},
      {"agosf", "unknown descriptor 'agosf': agosf needs an octree depth, e.g. agosf-3 (see `agpush describe --list`)"},
      {"agosf-0", "unknown descriptor 'agosf-0': octree depth must be in 1..8 (see `agpush describe --list`)"},
      {"agosf-9", "unknown descriptor 'agosf-9': octree depth must be in 1..8 (see `agpush describe --list`)"},
      {"action+action",
       "unknown descriptor 'action+action': 'action' already is the action features (see `agpush describe --list`)"},
      {"vfh+action", "unknown descriptor 'vfh+action' (see `agpush describe --list`)"},
  };
  for (const auto& [name, message] : bad) {
    EXPECT_THROW_MESSAGE(ParseDescriptorList("agvfh," + name), std::invalid_argument, message);
  }
  EXPECT_THROW(ParseDescriptorList(" , "), std::invalid_argument);
}

TEST(Registry, FeatureNamesLabelImportanceBars) {
  const auto agosf = FeatureNames(ParseDescriptorName("agosf-3"));
  EXPECT_EQ(agosf[8 * (9 + 17) + 3], "agosf-3.l2.c17.centroid_x");
  const auto agvfh = FeatureNames(ParseDescriptorName("agvfh"));
  EXPECT_EQ(agvfh[90 + 12], "agvfh.phi.b12");
  const auto with_action = FeatureNames(ParseDescriptorName("non-agosf-3+action"));
  EXPECT_EQ(with_action[584 + 4], "action.push_y");
  EXPECT_EQ(with_action[0], "non-agosf-3.l0.c0.normal_x");
}

TEST(Registry, EveryPaperDescriptorComputesOnTheMilkCarton) {
  const DescriptorInput in =
      PrepareDescriptorInput(LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")),
                             LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), std::nullopt, {}, {});
  const DescriptorOptions options;
  const Eigen::VectorXf action = ComputeActionFeatures(in);
  for (const auto& spec : ParseDescriptorList("paper,action")) {
    const Eigen::VectorXf v = ComputeDescriptor(in, spec, options);
    ASSERT_EQ(v.size(), spec.dims) << spec.name;
    EXPECT_TRUE(v.allFinite()) << spec.name;
    if (spec.with_action) {
      EXPECT_EQ(Eigen::VectorXf(v.tail(kActionDims)), action) << spec.name;
      const DescriptorSpec bare = ParseDescriptorName(spec.base + (spec.levels ? "-" + std::to_string(spec.levels) : ""));
      EXPECT_EQ(Eigen::VectorXf(v.head(bare.dims)), ComputeDescriptor(in, bare, options)) << spec.name;
    }
  }
}

// Every member is in its struct's field list (base/field_list.h), so none is
// missing from the fingerprint.
TEST(OptionsFingerprint, FieldListsHoldEveryMember) {
  EXPECT_EQ(base::VisitedFieldCount<DescriptorOptions>(), static_cast<int>(base::FieldCount<DescriptorOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<NormalOptions>(), static_cast<int>(base::FieldCount<NormalOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<PushActionOptions>(), static_cast<int>(base::FieldCount<PushActionOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<PfhOptions>(), static_cast<int>(base::FieldCount<PfhOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<VfhOptions>(), static_cast<int>(base::FieldCount<VfhOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<GrsdOptions>(), static_cast<int>(base::FieldCount<GrsdOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<GfpfhOptions>(), static_cast<int>(base::FieldCount<GfpfhOptions>()));
  EXPECT_EQ(base::VisitedFieldCount<AgosfOptions>(), static_cast<int>(base::FieldCount<AgosfOptions>()));
}

// A field that changes descriptor values must change the cache key, and the
// text is the one written by hand before the field lists (cache keys made
// then stay valid).
TEST(OptionsFingerprint, ChangesWithEveryField) {
  const DescriptorOptions defaults;
  const std::string base_text = OptionsFingerprint(defaults);
  EXPECT_EQ(base_text,
            "normals.k=9;push.contact_distance=0.014999999999999999;push.max_explicit_contact_offset=0.02;"
            "push.min_motion_after_contact=0.0050000000000000001;push.min_horizontal=0.5;pfh.max_pair_points=500;"
            "vfh.binning=0;grsd.radius=0.02;gfpfh.octree_leaf=0.02;gfpfh.edge_curvature=0.050000000000000003;"
            "agosf.count_as_fraction=0");
  std::vector<void (*)(DescriptorOptions*)> changes = {
      [](DescriptorOptions* o) { o->normals.k = 10; },
      [](DescriptorOptions* o) { o->push.contact_distance = 0.02; },
      [](DescriptorOptions* o) { o->push.max_explicit_contact_offset = 0.03; },
      [](DescriptorOptions* o) { o->push.min_motion_after_contact = 0.01; },
      [](DescriptorOptions* o) { o->push.min_horizontal = 0.6; },
      [](DescriptorOptions* o) { o->pfh.max_pair_points = 400; },
      [](DescriptorOptions* o) { o->vfh.binning = VfhAngleBinning::kPcl111; },
      [](DescriptorOptions* o) { o->grsd.radius = 0.03; },
      [](DescriptorOptions* o) { o->gfpfh.octree_leaf = 0.03; },
      [](DescriptorOptions* o) { o->gfpfh.edge_curvature = 0.1; },
      [](DescriptorOptions* o) { o->agosf.count_as_fraction = true; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    DescriptorOptions o;
    changes[i](&o);
    EXPECT_NE(OptionsFingerprint(o), base_text) << "change " << i;
  }
}

}  // namespace
}  // namespace agpush::features
