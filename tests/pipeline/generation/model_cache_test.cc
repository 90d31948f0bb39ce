#include "agpush/pipeline/generation/model_cache.h"

#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <thread>

namespace agpush::pipeline {
namespace {

const sim::Catalogue& Paper() {
  static const sim::Catalogue catalogue = sim::LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  return catalogue;
}

// A model from the cache is the one BuildObjectModel makes from the meshes,
// and asking again gives the same object, not a copy.
TEST(ModelCache, GivesTheBuiltModelOncePerKey) {
  ModelCache cache(Paper());
  const sim::ObjectSpec& spec = Paper().Find("book");
  const sim::ObjectModel direct = sim::BuildObjectModel(spec, sim::LoadObjectMeshes(spec), 1.1, 0.5);
  const auto model = cache.Get("book", 1.1, 0.5);
  EXPECT_EQ(model->name, "book");
  EXPECT_EQ(model->scale, 1.1);
  EXPECT_EQ(model->mass, 0.5);
  EXPECT_EQ(model->mass_properties.volume, direct.mass_properties.volume);
  EXPECT_EQ(model->visual.vertices, direct.visual.vertices);
  EXPECT_EQ(cache.Get("book", 1.1, 0.5), model);
  const auto other = cache.Get("book", 1.2, 0.5);
  EXPECT_NE(other, model);
  EXPECT_NEAR(other->mass_properties.volume / model->mass_properties.volume, std::pow(1.2 / 1.1, 3), 1e-9);
}

// Workers asking at once for one key all get the single model the first of
// them built; those asking for other objects load them meanwhile.
TEST(ModelCache, ConcurrentWorkersShareOneBuild) {
  ModelCache cache(Paper());
  const char* objects[] = {"coffee_cup", "coffee_cup", "yoghurt_bottle", "coffee_cup"};
  std::shared_ptr<const sim::ObjectModel> got[4];
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w) workers.emplace_back([&, w] { got[w] = cache.Get(objects[w], 1.0, 0.2); });
  for (auto& t : workers) t.join();
  EXPECT_EQ(got[0], got[1]);
  EXPECT_EQ(got[0], got[3]);
  EXPECT_EQ(got[2]->name, "yoghurt_bottle");
  EXPECT_EQ(got[0]->name, "coffee_cup");
}

// A failed build fails every caller with the same message, now and later.
TEST(ModelCache, AFailedBuildFailsEveryCaller) {
  ModelCache cache(Paper());
  for (int attempt = 0; attempt < 2; ++attempt) {
    EXPECT_THROW_MESSAGE(cache.Get("teapot", 1.0, 0.1), std::invalid_argument,
                         testing::HasSubstr("unknown object 'teapot'"));
  }
  EXPECT_EQ(cache.Get("book", 1.0, 0.1)->name, "book");
}

}  // namespace
}  // namespace agpush::pipeline
