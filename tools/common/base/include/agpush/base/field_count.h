#pragma once
/// @file
/// The number of fields of an aggregate, found at compile time: T{a, b, ...}
/// compiles for as many initialisers as T has fields, and no more. Code that
/// must list every field of a struct by hand (a cache fingerprint, a
/// serialiser) static_asserts the count, so a field added later cannot be
/// forgotten silently.

#include <cstddef>

namespace agpush::base {
namespace detail {

struct AnyField {
  template <typename T>
  operator T() const;  // never defined: used in unevaluated context only
};

// Clang warns about the fields a shorter T{a, ...} leaves out: that is the
// point of the probe.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
template <typename T, typename... A>
constexpr auto BraceInitialisable(int) -> decltype(T{A{}...}, true) {
  return true;
}
template <typename T, typename... A>
constexpr bool BraceInitialisable(...) {
  return false;
}
#pragma GCC diagnostic pop

}  // namespace detail

/// Fields of the aggregate T (scalars, enums or aggregates each count once).
template <typename T, typename... A>
constexpr std::size_t FieldCount() {
  if constexpr (detail::BraceInitialisable<T, A..., detail::AnyField>(0)) {
    return FieldCount<T, A..., detail::AnyField>();
  } else {
    return sizeof...(A);
  }
}

}  // namespace agpush::base
