#include "agpush/sim/labels.h"

#include "agpush/base/enum_names.h"
#include "agpush/base/numbers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agpush::sim {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

constexpr base::EnumTable<Label, 6> kLabelNames = {{{Label::kTopple, "topple"},
                                                    {Label::kTranslate, "translate"},
                                                    {Label::kRotateLeft, "rotate_left"},
                                                    {Label::kRotateRight, "rotate_right"},
                                                    {Label::kRoll, "roll"},
                                                    {Label::kUnknown, "unknown"}}};

constexpr base::EnumTable<SampleStatus, 2> kStatusNames = {{{SampleStatus::kValid, "valid"},
                                                            {SampleStatus::kInvalid, "invalid"}}};

constexpr base::EnumTable<InvalidReason, 12> kReasonNames = {{
    {InvalidReason::kNone, ""},
    {InvalidReason::kNotRun, "not_run"},
    {InvalidReason::kNoContact, "no_contact"},
    {InvalidReason::kNoEffect, "no_effect"},
    {InvalidReason::kLeftTable, "left_table"},
    {InvalidReason::kBlowUp, "blow_up"},
    {InvalidReason::kNotSettled, "not_settled"},
    {InvalidReason::kNotRendered, "not_rendered"},
    {InvalidReason::kEmptyWorkspace, "empty_workspace"},
    {InvalidReason::kNoTablePlane, "no_table_plane"},
    {InvalidReason::kNoObjectInView, "no_object_in_view"},
    {InvalidReason::kCameraLooksStraightDown, "camera_looks_straight_down"},
}};

}  // namespace

std::string ToString(Label label) { return base::EnumToString(kLabelNames, label); }

Label LabelFromString(const std::string& name) { return base::EnumFromString(kLabelNames, name, "label"); }

const std::array<Label, 4>& PaperLabelOrder() {
  static const std::array<Label, 4> kOrder = {Label::kTopple, Label::kTranslate, Label::kRotateLeft,
                                              Label::kRotateRight};
  return kOrder;
}

const std::vector<Label>& ClassLabels() {
  static const std::vector<Label> kLabels = [] {
    std::vector<Label> out;
    for (const auto& [label, name] : kLabelNames) {
      if (label != Label::kUnknown) out.push_back(label);
    }
    std::sort(out.begin(), out.end());
    return out;
  }();
  return kLabels;
}

int ClassLabelIndex(Label label) {
  const auto& labels = ClassLabels();
  const auto it = std::find(labels.begin(), labels.end(), label);
  return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
}

std::vector<std::string> PaperLabelNames() {
  std::vector<std::string> names;
  for (Label l : PaperLabelOrder()) names.push_back(ToString(l));
  return names;
}

std::string ToString(SampleStatus status) { return base::EnumToString(kStatusNames, status); }

SampleStatus SampleStatusFromString(const std::string& name) {
  return base::EnumFromString(kStatusNames, name, "sample status");
}

std::string ToString(InvalidReason reason) { return base::EnumToString(kReasonNames, reason); }

InvalidReason InvalidReasonFromString(const std::string& name) {
  return base::EnumFromString(kReasonNames, name, "invalid reason");
}

bool LabelThresholds::rolls() const { return std::find(classes.begin(), classes.end(), Label::kRoll) != classes.end(); }

