#pragma once
/// @file
/// samples.csv: one row per complete sample, in id order. Columns, in order:
///
///   id, object, pose, push_category, label, status, reason, seed,
///   start_x, start_y, start_yaw_deg, scale, mass, friction,
///   contact_true_x, contact_true_y, contact_true_z,
///   push_dx, push_dy, push_dz,
///   disp_x, disp_y, disp_z, yaw_change_deg, tilt_deg, travel_m,
///   points, distractors
///
/// - id: the zero-padded 8-digit sample index (as in the file names).
/// - push_category: top, bottom, left, right, centre or random; empty when not
///   known or when the push followed an explicit line.
/// - label: topple, translate, rotate_left, rotate_right; `unknown` when invalid.
/// - status: valid or invalid; reason: always quoted, "" for valid rows.
/// - seed: the sample's own seed (decimal uint64).
/// - contact_true_*: Bullet's first contact point in W; empty when there was
///   no contact. push_d*: the commanded unit push direction in W.
/// - disp_*, yaw_change_deg, tilt_deg, travel_m: the continuous outcome.
/// - points: points in the segmented cloud (0 when none was rendered).
/// - distractors: how many other objects stood near the pushed one (clutter);
///   empty when not known (imported real data). Datasets written before the
///   column existed are still read (every row then has it unknown).
/// - Floats use %.9g; a value that does not apply is an empty field.

#include "agpush/sim/labels.h"
#include "agpush/sim/push_simulation.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct SampleRow {
  static constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

  std::int64_t index = 0;
  std::string object, pose;
  sim::PushCategory push_category = sim::PushCategory::kNone;  ///< an empty field when kNone
  sim::Label label = sim::Label::kUnknown;
  sim::SampleStatus status = sim::SampleStatus::kInvalid;
  sim::InvalidReason reason = sim::InvalidReason::kNone;       ///< kNone exactly when valid
  std::uint64_t seed = 0;
  double start_x = kMissing, start_y = kMissing, start_yaw_deg = kMissing;
  double scale = kMissing, mass = kMissing, friction = kMissing;
  double contact_true_x = kMissing, contact_true_y = kMissing, contact_true_z = kMissing;
  double push_dx = kMissing, push_dy = kMissing, push_dz = kMissing;
  double disp_x = kMissing, disp_y = kMissing, disp_z = kMissing;
  double yaw_change_deg = kMissing, tilt_deg = kMissing, travel_m = kMissing;
  std::int64_t points = 0;
  std::int64_t distractors = -1;  ///< -1: not known (an empty field)
  /// A procedural object's drawn size [m]: box x, y, z; cylinder radius,
  /// height and an empty third. Columns only in datasets that use
  /// procedural objects, so every other dataset keeps its bytes.
  double dim_x = kMissing, dim_y = kMissing, dim_z = kMissing;

  bool valid() const { return status == sim::SampleStatus::kValid; }
};

/// The header line (no newline); with `dimensions`, the dim_x, dim_y, dim_z
/// columns of a dataset of procedural objects follow.
const std::string& SamplesCsvHeader(bool dimensions = false);

/// One row as a CSV line (no newline), with the dimension columns when the
/// dataset has them.
std::string FormatSampleRow(const SampleRow& row, bool dimensions = false);

/// Parses one line; `where` (e.g. "DIR/samples.csv:17") prefixes errors,
/// which are std::invalid_argument naming the column.
SampleRow ParseSampleRow(const std::string& line, const std::string& where);

/// Reads a whole samples.csv (header checked). Throws std::runtime_error when
/// the file cannot be read, std::invalid_argument for malformed content.
std::vector<SampleRow> ReadSamplesCsv(const std::string& path);

}  // namespace agpush::pipeline
