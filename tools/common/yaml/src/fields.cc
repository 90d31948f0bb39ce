#include "agpush/yaml/fields.h"

namespace agpush::yaml {

void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, double* v) {
  *v = r.Number(n, context, key);
}
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, int* v) {
  *v = r.Scalar<int>(n, context, key);
}
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               std::uint64_t* v) {
  *v = r.Scalar<std::uint64_t>(n, context, key);
}
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, bool* v) {
  *v = r.Scalar<bool>(n, context, key);
}
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               std::string* v) {
  *v = r.Scalar<std::string>(n, context, key);
}
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               Eigen::Vector3d* v) {
  *v = r.Vector3(n, context, key);
}

YAML::Node WriteValue(double v) { return YAML::Node(base::FormatShortest(v)); }
YAML::Node WriteValue(int v) { return YAML::Node(v); }
YAML::Node WriteValue(std::uint64_t v) { return YAML::Node(v); }
YAML::Node WriteValue(bool v) { return YAML::Node(v); }
YAML::Node WriteValue(const std::string& v) { return YAML::Node(v); }
YAML::Node WriteValue(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) n.push_back(WriteValue(v[i]));
  return n;
}

}  // namespace agpush::yaml
