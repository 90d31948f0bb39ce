#include "agpush/yaml/yaml_reader.h"

#include "agpush/base/names.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace agpush::yaml {

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

void YamlReader::Fail(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark mark = at.Mark();
  const std::string where = mark.line >= 0 ? source_ + ":" + std::to_string(mark.line + 1) : source_;
  throw std::invalid_argument(where + ": " + message);
}

void YamlReader::FailValue(const std::string& object, const std::string& message) const {
  throw std::invalid_argument(source_ + ": object '" + object + "': " + message);
}

void YamlReader::CheckKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                           const std::string& context) const {
  if (!map.IsMap()) Fail(map, context + " must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) Fail(kv.first, "unknown key '" + key + "' in " + context + " (allowed: " + base::JoinNames(allowed) + ")");
    if (!seen.insert(key).second) Fail(kv.first, "duplicate key '" + key + "' in " + context);
  }
}

const YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& key, const std::string& context) const {
  const YAML::Node n = map[key];
  if (!n) Fail(map, context + ": missing key '" + key + "'");
  return n;
}

double YamlReader::Number(const YAML::Node& n, const std::string& context, const std::string& what) const {
  const double v = Scalar<double>(n, context, what);
  if (!std::isfinite(v)) Fail(n, context + ": " + what + " must be finite, got " + n.Scalar());
  return v;
}

Eigen::Vector3d YamlReader::Vector3(const YAML::Node& n, const std::string& context, const std::string& what) const {
  if (!n.IsSequence() || n.size() != 3) Fail(n, context + ": " + what + " must be a list of 3 numbers");
  return {Number(n[0], context, what), Number(n[1], context, what), Number(n[2], context, what)};
}

}  // namespace agpush::yaml
