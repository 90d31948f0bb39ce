#pragma once
/// @file
/// The repository's object catalogue and its models at catalogue scale and
/// mass, loaded once per process: shared by the physics tests and benchmark.

#include "agpush/sim/object_model.h"

#include <map>
#include <string>

namespace agpush::test {

/// The catalogue at `path` (the first call's path wins).
inline const sim::Catalogue& RepoCatalogue(const std::string& path) {
  static const sim::Catalogue c = sim::LoadCatalogue(path);
  return c;
}

/// The model of a catalogue object, built on first use.
inline const sim::ObjectModel& RepoModel(const std::string& catalogue_path, const std::string& name) {
  static std::map<std::string, sim::ObjectModel> models;
  auto it = models.find(name);
  if (it == models.end()) it = models.emplace(name, sim::BuildObjectModel(RepoCatalogue(catalogue_path).Find(name))).first;
  return it->second;
}

}  // namespace agpush::test
