#include "agpush/pipeline/version.h"

namespace agpush::pipeline {

const char* AgpushVersion() { return AGPUSH_VERSION; }

}  // namespace agpush::pipeline
