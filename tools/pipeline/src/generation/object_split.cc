#include "agpush/pipeline/generation/object_split.h"

#include "agpush/base/files.h"
#include "agpush/sim/catalogue.h"
#include "agpush/yaml/yaml_reader.h"

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {

namespace fs = std::filesystem;

std::vector<std::string> ObjectSplit::Names(SplitSide side) const {
  std::vector<std::string> names;
  for (const auto& o : objects) {
    if (o.side == side) names.push_back(o.name);
  }
  return names;
}

ObjectSplit ParseObjectSplit(const std::string& text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = yaml::ParseYaml(text, source);
  const yaml::YamlReader r(source);
  if (!root.IsMap()) throw std::invalid_argument(source + ": an object split must be a mapping");
  r.CheckKeys(root, {"catalogue", "objects"}, "the split");
  ObjectSplit split;
  split.source = source;
  const YAML::Node catalogue_node = r.Required(root, "catalogue", "the split");
  split.catalogue = fs::absolute(fs::path(base_dir) / r.Scalar<std::string>(catalogue_node, "the split", "catalogue"))
                        .lexically_normal()
                        .string();
  sim::Catalogue catalogue;
  try {
    catalogue = sim::LoadCatalogue(split.catalogue);
  } catch (const std::exception& e) {
    r.Fail(catalogue_node, std::string("catalogue: ") + e.what());
  }
  const YAML::Node list = r.Required(root, "objects", "the split");
  if (!list.IsSequence() || list.size() == 0) r.Fail(list, "objects must be a non-empty list");
  std::set<std::string> seen;
  std::map<std::string, std::pair<SplitSide, std::string>> group_side;  // group -> (side, first object)
  for (const YAML::Node& n : list) {
    if (!n.IsMap()) r.Fail(n, "each object must be a mapping {object, kind, side, group}");
    r.CheckKeys(n, {"object", "kind", "side", "group"}, "objects");
    SplitObject o;
    o.name = r.Scalar<std::string>(r.Required(n, "object", "objects"), "objects", "object");
    const std::string context = "object '" + o.name + "'";
    if (!seen.insert(o.name).second) r.Fail(n, context + " is listed twice");
    const sim::ObjectSpec* spec = nullptr;
    for (const auto& c : catalogue.objects) {
      if (c.name == o.name) spec = &c;
    }
    if (!spec) r.Fail(n, context + " is not in the catalogue " + split.catalogue);
    o.kind = r.Scalar<std::string>(r.Required(n, "kind", context), context, "kind");
    if (o.kind != spec->kind) {
      r.Fail(n["kind"], context + ": kind '" + o.kind + "' differs from the catalogue's '" + spec->kind + "'");
    }
    const std::string side = r.Scalar<std::string>(r.Required(n, "side", context), context, "side");
    if (side != "train" && side != "test") r.Fail(n["side"], context + ": side must be train or test, got '" + side + "'");
    o.side = side == "train" ? SplitSide::kTrain : SplitSide::kTest;
    o.group = r.Scalar<std::string>(r.Required(n, "group", context), context, "group");
    const auto [it, fresh] = group_side.try_emplace(o.group, o.side, o.name);
    if (!fresh && it->second.first != o.side) {
      r.Fail(n["side"], context + ": group '" + o.group + "' is on both sides (object '" + it->second.second +
                            "' is " + (it->second.first == SplitSide::kTrain ? "train" : "test") + ")");
    }
    split.objects.push_back(o);
  }
  for (const SplitSide side : {SplitSide::kTrain, SplitSide::kTest}) {
    if (split.Names(side).empty()) {
      throw std::invalid_argument(source + ": no " + (side == SplitSide::kTrain ? "training" : "test") + " object");
    }
  }
  return split;
}

ObjectSplit LoadObjectSplit(const std::string& path) {
  return ParseObjectSplit(base::ReadTextFile(path, "object split"), path,
                          fs::absolute(fs::path(path)).parent_path().string());
}

}  // namespace agpush::pipeline
