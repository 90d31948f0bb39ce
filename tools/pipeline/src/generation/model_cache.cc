#include "agpush/pipeline/generation/model_cache.h"

#include "agpush/base/numbers.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

namespace agpush::pipeline {

template <typename T>
std::shared_ptr<const T> ModelCache::Once(Slots<T>& slots, const std::string& key, std::size_t max_slots,
                                          const std::function<T()>& build) {
  std::promise<std::shared_ptr<const T>> promise;
  std::shared_future<std::shared_ptr<const T>> slot;
  bool first = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = slots.find(key);
    if (it != slots.end()) {
      slot = it->second;
    } else {
      if (slots.size() >= max_slots) slots.clear();
      slot = promise.get_future().share();
      slots.emplace(key, slot);
      first = true;
    }
  }
  if (first) {
    try {
      promise.set_value(std::make_shared<const T>(build()));
    } catch (...) {
      // Every worker waiting on this key gets the same error, and so does a
      // later one: the inputs are fixed, so a retry would fail alike.
      promise.set_exception(std::current_exception());
    }
  }
  return slot.get();
}

std::shared_ptr<const sim::ObjectModel> ModelCache::Get(const std::string& object, double scale, double mass,
                                                        const std::optional<Eigen::Vector3d>& dims) {
  const sim::ObjectSpec& spec = catalogue_.Find(object);
  if (spec.procedural.has_value() != dims.has_value()) {
    throw std::invalid_argument("object '" + object + "': " +
                                (dims ? "dimensions given for an object with meshes" : "a procedural object needs its dimensions"));
  }
  // %.17g: every drawn size is its own model (FormatG9 would merge sizes a
  // nanometre apart into one, whichever came first).
  std::string key = object + "|" + base::FormatG9(scale) + "|" + base::FormatG9(mass);
  if (dims) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "|%.17g,%.17g,%.17g", dims->x(), dims->y(), dims->z());
    key += buf;
  }
  return Once<sim::ObjectModel>(models_, key, kMaxModels, [&] {
    if (dims) {
      sim::ObjectMeshes made;
      made.visual = spec.procedural->Mesh(*dims);
      made.collision_parts = {made.visual};
      return sim::BuildObjectModel(spec, made, scale, mass);
    }
    const std::shared_ptr<const sim::ObjectMeshes> meshes = Meshes(spec);
    return sim::BuildObjectModel(spec, *meshes, scale, mass);
  });
}

std::shared_ptr<const sim::ObjectMeshes> ModelCache::Meshes(const sim::ObjectSpec& spec) {
  return Once<sim::ObjectMeshes>(meshes_, spec.name, std::numeric_limits<std::size_t>::max(),
                                 [&] { return sim::LoadObjectMeshes(spec); });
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
