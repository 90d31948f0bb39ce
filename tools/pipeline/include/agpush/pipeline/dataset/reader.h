#pragma once
/// @file
/// Reads an agpush dataset folder (simulated, or real data brought into the
/// same layout by `agpush import-real`) for evaluation: samples.csv plus the
/// clouds and trajectories of its valid rows.

#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/sample_source.h"
#include "agpush/pipeline/dataset/samples_csv.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct Dataset {
  pipeline::DatasetLayout layout;
  /// Its per-sample files, in whichever layout dataset.yaml records.
  std::shared_ptr<const SampleSource> source;
  std::optional<DatasetMeta> meta;  ///< dataset.yaml, when there is one
  std::vector<pipeline::SampleRow> rows;  ///< every row of samples.csv, in id order
  std::vector<std::size_t> valid;    ///< positions in `rows` of the valid samples
  /// The labels its valid rows hold, in sim::ClassLabels() order: the
  /// classes of everything learned from it (the paper's four when all occur).
  std::vector<sim::Label> classes;

  std::vector<std::string> ClassNames() const;  ///< the names of `classes`
  /// The index of `label` in `classes`, or -1 (kUnknown, or not among them).
  int ClassIndex(sim::Label label) const;
};

/// The names of `classes`, in their order.
std::vector<std::string> ClassNamesOf(const std::vector<sim::Label>& classes);
/// The classes of both, in sim::ClassLabels() order (train and test sets
/// index one list).
std::vector<sim::Label> UnionOfClasses(const std::vector<sim::Label>& a, const std::vector<sim::Label>& b);

/// Reads DIR/samples.csv and checks that every valid row has its cloud and
/// trajectory (files, or pack members). Throws std::runtime_error naming the directory or file when
/// something is missing.
Dataset ReadDataset(const std::string& dir);

/// The largest width or height of a depth image agpush reads back.
inline constexpr int kMaxImageSize = 100000;

/// cameras.csv's header: imported datasets give each sample's pinhole there.
inline constexpr const char* kCamerasCsvHeader = "id,width,height,fx,fy,cx,cy";

/// Parses cameras.csv text; `source` names it in errors, which are
/// std::invalid_argument naming the line and field.
std::map<std::int64_t, DatasetMeta::Pinhole> ParseCamerasCsv(const std::string& text, const std::string& source);

/// The pinhole of each sample's depth image: DIR/cameras.csv for imported
/// data (recordings may come from several cameras), else dataset.yaml's one
/// camera for every row; empty when neither is recorded.
std::map<std::int64_t, DatasetMeta::Pinhole> ReadSampleCameras(const Dataset& dataset, const DatasetMeta& meta);

}  // namespace agpush::pipeline
