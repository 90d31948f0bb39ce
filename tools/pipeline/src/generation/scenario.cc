#include "agpush/pipeline/generation/scenario.h"

#include "agpush/pipeline/generation/assets.h"
#include "agpush/base/names.h"
#include "agpush/base/hash.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/generation/seeds.h"
#include "agpush/yaml/yaml_reader.h"

#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using yaml::YamlReader;

namespace {

// labels.classes: a list of label names (LabelThresholds::Validate checks
// which and how many).
std::vector<sim::Label> LabelClasses(const YamlReader& r, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) r.Fail(n, "labels: classes must be a non-empty list of labels");
  std::vector<sim::Label> out;
  for (const YAML::Node& item : n) {
    try {
      out.push_back(sim::LabelFromString(r.Scalar<std::string>(item, "labels", "classes")));
    } catch (const std::invalid_argument& e) {
      r.Fail(item, std::string("labels: classes: ") + e.what());
    }
  }
  return out;
}


Range ReadRange(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& what) {
  if (n.IsScalar()) {
    const double v = r.Number(n, context, what);
    return {v, v};
  }
  if (!n.IsSequence() || n.size() != 2) r.Fail(n, context + ": " + what + " must be a number or a range [lo, hi]");
  const Range range{r.Number(n[0], context, what), r.Number(n[1], context, what)};
  if (range.lo > range.hi) r.Fail(n, context + ": " + what + " must have lo <= hi, got [" + base::FormatG9(range.lo) +
                                         ", " + base::FormatG9(range.hi) + "]");
  return range;
}

double Positive(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& what,
                bool allow_zero) {
  const double v = r.Number(n, context, what);
  if (allow_zero ? v < 0 : v <= 0) r.Fail(n, context + ": " + what + " must be " + (allow_zero ? ">= 0" : "> 0") + ", got " + n.Scalar());
  return v;
}

void RequirePositive(const YamlReader& r, const YAML::Node& n, const Range& range, const std::string& context,
                     const std::string& what) {
  if (range.lo <= 0) r.Fail(n, context + ": " + what + " must be > 0, got " + base::FormatG9(range.lo));
}

void ReadStart(const YamlReader& r, const YAML::Node& n, const std::string& context, StartRanges* s) {
  r.CheckKeys(n, {"x", "y", "yaw_deg"}, context);
  if (n["x"]) s->x = ReadRange(r, n["x"], context, "x");
  if (n["y"]) s->y = ReadRange(r, n["y"], context, "y");
  if (n["yaw_deg"]) s->yaw_deg = ReadRange(r, n["yaw_deg"], context, "yaw_deg");
}

void ReadPush(const YamlReader& r, const YAML::Node& n, const std::string& context, PushRanges* p) {
  r.CheckKeys(n, {"speed", "distance_past_contact", "approach_distance", "direction_jitter_deg", "lateral_jitter",
                  "vertical_jitter", "tracker_jitter", "tracker_offset"},
              context);
  if (n["speed"]) {
    p->speed = ReadRange(r, n["speed"], context, "speed");
    RequirePositive(r, n["speed"], p->speed, context, "speed");
  }
  if (n["distance_past_contact"]) {
    p->distance_past_contact = ReadRange(r, n["distance_past_contact"], context, "distance_past_contact");
    RequirePositive(r, n["distance_past_contact"], p->distance_past_contact, context, "distance_past_contact");
  }
  if (n["approach_distance"]) p->approach_distance = Positive(r, n["approach_distance"], context, "approach_distance", true);
  if (n["direction_jitter_deg"]) {
    p->direction_jitter_deg = Positive(r, n["direction_jitter_deg"], context, "direction_jitter_deg", true);
    if (p->direction_jitter_deg > 45) r.Fail(n["direction_jitter_deg"], context + ": direction_jitter_deg must be <= 45");
  }
  if (n["lateral_jitter"]) p->lateral_jitter = Positive(r, n["lateral_jitter"], context, "lateral_jitter", true);
  if (n["vertical_jitter"]) p->vertical_jitter = Positive(r, n["vertical_jitter"], context, "vertical_jitter", true);
  if (n["tracker_jitter"]) p->tracker_jitter = Positive(r, n["tracker_jitter"], context, "tracker_jitter", true);
  if (n["tracker_offset"]) p->tracker_offset = r.Vector3(n["tracker_offset"], context, "tracker_offset");
}

