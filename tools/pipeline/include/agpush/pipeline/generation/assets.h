#pragma once
/// @file
/// Where the catalogue and meshes of a scenario without a `catalogue:` key
/// are found: the source tree's `assets/` as built, unless the process says
/// otherwise (an installed Python package ships its own copy beside itself and
/// points here at import).

#include <string>

namespace agpush::pipeline {

/// The assets folder in use (objects.yaml, meshes/, household.yaml, ...).
std::string AssetsDir();

/// Uses `dir` from now on; throws std::invalid_argument unless it holds
/// objects.yaml. Not thread-safe: call it before loading scenarios.
void SetAssetsDir(const std::string& dir);

}  // namespace agpush::pipeline
