#include "agpush/cloud_file.h"

#include <stdexcept>

namespace agpush::cli {

features::ObjectCloud LoadCloudToDescribe(const std::string& path, const features::NormalOptions& normals) {
  features::ObjectCloud cloud = features::LoadObjectCloud(path);
  if (cloud.points->size() < static_cast<std::size_t>(normals.k)) {
    throw std::invalid_argument(path + ": the cloud has " + std::to_string(cloud.points->size()) +
                                " points; describing it needs at least k = " + std::to_string(normals.k) +
                                " (the normals' neighbours)");
  }
  return cloud;
}

}  // namespace agpush::cli
