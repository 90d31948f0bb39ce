#pragma once
/// @file
/// The model files `agpush train` writes and `predict`, `plan` and
/// `plan-eval` read: what the forest was trained on, then the forest itself.
///
/// Layout (README, "Model files"): a text header of `key: value` lines,
///   agpush-model: 3                  (this header's format version; 1 had no objects line,
///                                       1 and 2 no header_checksum)
///   agpush_version: 0.1.0
///   descriptor: agosf-3
///   descriptor_fingerprint: v1-1b2c…  (kDescriptorVersion and the FNV-1a of
///                                       the descriptor options' fingerprint)
///   target: label | forward_m | …
///   classes: topple,translate,…       (empty for a regression target)
///   scenario_hash: …                  (the training dataset's identity:
///   seed: 1                             ScenarioHash, seed and the number of
///   samples: 3000                       training samples; never file times)
///   objects: book,cookie_pack,…       (the catalogue objects trained on, sorted)
///   features: <n>                     (then n lines, one feature name each)
///   forest_bytes: <m>
///   header_checksum: <16 hex digits>  (FNV-1a of every byte before this line)
/// an empty line, then the m bytes of TrainedForest::ToBytes (the forest's
/// own versioned, checksummed format). Written atomically. A flipped byte of
/// a class name or a swapped class order would otherwise make predict print
/// the wrong label with exit 0; versions 1 and 2 still load, with a warning
/// on stderr that their header is unprotected.

#include "agpush/features/registry.h"
#include "agpush/learning/forest.h"

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::pipeline {

constexpr int kModelFileVersion = 3;

struct ModelHeader {
  std::string agpush_version;
  std::string descriptor;              ///< canonical descriptor name
  std::string descriptor_fingerprint;  ///< DescriptorFingerprint of the options trained with
  std::string target = "label";        ///< "label" (classification) or a regression target
  std::vector<std::string> classes;    ///< class names, forest class index order; empty for regression
  std::vector<std::string> features;   ///< one name per column
  std::string scenario_hash;           ///< of the training dataset ("" for imported data)
  std::uint64_t seed = 0;              ///< the training dataset's generation seed
  std::int64_t samples = 0;            ///< training rows
  std::vector<std::string> objects;    ///< sorted object names of the training rows; empty from a version-1 file
  bool classification() const { return target == "label"; }
};

struct Model {
  ModelHeader header;
  learning::TrainedForest forest;
};

/// "v<kDescriptorVersion>-<16 hex digits of FNV-1a of OptionsFingerprint>":
/// equal exactly when this build computes the same descriptor values.
std::string DescriptorFingerprint(const features::DescriptorOptions& options);

/// Writes `model` to `path` through a temporary file and a rename. Throws
/// std::runtime_error naming the path.
void SaveModel(const std::string& path, const Model& model);

/// Reads a model SaveModel wrote. Throws std::runtime_error naming the file
/// and the problem: unreadable, not a model file, a newer header version, a
/// missing or malformed key, a header whose checksum does not match its
/// bytes, a feature count that differs from the forest's, or the forest's own
/// errors (truncated, corrupt, ...).
Model LoadModel(const std::string& path);

/// Throws std::invalid_argument when the model's descriptor fingerprint is
/// not this build's for `options`, naming both.
void CheckModelMatchesBuild(const ModelHeader& header, const std::string& path,
                            const features::DescriptorOptions& options);

}  // namespace agpush::pipeline
