#pragma once
/// @file
/// A split of a catalogue's objects into training and test objects, for
/// learning on objects never seen in training (scenarios/household-split.yaml):
///
/// ```yaml
/// catalogue: ../assets/household.yaml     # relative to this file
/// objects:                                # training objects in their nesting order
///   - {object: book_3, kind: book, side: train, group: book_1}
///   - {object: book_5, kind: book, side: test, group: book_5}
/// ```
///
/// `group` names the object's shape: scans of one shape (a colour variant, a
/// second copy) share it, and a group lies on one side only, so that no test
/// shape is trained on under another name. `kind` must be the catalogue's.
/// The training objects' order is their nesting order: a cell that trains on
/// N objects takes the first N.

#include <string>
#include <vector>

namespace agpush::pipeline {

enum class SplitSide { kTrain, kTest };

struct SplitObject {
  std::string name, kind, group;
  SplitSide side = SplitSide::kTrain;
};

struct ObjectSplit {
  std::string source;     ///< the file it was read from
  std::string catalogue;  ///< absolute path
  std::vector<SplitObject> objects;

  /// The names on one side, in file order.
  std::vector<std::string> Names(SplitSide side) const;
};

/// Reads and validates a split: unknown keys, an object listed twice or
/// missing from the catalogue, a kind other than the catalogue's, a side
/// other than train or test, a group on both sides, or a side with no
/// object are errors naming the file, line and object.
ObjectSplit LoadObjectSplit(const std::string& path);
ObjectSplit ParseObjectSplit(const std::string& text, const std::string& source, const std::string& base_dir);

}  // namespace agpush::pipeline
