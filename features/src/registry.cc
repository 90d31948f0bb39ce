#include "agpush/features/registry.h"

#include "agpush/features/action_features.h"
#include "agpush/features/agsf.h"
#include "agpush/features/octree_cells.h"
#include "agpush/features/omsegi.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace agpush::features {
namespace {

// What several descriptors of one sample share, each part computed on first
// use. Octree cells are made once at the deepest level any spec asks for.
struct SharedWork {
  SharedWork(const DescriptorInput& input, const DescriptorOptions& descriptor_options)
      : in(input), options(descriptor_options) {}
  const DescriptorInput& in;
  const DescriptorOptions& options;
  int action_levels = 0, world_levels = 0;
  std::optional<PfhPairSet> pfh;
  std::optional<VfhShape> vfh;
  std::optional<Eigen::MatrixXi> action_cells, world_cells;
  std::optional<Eigen::Vector3f> centroid_A;
  std::optional<Eigen::VectorXf> action;

  const PfhPairSet& Pfh() {
    if (!pfh) pfh = CountPfhPairs(in, options.pfh);
    return *pfh;
  }
  const VfhShape& Vfh() {
    if (!vfh) vfh = ComputeVfhShape(in, options.vfh);
    return *vfh;
  }
  const Eigen::MatrixXi& ActionCells(int levels) {
    if (!action_cells) action_cells = AgosfCells(in, std::max(levels, action_levels));
    return *action_cells;
  }
  const Eigen::MatrixXi& WorldCells(int levels) {
    if (!world_cells) world_cells = OmsEgiCells(in, std::max(levels, world_levels));
    return *world_cells;
  }
  const Eigen::VectorXf& Action() {
    if (!action) action = ComputeActionFeatures(in);
    return *action;
  }
  Eigen::Vector3f Origin(Grounding g) {
    if (g == Grounding::kAction) return GroundingOrigin_A(in, g);
    if (!centroid_A) centroid_A = GroundingOrigin_A(in, Grounding::kCentroid);
    return *centroid_A;
  }
};

using Compute = Eigen::VectorXf (*)(int levels, SharedWork& work);

Eigen::VectorXf Pfh(SharedWork& w, PfhQuery q) {
  const auto [point, normal] = PfhQueryPoint(w.in, q);
  return PfhWithQuery(w.Pfh(), point, normal);
}
Eigen::VectorXf Agosf(int l, SharedWork& w, Grounding g) {
  return ComputeAgosf(w.in, w.ActionCells(l), l, w.Origin(g), w.options.agosf);
}
Eigen::VectorXf Agsf(SharedWork& w, Grounding g) { return ComputeAgsf(w.in, w.Origin(Grounding::kCentroid), w.Origin(g)); }

// One row per descriptor family: everything the registry knows of it.
struct Family {
  const char* name;
  bool octree;  ///< named "<name>-D", D octree levels
  int dims;     ///< fixed families only
  const char* help;
  std::vector<std::string> (*feature_names)(const std::string& prefix, int levels);
  Compute compute;
};

// In `agpush describe --list` order.
const std::vector<Family>& Families() {
  static const std::vector<Family> kFamilies = {
      {"pfh-centroid", false, kPfhDims, "PFH over the pair set, query = centroid with its mean normal",
       [](const std::string& p, int) { return PfhFeatureNames(p); },
       [](int, SharedWork& w) { return Pfh(w, PfhQuery::kCentroid); }},
      {"pfh-contact", false, kPfhDims, "PFH over the pair set, query = contact point with the push vector",
       [](const std::string& p, int) { return PfhFeatureNames(p); },
       [](int, SharedWork& w) { return Pfh(w, PfhQuery::kContact); }},
      {"gfpfh", false, kGfpfhDims, "PCL GFPFH over agpush's normal/curvature surface classes",
       [](const std::string& p, int) { return GfpfhFeatureNames(p); },
       [](int, SharedWork& w) { return ComputeGfpfh(w.in, w.options.gfpfh); }},
      {"grsd", false, kGrsdDims, "PCL GRSD, 2 cm radius", [](const std::string& p, int) { return GrsdFeatureNames(p); },
       [](int, SharedWork& w) { return ComputeGrsd(w.in, w.options.grsd); }},
      {"vfh-origin", false, kVfhDims, "PCL VFH (<=1.10 binning), viewpoint = camera position",
       [](const std::string& p, int) { return VfhFeatureNames(p); },
       [](int, SharedWork& w) { return ComputeVfh(w.in, w.Vfh(), VfhViewpoint::kCamera); }},
      {"vfh-contact", false, kVfhDims, "the same, viewpoint = contact point",
       [](const std::string& p, int) { return VfhFeatureNames(p); },
       [](int, SharedWork& w) { return ComputeVfh(w.in, w.Vfh(), VfhViewpoint::kContact); }},
      {"agvfh", false, kVfhDims, "action-grounded VFH (paper Sec. II)",
       [](const std::string& p, int) { return VfhFeatureNames(p); },
       [](int, SharedWork& w) { return ComputeAgvfh(w.in, w.options.vfh); }},
      {"agsf", false, kAgsfDims, "action-grounded shape feature (reconstruction of [3])",
       [](const std::string& p, int) { return AgsfFeatureNames(p); },
       [](int, SharedWork& w) { return Agsf(w, Grounding::kAction); }},
      {"non-agsf", false, kAgsfDims, "non-grounded AGSF (origin at the centroid)",
       [](const std::string& p, int) { return AgsfFeatureNames(p); },
       [](int, SharedWork& w) { return Agsf(w, Grounding::kCentroid); }},
      {"omsegi", true, 0, "OMS-EGI, D levels (omsegi-2 72, omsegi-3 584)", OmsEgiFeatureNames,
       [](int l, SharedWork& w) { return ComputeOmsEgi(w.in, w.WorldCells(l), l); }},
      {"agosf", true, 0, "action-grounded octree shape features (agosf-2 72, agosf-3 584)", AgosfFeatureNames,
       [](int l, SharedWork& w) { return Agosf(l, w, Grounding::kAction); }},
      {"non-agosf", true, 0, "non-grounded AGOSF (origin at the centroid)", AgosfFeatureNames,
       [](int l, SharedWork& w) { return Agosf(l, w, Grounding::kCentroid); }},
      {"action", false, kActionDims, "contact point and push vector in the table frame",
       [](const std::string&, int) { return std::vector<std::string>(); },
       [](int, SharedWork& w) { return ComputeActionFeatures(w.in); }},
  };
  return kFamilies;
}

[[noreturn]] void Unknown(const std::string& name, const std::string& why) {
  throw std::invalid_argument("unknown descriptor '" + name + "'" + (why.empty() ? "" : ": " + why) +
                              " (see `agpush describe --list`)");
}

const Family& FindFamily(const std::string& name, bool octree, const std::string& full_name) {
  for (const Family& f : Families()) {
    if (name == f.name && f.octree == octree) return f;
  }
  Unknown(full_name, "");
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

// Every field below is listed by hand; these fail to compile when a field is
// added to an options struct and not to the fingerprint, which would leave
// stale feature caches behind.
// The text is the field lists' (base::FingerprintText): "normals.k=9;push.contact_distance=...",
// exactly as it was written out by hand before, so existing caches stay valid.
std::string OptionsFingerprint(const DescriptorOptions& o) { return base::FingerprintText(o); }

namespace {

// The name grammar: BASE["+action"], BASE a fixed family or FAMILY-DEPTH.
constexpr const char* kActionSuffix = "+action";

// Splits off the "+action" suffix: {base, with_action}.
std::pair<std::string, bool> SplitAction(const std::string& name) {
  const std::string suffix = kActionSuffix;
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return {name.substr(0, name.size() - suffix.size()), true};
  }
  return {name, false};
}

bool AllDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

DescriptorSpec ParseDescriptorName(const std::string& name) {
  DescriptorSpec spec;
  const auto parts = SplitAction(name);
  std::string base = parts.first;
  spec.with_action = parts.second;
  const std::string suffix = kActionSuffix;
  const bool fixed = std::any_of(Families().begin(), Families().end(),
                                 [&](const Family& f) { return !f.octree && base == f.name; });
  if (fixed) {
    if (base == "action" && spec.with_action) Unknown(name, "'action' already is the action features");
    spec.base = base;
    spec.dims = FindFamily(base, false, name).dims;
  } else {
    const auto dash = base.rfind('-');
    const std::string family = dash == std::string::npos ? base : base.substr(0, dash);
    FindFamily(family, true, name);
    const std::string depth = dash == std::string::npos ? "" : base.substr(dash + 1);
    if (depth.size() > 2 || !AllDigits(depth)) {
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

std::vector<std::string> ExpandDescriptorRange(const std::string& name) {
  const auto [base, with_action] = SplitAction(name);  // not captured by a lambda (C++17)
  const auto dots = base.find("..");
  const auto dash = dots == std::string::npos ? std::string::npos : base.rfind('-', dots);
  if (dash == std::string::npos) return {name};
  const std::string lo_text = base.substr(dash + 1, dots - dash - 1), hi_text = base.substr(dots + 2);
  if (!AllDigits(lo_text) || !AllDigits(hi_text) || dash == 0) return {name};
  const int lo = std::stoi(lo_text), hi = std::stoi(hi_text);
  if (lo > hi) throw std::invalid_argument("descriptor range '" + name + "' is empty");
  std::vector<std::string> out;
  for (int d = lo; d <= hi; ++d) {
    out.push_back(base.substr(0, dash) + "-" + std::to_string(d) + (with_action ? kActionSuffix : ""));
  }
  return out;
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
  std::vector<std::string> lines;
  for (const Family& f : Families()) {
    lines.push_back(std::string(f.name) + (f.octree ? "-D\t8*sum(8^l, l<D)" : "\t" + std::to_string(f.dims)) + "\t" +
                    f.help);
  }
  lines.push_back("NAME+action\tdims+6\tany of the above but action, with the action features appended");
  lines.push_back("paper\t-\tthe 17 rows of Table II, in order");
  return lines;
}

std::vector<std::string> FeatureNames(const DescriptorSpec& spec) {
  const std::string prefix = spec.base + (spec.levels > 0 ? "-" + std::to_string(spec.levels) : "");
  std::vector<std::string> names = FindFamily(spec.base, spec.levels > 0, spec.name).feature_names(prefix, spec.levels);
  if (spec.with_action || spec.base == "action") {
    const auto action = ActionFeatureNames();
    names.insert(names.end(), action.begin(), action.end());
  }
  return names;
}

Eigen::VectorXf ComputeDescriptor(const DescriptorInput& input, const DescriptorSpec& spec,
                                  const DescriptorOptions& options) {
  return std::move(ComputeDescriptorsOrThrow(input, {spec}, options).front());
}

std::vector<Eigen::VectorXf> ComputeDescriptorsOrThrow(const DescriptorInput& input,
                                                       const std::vector<DescriptorSpec>& specs,
                                                       const DescriptorOptions& options) {
  std::vector<Eigen::VectorXf> values;
  for (auto& outcome : ComputeDescriptors(input, specs, options)) {
    if (!outcome.failure.empty()) throw std::invalid_argument(outcome.failure);
    values.push_back(std::move(outcome.values));
  }
  return values;
}

std::vector<DescriptorOutcome> ComputeDescriptors(const DescriptorInput& input, const std::vector<DescriptorSpec>& specs,
                                                  const DescriptorOptions& options) {
  SharedWork work(input, options);
  for (const auto& spec : specs) {
    if (spec.base == "omsegi") work.world_levels = std::max(work.world_levels, spec.levels);
    if (spec.base == "agosf" || spec.base == "non-agosf") work.action_levels = std::max(work.action_levels, spec.levels);
  }
  // A base descriptor with and without "+action" is computed once.
  std::map<std::pair<std::string, int>, DescriptorOutcome> bases;
  std::vector<DescriptorOutcome> out(specs.size());
  for (std::size_t s = 0; s < specs.size(); ++s) {
    const DescriptorSpec& spec = specs[s];
    const auto key = std::make_pair(spec.base, spec.levels);
    auto it = bases.find(key);
    if (it == bases.end()) {
      DescriptorOutcome base;
      try {
        base.values = FindFamily(spec.base, spec.levels > 0, spec.name).compute(spec.levels, work);
      } catch (const std::exception& e) {
        base.failure = e.what();
      }
      it = bases.emplace(key, std::move(base)).first;
    }
    out[s] = it->second;
    if (spec.with_action && out[s].failure.empty()) {
      out[s].values.conservativeResize(it->second.values.size() + kActionDims);
      out[s].values.tail(kActionDims) = work.Action();
    }
  }
  return out;
}

}  // namespace agpush::features
