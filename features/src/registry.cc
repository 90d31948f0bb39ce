#include "agpush/features/registry.h"

#include "agpush/features/action_features.h"
#include "agpush/features/agsf.h"
#include "agpush/features/octree_cells.h"
#include "agpush/features/omsegi.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace agpush::features {
namespace {

const std::vector<std::string> kFixedFamilies = {"pfh-centroid", "pfh-contact", "gfpfh", "grsd", "vfh-origin",
                                                 "vfh-contact",  "agvfh",       "agsf",  "non-agsf", "action"};
const std::vector<std::string> kOctreeFamilies = {"omsegi", "agosf", "non-agosf"};

int FixedDims(const std::string& base) {
  if (base == "pfh-centroid" || base == "pfh-contact") return kPfhDims;
  if (base == "gfpfh") return kGfpfhDims;
  if (base == "grsd") return kGrsdDims;
  if (base == "vfh-origin" || base == "vfh-contact" || base == "agvfh") return kVfhDims;
  if (base == "agsf" || base == "non-agsf") return kAgsfDims;
  return kActionDims;  // "action"
}

[[noreturn]] void Unknown(const std::string& name, const std::string& why) {
  throw std::invalid_argument("unknown descriptor '" + name + "'" + (why.empty() ? "" : ": " + why) +
                              " (see `agpush describe --list`)");
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

void DescriptorOptions::Validate() const {
  normals.Validate();
  push.Validate();
  pfh.Validate();
  grsd.Validate();
  gfpfh.Validate();
}

std::string OptionsFingerprint(const DescriptorOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << "normals.k=" << o.normals.k << ";push.contact_distance=" << o.push.contact_distance
    << ";push.max_explicit_contact_offset=" << o.push.max_explicit_contact_offset
    << ";push.min_motion_after_contact=" << o.push.min_motion_after_contact
    << ";push.min_horizontal=" << o.push.min_horizontal << ";pfh.max_pair_points=" << o.pfh.max_pair_points
    << ";vfh.binning=" << static_cast<int>(o.vfh.binning) << ";grsd.radius=" << o.grsd.radius
    << ";gfpfh.octree_leaf=" << o.gfpfh.octree_leaf << ";gfpfh.edge_curvature=" << o.gfpfh.edge_curvature
    << ";agosf.count_as_fraction=" << o.agosf.count_as_fraction;
  return s.str();
}

DescriptorSpec ParseDescriptorName(const std::string& name) {
  DescriptorSpec spec;
  std::string base = name;
  const std::string suffix = "+action";
  if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
    spec.with_action = true;
    base = base.substr(0, base.size() - suffix.size());
  }
  if (std::find(kFixedFamilies.begin(), kFixedFamilies.end(), base) != kFixedFamilies.end()) {
    if (base == "action" && spec.with_action) Unknown(name, "'action' already is the action features");
    spec.base = base;
    spec.dims = FixedDims(base);
  } else {
    const auto dash = base.rfind('-');
    const std::string family = dash == std::string::npos ? base : base.substr(0, dash);
    if (std::find(kOctreeFamilies.begin(), kOctreeFamilies.end(), family) == kOctreeFamilies.end()) Unknown(name, "");
    const std::string depth = dash == std::string::npos ? "" : base.substr(dash + 1);
    if (depth.empty() || depth.size() > 2 || !std::all_of(depth.begin(), depth.end(), ::isdigit)) {
      Unknown(name, family + " needs an octree depth, e.g. " + family + "-3");
    }
    const int levels = std::stoi(depth);
    if (levels < 1 || levels > kMaxOctreeLevels) {
      Unknown(name, "octree depth must be in 1.." + std::to_string(kMaxOctreeLevels));
    }
    spec.base = family;
    spec.levels = levels;
    spec.dims = 8 * OctreeCellCount(levels);
    base = family + "-" + std::to_string(levels);
  }
  spec.name = base + (spec.with_action ? suffix : "");
  if (spec.with_action) spec.dims += kActionDims;
  return spec;
}

const std::vector<std::string>& PaperDescriptorNames() {
  static const std::vector<std::string> kPaper = {
      "pfh-centroid+action", "pfh-contact", "gfpfh+action",       "grsd+action", "vfh-origin", "vfh-origin+action",
      "vfh-contact",         "vfh-contact+action", "agvfh",       "non-agsf+action", "agsf",   "omsegi-2",
      "omsegi-3",            "non-agosf-2+action", "agosf-2",     "non-agosf-3+action", "agosf-3"};
  return kPaper;
}

std::vector<DescriptorSpec> ParseDescriptorList(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream ss(list);
  std::string token;
  while (std::getline(ss, token, ',')) {
    token = Trim(token);
    if (token.empty()) continue;
    if (token == "paper") {
      names.insert(names.end(), PaperDescriptorNames().begin(), PaperDescriptorNames().end());
    } else {
      names.push_back(token);
    }
  }
  if (names.empty()) throw std::invalid_argument("descriptor list '" + list + "' names no descriptor");
  std::vector<DescriptorSpec> specs;
  std::set<std::string> seen;
  for (const auto& n : names) {
    DescriptorSpec spec = ParseDescriptorName(n);
    if (seen.insert(spec.name).second) specs.push_back(spec);
  }
  return specs;
}

std::vector<std::string> DescriptorCatalogue() {
  return {
      "pfh-centroid\t125\tPFH over the pair set, query = centroid with its mean normal",
      "pfh-contact\t125\tPFH over the pair set, query = contact point with the push vector",
      "gfpfh\t16\tPCL GFPFH over agpush's normal/curvature surface classes",
      "grsd\t21\tPCL GRSD, 2 cm radius",
      "vfh-origin\t308\tPCL VFH (<=1.10 binning), viewpoint = camera position",
      "vfh-contact\t308\tthe same, viewpoint = contact point",
      "agvfh\t308\taction-grounded VFH (paper Sec. II)",
      "agsf\t35\taction-grounded shape feature (reconstruction of [3])",
      "non-agsf\t35\tnon-grounded AGSF (origin at the centroid)",
      "omsegi-D\t8*sum(8^l, l<D)\tOMS-EGI, D levels (omsegi-2 72, omsegi-3 584)",
      "agosf-D\t8*sum(8^l, l<D)\taction-grounded octree shape features (agosf-2 72, agosf-3 584)",
      "non-agosf-D\t8*sum(8^l, l<D)\tnon-grounded AGOSF (origin at the centroid)",
      "action\t6\tcontact point and push vector in the table frame",
      "NAME+action\tdims+6\tany of the above but action, with the action features appended",
      "paper\t-\tthe 17 rows of Table II, in order",
  };
}

std::vector<std::string> FeatureNames(const DescriptorSpec& spec) {
  const std::string prefix = spec.base + (spec.levels > 0 ? "-" + std::to_string(spec.levels) : "");
  std::vector<std::string> names;
  if (spec.base == "pfh-centroid" || spec.base == "pfh-contact") names = PfhFeatureNames(prefix);
  else if (spec.base == "gfpfh") names = GfpfhFeatureNames(prefix);
  else if (spec.base == "grsd") names = GrsdFeatureNames(prefix);
  else if (spec.base == "vfh-origin" || spec.base == "vfh-contact" || spec.base == "agvfh") names = VfhFeatureNames(prefix);
  else if (spec.base == "agsf" || spec.base == "non-agsf") names = AgsfFeatureNames(prefix);
  else if (spec.base == "omsegi") names = OmsEgiFeatureNames(prefix, spec.levels);
  else if (spec.base == "agosf" || spec.base == "non-agosf") names = AgosfFeatureNames(prefix, spec.levels);
  else if (spec.base != "action") Unknown(spec.name, "");
  if (spec.with_action || spec.base == "action") {
    const auto action = ActionFeatureNames();
    names.insert(names.end(), action.begin(), action.end());
  }
  return names;
}

Eigen::VectorXf ComputeDescriptor(const DescriptorInput& input, const DescriptorSpec& spec,
                                  const DescriptorOptions& options) {
  Eigen::VectorXf v;
  const std::string& b = spec.base;
  if (b == "pfh-centroid") v = ComputePfh(input, PfhQuery::kCentroid, options.pfh);
  else if (b == "pfh-contact") v = ComputePfh(input, PfhQuery::kContact, options.pfh);
  else if (b == "gfpfh") v = ComputeGfpfh(input, options.gfpfh);
  else if (b == "grsd") v = ComputeGrsd(input, options.grsd);
  else if (b == "vfh-origin") v = ComputeVfh(input, VfhViewpoint::kCamera, options.vfh);
  else if (b == "vfh-contact") v = ComputeVfh(input, VfhViewpoint::kContact, options.vfh);
  else if (b == "agvfh") v = ComputeAgvfh(input, options.vfh);
  else if (b == "agsf") v = ComputeAgsf(input, Grounding::kAction);
  else if (b == "non-agsf") v = ComputeAgsf(input, Grounding::kCentroid);
  else if (b == "omsegi") v = ComputeOmsEgi(input, spec.levels);
  else if (b == "agosf") v = ComputeAgosf(input, spec.levels, Grounding::kAction, options.agosf);
  else if (b == "non-agosf") v = ComputeAgosf(input, spec.levels, Grounding::kCentroid, options.agosf);
  else if (b == "action") return ComputeActionFeatures(input);
  else Unknown(spec.name, "");
  if (!spec.with_action) return v;
  Eigen::VectorXf out(v.size() + kActionDims);
  out << v, ComputeActionFeatures(input);
  return out;
}

}  // namespace agpush::features
