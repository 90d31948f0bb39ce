// libFuzzer target: the depth PNG reader (16-bit greyscale, millimetres).
#include "fuzz_input.h"
#include "agpush/sim/depth_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "depth.png");
  agpush::fuzz::RunParser([&] { agpush::sim::ReadDepthPng(path); });
  return 0;
}
