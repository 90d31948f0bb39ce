#pragma once
/// @file
/// Every descriptor of the paper's Table II by name, in one registry that the
/// CLI, the learner and the sweeps share.
///
/// Names: pfh-centroid, pfh-contact, gfpfh, grsd, vfh-origin, vfh-contact,
/// agvfh, agsf, non-agsf, omsegi-D, agosf-D, non-agosf-D (D = octree levels,
/// 1..8) and action. Any of them but `action` takes a `+action` suffix that
/// appends the six action features. In lists, `paper` expands to the 17 rows
/// of Table II in the paper's order, and duplicates are dropped, keeping the
/// first.

#include "agpush/base/field_list.h"
#include "agpush/features/agosf.h"
#include "agpush/features/descriptor_input.h"
#include "agpush/features/gfpfh.h"
#include "agpush/features/grsd.h"
#include "agpush/features/pfh.h"
#include "agpush/features/vfh.h"

#include <string>
#include <vector>

namespace agpush::features {

/// Every tunable of every descriptor, with the defaults agpush documents.
struct DescriptorOptions {
  NormalOptions normals;
  PushActionOptions push;
  PfhOptions pfh;
  VfhOptions vfh;
  GrsdOptions grsd;
  GfpfhOptions gfpfh;
  AgosfOptions agosf;
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(normals));
    a->Visit(AGPUSH_NVP(push));
    a->Visit(AGPUSH_NVP(pfh));
    a->Visit(AGPUSH_NVP(vfh));
    a->Visit(AGPUSH_NVP(grsd));
    a->Visit(AGPUSH_NVP(gfpfh));
    a->Visit(AGPUSH_NVP(agosf));
  }
  void Validate() const;
};

/// Every option value as canonical text ("normals.k=9;push.contact_distance=0.015;..."),
/// for cache keys: equal text ⇔ equal descriptor values for the same input.
std::string OptionsFingerprint(const DescriptorOptions& options);

/// Bumped whenever any descriptor's values change for the same input, so
/// that feature caches keyed by it are invalidated.
constexpr int kDescriptorVersion = 1;

struct DescriptorSpec {
  std::string name;          ///< canonical name, e.g. "agosf-3+action"
  std::string base;          ///< family, e.g. "agosf"
  int levels = 0;            ///< octree levels for the octree families, else 0
  bool with_action = false;  ///< "+action" suffix
  int dims = 0;
};

/// Parses one name. Throws std::invalid_argument naming the unknown name.
DescriptorSpec ParseDescriptorName(const std::string& name);

/// Expands an octree depth range, "agosf-1..5" (also with +action), into
/// agosf-1, ..., agosf-5, by the same name grammar as ParseDescriptorName;
/// other names are returned as they are. Throws std::invalid_argument for an
/// empty range.
std::vector<std::string> ExpandDescriptorRange(const std::string& name);

/// Splits a comma-separated list, expands `paper`, drops duplicates (keeping
/// the first) and validates every name.
std::vector<DescriptorSpec> ParseDescriptorList(const std::string& list);

/// The 17 rows of Table II, in the paper's order.
const std::vector<std::string>& PaperDescriptorNames();

/// One line per family for `agpush describe --list`: "name<TAB>dims<TAB>what".
std::vector<std::string> DescriptorCatalogue();

std::vector<std::string> FeatureNames(const DescriptorSpec& spec);

Eigen::VectorXf ComputeDescriptor(const DescriptorInput& input, const DescriptorSpec& spec,
                                  const DescriptorOptions& options);

/// One spec's values, or why it failed (empty values then).
struct DescriptorOutcome {
  Eigen::VectorXf values;
  std::string failure;
};

/// Every spec of one sample, each equal bit for bit to ComputeDescriptor's,
/// with the work they have in common done once: a base descriptor with and
/// without `+action`, the PFH subsample and its pairs, the VFH shape bins, the
/// octree cells of each frame (at the deepest level asked for) and the
/// centroid in the action frame. A spec that fails does not stop the others.
std::vector<DescriptorOutcome> ComputeDescriptors(const DescriptorInput& input, const std::vector<DescriptorSpec>& specs,
                                                  const DescriptorOptions& options);

/// ComputeDescriptors' values; the first failure, in spec order, is thrown as
/// std::invalid_argument.
std::vector<Eigen::VectorXf> ComputeDescriptorsOrThrow(const DescriptorInput& input,
                                                       const std::vector<DescriptorSpec>& specs,
                                                       const DescriptorOptions& options);

}  // namespace agpush::features
