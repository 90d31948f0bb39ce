#pragma once
/// @file
/// Loaded meshes per object and built models per (object, scale, mass),
/// shared read-only by the workers of `generate` and `plan-eval`.

#include "agpush/sim/catalogue.h"
#include "agpush/sim/clutter.h"
#include "agpush/sim/depth_renderer.h"
#include "agpush/sim/object_model.h"

#include <cstddef>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// A sample's distractors placed around its object, and their models kept
/// alive for as long as the placement is used.
struct PlacedDistractors {
  std::vector<std::shared_ptr<const sim::ObjectModel>> models;
  std::vector<sim::Distractor> placed;  ///< point into `models`
};

/// Thread-safe. Models are handed out as shared_ptr because a worker may
/// still simulate one the cache has dropped: randomised scale or mass makes
/// nearly every key new, so the cache forgets every model past kMaxModels.
/// Each mesh and model is built once, by the first worker to ask, outside
/// the lock: the others wait for that one only, so workers starting on
/// different objects load them in parallel.
class ModelCache {
 public:
  explicit ModelCache(const sim::Catalogue& catalogue) : catalogue_(catalogue) {}

  /// Throws what sim::LoadObjectMeshes and sim::BuildObjectModel throw. A
  /// procedural object needs its drawn `dims` (SampleSetup::dims), which are
  /// part of the key; its mesh is made, not loaded.
  std::shared_ptr<const sim::ObjectModel> Get(const std::string& object, double scale, double mass,
                                              const std::optional<Eigen::Vector3d>& dims = std::nullopt);

  /// The draws placed around `object` (sim::PlaceDistractors), each model at
  /// catalogue scale and mass.
  PlacedDistractors Distractors(const sim::ObjectModel& object, const sim::PushSetup& push,
                                const std::vector<sim::DistractorDraw>& draws);

 private:
  static constexpr std::size_t kMaxModels = 64;

  std::shared_ptr<const sim::ObjectMeshes> Meshes(const sim::ObjectSpec& spec);

  template <typename T>
  using Slots = std::map<std::string, std::shared_future<std::shared_ptr<const T>>>;

  /// slots[key], built by `build` if this call is the first to ask for it.
  template <typename T>
  std::shared_ptr<const T> Once(Slots<T>& slots, const std::string& key, std::size_t max_slots,
                                const std::function<T()>& build);

  const sim::Catalogue& catalogue_;
  std::mutex mutex_;
  Slots<sim::ObjectMeshes> meshes_;
  Slots<sim::ObjectModel> models_;
};

/// What the camera sees: the object at X_WO and each distractor at its pose
/// (poses may be fewer than the distractors when the scene never settled).
std::vector<sim::RenderItem> SceneItems(const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                                        const PlacedDistractors& distractors,
                                        const std::vector<Eigen::Isometry3d>& distractor_poses);

}  // namespace agpush::pipeline
