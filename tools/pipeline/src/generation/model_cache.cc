#include "agpush/pipeline/generation/model_cache.h"

#include "agpush/base/numbers.h"

namespace agpush::pipeline {

std::shared_ptr<const sim::ObjectModel> ModelCache::Get(const std::string& object, double scale, double mass) {
  const std::string key = object + "|" + base::FormatG9(scale) + "|" + base::FormatG9(mass);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = models_.find(key);
    if (it != models_.end()) return it->second;
  }
  const sim::ObjectSpec& spec = catalogue_.Find(object);
  std::shared_ptr<const sim::ObjectMeshes> meshes = Meshes(spec);
  auto model = std::make_shared<const sim::ObjectModel>(sim::BuildObjectModel(spec, *meshes, scale, mass));
  std::lock_guard<std::mutex> lock(mutex_);
  if (models_.size() >= kMaxModels) models_.clear();
  models_.emplace(key, model);
  return model;
}

std::shared_ptr<const sim::ObjectMeshes> ModelCache::Meshes(const sim::ObjectSpec& spec) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = meshes_[spec.name];
  if (!slot) slot = std::make_shared<const sim::ObjectMeshes>(sim::LoadObjectMeshes(spec));
  return slot;
}

PlacedDistractors ModelCache::Distractors(const sim::ObjectModel& object, const sim::PushSetup& push,
                                          const std::vector<sim::DistractorDraw>& draws) {
  PlacedDistractors out;
  std::vector<const sim::ObjectModel*> pointers;
  for (const sim::DistractorDraw& d : draws) {
    out.models.push_back(Get(d.object, 1.0, catalogue_.Find(d.object).mass));
    pointers.push_back(out.models.back().get());
  }
  out.placed = sim::PlaceDistractors(object, push, draws, pointers);
  return out;
}

std::vector<sim::RenderItem> SceneItems(const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                                        const PlacedDistractors& distractors,
                                        const std::vector<Eigen::Isometry3d>& distractor_poses) {
  std::vector<sim::RenderItem> items = {{&object.visual, X_WO}};
  for (std::size_t i = 0; i < distractor_poses.size() && i < distractors.models.size(); ++i)
    items.push_back({&distractors.models[i]->visual, distractor_poses[i]});
  return items;
}

}  // namespace agpush::pipeline
