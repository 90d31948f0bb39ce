#pragma once
/// @file
/// `agpush show --out X.html`: one sample, or a sheet of samples, as one
/// self-contained web page with a 3-D view a person can turn around, beside
/// the PNG pictures of sample_picture.h and from the same SampleContent.
///
/// A sample's view holds the segmented cloud as seen, coloured by height
/// (HeightRgb, with the scale in a legend), the cloud moved by the object's
/// recorded pose at the time on a slider (poses/; green, FinalPoseRgb), the
/// object's path, the fingertip path and its position at that time
/// (TrajectoryRgb), the push arrow and the contact, over a 5 cm grid on the
/// table; the title and the line under it are the PNG's. The time is in the
/// page's address as `#t=<seconds>`: read at load (no `#t=`: the end, as the
/// PNG shows it) and written as the slider moves. A sheet draws the samples
/// of SheetIds in one WebGL canvas through scissor viewports (a browser
/// gives a page about 16 WebGL contexts), with one slider for all.
///
/// The page inlines three.js r170 and its OrbitControls (third_party/three,
/// with their licence), built into the binary: it opens from file:// with no
/// network. Its data is the JSON of `<script type="application/json"
/// id="agpush-data">`:
///   {"kind": "sample" | "sheet", "title": TEXT, "ramp": [[R, G, B], ...],
///    "colours": {"moved": RGB, "trajectory": RGB, "push": RGB, "contact": RGB},
///    "samples": [SAMPLE, ...],
///    "rows": [{"label": NAME, "samples": [INDEX, ...]}, ...]}   (a sheet's)
/// where "ramp" is HeightRgb at equal steps from 0 to 1, "colours" are
/// FinalPoseRgb, TrajectoryRgb, PushArrowRgb and ContactRgb, and a SAMPLE is
///   {"id": N, "title": SampleTitle, "subtitle": SampleSubtitle,
///    "caption": SheetCaption, "cloud": B64 | null, "height_range": [lo, hi],
///    "sensor": [x, y, z] | null, "poses": B64, "trajectory": B64,
///    "contact": [x, y, z] | null, "push": [dx, dy] | null}.
/// B64 is base64 of little-endian IEEE numbers: "cloud" the points' x, y, z
/// as float32, bit for bit the PCD's; "poses" the rows t, x, y, z, qw, qx,
/// qy, qz of poses/ and "trajectory" the rows t, x, y, z of trajectories/,
/// as float64, the values the CSV readers return. Other numbers are the
/// shortest text that reads back as the same double.

#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/dataset/sample_picture.h"

#include <string>

namespace agpush::pipeline {

/// The page of one sample.
std::string SampleViewHtml(const SampleContent& content);

/// The page of a sheet: one row per class of the dataset with the first
/// `options.per_label` valid samples of that label (SheetIds), each cell
/// `options.panel_size` CSS pixels square. Throws as options.Validate().
std::string LabelSheetViewHtml(const Dataset& dataset, const DatasetMeta& meta, const SheetOptions& options = {});

/// Writes a page atomically. Throws std::invalid_argument when `path` does
/// not end in .html, std::runtime_error naming it when it cannot be written.
void WriteViewHtml(const std::string& path, const std::string& html);

}  // namespace agpush::pipeline