void ReadRandomisation(const YamlReader& r, const YAML::Node& n, const std::string& context, Randomisation* d) {
  r.CheckKeys(n, {"friction", "mass", "scale"}, context);
  for (auto [key, range] : {std::pair{"friction", &d->friction}, {"mass", &d->mass}, {"scale", &d->scale}}) {
    if (!n[key]) continue;
    *range = ReadRange(r, n[key], context, key);
    RequirePositive(r, n[key], *range, context, key);
  }
}

void ReadDistractors(const YamlReader& r, const YAML::Node& n, const std::string& context,
                     const sim::Catalogue& catalogue, DistractorRanges* d) {
  r.CheckKeys(n, {"count", "objects", "gap"}, context);
  if (n["count"]) {
    const Range c = ReadRange(r, n["count"], context, "count");
    if (c.lo < 0 || c.hi > 8 || c.lo != std::floor(c.lo) || c.hi != std::floor(c.hi))
      r.Fail(n["count"], context + ": count must be whole numbers in 0..8");
    d->count_lo = static_cast<int>(c.lo);
    d->count_hi = static_cast<int>(c.hi);
  }
  if (n["objects"]) {
    if (!n["objects"].IsSequence() || n["objects"].size() == 0) r.Fail(n["objects"], context + ": objects must be a non-empty list");
    d->objects.clear();
    for (const YAML::Node& o : n["objects"]) {
      d->objects.push_back(r.Scalar<std::string>(o, context, "objects"));
      const sim::ObjectSpec* spec = nullptr;
      try {
        spec = &catalogue.Find(d->objects.back());
      } catch (const std::invalid_argument& e) {
        r.Fail(o, context + ": " + e.what());
      }
      if (spec->UsablePoses().empty()) {
        r.Fail(o, context + ": object '" + spec->name + "' has no usable pose in the catalogue");
      }
      if (spec->procedural) r.Fail(o, context + ": object '" + spec->name + "' is procedural; distractors have meshes");
    }
  }
  if (n["gap"]) {
    d->gap = ReadRange(r, n["gap"], context, "gap");
    RequirePositive(r, n["gap"], d->gap, context, "gap");
  }
  if (d->count_hi > 0 && d->objects.empty()) r.Fail(n, context + ": objects must name the distractors to draw from");
}

// Overrides of a group or mixture object: start / push / randomisation / distractors.
void ReadOverrides(const YamlReader& r, const YAML::Node& n, const std::string& context,
                   const sim::Catalogue& catalogue, SampleRanges* s) {
  if (n["start"]) ReadStart(r, n["start"], context + ": start", &s->start);
  if (n["push"]) ReadPush(r, n["push"], context + ": push", &s->push);
  if (n["randomisation"]) ReadRandomisation(r, n["randomisation"], context + ": randomisation", &s->randomisation);
  if (n["distractors"]) ReadDistractors(r, n["distractors"], context + ": distractors", catalogue, &s->distractors);
}

const sim::RestingPose& CheckObjectPose(const YamlReader& r, const YAML::Node& at, const sim::Catalogue& catalogue,
                                        const std::string& object, const std::string& pose, const std::string& context) {
  const sim::RestingPose* found = nullptr;
  try {
    found = &catalogue.Find(object).FindPose(pose);
  } catch (const std::invalid_argument& e) {
    r.Fail(at, context + ": " + e.what());
  }
  if (!found->usable) {
    r.Fail(at, context + ": object '" + object + "': pose '" + pose + "' is marked unusable in the catalogue (" +
                   found->reason + ")");
  }
  return *found;
}

