#pragma once
/// @file
/// One field list per configuration struct, after Drake's Serialize(Archive*)
/// with DRAKE_NVP: a struct names its fields once,
///
///   struct PushRanges {
///     Range speed{0.12, 0.18};
///     double approach_distance = 0.03;
///     template <typename Archive>
///     void Serialize(Archive* a) {
///       a->Visit(AGPUSH_NVP(speed));
///       a->Visit(AGPUSH_NVP(approach_distance));
///     }
///   };
///
/// and every archive reads that list: the strict YAML reader and the resolved
/// writer (yaml/fields.h), the fingerprint text of a cache key
/// (FingerprintText below), and the field count a test compares with the
/// struct's (VisitedFieldCount against base::FieldCount), so that a member
/// added to the struct but not to its list fails a test.
///
/// A file key that differs from the member's name is given explicitly:
/// a->Visit(base::MakeNameValue("scale", &noise_scale)).

#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

namespace agpush::base {

template <typename T>
struct NameValue {
  const char* name;
  T* value;
};

template <typename T>
NameValue<T> MakeNameValue(const char* name, T* value) {
  return {name, value};
}

#define AGPUSH_NVP(member) ::agpush::base::MakeNameValue(#member, &(member))

/// Whether T has a field list of its own (a nested configuration struct).
template <typename T, typename = void>
struct HasSerialize : std::false_type {};
struct NullArchive {
  template <typename T>
  void Visit(const NameValue<T>&) {}
};
template <typename T>
struct HasSerialize<T, std::void_t<decltype(std::declval<T&>().Serialize(std::declval<NullArchive*>()))>>
    : std::true_type {};

/// Counts the fields a Serialize visits.
class FieldCounter {
 public:
  template <typename T>
  void Visit(const NameValue<T>&) {
    ++count_;
  }
  int count() const { return count_; }

 private:
  int count_ = 0;
};

template <typename T>
int VisitedFieldCount() {
  T value{};
  FieldCounter counter;
  value.Serialize(&counter);
  return counter.count();
}

/// "a.b=value;a.c=value;..." over the field list, nested structs as
/// "outer.inner", numbers with 17 significant digits, enums as their integer:
/// a cache key's text (features::OptionsFingerprint). Changing what it writes
/// for an existing struct changes every key made with it.
class FingerprintArchive {
 public:
  explicit FingerprintArchive(std::string prefix = "") : prefix_(std::move(prefix)) { out_.precision(17); }

  template <typename T>
  void Visit(const NameValue<T>& f) {
    if constexpr (HasSerialize<T>::value) {
      FingerprintArchive inner(prefix_ + f.name + ".");
      f.value->Serialize(&inner);
      Append(inner.text());
    } else {
      std::ostringstream item;
      item.precision(17);
      item << prefix_ << f.name << "=";
      if constexpr (std::is_enum_v<T>) {
        item << static_cast<int>(*f.value);
      } else {
        item << *f.value;
      }
      Append(item.str());
    }
  }

  std::string text() const { return out_.str(); }

 private:
  void Append(const std::string& item) {
    if (item.empty()) return;
    if (!first_) out_ << ";";
    out_ << item;
    first_ = false;
  }

  std::string prefix_;
  std::ostringstream out_;
  bool first_ = true;
};

/// FingerprintArchive's text of `value`'s fields.
template <typename T>
std::string FingerprintText(const T& value) {
  T copy = value;  // Serialize visits mutable members
  FingerprintArchive archive;
  copy.Serialize(&archive);
  return archive.text();
}

}  // namespace agpush::base
