#include "agpush/sim/clutter.h"

#include "agpush/base/enum_names.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace agpush::sim {

namespace {

constexpr base::EnumTable<DistractorSide, 3> kSideNames = {{{DistractorSide::kLeft, "left"},
                                                           {DistractorSide::kRight, "right"},
                                                           {DistractorSide::kBehind, "behind"}}};

}  // namespace

std::string ToString(DistractorSide side) { return base::EnumToString(kSideNames, side); }

Footprint StartFootprint(const ObjectModel& model, const std::string& pose, const Eigen::Vector2d& start_xy,
                         double start_yaw_deg) {
  const Eigen::Isometry3d X_WO = StartPoseOnTable(model.FindPose(pose), start_xy, start_yaw_deg);
  Footprint f;
  f.min.setConstant(std::numeric_limits<double>::infinity());
  f.max.setConstant(-std::numeric_limits<double>::infinity());
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      const Eigen::Vector2d p = (X_WO * v).head<2>();
      f.min = f.min.cwiseMin(p);
      f.max = f.max.cwiseMax(p);
    }
  }
  return f;
}

std::vector<Distractor> PlaceDistractors(const ObjectModel& object, const PushSetup& setup,
                                         const std::vector<DistractorDraw>& draws,
                                         const std::vector<const ObjectModel*>& models) {
  if (draws.size() != models.size())
    throw std::invalid_argument("PlaceDistractors: " + std::to_string(draws.size()) + " draws but " +
                                std::to_string(models.size()) + " models");
  const Footprint o = StartFootprint(object, setup.pose, setup.start_xy, setup.start_yaw_deg);
  // The outer edge so far on each side: left's smallest x, right's largest x, behind's largest y.
  std::array<double, 3> edge = {o.min.x(), o.max.x(), o.max.y()};
  std::vector<Distractor> out;
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const DistractorDraw& d = draws[i];
    if (models[i] == nullptr) throw std::invalid_argument("PlaceDistractors: no model for '" + d.object + "'");
    if (!(d.gap > 0)) throw std::invalid_argument("PlaceDistractors: gap must be > 0 for '" + d.object + "'");
    // Its footprint centred at the origin, then moved into place.
    const Footprint f = StartFootprint(*models[i], d.pose, Eigen::Vector2d::Zero(), d.yaw_deg);
    Eigen::Vector2d xy;
    const auto side = static_cast<std::size_t>(d.side);
    switch (d.side) {
      case DistractorSide::kLeft:
        xy = {edge[side] - d.gap - f.max.x(), o.min.y() - f.min.y()};
        edge[side] = xy.x() + f.min.x();
        break;
      case DistractorSide::kRight:
        xy = {edge[side] + d.gap - f.min.x(), o.min.y() - f.min.y()};
        edge[side] = xy.x() + f.max.x();
        break;
      case DistractorSide::kBehind:
        xy = {(o.min.x() + o.max.x()) / 2 - (f.min.x() + f.max.x()) / 2, edge[side] + d.gap - f.min.y()};
        edge[side] = xy.y() + f.max.y();
        break;
    }
    out.push_back(Distractor{models[i], d.pose, xy, d.yaw_deg});
  }
  return out;
}

}  // namespace agpush::sim
