#pragma once
/// @file
/// `agpush inspect DIR`: validates a dataset folder and summarises it as the
/// paper's Table I (object × label), then the invalid samples' reasons.
///
/// Validation: dataset.yaml and samples.csv parse and agree
/// (dataset/consistency.h: row count, scenario hash, cameras.csv); ids are
/// unique and increasing; every row has its trajectory and pose
/// files and they parse; every row with points > 0 has its cloud, which loads
/// with exactly that many points; with depth on, every rendered sample's
/// depth PNG decodes.

#include "agpush/sim/labels.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct InspectReport {
  std::int64_t rows = 0, valid = 0, invalid = 0;
  std::vector<std::string> objects;  ///< in order of first appearance
  std::map<std::string, std::vector<std::int64_t>> matrix;  ///< object → counts, in sim::ClassLabels() order
  std::map<std::string, std::int64_t> invalid_reasons;
  std::vector<std::string> problems;  ///< empty for a valid dataset
  std::vector<std::string> notes;     ///< what could not be checked, an incomplete folder

  bool ok() const { return problems.empty(); }
};

/// Throws std::runtime_error only when DIR is not a dataset at all (no
/// samples.csv); everything else is reported in `problems`.
InspectReport InspectDataset(const std::string& dir);

/// The object × label matrix in Table I's layout (Topple, Trans., Left Rot.,
/// Right Rot., then roll only when some sample rolled, Total; a Total row), then the invalid reasons with counts.
std::string FormatInspectReport(const InspectReport& report);

}  // namespace agpush::pipeline
