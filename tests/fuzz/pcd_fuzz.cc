// libFuzzer target: features::LoadObjectCloud: agpush's checks in front of PCL's PCD reader.
#include "fuzz_input.h"
#include "agpush/features/object_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "cloud.pcd");
  agpush::fuzz::RunParser([&] { agpush::features::LoadObjectCloud(path); });
  return 0;
}