sim::PushCategory ReadCategory(const YamlReader& r, const YAML::Node& key, const std::string& context) {
  try {
    return sim::PushCategoryFromString(key.as<std::string>());
  } catch (const std::invalid_argument& e) {
    r.Fail(key, context + ": " + e.what());
  }
}

void ReadSamples(const YamlReader& r, const YAML::Node& list, const sim::Catalogue& catalogue, Scenario* s) {
  if (!list.IsSequence() || list.size() == 0) r.Fail(list, "samples must be a non-empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string context = "samples[" + std::to_string(i) + "]";
    r.CheckKeys(n, {"object", "pose", "pushes", "start", "push", "randomisation", "distractors"}, context);
    SampleGroup g;
    g.object = r.Scalar<std::string>(r.Required(n, "object", context), context, "object");
    g.pose = r.Scalar<std::string>(r.Required(n, "pose", context), context, "pose");
    CheckObjectPose(r, n["object"], catalogue, g.object, g.pose, context);
    const YAML::Node pushes = r.Required(n, "pushes", context);
    if (!pushes.IsMap() || pushes.size() == 0) r.Fail(pushes, context + ": pushes must map categories to counts");
    std::map<int, int> counts;
    for (const auto& kv : pushes) {
      const sim::PushCategory c = ReadCategory(r, kv.first, context + ": pushes");
      const int count = r.Scalar<int>(kv.second, context + ": pushes", kv.first.as<std::string>());
      if (count < 0) r.Fail(kv.second, context + ": pushes: counts must be >= 0, got " + std::to_string(count));
      if (counts.count(static_cast<int>(c))) r.Fail(kv.first, context + ": pushes: duplicate category");
      counts[static_cast<int>(c)] = count;
    }
    std::vector<sim::PushCategory> order(sim::AllPushCategories().begin(), sim::AllPushCategories().end());
    order.push_back(sim::PushCategory::kRandom);
    for (sim::PushCategory c : order) {
      if (counts.count(static_cast<int>(c)) && counts[static_cast<int>(c)] > 0) g.pushes.push_back({c, counts[static_cast<int>(c)]});
    }
    g.ranges = s->defaults;
    ReadOverrides(r, n, context, catalogue, &g.ranges);
    s->samples.push_back(std::move(g));
  }
}

void ReadMixture(const YamlReader& r, const YAML::Node& n, const sim::Catalogue& catalogue, Scenario* s) {
  r.CheckKeys(n, {"count", "objects", "categories"}, "mixture");
  Mixture m;
  m.count = r.Scalar<std::int64_t>(r.Required(n, "count", "mixture"), "mixture", "count");
  if (m.count <= 0) r.Fail(n["count"], "mixture: count must be > 0");
  const YAML::Node objects = r.Required(n, "objects", "mixture");
  if (!objects.IsSequence() || objects.size() == 0) r.Fail(objects, "mixture: objects must be a non-empty list");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const YAML::Node o = objects[i];
    const std::string context = "mixture: objects[" + std::to_string(i) + "]";
    r.CheckKeys(o, {"object", "weight", "poses", "start", "push", "randomisation", "distractors"}, context);
    MixtureObject mo;
    mo.object = r.Scalar<std::string>(r.Required(o, "object", context), context, "object");
    if (o["weight"]) mo.weight = Positive(r, o["weight"], context, "weight", false);
    const YAML::Node poses = r.Required(o, "poses", context);
    if (!poses.IsMap() || poses.size() == 0) r.Fail(poses, context + ": poses must map pose names to weights");
    for (const auto& kv : poses) {
      const std::string pose = kv.first.as<std::string>();
      CheckObjectPose(r, kv.first, catalogue, mo.object, pose, context);
      mo.poses.push_back({pose, Positive(r, kv.second, context + ": poses", pose, false)});
    }
    mo.ranges = s->defaults;
    ReadOverrides(r, o, context, catalogue, &mo.ranges);
    m.objects.push_back(std::move(mo));
  }
  const YAML::Node categories = r.Required(n, "categories", "mixture");
  if (!categories.IsMap() || categories.size() == 0) r.Fail(categories, "mixture: categories must map names to weights");
  for (const auto& kv : categories) {
    m.categories.push_back({ReadCategory(r, kv.first, "mixture: categories"),
                            Positive(r, kv.second, "mixture: categories", kv.first.as<std::string>(), false)});
  }
  s->mixture = std::move(m);
}

