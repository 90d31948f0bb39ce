#pragma once
/// @file
/// Loaded meshes per object and built models per (object, scale, mass),
/// shared read-only by the workers of `generate` and `plan-eval`.

#include "agpush/sim/catalogue.h"
#include "agpush/sim/object_model.h"

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace agpush::pipeline {

/// Thread-safe. Models are handed out as shared_ptr because a worker may
/// still simulate one the cache has dropped: randomised scale or mass makes
/// nearly every key new, so the cache forgets every model past kMaxModels.
class ModelCache {
 public:
  explicit ModelCache(const sim::Catalogue& catalogue) : catalogue_(catalogue) {}

  /// Throws what sim::LoadObjectMeshes and sim::BuildObjectModel throw.
  std::shared_ptr<const sim::ObjectModel> Get(const std::string& object, double scale, double mass);

 private:
  static constexpr std::size_t kMaxModels = 64;

  std::shared_ptr<const sim::ObjectMeshes> Meshes(const sim::ObjectSpec& spec);

  const sim::Catalogue& catalogue_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const sim::ObjectMeshes>> meshes_;
  std::map<std::string, std::shared_ptr<const sim::ObjectModel>> models_;
};

}  // namespace agpush::pipeline
