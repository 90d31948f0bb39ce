#include "sweep_axes.h"

#include "agpush/base/names.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/forest.h"

#include <functional>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using yaml::YamlReader;

std::vector<SweepValue> One(std::string text, decltype(SweepValue::value) value) {
  return {SweepValue{std::move(text), std::move(value)}};
}

std::vector<SweepValue> ParseDescriptor(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const std::string value = r.Scalar<std::string>(n, "grid", what);
  std::vector<SweepValue> out;
  try {
    for (const auto& name : DescriptorAxisNames(value)) out.push_back({name, name});
  } catch (const std::invalid_argument& e) {
    r.Fail(n, "grid: " + what + ": " + e.what());
  }
  return out;
}

std::vector<SweepValue> ParseSeed(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const auto seed = r.Scalar<std::uint64_t>(n, "grid", what);
  return One(std::to_string(seed), seed);
}

std::vector<SweepValue> ParseNoiseModel(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const std::string m = r.Scalar<std::string>(n, "grid", what);
  try {
    return One(m, sim::NoiseModelFromString(m));
  } catch (const std::invalid_argument&) {
    r.Fail(n, "grid: " + what + ": noise model must be " + base::JoinAlternatives(sim::NoiseModelNames()));
  }
}

std::vector<SweepValue> ParseNumber(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const double v = r.Number(n, "grid", what);
  return One(base::FormatShortest(v), v);
}

std::vector<SweepValue> ParseSamplesPerClass(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && n.Scalar() == "all") return One("all", std::monostate{});
  const int per_class = r.Scalar<int>(n, "grid", what);
  if (per_class < 1) r.Fail(n, "grid: " + what + " must be >= 1 or all");
  return One(std::to_string(per_class), std::int64_t{per_class});
}

std::vector<SweepValue> ParseObjects(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && n.Scalar() == "all") return One("all", std::monostate{});
  if (!n.IsSequence() || n.size() == 0) r.Fail(n, "grid: " + what + " must be all or a list of object names");
  std::vector<std::string> objects;
  std::string joined;
  for (std::size_t k = 0; k < n.size(); ++k) {
    objects.push_back(r.Scalar<std::string>(n[k], "grid", what));
    joined += (k ? "+" : "") + objects.back();
  }
  return One(joined, objects);
}

std::vector<SweepValue> ParseMultiplierRange(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 2) r.Fail(n, "grid: " + what + " must be a range [lo, hi]");
  const double lo = r.Number(n[0], "grid", what), hi = r.Number(n[1], "grid", what);
  if (!(lo > 0 && lo <= hi)) r.Fail(n, "grid: " + what + " must have 0 < lo <= hi");
  return One(base::FormatShortest(lo) + ".." + base::FormatShortest(hi), Range{lo, hi});
}

std::vector<SweepValue> ParseTrees(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const int trees = r.Integer(n, "grid", what, 1, learning::kMaxTrees);
  return One(std::to_string(trees), std::int64_t{trees});
}

// Every sample range of the scenario: the defaults, each group's, each
// mixture object's.
void ForEachRanges(Scenario* s, const std::function<void(SampleRanges*)>& f) {
  f(&s->defaults);
  for (auto& g : s->samples) f(&g.ranges);
  if (s->mixture) {
    for (auto& o : s->mixture->objects) f(&o.ranges);
  }
}

template <Range Randomisation::*kMember>
void ApplyRandomisation(const SweepValue& v, CellSettings* c) {
  const Range range = std::get<Range>(v.value);
  ForEachRanges(&c->scenario, [&](SampleRanges* r) { r->randomisation.*kMember = range; });
}

template <double sim::LabelThresholds::*kMember>
void ApplyLabel(const SweepValue& v, CellSettings* c) {
  c->scenario.labels.*kMember = std::get<double>(v.value);
}

const std::vector<SweepAxisKind> kSweepAxes = {
    {"descriptors", false, ParseDescriptor,
     [](const SweepValue& v, CellSettings* c) { c->descriptor = std::get<std::string>(v.value); }},
    {"seed", true, ParseSeed, [](const SweepValue& v, CellSettings* c) { c->scenario.seed = std::get<std::uint64_t>(v.value); }},
    {"noise.model", false, ParseNoiseModel,
     [](const SweepValue& v, CellSettings* c) { c->scenario.noise.model = std::get<sim::NoiseModel>(v.value); }},
    {"noise.scale", true, ParseNumber,
     [](const SweepValue& v, CellSettings* c) { c->scenario.noise.noise_scale = std::get<double>(v.value); }},
    {"samples_per_class", true, ParseSamplesPerClass,
     [](const SweepValue& v, CellSettings* c) {
       if (const auto* n = std::get_if<std::int64_t>(&v.value)) c->samples_per_class = static_cast<int>(*n);
     }},
    {"objects", false, ParseObjects,
     [](const SweepValue& v, CellSettings* c) {
       if (const auto* o = std::get_if<std::vector<std::string>>(&v.value)) c->objects = *o;
     }},
    {"randomisation.friction", false, ParseMultiplierRange, ApplyRandomisation<&Randomisation::friction>},
    {"randomisation.mass", false, ParseMultiplierRange, ApplyRandomisation<&Randomisation::mass>},
    {"randomisation.scale", false, ParseMultiplierRange, ApplyRandomisation<&Randomisation::scale>},
    {"labels.rest_face_tilt_deg", true, ParseNumber, ApplyLabel<&sim::LabelThresholds::rest_face_tilt_deg>},
    {"labels.rotate_yaw_deg", true, ParseNumber, ApplyLabel<&sim::LabelThresholds::rotate_yaw_deg>},
    {"labels.min_translation", true, ParseNumber, ApplyLabel<&sim::LabelThresholds::min_translation>},
    {"trees", true, ParseTrees,
     [](const SweepValue& v, CellSettings* c) { c->forest.trees = static_cast<int>(std::get<std::int64_t>(v.value)); }},
};

}  // namespace

const std::vector<SweepAxisKind>& SweepAxisKinds() { return kSweepAxes; }

const SweepAxisKind* FindSweepAxis(const std::string& name) {
  for (const auto& a : kSweepAxes) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

}  // namespace agpush::pipeline