// Uniform doubles from the top 53 bits: the same on every standard library.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}
double Draw(std::mt19937_64& rng, const Range& r) { return Uniform(rng, r.lo, r.hi); }

template <typename T>
const T& Choose(std::mt19937_64& rng, const std::vector<std::pair<T, double>>& weighted) {
  double total = 0;
  for (const auto& w : weighted) total += w.second;
  double u = Uniform(rng, 0, total);
  for (const auto& w : weighted) {
    if (u < w.second) return w.first;
    u -= w.second;
  }
  return weighted.back().first;
}

YAML::Node Num(double v) { return YAML::Node(base::FormatShortest(v)); }

YAML::Node RangeNode(const Range& r) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  n.push_back(Num(r.lo));
  n.push_back(Num(r.hi));
  return n;
}

YAML::Node RangesNode(const SampleRanges& s) {
  YAML::Node n;
  n["start"]["x"] = RangeNode(s.start.x);
  n["start"]["y"] = RangeNode(s.start.y);
  n["start"]["yaw_deg"] = RangeNode(s.start.yaw_deg);
  n["push"]["speed"] = RangeNode(s.push.speed);
  n["push"]["distance_past_contact"] = RangeNode(s.push.distance_past_contact);
  n["push"]["approach_distance"] = Num(s.push.approach_distance);
  n["push"]["direction_jitter_deg"] = Num(s.push.direction_jitter_deg);
  n["push"]["lateral_jitter"] = Num(s.push.lateral_jitter);
  n["push"]["vertical_jitter"] = Num(s.push.vertical_jitter);
  n["push"]["tracker_jitter"] = Num(s.push.tracker_jitter);
  YAML::Node offset(YAML::NodeType::Sequence);
  offset.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) offset.push_back(Num(s.push.tracker_offset[i]));
  n["push"]["tracker_offset"] = offset;
  n["randomisation"]["friction"] = RangeNode(s.randomisation.friction);
  n["randomisation"]["mass"] = RangeNode(s.randomisation.mass);
  n["randomisation"]["scale"] = RangeNode(s.randomisation.scale);
  if (s.distractors.count_hi > 0) {  // only then: scenarios without clutter keep their hash
    YAML::Node count(YAML::NodeType::Sequence);
    count.SetStyle(YAML::EmitterStyle::Flow);
    count.push_back(s.distractors.count_lo);
    count.push_back(s.distractors.count_hi);
    n["distractors"]["count"] = count;
    YAML::Node objects(YAML::NodeType::Sequence);
    objects.SetStyle(YAML::EmitterStyle::Flow);
    for (const std::string& o : s.distractors.objects) objects.push_back(o);
    n["distractors"]["objects"] = objects;
    n["distractors"]["gap"] = RangeNode(s.distractors.gap);
  }
  return n;
}

}  // namespace

std::int64_t Scenario::count() const {
  if (mixture) return mixture->count;
  std::int64_t n = 0;
  for (const auto& g : samples)
    for (const auto& p : g.pushes) n += p.second;
  return n;
}