void LabelThresholds::Validate() const {
  const std::string w = "label thresholds: ";
  if (!(rest_face_tilt_deg > 0 && rest_face_tilt_deg < 180))
    throw std::invalid_argument(w + "rest_face_tilt_deg must be in (0, 180), got " + base::FormatG9(rest_face_tilt_deg));
  if (!(rotate_yaw_deg > 0 && rotate_yaw_deg < 180))
    throw std::invalid_argument(w + "rotate_yaw_deg must be in (0, 180), got " + base::FormatG9(rotate_yaw_deg));
  if (!(min_translation > 0 && std::isfinite(min_translation)))
    throw std::invalid_argument(w + "min_translation must be > 0, got " + base::FormatG9(min_translation));
  if (!(roll_deg > 0 && std::isfinite(roll_deg)))
    throw std::invalid_argument(w + "roll_deg must be > 0, got " + base::FormatG9(roll_deg));
  if (!(roll_height_tolerance > 0 && std::isfinite(roll_height_tolerance)))
    throw std::invalid_argument(w + "roll_height_tolerance must be > 0, got " + base::FormatG9(roll_height_tolerance));
  for (Label required : PaperLabelOrder()) {
    if (std::find(classes.begin(), classes.end(), required) == classes.end())
      throw std::invalid_argument(w + "classes must hold topple, translate, rotate_left and rotate_right (and may add "
                                  "roll); " + ToString(required) + " is missing");
  }
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (classes[i] == Label::kUnknown || std::count(classes.begin(), classes.end(), classes[i]) > 1)
      throw std::invalid_argument(w + "classes may hold only topple, translate, rotate_left, rotate_right and roll, "
                                  "each once; got " + ToString(classes[i]) + " at " + std::to_string(i));
  }
}

double TiltDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end) {
  const Eigen::Vector3d up = (q_WO_end * q_WO_start.conjugate()) * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(up.z(), -1.0, 1.0)) * kRadToDeg;
}

double YawChangeDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end) {
  const Eigen::Quaterniond q = (q_WO_end * q_WO_start.conjugate()).normalized();
  // The twist about z keeps the w and z components of the quaternion.
  if (std::abs(q.w()) < 1e-12 && std::abs(q.z()) < 1e-12) return 0.0;
  double angle = 2.0 * std::atan2(q.z(), q.w()) * kRadToDeg;  // (−360, 360]
  if (angle > 180.0) angle -= 360.0;
  if (angle <= -180.0) angle += 360.0;
  return angle;
}

Eigen::Vector2d HorizontalTurnDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end) {
  const Eigen::AngleAxisd turn((q_WO_end * q_WO_start.conjugate()).normalized());
  return (turn.angle() * kRadToDeg) * turn.axis().head<2>();
}

Motion MeasureMotion(const Eigen::Isometry3d& X_WO_start, const Eigen::Isometry3d& X_WO_end,
                     const Eigen::Vector3d& push_direction_W) {
  const Eigen::Vector2d horizontal = push_direction_W.head<2>();
  if (!(horizontal.norm() > 1e-9))
    throw std::invalid_argument("motion: the push direction has no horizontal component");
  const Eigen::Quaterniond q_start(X_WO_start.linear()), q_end(X_WO_end.linear());
  Motion m;
  m.displacement_W = X_WO_end.translation() - X_WO_start.translation();
  m.forward_m = m.displacement_W.head<2>().dot(horizontal.normalized());
  m.yaw_change_deg = YawChangeDeg(q_start, q_end);
  m.tilt_deg = TiltDeg(q_start, q_end);
  m.max_tilt_deg = m.tilt_deg;
  m.roll_deg = HorizontalTurnDeg(q_start, q_end).norm();
  m.max_height_change_m = std::abs(m.displacement_W.z());
  m.travel_m = m.displacement_W.head<2>().norm();
  return m;
}

LabelResult LabelMotion(const Motion& motion, const LabelThresholds& thresholds) {
  thresholds.Validate();
  LabelResult r;
  r.status = SampleStatus::kValid;
  r.reason = InvalidReason::kNone;
  if (thresholds.rolls() && motion.roll_deg >= thresholds.roll_deg &&
      motion.max_height_change_m <= thresholds.roll_height_tolerance) {
    r.label = Label::kRoll;
  } else if (motion.tilt_deg >= thresholds.rest_face_tilt_deg) {
    r.label = Label::kTopple;
  } else if (motion.yaw_change_deg >= thresholds.rotate_yaw_deg) {
    r.label = Label::kRotateLeft;
  } else if (motion.yaw_change_deg <= -thresholds.rotate_yaw_deg) {
    r.label = Label::kRotateRight;
  } else if (motion.forward_m >= thresholds.min_translation) {
    r.label = Label::kTranslate;
  } else {
    r.status = SampleStatus::kInvalid;
    r.reason = InvalidReason::kNoEffect;
    r.label = Label::kUnknown;
  }
  return r;
}

}  // namespace agpush::sim
