#pragma once
/// @file
/// Descriptor matrices stored with a dataset (`generate --features NAME,...`),
/// one folder per descriptor and one pack of rows per pack of samples (the
/// tar layout's packs; 1000 ids in the files layout):
///
///   DIR/features/<descriptor>/<pack>.npy      float32 (rows, dims): the pack's valid samples that
///                                              could be described, in id order
///   DIR/features/<descriptor>/<pack>.ids.npy  int64 (rows,): their sample ids
///   DIR/features/<descriptor>/names.txt       the dims feature names, one per line
///   DIR/features/<descriptor>/failed.csv      id,reason of the valid samples that could not be described
///
/// `numpy.load` reads the matrices. dataset.yaml records the descriptors and
/// the options fingerprint they were computed with (meta.h). A pack's files
/// are written when its last sample is committed (failed.csv, the matrix,
/// then the ids: a pack is complete when its ids file exists), so after a
/// crash a resume describes the committed samples of incomplete packs again.

#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/samples_writer.h"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// What one descriptor stores, and where.
struct FeatureStore {
  std::string name;                        ///< the canonical descriptor name
  std::vector<std::string> feature_names;  ///< its dims columns
  int dims() const { return static_cast<int>(feature_names.size()); }
};

/// failed.csv's text: "id,reason", then one line per sample in id order
/// (reasons quoted, newlines made spaces).
std::string FormatFailedCsv(const std::map<std::int64_t, std::string>& failed);
/// Parses it; throws std::invalid_argument naming `source` and the line.
std::map<std::int64_t, std::string> ParseFailedCsv(const std::string& text, const std::string& source);

std::filesystem::path FeatureDir(const DatasetLayout& layout, const std::string& descriptor);
std::filesystem::path FeatureMatrixFile(const DatasetLayout& layout, const std::string& descriptor, std::int64_t pack);
std::filesystem::path FeatureIdsFile(const DatasetLayout& layout, const std::string& descriptor, std::int64_t pack);

/// Collects the results of the committed samples in id order and writes each
/// pack's files after its last sample (a resource: the rows of the packs in
/// progress, at most one pack's per descriptor).
class FeatureAppender {
 public:
  /// Creates the folders and names.txt; reads failed.csv back for the packs
  /// already complete. Throws std::runtime_error naming a file.
  FeatureAppender(const DatasetLayout& layout, const IndexSequence& sequence, std::vector<FeatureStore> stores);

  /// The first sequence position whose pack is not complete: a resume
  /// describes the committed samples from there on again.
  std::int64_t FirstIncompletePosition() const { return first_incomplete_; }

  /// The results (one per store) of the sample at `position`, positions in
  /// order from FirstIncompletePosition() (earlier ones are already stored
  /// and ignored); empty for a sample that is not described (an invalid one). Throws std::runtime_error naming the file
  /// that cannot be written.
  void Append(std::int64_t position, const std::vector<DescriptorResult>& results);

 private:
  void WritePack(std::int64_t pack);

  DatasetLayout layout_;
  IndexSequence sequence_;
  std::vector<FeatureStore> stores_;
  std::int64_t first_incomplete_ = 0;
  struct Pending {
    std::vector<std::int64_t> ids;
    std::vector<float> values;
    std::map<std::int64_t, std::string> failed;  ///< every failure so far, complete packs included
  };
  std::vector<Pending> pending_;  ///< per store
};

/// One descriptor's stored values for `valid_ids` (every valid sample of the
/// dataset, in id order): X has a row per id (zero for a failed one) and
/// `failed` the reasons, as the feature table's cache holds them.
struct StoredFeatures {
  Eigen::MatrixXf X;
  std::map<std::int64_t, std::string> failed;
};

/// Reads and checks every pack of the descriptor: each ids file matches its
/// matrix's rows, the ids lie in their pack and increase, the matrix has
/// `dims` columns, and every valid id is either a row or failed (and nothing
/// else is). Throws std::runtime_error naming the file and the mismatch.
StoredFeatures ReadStoredFeatures(const DatasetLayout& layout, std::int64_t count, const FeatureStore& store,
                                  const std::vector<std::int64_t>& valid_ids);

/// Writes the merged dataset's feature folders from its shards' (files-layout
/// shards hold every N-th id, so each of their packs is partial): every pack
/// of rows in id order, failed.csv joined. Throws std::runtime_error naming a
/// file.
void MergeStoredFeatures(const DatasetLayout& out, std::int64_t count, const std::vector<DatasetLayout>& shards,
                         const std::vector<FeatureStore>& stores);

/// The stores of dataset.yaml's recorded descriptors, read from their
/// names.txt. Throws std::runtime_error naming the file.
std::vector<FeatureStore> ReadFeatureStores(const DatasetLayout& layout, const std::vector<std::string>& descriptors);

}  // namespace agpush::pipeline