Scenario ParseScenario(const std::string& text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = yaml::ParseYaml(text, source);
  const YamlReader r(source);
  if (!root.IsMap()) throw std::invalid_argument(source + ": a scenario must be a mapping");
  r.CheckKeys(root, {"name", "description", "seed", "catalogue", "samples", "mixture", "start", "push", "physics",
                     "labels", "randomisation", "camera", "noise", "distractors"},
              "the scenario");
  Scenario s;
  s.source = source;
  s.name = r.Scalar<std::string>(r.Required(root, "name", "the scenario"), "the scenario", "name");
  if (!base::IsPlainName(s.name)) r.Fail(root["name"], "name must match [A-Za-z0-9_-]+, got '" + s.name + "'");
  if (root["seed"]) s.seed = r.Scalar<std::uint64_t>(root["seed"], "the scenario", "seed");
  s.catalogue = root["catalogue"]
                    ? fs::absolute(fs::path(base_dir) / r.Scalar<std::string>(root["catalogue"], "the scenario", "catalogue"))
                          .lexically_normal()
                          .string()
                    : (fs::path(AssetsDir()) / "objects.yaml").string();
  sim::Catalogue catalogue;
  try {
    catalogue = sim::LoadCatalogue(s.catalogue);
  } catch (const std::exception& e) {
    if (root["catalogue"]) r.Fail(root["catalogue"], std::string("catalogue: ") + e.what());
    throw;
  }

  if (root["start"]) ReadStart(r, root["start"], "start", &s.defaults.start);
  if (root["push"]) ReadPush(r, root["push"], "push", &s.defaults.push);
  if (root["randomisation"]) ReadRandomisation(r, root["randomisation"], "randomisation", &s.defaults.randomisation);
  if (root["distractors"]) ReadDistractors(r, root["distractors"], "distractors", catalogue, &s.defaults.distractors);
  if (root["physics"]) {
    r.CheckKeys(root["physics"], {"time_step"}, "physics");
    if (root["physics"]["time_step"]) {
      s.time_step = Positive(r, root["physics"]["time_step"], "physics", "time_step", false);
      const double per_record = 1.0 / (60.0 * s.time_step);
      if (std::abs(per_record - std::round(per_record)) > 1e-6 || std::round(per_record) < 1) {
        r.Fail(root["physics"]["time_step"], "physics: time_step must divide 1/60 s (the 60 Hz recording), got " +
                                                 root["physics"]["time_step"].Scalar());
      }
    }
  }
  if (root["labels"]) {
    const YAML::Node n = root["labels"];
    if (n["topple_tilt_deg"]) r.Fail(n["topple_tilt_deg"], kRetiredToppleTilt);
    r.CheckKeys(n, {"rest_face_tilt_deg", "rotate_yaw_deg", "min_translation", "classes", "roll_deg",
                    "roll_height_tolerance"}, "labels");
    if (n["classes"]) s.labels.classes = LabelClasses(r, n["classes"]);
    if (n["roll_deg"]) s.labels.roll_deg = r.Number(n["roll_deg"], "labels", "roll_deg");
    if (n["roll_height_tolerance"])
      s.labels.roll_height_tolerance = r.Number(n["roll_height_tolerance"], "labels", "roll_height_tolerance");
    if (n["rest_face_tilt_deg"]) s.labels.rest_face_tilt_deg = r.Number(n["rest_face_tilt_deg"], "labels", "rest_face_tilt_deg");
    if (n["rotate_yaw_deg"]) s.labels.rotate_yaw_deg = r.Number(n["rotate_yaw_deg"], "labels", "rotate_yaw_deg");
    if (n["min_translation"]) s.labels.min_translation = r.Number(n["min_translation"], "labels", "min_translation");
    try {
      s.labels.Validate();
    } catch (const std::invalid_argument& e) {
      r.Fail(n, std::string("labels: ") + e.what());
    }
  }
  if (root["camera"]) {
    const YAML::Node n = root["camera"];
    r.CheckKeys(n, {"height", "look_at_distance", "intrinsics"}, "camera");
    if (n["height"]) s.camera.height = Positive(r, n["height"], "camera", "height", false);
    if (n["look_at_distance"]) s.camera.look_at_distance = Positive(r, n["look_at_distance"], "camera", "look_at_distance", false);
    if (n["intrinsics"]) {
      const YAML::Node k = n["intrinsics"];
      r.CheckKeys(k, {"width", "height", "fx", "fy", "cx", "cy", "near", "far"}, "camera: intrinsics");
      const std::string c = "camera: intrinsics";
      if (k["width"]) s.camera.intrinsics.width = r.Scalar<int>(k["width"], c, "width");
      if (k["height"]) s.camera.intrinsics.height = r.Scalar<int>(k["height"], c, "height");
      if (k["fx"]) s.camera.intrinsics.fx = Positive(r, k["fx"], c, "fx", false);
      if (k["fy"]) s.camera.intrinsics.fy = Positive(r, k["fy"], c, "fy", false);
      if (k["cx"]) s.camera.intrinsics.cx = r.Number(k["cx"], c, "cx");
      if (k["cy"]) s.camera.intrinsics.cy = r.Number(k["cy"], c, "cy");
      if (k["near"]) s.camera.intrinsics.near = Positive(r, k["near"], c, "near", false);
      if (k["far"]) s.camera.intrinsics.far = Positive(r, k["far"], c, "far", false);
      if (s.camera.intrinsics.width <= 0 || s.camera.intrinsics.height <= 0) r.Fail(k, c + ": width and height must be > 0");
      if (s.camera.intrinsics.near >= s.camera.intrinsics.far) r.Fail(k, c + ": near must be < far");
    }
  }
  if (root["noise"]) {
    const YAML::Node n = root["noise"];
    r.CheckKeys(n, {"model", "scale"}, "noise");
    if (n["model"]) {
      const std::string model = r.Scalar<std::string>(n["model"], "noise", "model");
      const auto names = sim::NoiseModelNames();
      if (std::find(names.begin(), names.end(), model) == names.end()) {
        r.Fail(n["model"], "noise: model must be " + base::JoinAlternatives(names) + ", got '" + model + "'");
      }
      s.noise.model = sim::NoiseModelFromString(model);
    }
    if (n["scale"]) s.noise.scale = Positive(r, n["scale"], "noise", "scale", true);
  }

  const bool has_samples = static_cast<bool>(root["samples"]), has_mixture = static_cast<bool>(root["mixture"]);
  if (has_samples == has_mixture) r.Fail(root, "the scenario needs exactly one of 'samples' and 'mixture'");
  if (has_samples) ReadSamples(r, root["samples"], catalogue, &s);
  else ReadMixture(r, root["mixture"], catalogue, &s);
  if (s.count() <= 0) r.Fail(root, "the scenario generates no sample");
  return s;
}

