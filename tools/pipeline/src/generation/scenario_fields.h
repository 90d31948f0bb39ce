#pragma once
// The YAML form of the value types in scenario field lists that yaml/fields.h
// does not know: ranges (pipeline) and the noise model (sim). They live in
// their types' namespaces so that yaml::FieldReader and FieldWriter find them
// by argument-dependent lookup.

#include "agpush/pipeline/generation/scenario.h"
#include "agpush/yaml/fields.h"

#include <string>

namespace agpush::pipeline {

/// A number (a fixed value) or [lo, hi] with lo <= hi.
void ReadValue(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               Range* v);
/// A flow sequence [lo, hi].
YAML::Node WriteValue(const Range& v);

}  // namespace agpush::pipeline

namespace agpush::sim {

/// One of NoiseModelNames(); NoiseModelFromString's error at the key's line.
void ReadValue(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               NoiseModel* v);
YAML::Node WriteValue(NoiseModel v);

}  // namespace agpush::sim
