#include "agpush/features/trajectory.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace agpush::features {

Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  if (!std::getline(in, line)) throw std::invalid_argument(source + ": empty trajectory file, expected header t,x,y,z");
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,z") {
    throw std::invalid_argument(source + ":1: trajectory header must be 't,x,y,z', got '" + line + "'");
  }
  Trajectory trajectory;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_no);
    const std::vector<std::string> fields = base::SplitCsvLine(line);
    if (fields.size() != 4) {
      throw std::invalid_argument(where + ": expected 4 fields t,x,y,z, got " + std::to_string(fields.size()));
    }
    TrajectorySample s;
    s.t = base::ParseDouble(fields[0], where + ": t");
    for (int i = 0; i < 3; ++i) s.p_WF[i] = base::ParseDouble(fields[i + 1], where + ": " + "xyz"[i]);
    if (!trajectory.empty() && s.t < trajectory.back().t) {
      throw std::invalid_argument(where + ": time goes backwards (" + base::FormatG9(s.t) + " after " +
                                  base::FormatG9(trajectory.back().t) + ")");
    }
    trajectory.push_back(s);
  }
  ValidateTrajectory(trajectory, source);
  return trajectory;
}

void ValidateTrajectory(const Trajectory& trajectory, const std::string& what) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const TrajectorySample& s = trajectory[i];
    if (!std::isfinite(s.t) || !s.p_WF.allFinite()) {
      throw std::invalid_argument(what + ": sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && s.t < trajectory[i - 1].t) {
      throw std::invalid_argument(what + ": sample " + std::to_string(i) + ": time goes backwards (" +
                                  base::FormatG9(s.t) + " after " + base::FormatG9(trajectory[i - 1].t) + ")");
    }
  }
  // One sample is a point: no direction to push along, no contact to find.
  if (trajectory.size() < 2) {
    throw std::invalid_argument(what + ": the trajectory has " + std::to_string(trajectory.size()) +
                                " sample(s); a push needs at least 2");
  }
}

Trajectory LoadTrajectoryCsv(const std::string& path) {
  return ParseTrajectoryCsv(base::ReadTextFile(path, "trajectory"), path);
}

std::string FormatTrajectoryCsv(const Trajectory& trajectory) {
  std::string out = "t,x,y,z\n";
  for (const auto& s : trajectory) {
    out += base::FormatG9(s.t) + "," + base::FormatG9(s.p_WF.x()) + "," + base::FormatG9(s.p_WF.y()) + "," + base::FormatG9(s.p_WF.z()) + "\n";
  }
  return out;
}

}  // namespace agpush::features