Scenario LoadScenario(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such scenario file");
  return ParseScenario(base::ReadTextFile(path, "scenario"), path,
                       fs::absolute(path).parent_path().string());
}

std::string ResolvedScenarioYaml(const Scenario& s) {
  YAML::Node root;
  root["name"] = s.name;
  root["seed"] = s.seed;
  root["catalogue"] = s.catalogue;
  if (s.mixture) {
    YAML::Node m;
    m["count"] = s.mixture->count;
    for (const auto& o : s.mixture->objects) {
      YAML::Node on = RangesNode(o.ranges);
      on["object"] = o.object;
      on["weight"] = Num(o.weight);
      for (const auto& [pose, w] : o.poses) on["poses"][pose] = Num(w);
      m["objects"].push_back(on);
    }
    for (const auto& [c, w] : s.mixture->categories) m["categories"][sim::ToString(c)] = Num(w);
    root["mixture"] = m;
  } else {
    for (const auto& g : s.samples) {
      YAML::Node gn = RangesNode(g.ranges);
      gn["object"] = g.object;
      gn["pose"] = g.pose;
      for (const auto& [c, count] : g.pushes) gn["pushes"][sim::ToString(c)] = count;
      root["samples"].push_back(gn);
    }
  }
  root["physics"]["time_step"] = Num(s.time_step);
  root["labels"]["rest_face_tilt_deg"] = Num(s.labels.rest_face_tilt_deg);
  root["labels"]["rotate_yaw_deg"] = Num(s.labels.rotate_yaw_deg);
  root["labels"]["min_translation"] = Num(s.labels.min_translation);
  if (s.labels.rolls()) {  // only then: the paper's four keep today's resolved text
    YAML::Node classes(YAML::NodeType::Sequence);
    for (sim::Label l : s.labels.classes) classes.push_back(sim::ToString(l));
    root["labels"]["classes"] = classes;
    root["labels"]["roll_deg"] = Num(s.labels.roll_deg);
    root["labels"]["roll_height_tolerance"] = Num(s.labels.roll_height_tolerance);
  }
  root["camera"]["height"] = Num(s.camera.height);
  root["camera"]["look_at_distance"] = Num(s.camera.look_at_distance);
  YAML::Node k;
  k["width"] = s.camera.intrinsics.width;
  k["height"] = s.camera.intrinsics.height;
  k["fx"] = Num(s.camera.intrinsics.fx);
  k["fy"] = Num(s.camera.intrinsics.fy);
  k["cx"] = Num(s.camera.intrinsics.cx);
  k["cy"] = Num(s.camera.intrinsics.cy);
  k["near"] = Num(s.camera.intrinsics.near);
  k["far"] = Num(s.camera.intrinsics.far);
  root["camera"]["intrinsics"] = k;
  root["noise"]["model"] = sim::ToString(s.noise.model);
  root["noise"]["scale"] = Num(s.noise.scale);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string ScenarioHash(const Scenario& s) { return base::ContentHash(ResolvedScenarioYaml(s)); }

SceneSettings SceneSettingsFor(const Scenario& scenario) {
  SceneSettings c;
  c.sim.world.time_step = scenario.time_step;
  c.sim.labels = scenario.labels;
  c.sim.Validate();
  c.intrinsics = scenario.camera.intrinsics;
  c.intrinsics.Validate();
  c.X_WC = sim::DefaultCameraPose(scenario.camera.height, scenario.camera.look_at_distance);
  c.noise.model = scenario.noise.model;
  c.noise.noise_scale = scenario.noise.scale;
  c.noise.Validate();
  return c;
}

bool UsesProceduralObjects(const Scenario& s, const sim::Catalogue& catalogue) {
  std::vector<std::string> objects;
  for (const auto& g : s.samples) objects.push_back(g.object);
  if (s.mixture) {
    for (const auto& o : s.mixture->objects) objects.push_back(o.object);
  }
  for (const auto& o : objects) {
    if (catalogue.Find(o).procedural) return true;
  }
  return false;
}

SampleSetup SampleSetupFor(const Scenario& s, const sim::Catalogue& catalogue, std::int64_t index) {
  if (index < 0 || (!s.mixture && index >= s.count())) {
    throw std::invalid_argument("sample " + std::to_string(index) + " is outside scenario '" + s.name + "' (" +
                                std::to_string(s.count()) + " samples)");
  }
  SampleSetup out;
  out.index = index;
  out.seed = SampleSeed(s.seed, index);
  std::mt19937_64 rng(SubSeed(out.seed, kSetupStream));
  const SampleRanges* ranges = nullptr;
  sim::PushCategory category = sim::PushCategory::kCentre;
  if (s.mixture) {
    std::vector<std::pair<std::size_t, double>> objects;
    for (std::size_t i = 0; i < s.mixture->objects.size(); ++i) objects.push_back({i, s.mixture->objects[i].weight});
    const MixtureObject& o = s.mixture->objects[Choose(rng, objects)];
    out.object = o.object;
    out.pose = Choose(rng, o.poses);
    category = Choose(rng, s.mixture->categories);
    ranges = &o.ranges;
  } else {
    std::int64_t k = index;
    for (const auto& g : s.samples) {
      for (const auto& [c, count] : g.pushes) {
        if (ranges == nullptr && k < count) {
          out.object = g.object;
          out.pose = g.pose;
          category = c;
          ranges = &g.ranges;
        }
        if (ranges == nullptr) k -= count;
      }
    }
  }
  const sim::ObjectSpec& spec = catalogue.Find(out.object);
  sim::PushSetup& p = out.push;
  p.pose = out.pose;
  p.category = category;
  p.start_xy = Eigen::Vector2d(Draw(rng, ranges->start.x), Draw(rng, ranges->start.y));
  p.start_yaw_deg = Draw(rng, ranges->start.yaw_deg);
  p.lateral_offset = Uniform(rng, -ranges->push.lateral_jitter, ranges->push.lateral_jitter);
  p.vertical_offset = Uniform(rng, -ranges->push.vertical_jitter, ranges->push.vertical_jitter);
  p.direction_jitter_deg = Uniform(rng, -ranges->push.direction_jitter_deg, ranges->push.direction_jitter_deg);
  p.speed = Draw(rng, ranges->push.speed);
  p.distance_past_contact = Draw(rng, ranges->push.distance_past_contact);
  p.approach_distance = ranges->push.approach_distance;
  out.scale = Draw(rng, ranges->randomisation.scale);
  const double mass_factor = Draw(rng, ranges->randomisation.mass);
  out.mass = spec.mass * mass_factor;
  if (spec.procedural) {
    // Its own stream: the draws above are those of a catalogue object.
    std::mt19937_64 shape_rng(SubSeed(out.seed, kProceduralStream));
    const sim::ProceduralShape& shape = *spec.procedural;
    // A cylinder's third dimension is NaN: an empty samples.csv field.
    Eigen::Vector3d dims = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    const int n = shape.kind == sim::ProceduralShape::Kind::kBox ? 3 : 2;
    for (int a = 0; a < n; ++a) dims[a] = Uniform(shape_rng, shape.ranges[a][0], shape.ranges[a][1]);
    const double density = Uniform(shape_rng, shape.density[0], shape.density[1]);
    out.dims = dims;
    out.mass = density * shape.Volume(dims) * mass_factor;
  }
  out.friction = spec.friction * Draw(rng, ranges->randomisation.friction);
  p.friction = out.friction;
  p.tracker.position_stddev = ranges->push.tracker_jitter;
  p.tracker.sensor_offset_W = ranges->push.tracker_offset;
  p.noise_seed = SubSeed(out.seed, kTrackerStream);
  out.depth_noise_seed = SubSeed(out.seed, kDepthNoiseStream);
  if (category == sim::PushCategory::kRandom) {
    // Its own stream, so that the setup draws above stay those of every
    // category; the fractions already spread the contact, so no jitter.
    std::mt19937_64 line_rng(SubSeed(out.seed, kRandomLineStream));
    p.lateral_offset = 0;
    p.vertical_offset = 0;
    p.random_lateral_fraction = Uniform(line_rng, 0, 1);
    p.random_height_fraction = Uniform(line_rng, kRandomHeightRange.lo, kRandomHeightRange.hi);
    p.direction_jitter_deg = Uniform(line_rng, -kRandomDirectionDeg, kRandomDirectionDeg);
  }
  const DistractorRanges& d = ranges->distractors;
  if (d.count_hi > 0) {
    std::mt19937_64 clutter_rng(SubSeed(out.seed, kDistractorStream));
    const int n = std::uniform_int_distribution<int>(d.count_lo, d.count_hi)(clutter_rng);
    for (int k = 0; k < n; ++k) {
      sim::DistractorDraw draw;
      draw.object = d.objects[std::uniform_int_distribution<std::size_t>(0, d.objects.size() - 1)(clutter_rng)];
      draw.pose = catalogue.Find(draw.object).UsablePoses().front()->name;
      draw.side = static_cast<sim::DistractorSide>(std::uniform_int_distribution<int>(0, 2)(clutter_rng));
      draw.gap = Draw(clutter_rng, d.gap);
      draw.yaw_deg = Uniform(clutter_rng, -180, 180);
      out.distractors.push_back(draw);
    }
  }
  return out;
}

}  // namespace agpush::pipeline
