#include "agpush/features/pcd_file.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cstring>

namespace agpush::features {
namespace {

std::string Header(const std::string& fields, const std::string& sizes, const std::string& types, const std::string& counts,
                   int width, int points, const std::string& data) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts +
         "\nWIDTH " + std::to_string(width) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) +
         "\nDATA " + data + "\n";
}

TEST(PcdFile, AWellFormedHeaderGivesItsLayout) {
  const std::string h = Header("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1", 2, 2, "binary");
  const PcdLayout layout = CheckPcdHeader(h + std::string(32, '\0'), "a.pcd");
  EXPECT_EQ(layout.data, "binary");
  EXPECT_EQ(layout.points, 2);
  EXPECT_EQ(layout.point_bytes, 16);
  EXPECT_EQ(layout.header_bytes, h.size());
}

TEST(PcdFile, InconsistentHeadersAreRefusedByName) {
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y z", "4 4", "F F F", "1 1 1", 1, 1, "ascii"), "a.pcd"),
                       std::invalid_argument, "a.pcd: the PCD header lists 3 FIELDS but 2 SIZE, 3 TYPE and 3 COUNT entries");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y z", "4 4 4", "F F F", "1 1 1", 3, 2, "ascii"), "a.pcd"),
                       std::invalid_argument, "a.pcd: POINTS 2 is not WIDTH × HEIGHT = 3");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y", "4 4", "F F", "1 1", 1, 1, "ascii"), "a.pcd"), std::invalid_argument,
                       "a.pcd: the PCD has no float field z");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y z", "4 4 3", "F F F", "1 1 1", 1, 1, "ascii"), "a.pcd"),
                       std::invalid_argument, "a.pcd: PCD field size '3' is not 1, 2, 4 or 8");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "lzma"), "a.pcd"),
                       std::invalid_argument, "a.pcd:11: DATA must be ascii, binary or binary_compressed");
  EXPECT_THROW_MESSAGE(CheckPcdHeader("VERSION 0.7\nFIELDS x y z\nWIDTH -4\n", "a.pcd"), std::invalid_argument,
                       "a.pcd:3: WIDTH: '-4' is not a non-negative integer");
  EXPECT_THROW_MESSAGE(CheckPcdHeader("VERSION 0.7\nFIELDS x y z\n", "a.pcd"), std::invalid_argument,
                       "a.pcd: the PCD header has no DATA line");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(Header("x y z", "4 4 4", "F F F", "1 1 1", 200000000, 200000000, "ascii"), "a.pcd"),
                       std::invalid_argument, "a.pcd: WIDTH × HEIGHT is more than 10^8 points");
}

// A PCL-written compressed file, then its block sizes corrupted in place.
TEST(PcdFile, CompressedBlocksMustFitTheFileAndThePoints) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 50; ++i) cloud.push_back({0.01f * i, 0.02f, 0.03f});
  const std::string path = test::MakeScratchDir() + "/c.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path, cloud), 0);
  const std::string good = base::ReadTextFile(path, "PCD");
  const PcdLayout layout = CheckPcdHeader(good, path);
  EXPECT_EQ(layout.data, "binary_compressed");
  EXPECT_EQ(layout.points, 50);
  std::uint32_t sizes[2];
  std::memcpy(sizes, good.data() + layout.header_bytes, sizeof(sizes));
  EXPECT_EQ(sizes[1], 50u * 12u);  // x, y and z only: PCL writes no padding

  std::string longer = good;
  const std::uint32_t too_long = static_cast<std::uint32_t>(good.size());
  std::memcpy(&longer[layout.header_bytes], &too_long, sizeof(too_long));
  EXPECT_THROW_MESSAGE(CheckPcdHeader(longer, "c.pcd"), std::invalid_argument,
                       "c.pcd: truncated: the compressed block has " + std::to_string(too_long) + " bytes, the file " +
                           std::to_string(good.size() - layout.header_bytes - 8));
  std::string bigger = good;
  const std::uint32_t huge = 4000000000u;
  std::memcpy(&bigger[layout.header_bytes + 4], &huge, sizeof(huge));
  EXPECT_THROW_MESSAGE(CheckPcdHeader(bigger, "c.pcd"), std::invalid_argument,
                       "c.pcd: corrupt: the compressed block decompresses to 4000000000 bytes, 50 points need 600");
  EXPECT_THROW_MESSAGE(CheckPcdHeader(good.substr(0, layout.header_bytes + 5), "c.pcd"), std::invalid_argument,
                       "c.pcd: truncated: no compressed block sizes");
}

TEST(PcdFile, ReadsWhatPclWrote) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.1f, 0.2f, 0.3f});
  cloud.push_back({0.4f, 0.5f, 0.6f});
  cloud.sensor_origin_ << 0.0f, -0.8f, 0.6f, 0.0f;
  const std::string path = test::MakeScratchDir() + "/b.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, cloud), 0);
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  ReadPcdFile(path, &blob, &origin, &orientation);
  EXPECT_EQ(blob.width * blob.height, 2u);
  EXPECT_FLOAT_EQ(origin.y(), -0.8f);
  EXPECT_FLOAT_EQ(origin.z(), 0.6f);
  EXPECT_THROW_MESSAGE(ReadPcdFile(path + ".missing", &blob, &origin, &orientation), std::runtime_error,
                       path + ".missing: no such PCD file");
}

}  // namespace
}  // namespace agpush::features
