#include "agpush/base/npy.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::base {
namespace {

// The bytes numpy 1.24 writes for np.save(f, np.array([[1.5, -2], [0.25, 3e38], [0, 1]], dtype="<f4")).
TEST(Npy, Float32MatrixHasNumpysOwnBytes) {
  const float m[] = {1.5f, -2.f, 0.25f, 3e38f, 0.f, 1.f};
  const std::string bytes = EncodeNpyFloat32(m, 3, 2);
  ASSERT_EQ(bytes.size(), 128u + 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_EQ(bytes.substr(10, 60), "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), } ");
  EXPECT_EQ(bytes[127], '\n');
  const NpyArray a = DecodeNpy(bytes, "m.npy");
  EXPECT_EQ(a.shape, (std::vector<std::int64_t>{3, 2}));
  EXPECT_EQ(NpyFloat32Values(a, "m.npy"), (std::vector<float>{1.5f, -2.f, 0.25f, 3e38f, 0.f, 1.f}));
}

// numpy.load reads what agpush writes, and agpush reads what numpy writes.
TEST(Npy, NumpyReadsAndWritesTheSameFiles) {
  const std::string dir = test::MakeScratchDir();
  const std::int64_t ids[] = {0, 7, 1000, 99999999};
  WriteFileAtomically(dir + "/ids.npy", EncodeNpyInt64(ids, 4));
  const float m[] = {0.5f, 1.f, 2.f, -4.f};
  WriteFileAtomically(dir + "/m.npy", EncodeNpyFloat32(m, 2, 2));
  const auto r = test::RunCommand(
      "/usr/bin/python3 -c \"import numpy as np; d='" + dir + "'; i=np.load(d+'/ids.npy'); m=np.load(d+'/m.npy');"
      " print(i.dtype, i.shape, list(i), m.dtype, m.shape, m.sum());"
      " np.save(d+'/py.npy', np.arange(6, dtype='<f4').reshape(2, 3)); np.save(d+'/empty.npy', np.zeros((0, 5), '<f4'))\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "int64 (4,) [0, 7, 1000, 99999999] float32 (2, 2) -0.5\n");
  EXPECT_EQ(ReadTextFile(dir + "/m.npy", "npy"), EncodeNpyFloat32(m, 2, 2));
  const NpyArray py = DecodeNpy(ReadTextFile(dir + "/py.npy", "npy"), "py.npy");
  EXPECT_EQ(py.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(NpyFloat32Values(py, "py.npy"), (std::vector<float>{0, 1, 2, 3, 4, 5}));
  const NpyArray empty = DecodeNpy(ReadTextFile(dir + "/empty.npy", "npy"), "empty.npy");
  EXPECT_EQ(empty.rows(), 0);
  EXPECT_EQ(empty.cols(), 5);
  EXPECT_EQ(ReadTextFile(dir + "/empty.npy", "npy"), EncodeNpyFloat32(nullptr, 0, 5));
}

TEST(Npy, MalformedFilesNameTheFileAndTheProblem) {
  const float m[] = {1.f, 2.f};
  const std::string good = EncodeNpyFloat32(m, 1, 2);
  auto error = [](const std::string& bytes) {
    try {
      DecodeNpy(bytes, "x.npy");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("PK\x03\x04"), "x.npy: not an .npy file agpush reads: no \\x93NUMPY magic");
  EXPECT_EQ(error(good.substr(0, good.size() - 1)),
            "x.npy: not an .npy file agpush reads: its shape needs 8 bytes of data, it has 7");
  std::string f8 = good;
  f8.replace(f8.find("<f4"), 3, "<f8");
  EXPECT_EQ(error(f8), "x.npy: not an .npy file agpush reads: element type '<f8' (agpush reads '<f4' and '<i8')");
  std::string fortran = good;
  fortran.replace(fortran.find("False"), 5, "True ");
  EXPECT_EQ(error(fortran), "x.npy: not an .npy file agpush reads: Fortran order");
  std::string v2 = good;
  v2[6] = '\x02';
  EXPECT_EQ(error(v2), "x.npy: not an .npy file agpush reads: format version 2.0 (agpush reads 1.0)");
  std::string huge = good;
  huge.replace(huge.find("(1, 2)"), 6, "(9999999999999, 99999999)");
  EXPECT_NE(error(huge).find("too large"), std::string::npos) << error(huge);
  EXPECT_EQ(error(good.substr(0, 30)), "x.npy: not an .npy file agpush reads: truncated inside its header");
  EXPECT_THROW_MESSAGE(NpyInt64Values(DecodeNpy(good, "x.npy"), "x.npy"), std::invalid_argument,
                       ::testing::StrEq("x.npy: holds float32, expected int64"));
}

}  // namespace
}  // namespace agpush::base
