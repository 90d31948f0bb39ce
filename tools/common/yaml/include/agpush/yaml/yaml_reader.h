#pragma once
/// @file
/// Strict reading of agpush's YAML files (the object catalogue, scenarios,
/// sweeps): every error names the file and, where yaml-cpp knows it, the
/// 1-based line; unknown and duplicate keys are errors, never ignored.

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "agpush/base/numbers.h"

#include <string>
#include <type_traits>
#include <vector>

namespace agpush::yaml {

/// Parses YAML text; a syntax error becomes std::invalid_argument
/// "<source>:<line>: <yaml-cpp's message>".
YAML::Node ParseYaml(const std::string& text, const std::string& source);

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  /// std::invalid_argument "<source>:<line>: <message>".
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& message) const;
  /// std::invalid_argument "<source>: object '<object>': <message>".
  [[noreturn]] void FailValue(const std::string& object, const std::string& message) const;

  /// Every key of `map` must be one of `allowed`, once.
  void CheckKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& context) const;

  const YAML::Node Required(const YAML::Node& map, const std::string& key, const std::string& context) const;

  template <typename T>
  T Scalar(const YAML::Node& n, const std::string& context, const std::string& what) const {
    if (!n.IsScalar()) Fail(n, context + ": " + what + " must be a scalar");
    // yaml-cpp reads 0x10 and 010 as integers and wraps or saturates some
    // out-of-range values: whole numbers are agpush's decimal grammar.
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      try {
        return base::ParseInteger<T>(n.Scalar(), what);
      } catch (const std::invalid_argument& e) {
        Fail(n, context + ": " + e.what());
      }
    }
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, context + ": " + what + ": '" + n.Scalar() + "' is not " + Kind<T>());
    }
  }

  /// A whole number in [min, max]: "<context>: <what>: '<text>' is out of
  /// range [min, max]" otherwise, the CLI's wording of the same bound.
  template <typename T>
  T Integer(const YAML::Node& n, const std::string& context, const std::string& what, T min, T max) const {
    if (!n.IsScalar()) Fail(n, context + ": " + what + " must be a scalar");
    try {
      return base::ParseIntegerIn<T>(n.Scalar(), what, min, max);
    } catch (const std::invalid_argument& e) {
      Fail(n, context + ": " + e.what());
    }
  }

  /// A finite number.
  double Number(const YAML::Node& n, const std::string& context, const std::string& what) const;
  /// A list of exactly 3 numbers.
  Eigen::Vector3d Vector3(const YAML::Node& n, const std::string& context, const std::string& what) const;

 private:
  template <typename T>
  static const char* Kind() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    else if constexpr (std::is_integral_v<T>) return "an integer";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else return "a string";
  }

  std::string source_;
};

}  // namespace agpush::yaml
