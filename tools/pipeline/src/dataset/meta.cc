#include "agpush/pipeline/dataset/meta.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/yaml/yaml_reader.h"

#include <ctime>
#include <limits>
#include <stdexcept>

namespace agpush::pipeline {

bool DatasetMeta::SameDatasetAs(const DatasetMeta& o) const { return DifferenceFrom(o).empty(); }

std::string DatasetMeta::DifferenceFrom(const DatasetMeta& o) const {
  // The resolved scenario includes the seed: name the simpler difference first.
  if (seed != o.seed) return "seed " + std::to_string(seed) + " vs " + std::to_string(o.seed);
  if (count != o.count) return "count " + std::to_string(count) + " vs " + std::to_string(o.count);
  if (shard_count != o.shard_count || shard_index != o.shard_index) {
    return "shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) + " vs " +
           std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
  }
  if (layout != o.layout) return "layout " + ToString(layout) + " vs " + ToString(o.layout);
  if (pack_size != o.pack_size && layout == StorageLayout::kTar) {
    return "pack size " + std::to_string(pack_size) + " vs " + std::to_string(o.pack_size);
  }
  if (shard_by_packs != o.shard_by_packs) return "shards by " + ShardRule() + " vs by " + o.ShardRule();
  if (depth != o.depth) return std::string("depth ") + (depth ? "on" : "off") + " vs " + (o.depth ? "on" : "off");
  if (source != o.source) return "source " + source + " vs " + o.source;
  if (depth_png_encoder != o.depth_png_encoder || depth_png_level != o.depth_png_level) {
    auto png = [](const DatasetMeta& m) {
      return m.depth_png_encoder.empty() ? std::string("(none recorded)")
                                         : m.depth_png_encoder + " level " + std::to_string(m.depth_png_level);
    };
    return "depth PNG encoder " + png(*this) + " vs " + png(o);
  }
  if (features != o.features || features_options != o.features_options) {
    auto list = [](const DatasetMeta& m) {
      std::string s;
      for (const auto& f : m.features) s += (s.empty() ? "" : ",") + f;
      return s.empty() ? std::string("none") : s + " (options " + m.features_options + ")";
    };
    return "features " + list(*this) + " vs " + list(o);
  }
  if (scenario_hash != o.scenario_hash) return "scenario (hash " + scenario_hash + " vs " + o.scenario_hash + ")";
  return "";
}

std::string UtcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void WriteDatasetMeta(const std::string& path, const DatasetMeta& m) {
  YAML::Node root;
  root["format"] = "agpush-dataset 1";
  root["agpush_version"] = m.agpush_version;
  root["git_describe"] = m.git_describe;
  root["created"] = m.created;
  root["scenario_file"] = m.scenario_file;
  root["scenario_hash"] = m.scenario_hash;
  root["seed"] = m.seed;
  root["count"] = m.count;
  root["layout"] = ToString(m.layout);
  if (m.layout == StorageLayout::kTar) root["pack_size"] = m.pack_size;
  root["shard"]["index"] = m.shard_index;
  root["shard"]["count"] = m.shard_count;
  root["shard"]["by"] = m.ShardRule();
  root["shard"].SetStyle(YAML::EmitterStyle::Flow);
  root["depth"] = m.depth;
  if (!m.depth_png_encoder.empty()) {
    root["depth_png"]["encoder"] = m.depth_png_encoder;
    root["depth_png"]["level"] = m.depth_png_level;
    root["depth_png"].SetStyle(YAML::EmitterStyle::Flow);
  }
  if (!m.features.empty()) {
    YAML::Node f;
    f.SetStyle(YAML::EmitterStyle::Flow);
    for (const auto& d : m.features) f["descriptors"].push_back(d);
    f["options"] = m.features_options;
    root["features"] = f;
  }
  root["source"] = m.source;
  if (m.camera) {
    YAML::Node c;
    c.SetStyle(YAML::EmitterStyle::Flow);
    c["width"] = m.camera->width;
    c["height"] = m.camera->height;
    c["fx"] = m.camera->fx;
    c["fy"] = m.camera->fy;
    c["cx"] = m.camera->cx;
    c["cy"] = m.camera->cy;
    root["camera"] = c;
  }
  root["scenario"] = m.scenario_yaml.empty() ? YAML::Node() : YAML::Load(m.scenario_yaml);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  base::WriteFileAtomically(path, std::string(out.c_str()) + "\n");
}

namespace {

const char* const kContext = "dataset.yaml";

// The provenance strings, seed and count; all required.
void ReadIdentity(const yaml::YamlReader& r, const YAML::Node& root, DatasetMeta& m) {
  const std::string c = kContext;
  m.agpush_version = r.Scalar<std::string>(r.Required(root, "agpush_version", c), c, "agpush_version");
  m.git_describe = r.Scalar<std::string>(r.Required(root, "git_describe", c), c, "git_describe");
  m.created = r.Scalar<std::string>(r.Required(root, "created", c), c, "created");
  m.scenario_file = r.Scalar<std::string>(r.Required(root, "scenario_file", c), c, "scenario_file");
  m.scenario_hash = r.Scalar<std::string>(r.Required(root, "scenario_hash", c), c, "scenario_hash");
  m.seed = r.Scalar<std::uint64_t>(r.Required(root, "seed", c), c, "seed");
  m.count = r.Integer<std::int64_t>(r.Required(root, "count", c), c, "count", 0, std::numeric_limits<std::int64_t>::max());
}

// The shard, layout and pack size, which constrain one another; returns the
// shard node for the range check made last.
YAML::Node ReadStorage(const yaml::YamlReader& r, const YAML::Node& root, DatasetMeta& m) {
  const std::string c = kContext;
  const YAML::Node shard = r.Required(root, "shard", c);
  r.CheckKeys(shard, {"index", "count", "by"}, "shard");
  m.shard_index = r.Scalar<int>(r.Required(shard, "index", "shard"), "shard", "index");
  m.shard_count = r.Scalar<int>(r.Required(shard, "count", "shard"), "shard", "count");
  // Datasets written before the records existed are files sharded by ids.
  if (root["layout"]) {
    try {
      m.layout = StorageLayoutFromString(r.Scalar<std::string>(root["layout"], c, "layout"), "layout");
    } catch (const std::invalid_argument& e) {
      r.Fail(root["layout"], e.what());
    }
  }
  if (shard["by"]) {
    const std::string by = r.Scalar<std::string>(shard["by"], "shard", "by");
    if (by != "ids" && by != "packs") r.Fail(shard["by"], "shard: by must be ids or packs, got '" + by + "'");
    m.shard_by_packs = by == "packs";
  }
  if (root["pack_size"]) {
    m.pack_size = r.Integer<std::int64_t>(root["pack_size"], c, "pack_size", 1, kMaxSamplesPerPack);
  }
  if (m.layout == StorageLayout::kTar && !m.shard_by_packs) r.Fail(shard, "shard: a tar-layout dataset is sharded by packs");
  return shard;
}

// The optional depth_png and features records.
void ReadStoredFormats(const yaml::YamlReader& r, const YAML::Node& root, DatasetMeta& m) {
  if (const YAML::Node png = root["depth_png"]) {
    r.CheckKeys(png, {"encoder", "level"}, "depth_png");
    m.depth_png_encoder = r.Scalar<std::string>(r.Required(png, "encoder", "depth_png"), "depth_png", "encoder");
    m.depth_png_level = r.Scalar<int>(r.Required(png, "level", "depth_png"), "depth_png", "level");
  }
  if (const YAML::Node f = root["features"]) {
    r.CheckKeys(f, {"descriptors", "options"}, "features");
    const YAML::Node list = r.Required(f, "descriptors", "features");
    if (!list.IsSequence()) r.Fail(list, "features: descriptors must be a list");
    for (const auto& d : list) m.features.push_back(r.Scalar<std::string>(d, "features", "descriptors"));
    m.features_options = r.Scalar<std::string>(r.Required(f, "options", "features"), "features", "options");
  }
}

DatasetMeta::Pinhole ReadCamera(const yaml::YamlReader& r, const YAML::Node& cam) {
  r.CheckKeys(cam, {"width", "height", "fx", "fy", "cx", "cy"}, "camera");
  DatasetMeta::Pinhole p;
  p.width = r.Integer<int>(r.Required(cam, "width", "camera"), "camera", "width", 1, kMaxImageSize);
  p.height = r.Integer<int>(r.Required(cam, "height", "camera"), "camera", "height", 1, kMaxImageSize);
  p.fx = r.Number(r.Required(cam, "fx", "camera"), "camera", "fx");
  p.fy = r.Number(r.Required(cam, "fy", "camera"), "camera", "fy");
  p.cx = r.Number(r.Required(cam, "cx", "camera"), "camera", "cx");
  p.cy = r.Number(r.Required(cam, "cy", "camera"), "camera", "cy");
  if (!(p.fx > 0)) r.Fail(cam["fx"], "camera: fx must be > 0");
  if (!(p.fy > 0)) r.Fail(cam["fy"], "camera: fy must be > 0");
  return p;
}

}  // namespace

// The records are read in file order, so that the first error reported is
// the first one in the file.
DatasetMeta ReadDatasetMeta(const std::string& path) {
  const YAML::Node root = yaml::ParseYaml(base::ReadTextFile(path, "dataset"), path);
  const yaml::YamlReader r(path);
  r.CheckKeys(root, {"format", "agpush_version", "git_describe", "created", "scenario_file", "scenario_hash", "seed",
                     "count", "layout", "pack_size", "shard", "depth", "depth_png", "features", "source", "camera", "scenario"},
              "dataset.yaml");
  const std::string c = kContext;
  if (r.Scalar<std::string>(r.Required(root, "format", c), c, "format") != "agpush-dataset 1") {
    r.Fail(root["format"], "format: expected 'agpush-dataset 1'");
  }
  DatasetMeta m;
  ReadIdentity(r, root, m);
  const YAML::Node shard = ReadStorage(r, root, m);
  m.depth = r.Scalar<bool>(r.Required(root, "depth", c), c, "depth");
  ReadStoredFormats(r, root, m);
  if (root["source"]) m.source = r.Scalar<std::string>(root["source"], c, "source");
  if (const YAML::Node cam = root["camera"]) m.camera = ReadCamera(r, cam);
  if (root["scenario"] && !root["scenario"].IsNull()) {
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << root["scenario"];
    m.scenario_yaml = std::string(out.c_str()) + "\n";
  }
  if (m.shard_count < 1 || m.shard_index < 0 || m.shard_index >= m.shard_count) {
    r.Fail(shard, "shard: index must be in [0, count)");
  }
  return m;
}

}  // namespace agpush::pipeline
