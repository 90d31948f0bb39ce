#pragma once
/// @file
/// `agpush plan`: which push of a visible object cloud most likely produces
/// a goal outcome, by a classification model (model_file.h).
///
/// Candidates (all in the table frame W, +z up, the camera looking along
/// +y): `directions` horizontal directions evenly spread within
/// ±max_angle_deg of +y; for each, `offsets` lateral offsets across the
/// cloud's silhouette seen along it (at the centres of equal slices of its
/// width) and `heights` contact heights (at the centres of equal slices of
/// its height above the table). A candidate's p_c is the first cloud point
/// the push line meets, i.e. the point within fingertip_radius of the line
/// with the smallest coordinate along the push; a line that meets none, or
/// meets the same point along the same direction as an earlier one, is
/// dropped. Each candidate is described (normals once per cloud, the push
/// frame per candidate) and scored with the model's vote fractions.

#include "agpush/features/object_cloud.h"
#include "agpush/features/registry.h"
#include "agpush/pipeline/model/model_file.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::pipeline {

/// The most candidate pushes one plan scores (README, "Bounded counts"):
/// each holds a descriptor row and class probabilities.
constexpr int kMaxCandidates = 100000;

struct PlanOptions {
  int directions = 5;             ///< >= 1
  int offsets = 10;               ///< >= 1
  int heights = 4;                ///< >= 1
  double max_angle_deg = 45;      ///< in [0, 90)
  double fingertip_radius = 0.01; ///< [m], > 0: the simulated fingertip's
  features::DescriptorOptions descriptors;
  void Validate() const;          ///< throws std::invalid_argument naming the field
  /// directions × offsets × heights, at most kMaxCandidates.
  long long candidates() const { return static_cast<long long>(directions) * offsets * heights; }
  /// Sets directions × offsets × heights close to `n` (1..kMaxCandidates) with 5 directions
  /// and 4 heights when n allows, the offsets taking the rest.
  static PlanOptions ForCandidates(int n);
};

struct PushCandidate {
  int index = 0;                    ///< in generation order (direction, offset, height)
  Eigen::Vector3d contact_W;        ///< p_c, a cloud point
  Eigen::Vector2d direction_xy;     ///< unit
  double angle_deg = 0;             ///< from +y, positive towards −x (counter-clockwise seen from above)
  double height = 0;                ///< of the push line above the table [m]
  double lateral = 0;               ///< the line's offset across the push, (dy, −dx)·(x, y) [m]
  Eigen::VectorXd probabilities;    ///< per model class
  int predicted = 0;                ///< argmax class (ties to the lowest index)
};

struct Plan {
  int goal = 0;                          ///< the goal's class index in the model
  std::vector<PushCandidate> ranked;     ///< by goal probability, highest first; ties by index
  double normals_seconds = 0, scoring_seconds = 0;
};

/// Every candidate of the cloud, described and scored, in generation order
/// (plan-eval ranks one set for several goals).
struct ScoredCandidates {
  std::vector<PushCandidate> candidates;
  double normals_seconds = 0, scoring_seconds = 0;
};

/// The cloud's candidate pushes in generation order, not yet scored (empty
/// probabilities). They depend on the cloud and the options only, so one
/// set serves every model (the unseen-objects sweep's cells). Throws
/// std::invalid_argument for bad options or a cloud no candidate line meets.
std::vector<PushCandidate> CandidatePushes(const features::ObjectCloud& cloud, const PlanOptions& options = {});

/// One descriptor's rows for some candidates: candidates × its features, or
/// why a candidate could not be described (X empty then).
struct CandidateRows {
  Eigen::MatrixXf X;
  std::string failure;
};

/// The candidates' descriptor rows, one entry per spec, from one call of
/// features::ComputeDescriptors per candidate, so the work the specs share is
/// done once, and the normals once for the cloud. A spec that fails on a
/// candidate does not stop the others.
std::vector<CandidateRows> DescribeCandidates(const features::ObjectCloud& cloud,
                                              const std::vector<PushCandidate>& candidates,
                                              const std::vector<features::DescriptorSpec>& specs,
                                              const PlanOptions& options = {}, double* normals_seconds = nullptr);

/// Sets each candidate's probabilities and predicted class from the forest's
/// votes on its row of X.
void ScoreCandidates(const learning::TrainedForest& forest, const Eigen::MatrixXf& X,
                     std::vector<PushCandidate>* candidates);

/// CandidatePushes, DescribeCandidates for the model's descriptor, then
/// ScoreCandidates. Throws std::invalid_argument for a regression model, a
/// fingerprint mismatch (CheckModelMatchesBuild), bad options, or a cloud no
/// candidate line meets.
ScoredCandidates ScorePushCandidates(const Model& model, const std::string& model_path,
                                     const features::ObjectCloud& cloud, const PlanOptions& options = {});

/// Throws std::invalid_argument naming the file for a regression model.
void CheckClassificationModel(const Model& model, const std::string& model_path);

/// The goal's class index in the model; throws std::invalid_argument for a
/// goal that is not one of its classes, naming them.
int GoalClassIndex(const Model& model, const std::string& goal);

/// The candidates ranked by the goal class's probability, highest first,
/// ties by generation order.
Plan RankCandidates(ScoredCandidates scored, int goal);

/// ScorePushCandidates, then RankCandidates for the goal; throws as they do
/// (the goal is checked first).
Plan PlanPush(const Model& model, const std::string& model_path, const features::ObjectCloud& cloud,
              const std::string& goal, const PlanOptions& options = {});

/// rank,index,contact_x,contact_y,contact_z,dx,dy,angle_deg,height,predicted,p_<class>...
std::string FormatPlanCsv(const Model& model, const Plan& plan);

/// A top-down view of the cloud (shaded by height) with the best `arrows`
/// candidates as arrows ending at their contact, coloured by predicted class
/// (learning::SeriesRgb of the class index), the chosen one thicker, and a
/// legend. Written atomically.
void WritePlanPng(const std::string& path, const Model& model, const features::ObjectCloud& cloud, const Plan& plan,
                  int arrows = 20);

}  // namespace agpush::pipeline
