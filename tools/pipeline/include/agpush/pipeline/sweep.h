#pragma once
/// @file
/// `agpush sweep SWEEP.yaml --out OUT`: a grid of evaluations. Every
/// combination of the grid's values is a cell: a dataset (the base scenario
/// with the cell's overrides, generated once into OUT/datasets/ and reused),
/// a descriptor, and the paper's CV protocol.
///
/// ```yaml
/// name: octree-depth
/// scenario: ../paper.yaml            # the base scenario, relative to this file
/// count: 2000                        # optional: generate only the scenario's first N samples
/// evaluate: {trials: 10, folds: 10, trees: 500, seed: 1, importance: none, jobs: 0,
///            forest: agpush, importance_kind: permutation}   # forest: agpush | opencv-rtrees
/// grid:                              # axes; each value list may hold one value
///   descriptors: [agosf-1..5, non-agosf-1..5+action, omsegi-1..5]   # a..b expands
///   seed: [1, 2, 3]                  # generation seed
///   noise.model: [none, gaussian, kinect-v1]
///   noise.scale: [0.5, 1, 2]
///   samples_per_class: [10, 25, 50, all]      # learning curves
///   objects: [all, [book, cookie_pack]]       # object subsets
///   randomisation.friction: [[1, 1], [0.8, 1.2]]   # also .mass, .scale
///   labels.rotate_yaw_deg: [10, 15, 20]      # any label threshold
///   trees: [50, 100, 500]
/// ```
///
/// OUT/sweep.csv has one row per cell: the axes' values, the forest backend
/// and importance kind (part of the cell's identity: a rerun with another
/// forest recomputes every cell), dims, then f1 (pooled,
/// exactly as `agpush evaluate` computes it), f1_trial_mean, f1_ci95_low and
/// f1_ci95_high (Student's t over the trials' F1s), accuracy and seconds. A
/// rerun skips the cells already in it. Line plots (PNG): F1 against octree
/// depth per descriptor family, learning curves (F1 against samples per
/// class), and F1 against every other numeric axis.

#include "agpush/features/registry.h"
#include "agpush/pipeline/evaluation/evaluation.h"
#include "agpush/pipeline/generation/scenario.h"

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace agpush::pipeline {

/// One value of an axis: typed, and its canonical text (sweep.csv's column,
/// and the key by which a rerun finds the cells already computed).
struct SweepValue {
  std::string text;
  /// "all" (objects, samples_per_class), a name (descriptor), a number, a
  /// count or seed, a range, the noise model, or an object list.
  std::variant<std::monostate, std::string, double, std::int64_t, std::uint64_t, Range, sim::NoiseModel,
               std::vector<std::string>>
      value;
};

struct SweepAxis {
  std::string name;                ///< e.g. "descriptors", "noise.scale"
  std::vector<SweepValue> values;
  std::vector<std::string> texts() const;  ///< the values' canonical texts
};

struct Sweep {
  std::string source, name;
  Scenario scenario;
  std::optional<std::int64_t> count;  ///< generate only the first `count` samples
  EvaluateOptions evaluate;  ///< the defaults of every cell (no descriptors)
  std::vector<SweepAxis> axes;  ///< "descriptors" first

  std::size_t cells() const;
};

/// Loads and validates a sweep file: unknown keys or axes, empty value lists,
/// malformed values are errors naming the file, line and key.
Sweep LoadSweep(const std::string& path);
Sweep ParseSweep(const std::string& text, const std::string& source, const std::string& base_dir);

/// Expands "agosf-1..5" into agosf-1, ..., agosf-5 (also with +action); other
/// names are kept. Throws std::invalid_argument for a bad range. The
/// registry's, by its name grammar.
using features::ExpandDescriptorRange;

/// A descriptors axis value as canonical names: the range expanded, each
/// name through features::ParseDescriptorName (whose errors it throws).
std::vector<std::string> DescriptorAxisNames(const std::string& value);

struct SweepProgress {
  std::size_t done = 0, total = 0, skipped = 0;
  std::string cell;  ///< what runs now
};

struct SweepSummary {
  std::size_t cells = 0, computed = 0, reused = 0;
};

/// Runs every cell not yet in OUT/sweep.csv (or in OUT/cells/, where cells
/// computed one by one land) and writes sweep.csv and the plots. With
/// `only_cell`, computes just that cell (0-based, in sweep.csv's order) into
/// OUT/cells/<cell>.csv: one Slurm array task per cell.
SweepSummary RunSweep(const Sweep& sweep, const std::string& out_dir,
                      const std::function<void(const SweepProgress&)>& progress = {},
                      std::optional<std::size_t> only_cell = std::nullopt);

/// The two-sided 95 % interval of the mean of `values` (Student's t).
std::pair<double, double> ConfidenceInterval95(const std::vector<double>& values);

}  // namespace agpush::pipeline
