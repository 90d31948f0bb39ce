#pragma once
// The sweep's axes, one row each: its name, how a YAML value becomes typed
// values (a descriptor range gives several), and how a value changes a
// cell's settings. ParseSweep reads the table, ScenarioFor and ComputeCell
// apply it; adding an axis is adding a row (kSweepAxes in sweep_axes.cc).

#include "agpush/learning/forest.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/pipeline/sweep.h"
#include "agpush/yaml/yaml_reader.h"

#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// What a cell's axis values set: its dataset's scenario and its learning.
struct CellSettings {
  Scenario scenario;
  std::string descriptor = "agosf-3";
  std::optional<int> samples_per_class;  ///< none: all
  std::vector<std::string> objects;      ///< empty: all
  learning::ForestOptions forest;
};

struct SweepAxisKind {
  const char* name;
  /// A value on the x axis of the F1 plots (numbers and counts).
  bool numeric;
  /// The values of one YAML list entry, each with its canonical text;
  /// errors name the source line and `what` (e.g. "trees[2]").
  std::vector<SweepValue> (*parse)(const yaml::YamlReader& r, const YAML::Node& n, const std::string& what);
  void (*apply)(const SweepValue& value, CellSettings* cell);
};

/// Every axis, in the order of the sweep file's documentation.
const std::vector<SweepAxisKind>& SweepAxisKinds();

/// The row of `name`, or nullptr.
const SweepAxisKind* FindSweepAxis(const std::string& name);

}  // namespace agpush::pipeline
