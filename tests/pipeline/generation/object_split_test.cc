#include "agpush/pipeline/generation/object_split.h"

#include "agpush/pipeline/generation/scenario.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace agpush::pipeline {
namespace {

using testing::HasSubstr;

std::vector<std::string> MixtureObjects(const std::string& scenario) {
  const Scenario s = LoadScenario(test::SourcePath(scenario));
  std::vector<std::string> names;
  for (const auto& o : s.mixture->objects) names.push_back(o.object);
  return names;
}

TEST(ObjectSplit, TheCommittedHouseholdSplitKeepsShapesOnOneSideAndEveryKindOfTwoShapesOnBoth) {
  const ObjectSplit split = LoadObjectSplit(test::SourcePath("scenarios/household-split.yaml"));
  EXPECT_EQ(split.catalogue, test::SourcePath("assets/household.yaml"));
  const auto train = split.Names(SplitSide::kTrain), test_names = split.Names(SplitSide::kTest);
  EXPECT_EQ(train.size(), 55u);
  EXPECT_EQ(test_names.size(), 16u);
  // Exactly the objects of scenarios/household.yaml (every usable one).
  const auto all = MixtureObjects("scenarios/household.yaml");
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), 71u);
  std::set<std::string> both(train.begin(), train.end());
  both.insert(test_names.begin(), test_names.end());
  EXPECT_EQ(both, std::set<std::string>(all.begin(), all.end()));
  // The two scenarios list each side in the split's order, with other seeds.
  EXPECT_EQ(MixtureObjects("scenarios/household-train.yaml"), train);
  EXPECT_EQ(MixtureObjects("scenarios/household-test.yaml"), test_names);
  EXPECT_EQ(LoadScenario(test::SourcePath("scenarios/household-train.yaml")).seed, 2026u);
  EXPECT_EQ(LoadScenario(test::SourcePath("scenarios/household-test.yaml")).seed, 2027u);

  std::map<std::string, std::set<std::string>> groups_of_kind;
  std::map<std::string, std::set<SplitSide>> sides_of_kind;
  std::map<std::string, std::string> group_of;
  for (const auto& o : split.objects) {
    groups_of_kind[o.kind].insert(o.group);
    sides_of_kind[o.kind].insert(o.side);
    group_of[o.name] = o.group;
  }
  EXPECT_EQ(groups_of_kind.size(), 10u);
  for (const auto& [kind, groups] : groups_of_kind) {
    EXPECT_EQ(sides_of_kind[kind].size(), groups.size() >= 2 ? 2u : 1u) << kind;
  }
  // The three cups are one scan in three colours: one group, training only.
  EXPECT_EQ(group_of["orange_cup"], "green_cup");
  EXPECT_EQ(group_of["yellow_cup"], "green_cup");
  EXPECT_EQ(sides_of_kind["cup"], std::set<SplitSide>{SplitSide::kTrain});
  EXPECT_EQ(group_of["book_6"], "book_5");
  EXPECT_EQ(group_of["red_marker"], "black_marker");
  EXPECT_NE(group_of["large_marker"], "black_marker");
  // Nesting order: the first ten training objects are of ten kinds.
  std::set<std::string> first_kinds;
  for (std::size_t i = 0; i < 10; ++i) {
    for (const auto& o : split.objects) {
      if (o.name == train[i]) first_kinds.insert(o.kind);
    }
  }
  EXPECT_EQ(first_kinds.size(), 10u);
}

std::string SplitError(const std::string& objects) {
  const std::string text = "catalogue: " + test::SourcePath("assets/household.yaml") + "\nobjects:\n" + objects;
  try {
    ParseObjectSplit(text, "s.yaml", "/");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ObjectSplit, BadSplitsAreErrorsNamingTheFileLineAndObject) {
  const std::string train = "  - {object: book_1, kind: book, side: train, group: book_1}\n";
  const std::string test_side = "  - {object: knife, kind: cutlery, side: test, group: knife}\n";
  EXPECT_EQ(SplitError(train + test_side), "");
  EXPECT_EQ(SplitError(train + "  - {object: book_2, kind: book, side: test, group: book_1}\n"),
            "s.yaml:4: object 'book_2': group 'book_1' is on both sides (object 'book_1' is train)");
  EXPECT_EQ(SplitError(train + "  - {object: teapot, kind: cup, side: test, group: teapot}\n"),
            "s.yaml:4: object 'teapot' is not in the catalogue " + test::SourcePath("assets/household.yaml"));
  EXPECT_EQ(SplitError(train + "  - {object: knife, kind: tool, side: test, group: knife}\n"),
            "s.yaml:4: object 'knife': kind 'tool' differs from the catalogue's 'cutlery'");
  EXPECT_EQ(SplitError(train + "  - {object: knife, kind: cutlery, side: validation, group: knife}\n"),
            "s.yaml:4: object 'knife': side must be train or test, got 'validation'");
  EXPECT_EQ(SplitError(train + test_side + train), "s.yaml:5: object 'book_1' is listed twice");
  EXPECT_EQ(SplitError(train), "s.yaml: no test object");
  EXPECT_THAT(SplitError(train + "  - {object: knife, kind: cutlery, side: test, group: knife, weight: 2}\n"),
              testing::StrEq("s.yaml:4: unknown key 'weight' in objects (allowed: object, kind, side, group)"));
  EXPECT_THROW_MESSAGE(LoadObjectSplit("/nonexistent/split.yaml"), std::runtime_error, HasSubstr("/nonexistent/split.yaml"));
}

}  // namespace
}  // namespace agpush::pipeline
