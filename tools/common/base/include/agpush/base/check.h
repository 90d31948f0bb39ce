#pragma once
/// @file
/// AGPUSH_DEMAND(condition): an internal invariant, checked in every build
/// type (after Drake's DRAKE_DEMAND). `assert` is compiled out of Release
/// builds, which are the ones users run; a broken invariant there would go on
/// to write wrong bytes. It throws base::InvariantError rather than aborting,
/// so that the Python module reports it instead of killing the interpreter.
/// For bad input use the typed errors of the module that reads it.

#include <stdexcept>
#include <string>

namespace agpush::base {

/// A broken internal invariant: a bug in agpush, not bad input.
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void ThrowInvariantError(const char* condition, const char* file, int line);

}  // namespace agpush::base

#define AGPUSH_DEMAND(condition)                                                          \
  do {                                                                                    \
    if (!(condition)) ::agpush::base::ThrowInvariantError(#condition, __FILE__, __LINE__); \
  } while (false)
