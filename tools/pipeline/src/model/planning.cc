#include "agpush/pipeline/model/planning.h"

#include "agpush/base/numbers.h"
#include "agpush/features/descriptor_input.h"
#include "agpush/features/push_action.h"
#include "agpush/figures/drawing.h"
#include "agpush/learning/plots.h"
#include "agpush/pipeline/model/training.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Candidate lines before the cloud is met.
struct Line {
  Eigen::Vector2d direction;
  double angle_deg, lateral, height;
};

std::vector<Line> CandidateLines(const features::ObjectCloud& cloud, const PlanOptions& o) {
  double top = 0;
  for (const auto& p : *cloud.points) top = std::max(top, static_cast<double>(p.z));
  std::vector<Line> lines;
  for (int d = 0; d < o.directions; ++d) {
    const double angle = o.directions == 1 ? 0.0 : -o.max_angle_deg + 2 * o.max_angle_deg * d / (o.directions - 1);
    const double a = angle * M_PI / 180;
    const Eigen::Vector2d n(0.0 - std::sin(a), std::cos(a));  // 0.0 - : no "-0" in plan.csv
    const Eigen::Vector2d across(n.y(), -n.x());  // to the push's right
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : *cloud.points) {
      const double s = across.dot(Eigen::Vector2d(p.x, p.y));
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    for (int k = 0; k < o.offsets; ++k) {
      for (int h = 0; h < o.heights; ++h) {
        lines.push_back({n, angle, lo + (hi - lo) * (k + 0.5) / o.offsets, top * (h + 0.5) / o.heights});
      }
    }
  }
  return lines;
}

