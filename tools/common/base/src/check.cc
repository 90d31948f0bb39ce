#include "agpush/base/check.h"

namespace agpush::base {

void ThrowInvariantError(const char* condition, const char* file, int line) {
  throw InvariantError(std::string("internal error: ") + condition + " failed at " + file + ":" + std::to_string(line) +
                       " (a bug in agpush; please report it with the command that led here)");
}

}  // namespace agpush::base
