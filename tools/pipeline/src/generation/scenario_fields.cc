#include "scenario_fields.h"

#include "agpush/base/numbers.h"

#include <cmath>

namespace agpush::pipeline {

void ReadValue(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               Range* v) {
  if (n.IsScalar()) {
    const double x = r.Number(n, context, key);
    *v = {x, x};
    return;
  }
  if (!n.IsSequence() || n.size() != 2) r.Fail(n, context + ": " + key + " must be a number or a range [lo, hi]");
  const Range range{r.Number(n[0], context, key), r.Number(n[1], context, key)};
  if (range.lo > range.hi) {
    r.Fail(n, context + ": " + key + " must have lo <= hi, got [" + base::FormatG9(range.lo) + ", " +
                  base::FormatG9(range.hi) + "]");
  }
  *v = range;
}

YAML::Node WriteValue(const Range& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  n.push_back(yaml::WriteValue(v.lo));
  n.push_back(yaml::WriteValue(v.hi));
  return n;
}

}  // namespace agpush::pipeline

namespace agpush::sim {

void ReadValue(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               NoiseModel* v) {
  const std::string word = r.Scalar<std::string>(n, context, key);
  try {
    *v = NoiseModelFromString(word);
  } catch (const std::invalid_argument& e) {
    r.Fail(n, context + ": " + e.what());
  }
}

YAML::Node WriteValue(NoiseModel v) { return YAML::Node(ToString(v)); }

}  // namespace agpush::sim