// The first cloud point within `radius` of the line {across·x = lateral,
// z = height} along the push, or -1.
int FirstContact(const features::ObjectCloud& cloud, const Line& line, double radius) {
  const Eigen::Vector2d across(line.direction.y(), -line.direction.x());
  int best = -1;
  double best_s = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cloud.points->size(); ++i) {
    const auto& p = (*cloud.points)[i];
    const Eigen::Vector2d xy(p.x, p.y);
    const double off = across.dot(xy) - line.lateral, dz = p.z - line.height;
    if (off * off + dz * dz > radius * radius) continue;
    const double s = line.direction.dot(xy);
    if (s < best_s) {
      best_s = s;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

void CheckClassificationModel(const Model& model, const std::string& model_path) {
  if (!model.header.classification()) {
    throw std::invalid_argument(model_path + ": a regression model (" + model.header.target +
                                ") cannot plan for an outcome; train one with --target label");
  }
}

void PlanOptions::Validate() const {
  const std::string what = "plan options: ";
  if (directions < 1) throw std::invalid_argument(what + "directions must be >= 1, got " + std::to_string(directions));
  if (offsets < 1) throw std::invalid_argument(what + "offsets must be >= 1, got " + std::to_string(offsets));
  if (heights < 1) throw std::invalid_argument(what + "heights must be >= 1, got " + std::to_string(heights));
  if (candidates() > kMaxCandidates) {
    throw std::invalid_argument(what + "directions x offsets x heights must be at most " +
                                std::to_string(kMaxCandidates) + ", got " + std::to_string(candidates()));
  }
  if (!(max_angle_deg >= 0 && max_angle_deg < 90))
    throw std::invalid_argument(what + "max_angle_deg must be in [0, 90), got " + base::FormatG9(max_angle_deg));
  if (!(fingertip_radius > 0))
    throw std::invalid_argument(what + "fingertip_radius must be > 0, got " + base::FormatG9(fingertip_radius));
  descriptors.Validate();
}

PlanOptions PlanOptions::ForCandidates(int n) {
  if (n < 1 || n > kMaxCandidates) {
    throw std::invalid_argument("plan options: candidates must be in [1, " + std::to_string(kMaxCandidates) +
                                "], got " + std::to_string(n));
  }
  PlanOptions o;
  o.directions = std::min(5, n);
  o.heights = std::min(4, std::max(1, n / o.directions));
  o.offsets = std::max(1, static_cast<int>(std::lround(static_cast<double>(n) / (o.directions * o.heights))));
  return o;
}

int GoalClassIndex(const Model& model, const std::string& goal) {
  const auto& classes = model.header.classes;
  const auto it = std::find(classes.begin(), classes.end(), goal);
  if (it == classes.end()) {
    std::string known;
    for (const auto& c : classes) known += (known.empty() ? "" : ", ") + c;
    throw std::invalid_argument("plan: goal '" + goal + "' is not one of the model's classes (" + known + ")");
  }
  return static_cast<int>(it - classes.begin());
}

std::vector<PushCandidate> CandidatePushes(const features::ObjectCloud& cloud, const PlanOptions& options) {
  options.Validate();
  std::vector<PushCandidate> candidates;
  const std::vector<Line> lines = CandidateLines(cloud, options);
  std::set<std::pair<int, int>> seen;  // (contact point, direction): neighbouring lines may meet the same point
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const int hit = FirstContact(cloud, lines[k], options.fingertip_radius);
    if (hit < 0 || !seen.insert({hit, static_cast<int>(k) / (options.offsets * options.heights)}).second) continue;
    PushCandidate c;
    c.index = static_cast<int>(k);
    c.contact_W = (*cloud.points)[static_cast<std::size_t>(hit)].getVector3fMap().cast<double>();
    c.direction_xy = lines[k].direction;
    c.angle_deg = lines[k].angle_deg;
    c.height = lines[k].height;
    c.lateral = lines[k].lateral;
    candidates.push_back(std::move(c));
  }
  if (candidates.empty()) throw std::invalid_argument("plan: no candidate push line meets the cloud");
  return candidates;
}

std::vector<CandidateRows> DescribeCandidates(const features::ObjectCloud& cloud,
                                              const std::vector<PushCandidate>& candidates,
                                              const std::vector<features::DescriptorSpec>& specs,
                                              const PlanOptions& options, double* normals_seconds) {
  const auto t = Clock::now();
  features::DescriptorInput input = features::PrepareCloudInput(cloud, options.descriptors.normals);
  if (normals_seconds) *normals_seconds = Since(t);
  std::vector<CandidateRows> out(specs.size());
  for (std::size_t r = 0; r < candidates.size(); ++r) {
    const PushCandidate& c = candidates[r];
    features::SetPush(
        features::PlannedPushAction(cloud, *input.tree, c.contact_W, c.direction_xy, options.descriptors.push), &input);
    const std::vector<features::DescriptorOutcome> rows = features::ComputeDescriptors(input, specs, options.descriptors);
    for (std::size_t d = 0; d < specs.size(); ++d) {
      CandidateRows& o = out[d];
      if (!o.failure.empty()) continue;
      if (!rows[d].failure.empty()) {
        o = {Eigen::MatrixXf(), specs[d].name + ": " + rows[d].failure};
        continue;
      }
      if (r == 0) o.X.resize(static_cast<Eigen::Index>(candidates.size()), rows[d].values.size());
      o.X.row(static_cast<Eigen::Index>(r)) = rows[d].values.transpose();
    }
  }
  return out;
}

void ScoreCandidates(const learning::TrainedForest& forest, const Eigen::MatrixXf& X,
                     std::vector<PushCandidate>* candidates) {
  const Eigen::MatrixXd proba = forest.PredictProba(X);
  const std::vector<int> predicted = forest.Predict(X);
  for (std::size_t r = 0; r < candidates->size(); ++r) {
    (*candidates)[r].probabilities = proba.row(static_cast<Eigen::Index>(r)).transpose();
    (*candidates)[r].predicted = predicted[r];
  }
}

ScoredCandidates ScorePushCandidates(const Model& model, const std::string& model_path,
                                     const features::ObjectCloud& cloud, const PlanOptions& options) {
  options.Validate();
  CheckClassificationModel(model, model_path);
  CheckModelMatchesBuild(model.header, model_path, options.descriptors);
  ScoredCandidates scored;
  scored.candidates = CandidatePushes(cloud, options);
  const auto t = Clock::now();
  const auto rows = DescribeCandidates(cloud, scored.candidates,
                                       {features::ParseDescriptorName(model.header.descriptor)}, options,
                                       &scored.normals_seconds);
  if (!rows.front().failure.empty()) throw std::invalid_argument("plan: a candidate cannot be described: " + rows.front().failure);
  ScoreCandidates(model.forest, rows.front().X, &scored.candidates);
  scored.scoring_seconds = Since(t) - scored.normals_seconds;
  return scored;
}

Plan RankCandidates(ScoredCandidates scored, int goal) {
  Plan plan;
  plan.goal = goal;
  plan.ranked = std::move(scored.candidates);
  std::stable_sort(plan.ranked.begin(), plan.ranked.end(), [&](const PushCandidate& a, const PushCandidate& b) {
    return a.probabilities[goal] > b.probabilities[goal];
  });
  plan.normals_seconds = scored.normals_seconds;
  plan.scoring_seconds = scored.scoring_seconds;
  return plan;
}

Plan PlanPush(const Model& model, const std::string& model_path, const features::ObjectCloud& cloud,
              const std::string& goal, const PlanOptions& options) {
  options.Validate();
  CheckClassificationModel(model, model_path);
  const int g = GoalClassIndex(model, goal);
  return RankCandidates(ScorePushCandidates(model, model_path, cloud, options), g);
}

std::string FormatPlanCsv(const Model& model, const Plan& plan) {
  std::string out = "rank,index,contact_x,contact_y,contact_z,dx,dy,angle_deg,height,predicted";
  for (const auto& c : model.header.classes) out += ",p_" + c;
  out += "\n";
  for (std::size_t r = 0; r < plan.ranked.size(); ++r) {
    const PushCandidate& c = plan.ranked[r];
    out += std::to_string(r + 1) + "," + std::to_string(c.index);
    for (double v : {c.contact_W.x(), c.contact_W.y(), c.contact_W.z(), c.direction_xy.x(), c.direction_xy.y(),
                     c.angle_deg, c.height}) {
      out += "," + base::FormatG9(v);
    }
    out += "," + model.header.classes[static_cast<std::size_t>(c.predicted)];
    for (Eigen::Index k = 0; k < c.probabilities.size(); ++k) out += "," + base::FormatG9(c.probabilities[k]);
    out += "\n";
  }
  return out;
}

void WritePlanPng(const std::string& path, const Model& model, const features::ObjectCloud& cloud, const Plan& plan,
                  int arrows) {
  figures::CheckPngPath(path);
  constexpr int kSize = 700, kLegend = 220, kTop = 50;
  cv::Mat image(kSize + kTop, kSize + kLegend, CV_8UC3, figures::kWhite);
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, z1 = 1e-6;
  for (const auto& p : *cloud.points) {
    x0 = std::min(x0, double(p.x)), x1 = std::max(x1, double(p.x));
    y0 = std::min(y0, double(p.y)), y1 = std::max(y1, double(p.y));
    z1 = std::max(z1, double(p.z));
  }
  constexpr double kArrow = 0.08;  // [m]
  const double span = std::max(x1 - x0, y1 - y0) + 2 * kArrow + 0.04;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, mpp = span / kSize;
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(kSize / 2 + (x - cx) / mpp)),
                     kTop + static_cast<int>(std::lround(kSize / 2 - (y - cy) / mpp)));
  };
  for (const auto& p : *cloud.points) {
    const int g = 200 - static_cast<int>(150 * std::clamp(p.z / z1, 0.0, 1.0));
    cv::circle(image, px(p.x, p.y), 1, cv::Scalar(g, g, g), cv::FILLED);
  }
  const int n = std::min<int>(arrows, static_cast<int>(plan.ranked.size()));
  for (int r = n - 1; r >= 0; --r) {  // the chosen one drawn last, on top
    const PushCandidate& c = plan.ranked[static_cast<std::size_t>(r)];
    const Eigen::Vector2d tail = c.contact_W.head<2>() - kArrow * c.direction_xy;
    const cv::Scalar colour = figures::Bgr(learning::SeriesRgb(c.predicted));
    cv::arrowedLine(image, px(tail.x(), tail.y()), px(c.contact_W.x(), c.contact_W.y()), colour, r == 0 ? 4 : 1,
                    cv::LINE_AA, 0, 0.15);
  }
  const PushCandidate& best = plan.ranked.front();
  cv::circle(image, px(best.contact_W.x(), best.contact_W.y()), 6, figures::kBlack, 2, cv::LINE_AA);
  const std::string& goal = model.header.classes[static_cast<std::size_t>(plan.goal)];
  figures::PutText(image, model.header.descriptor + ": best " + std::to_string(n) + " of " +
                                         std::to_string(plan.ranked.size()) + " pushes for " + goal + " (p = " +
                                         base::FormatG9(best.probabilities[plan.goal]) + ")",
                              10, kTop / 2, 0.6, figures::kBlack);
  for (std::size_t k = 0; k < model.header.classes.size(); ++k) {
    const int y = kTop + 20 + 24 * static_cast<int>(k);
    cv::line(image, {kSize + 10, y}, {kSize + 40, y}, figures::Bgr(learning::SeriesRgb(static_cast<int>(k))), 3);
    figures::PutText(image, "predicted " + model.header.classes[k], kSize + 48, y, 0.45,
                                figures::kBlack);
  }
  figures::WritePng(path, image);
}

}  // namespace agpush::pipeline
