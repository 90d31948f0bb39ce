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

}  // namespace agpush::pipeline
