// The bag reader of a build without Debian's ROS libraries (bag_reader.h):
// import-real refuses bag manifests before it gets here.
#include "agpush/pipeline/generation/bag_reader.h"

#include <stdexcept>

namespace agpush::pipeline {

bool BagSupportBuilt() { return false; }

const char* BagSupportPackages() {
  return "librosbag-dev libsensor-msgs-dev libgeometry-msgs-dev libtf2-dev libtf2-msgs-dev "
         "(tools/install-deps.sh --test installs them), then reconfigure and rebuild";
}

struct BagReader::Impl {
  BagSource source;
};

BagReader::BagReader(const BagSource& source) {
  throw std::invalid_argument(source.file + ": this agpush was built without ROS bag support; install " +
                              BagSupportPackages());
}

BagReader::~BagReader() = default;

const BagSource& BagReader::source() const { return impl_->source; }

BagPush BagReader::Read(double, double, const std::string&) const { return {}; }

}  // namespace agpush::pipeline
