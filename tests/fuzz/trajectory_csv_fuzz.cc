// libFuzzer target: the t,x,y,z trajectory CSV parser.
#include "fuzz_input.h"
#include "agpush/features/trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  agpush::fuzz::RunParser([&] { agpush::features::ParseTrajectoryCsv(agpush::fuzz::AsText(data, size), "fuzz.csv"); });
  return 0;
}
