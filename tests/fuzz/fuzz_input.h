#pragma once
// What every agpush fuzz target shares: the rule for what counts as a
// failure, and a place on disk for parsers that only take a path.
//
// A parser fed any bytes may throw std::invalid_argument or
// std::runtime_error (or their subclasses): that is a clear error, the
// contract of every agpush reader. Anything else escapes RunParser, reaches
// libFuzzer as an uncaught exception (std::terminate, abort) and is reported
// as a crash, as are sanitizer reports, hangs and running out of memory.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace agpush::fuzz {

inline std::string AsText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `parse`, swallowing only the two expected error types.
inline void RunParser(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
}

/// A scratch folder of this process (created once, under TMPDIR or /tmp).
const std::string& ScratchDir();

/// Writes the input to ScratchDir()/<name> (replacing it) and returns the path.
std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name);

}  // namespace agpush::fuzz
