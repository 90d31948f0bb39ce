#include "agpush/pipeline/generation/scenario.h"

#include "agpush/pipeline/generation/assets.h"
#include "agpush/base/names.h"
#include "agpush/base/hash.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/generation/seeds.h"
#include "agpush/yaml/fields.h"
#include "agpush/yaml/yaml_reader.h"
#include "scenario_fields.h"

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


double Positive(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& what,
                bool allow_zero) {
  const double v = r.Number(n, context, what);
  if (allow_zero ? v < 0 : v <= 0) r.Fail(n, context + ": " + what + " must be " + (allow_zero ? ">= 0" : "> 0") + ", got " + n.Scalar());
  return v;
}

// A range read by its field list (scenario_fields.h), with lo > 0.
Range ReadPositiveRange(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& what) {
  Range range;
  ReadValue(r, n, context, what, &range);
  if (range.lo <= 0) r.Fail(n, context + ": " + what + " must be > 0, got " + base::FormatG9(range.lo));
  return range;
}

void ReadDistractors(const YamlReader& r, const YAML::Node& n, const std::string& context,
                     const sim::Catalogue& catalogue, DistractorRanges* d) {
  r.CheckKeys(n, {"count", "objects", "gap"}, context);
  if (n["count"]) {
    Range c;
    ReadValue(r, n["count"], context, "count", &c);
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
    d->gap = ReadPositiveRange(r, n["gap"], context, "gap");
  }
  if (d->count_hi > 0 && d->objects.empty()) r.Fail(n, context + ": objects must name the distractors to draw from");
}

// Overrides of a group or mixture object: start / push / randomisation / distractors.
void ReadOverrides(const YamlReader& r, const YAML::Node& n, const std::string& context,
                   const sim::Catalogue& catalogue, SampleRanges* s) {
  if (n["start"]) yaml::ReadFields(r, n["start"], context + ": start", &s->start);
  if (n["push"]) yaml::ReadFields(r, n["push"], context + ": push", &s->push);
  if (n["randomisation"]) yaml::ReadFields(r, n["randomisation"], context + ": randomisation", &s->randomisation);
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

YAML::Node Num(double v) { return yaml::WriteValue(v); }

YAML::Node RangesNode(const SampleRanges& s) {
  YAML::Node n;
  n["start"] = yaml::WriteFields(s.start);
  n["push"] = yaml::WriteFields(s.push);
  n["randomisation"] = yaml::WriteFields(s.randomisation);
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
    n["distractors"]["gap"] = WriteValue(s.distractors.gap);
  }
  return n;
}

}  // namespace

namespace {

void RequireAtLeast(double value, double bound, bool inclusive, const char* field) {
  if (inclusive ? value >= bound : value > bound) return;
  throw std::invalid_argument(std::string(field) + " must be " + (inclusive ? ">= " : "> ") + base::FormatG9(bound) +
                              ", got " + base::FormatG9(value));
}

}  // namespace

void PushRanges::Validate() const {
  RequireAtLeast(speed.lo, 0, false, "speed");
  RequireAtLeast(distance_past_contact.lo, 0, false, "distance_past_contact");
  RequireAtLeast(approach_distance, 0, true, "approach_distance");
  RequireAtLeast(direction_jitter_deg, 0, true, "direction_jitter_deg");
  if (direction_jitter_deg > 45) throw std::invalid_argument("direction_jitter_deg must be <= 45");
  RequireAtLeast(lateral_jitter, 0, true, "lateral_jitter");
  RequireAtLeast(vertical_jitter, 0, true, "vertical_jitter");
  RequireAtLeast(tracker_jitter, 0, true, "tracker_jitter");
}

void Randomisation::Validate() const {
  RequireAtLeast(friction.lo, 0, false, "friction");
  RequireAtLeast(mass.lo, 0, false, "mass");
  RequireAtLeast(scale.lo, 0, false, "scale");
}

void CameraSettings::Validate() const {
  RequireAtLeast(height, 0, false, "height");
  RequireAtLeast(look_at_distance, 0, false, "look_at_distance");
}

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

  if (root["start"]) yaml::ReadFields(r, root["start"], "start", &s.defaults.start);
  if (root["push"]) yaml::ReadFields(r, root["push"], "push", &s.defaults.push);
  if (root["randomisation"]) yaml::ReadFields(r, root["randomisation"], "randomisation", &s.defaults.randomisation);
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
  if (root["camera"]) yaml::ReadFields(r, root["camera"], "camera", &s.camera);
  if (root["noise"]) yaml::ReadFields(r, root["noise"], "noise", &s.noise);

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
  root["camera"] = yaml::WriteFields(s.camera);
  // Model and scale always (they were the only noise keys once); the other
  // fields only when set, so that older scenarios keep their hash.
  root["noise"] = yaml::WriteChangedFields(s.noise, sim::NoiseOptions{}, {"model", "scale"});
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
  c.noise = scenario.noise;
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
