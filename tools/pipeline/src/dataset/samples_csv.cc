#include "agpush/pipeline/dataset/samples_csv.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using base::FormatG9;

std::string Num(double v) { return std::isnan(v) ? "" : base::FormatG9(v); }

// One enum column; the error names the column and the text.
template <typename E>
E Word(E (*parse)(const std::string&), const std::string& text, const std::string& what, const std::string& kind) {
  try {
    return parse(text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(what + ": '" + text + "' is not " + kind);
  }
}

double ParseOptional(const std::string& text, const std::string& what) {
  return text.empty() ? SampleRow::kMissing : base::ParseDouble(text, what);
}


}  // namespace

const std::string& SamplesCsvHeader(bool dimensions) {
  static const std::string kHeader =
      "id,object,pose,push_category,label,status,reason,seed,"
      "start_x,start_y,start_yaw_deg,scale,mass,friction,"
      "contact_true_x,contact_true_y,contact_true_z,"
      "push_dx,push_dy,push_dz,"
      "disp_x,disp_y,disp_z,yaw_change_deg,tilt_deg,travel_m,"
      "points,distractors";
  static const std::string kWithDimensions = kHeader + ",dim_x,dim_y,dim_z";
  return dimensions ? kWithDimensions : kHeader;
}

namespace {

// The header before the distractors column, which the reader still accepts.
const std::string& HeaderWithoutDistractors() {
  static const std::string kOld = SamplesCsvHeader().substr(0, SamplesCsvHeader().rfind(','));
  return kOld;
}

// What is wrong with a header that is neither the current one nor the one
// without distractors, by column name.
std::string HeaderProblem(const std::string& line) {
  const std::vector<std::string> found = base::SplitCsvLine(line);
  const bool dimensions = std::find(found.begin(), found.end(), "dim_x") != found.end();
  const std::vector<std::string> expected = base::SplitCsvLine(SamplesCsvHeader(dimensions));
  for (const auto& name : expected) {
    if (name != "distractors" && std::find(found.begin(), found.end(), name) == found.end()) {
      return "missing column '" + name + "'";
    }
  }
  for (const auto& name : found) {
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) return "unexpected column '" + name + "'";
  }
  for (std::size_t c = 0; c < found.size() && c < expected.size(); ++c) {
    if (found[c] != expected[c]) {
      return "column " + std::to_string(c + 1) + " is '" + found[c] + "', expected '" + expected[c] + "'";
    }
  }
  return "a column appears twice";
}

}  // namespace

std::string FormatSampleRow(const SampleRow& r, bool dimensions) {
  std::ostringstream o;
  char id[16];
  std::snprintf(id, sizeof(id), "%08lld", static_cast<long long>(r.index));
  o << id << ',' << base::QuoteCsvField(r.object) << ',' << base::QuoteCsvField(r.pose) << ','
    << (r.push_category == sim::PushCategory::kNone ? "" : sim::ToString(r.push_category)) << ','
    << sim::ToString(r.label) << ',' << sim::ToString(r.status) << ','
    << base::QuoteCsvField(sim::ToString(r.reason), true) << ',' << r.seed;
  for (double v : {r.start_x, r.start_y, r.start_yaw_deg, r.scale, r.mass, r.friction, r.contact_true_x, r.contact_true_y,
                   r.contact_true_z, r.push_dx, r.push_dy, r.push_dz, r.disp_x, r.disp_y, r.disp_z, r.yaw_change_deg,
                   r.tilt_deg, r.travel_m}) {
    o << ',' << Num(v);
  }
  o << ',' << r.points << ',';
  if (r.distractors >= 0) o << r.distractors;
  if (dimensions) o << ',' << Num(r.dim_x) << ',' << Num(r.dim_y) << ',' << Num(r.dim_z);
  return o.str();
}

SampleRow ParseSampleRow(const std::string& line, const std::string& where) {
  static const std::vector<std::string> kColumns = base::SplitCsvLine(SamplesCsvHeader(true));
  const std::vector<std::string> f = base::SplitCsvLine(line);
  // 28 columns, 27 without distractors (an older dataset), or 31 with the
  // dimensions of procedural objects.
  if (f.size() != kColumns.size() && f.size() != kColumns.size() - 3 && f.size() != kColumns.size() - 4) {
    throw std::invalid_argument(where + ": expected " + std::to_string(kColumns.size() - 3) + " (or " +
                                std::to_string(kColumns.size()) + " with dimensions) columns, got " +
                                std::to_string(f.size()));
  }
  auto what = [&](std::size_t c) { return where + ": " + kColumns[c]; };
  SampleRow r;
  r.index = base::ParseInt64(f[0], what(0));
  r.object = f[1];
  r.pose = f[2];
  r.push_category = f[3].empty() ? sim::PushCategory::kNone : Word(sim::PushCategoryFromString, f[3], what(3),
                                                                          "a push category");
  r.label = Word(sim::LabelFromString, f[4], what(4), "a label");
  r.status = Word(sim::SampleStatusFromString, f[5], what(5), "valid/invalid");
  r.reason = Word(sim::InvalidReasonFromString, f[6], what(6), "an invalid reason");
  r.seed = base::ParseUint64(f[7], what(7));
  double* doubles[] = {&r.start_x,        &r.start_y,        &r.start_yaw_deg,  &r.scale,   &r.mass,   &r.friction,
                       &r.contact_true_x, &r.contact_true_y, &r.contact_true_z, &r.push_dx, &r.push_dy, &r.push_dz,
                       &r.disp_x,         &r.disp_y,         &r.disp_z,         &r.yaw_change_deg, &r.tilt_deg,
                       &r.travel_m};
  for (std::size_t k = 0; k < std::size(doubles); ++k) *doubles[k] = ParseOptional(f[8 + k], what(8 + k));
  r.points = base::ParseInt64(f[26], what(26));
  if (f.size() > 27 && !f[27].empty()) {
    r.distractors = base::ParseInt64(f[27], what(27));
    if (r.distractors < 0) throw std::invalid_argument(what(27) + ": must be >= 0, got " + f[27]);
  }
  if (f.size() == kColumns.size()) {
    r.dim_x = ParseOptional(f[28], what(28));
    r.dim_y = ParseOptional(f[29], what(29));
    r.dim_z = ParseOptional(f[30], what(30));
  }
  const bool valid = r.valid(), unknown = r.label == sim::Label::kUnknown, none = r.reason == sim::InvalidReason::kNone;
  if (valid && unknown) throw std::invalid_argument(what(4) + ": a valid row needs a label");
  if (!valid && !unknown) throw std::invalid_argument(what(4) + ": an invalid row has label unknown");
  if (valid && !none) throw std::invalid_argument(what(6) + ": a valid row has an empty reason");
  if (!valid && none) throw std::invalid_argument(what(6) + ": an invalid row needs a reason");
  return r;
}

std::vector<SampleRow> ReadSamplesCsv(const std::string& path) {
  std::istringstream in(base::ReadTextFile(path, "samples"));
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(path + ":1: empty file, expected a samples.csv header");
  if (line != SamplesCsvHeader() && line != SamplesCsvHeader(true) && line != HeaderWithoutDistractors()) {
    throw std::invalid_argument(path + ":1: not a samples.csv header: " + HeaderProblem(line));
  }
  std::vector<SampleRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    rows.push_back(ParseSampleRow(line, path + ":" + std::to_string(line_no)));
  }
  return rows;
}

}  // namespace agpush::pipeline
