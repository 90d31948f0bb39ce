#include "agpush/base/numbers.h"

#include <cerrno>
#include <charconv>
#include <limits>
#include <type_traits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace agpush::base {

std::string FormatG9(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", value);
  return buf;
}

std::string FormatFixed4(double value) {
  if (std::isnan(value)) return "-";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.4f", value);
  return buf;
}

std::string FormatShortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Every double with at most 15 significant decimal digits prints as those
  // digits at %.15g (DBL_DIG = 15), so starting at 15 finds the shortest
  // digits while keeping %g from switching to an exponent for 30 or 1e6.
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

double ParseDouble(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  }
  return v;
}

bool IsDecimalInteger(const std::string& text) {
  const std::size_t digits_from = !text.empty() && text[0] == '-' ? 1 : 0;
  if (text.size() == digits_from) return false;
  for (std::size_t i = digits_from; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
  }
  return true;
}

namespace {

std::string IntegerText(long double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.0Lf", v);
  return buf;
}

}  // namespace

std::string OutOfRangeMessage(const std::string& what, const std::string& text, long double min, long double max) {
  return what + ": '" + text + "' is out of range [" + IntegerText(min) + ", " + IntegerText(max) + "]";
}

template <typename T>
T ParseInteger(const std::string& text, const std::string& what) {
  static_assert(std::is_integral_v<T>);
  if (!IsDecimalInteger(text)) throw std::invalid_argument(what + ": '" + text + "' is not an integer");
  if (std::is_unsigned_v<T> && text[0] == '-' && text.find_first_not_of('0', 1) == std::string::npos) return 0;
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  // from_chars refuses '-' for an unsigned T: that, too, is a whole number
  // out of T's range.
  if (error != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument(OutOfRangeMessage(what, text, std::numeric_limits<T>::min(),
                                                  std::numeric_limits<T>::max()));
  }
  return value;
}

template int ParseInteger<int>(const std::string&, const std::string&);
template long ParseInteger<long>(const std::string&, const std::string&);
template long long ParseInteger<long long>(const std::string&, const std::string&);
template unsigned ParseInteger<unsigned>(const std::string&, const std::string&);
template unsigned long ParseInteger<unsigned long>(const std::string&, const std::string&);
template unsigned long long ParseInteger<unsigned long long>(const std::string&, const std::string&);

}  // namespace agpush::base
