#pragma once
/// @file
/// Fingertip trajectories: CSV with header `t,x,y,z`, seconds and metres, in
/// the table frame W, sampled at 60 Hz (the Polhemus tracker's rate).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::features {

struct TrajectorySample {
  double t = 0;                                ///< time [s]
  Eigen::Vector3d p_WF = Eigen::Vector3d::Zero();  ///< fingertip position in W [m]
};

using Trajectory = std::vector<TrajectorySample>;

/// Parses a `t,x,y,z` CSV. Throws std::runtime_error naming the file when it
/// cannot be read, and std::invalid_argument naming the file and line for a
/// wrong header, a malformed or non-finite number, times that go backwards, or
/// fewer than 2 samples.
Trajectory LoadTrajectoryCsv(const std::string& path);

/// The same parser over in-memory text; `source` names it in errors.
Trajectory ParseTrajectoryCsv(const std::string& text, const std::string& source);

/// Throws std::invalid_argument, `what` first, for a non-finite sample, times
/// that go backwards, or fewer than 2 samples (what the parser checks).
void ValidateTrajectory(const Trajectory& trajectory, const std::string& what);

/// Formats a trajectory as `t,x,y,z` CSV text, every number with %.9g.
std::string FormatTrajectoryCsv(const Trajectory& trajectory);

}  // namespace agpush::features
