#pragma once
/// @file
/// The YAML archives of base/field_list.h: a struct's field list gives its strict
/// reader (ReadFields: unknown keys are errors listing the allowed ones, each
/// value read by type, then the struct's Validate()) and its writer
/// (WriteFields, or WriteChangedFields for the fields that differ from the
/// defaults, so that adding a field to a file format leaves the text of
/// every older file alone).
///
/// Values are read and written by ReadValue / WriteValue overloads: the ones
/// below for numbers, strings, booleans and 3-vectors, and overloads in a
/// type's own namespace for other types (found by argument-dependent lookup),
/// e.g. pipeline's Range and sim's NoiseModel.

#include "agpush/base/field_list.h"
#include "agpush/base/numbers.h"
#include "agpush/yaml/yaml_reader.h"

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace agpush::yaml {

void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, double* v);
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, int* v);
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               std::uint64_t* v);
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key, bool* v);
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               std::string* v);
void ReadValue(const YamlReader& r, const YAML::Node& n, const std::string& context, const std::string& key,
               Eigen::Vector3d* v);

/// Numbers as their shortest round-trip text (base::FormatShortest).
YAML::Node WriteValue(double v);
YAML::Node WriteValue(int v);
YAML::Node WriteValue(std::uint64_t v);
YAML::Node WriteValue(bool v);
YAML::Node WriteValue(const std::string& v);
/// A flow sequence [x, y, z].
YAML::Node WriteValue(const Eigen::Vector3d& v);

/// Collects the keys of a field list.
struct KeyCollector {
  std::vector<std::string> names;
  template <typename U>
  void Visit(const base::NameValue<U>& f) {
    names.emplace_back(f.name);
  }
};

/// The keys of T's field list, in order.
template <typename T>
std::vector<std::string> FieldKeys() {
  KeyCollector keys;
  T value{};
  value.Serialize(&keys);
  return keys.names;
}

template <typename T>
void ReadFields(const YamlReader& r, const YAML::Node& map, const std::string& context, T* value);

/// Reads each listed key present in a map; absent keys keep their values.
class FieldReader {
 public:
  FieldReader(const YamlReader& r, const YAML::Node& map, std::string context)
      : r_(r), map_(map), context_(std::move(context)) {}

  template <typename T>
  void Visit(const base::NameValue<T>& f) {
    const YAML::Node n = map_[f.name];
    if (!n) return;
    if constexpr (base::HasSerialize<T>::value) {
      ReadFields(r_, n, context_ + ": " + f.name, f.value);
    } else {
      ReadValue(r_, n, context_, f.name, f.value);
    }
  }

 private:
  const YamlReader& r_;
  const YAML::Node map_;
  std::string context_;
};

template <typename T, typename = void>
struct HasValidate : std::false_type {};
template <typename T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().Validate())>> : std::true_type {};

/// Reads `map` into *value by T's field list, then checks it with
/// T::Validate() if it has one: its std::invalid_argument becomes
/// "<source>:<line>: <context>: <message>" at the map's line.
template <typename T>
void ReadFields(const YamlReader& r, const YAML::Node& map, const std::string& context, T* value) {
  if (!map.IsMap()) r.Fail(map, context + " must be a mapping");
  r.CheckKeys(map, FieldKeys<T>(), context);
  FieldReader reader(r, map, context);
  value->Serialize(&reader);
  if constexpr (HasValidate<T>::value) {
    try {
      value->Validate();
    } catch (const std::invalid_argument& e) {
      r.Fail(map, context + ": " + e.what());
    }
  }
}

/// Writes every listed field (nested field lists as nested maps), or, with
/// `defaults`, only those whose text differs from the default's, and the
/// keys in `always` whatever their value.
class FieldWriter {
 public:
  template <typename T>
  void Visit(const base::NameValue<T>& f) {
    if constexpr (base::HasSerialize<T>::value) {
      FieldWriter inner;
      f.value->Serialize(&inner);
      node_[f.name] = inner.node();
    } else {
      node_[f.name] = WriteValue(*f.value);
    }
  }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_{YAML::NodeType::Map};
};

template <typename T>
YAML::Node WriteFields(const T& value) {
  T copy = value;  // Serialize visits mutable members
  FieldWriter writer;
  copy.Serialize(&writer);
  return writer.node();
}

/// The fields whose written text differs from `defaults`'s, and those in
/// `always`, in field-list order.
template <typename T>
YAML::Node WriteChangedFields(const T& value, const T& defaults, const std::vector<std::string>& always) {
  const YAML::Node all = WriteFields(value), base = WriteFields(defaults);
  YAML::Node out(YAML::NodeType::Map);
  for (const std::string& key : FieldKeys<T>()) {
    const bool keep = std::find(always.begin(), always.end(), key) != always.end() ||
                      YAML::Dump(all[key]) != YAML::Dump(base[key]);
    if (keep) out[key] = all[key];
  }
  return out;
}

}  // namespace agpush::yaml
