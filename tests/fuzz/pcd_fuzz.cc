// libFuzzer target: features::LoadObjectCloud, agpush's checks in front of
// PCL's PCD reader, then the normals and kd-tree every descriptor starts
// from: a cloud the reader accepts must not abort inside FLANN (finite but
// huge coordinates once did; regressions/pcd/huge-coordinates.pcd).
#include "fuzz_input.h"
#include "agpush/features/descriptor_input.h"
#include "agpush/features/object_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "cloud.pcd");
  agpush::fuzz::RunParser([&] {
    const agpush::features::ObjectCloud cloud = agpush::features::LoadObjectCloud(path);
    const agpush::features::NormalOptions normals;
    if (cloud.points->size() >= static_cast<std::size_t>(normals.k) && cloud.points->size() <= 20000) {
      agpush::features::PrepareCloudInput(cloud, normals);
    }
  });
  return 0;
}
