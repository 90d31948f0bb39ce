#pragma once
/// @file
/// Reading users' PCD files safely. PCL's reader trusts the header: a SIZE
/// list shorter than FIELDS, a POINTS count larger than the data, or a
/// compressed block claiming more bytes than the file holds send it out of
/// bounds. agpush checks the header against itself and against the file's
/// size first, and only then hands the file to PCL.

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>

namespace agpush::features {

/// What CheckPcdHeader found: the data section's layout.
struct PcdLayout {
  std::string data;              ///< ascii, binary or binary_compressed
  std::int64_t points = 0;       ///< WIDTH × HEIGHT
  std::int64_t point_bytes = 0;  ///< sum of SIZE × COUNT
  std::size_t header_bytes = 0;  ///< where the data section starts
};

/// Checks a PCD file's header (`bytes` is the whole file; `path` names it in
/// errors, which are std::invalid_argument naming the line or the problem):
/// every known key well-formed; FIELDS, SIZE, TYPE and COUNT of one length;
/// sizes 1, 2, 4 or 8 and types I, U or F (F of size 4 or 8); fields x, y and
/// z; POINTS = WIDTH × HEIGHT, at most 10^8; VIEWPOINT 7 numbers; and a data
/// section as large as the header says (for binary_compressed, a compressed
/// block inside the file whose decompressed size matches and is at most
/// LZF's largest expansion of it).
PcdLayout CheckPcdHeader(const std::string& bytes, const std::string& path);

/// Reads a PCD file with x, y, z fields after CheckPcdHeader. Throws
/// std::runtime_error naming the file when it is missing, unreadable or
/// rejected by PCL, std::invalid_argument when its header is malformed or it
/// holds no points.
void ReadPcdFile(const std::string& path, pcl::PCLPointCloud2* blob, Eigen::Vector4f* origin,
                 Eigen::Quaternionf* orientation);

/// ReadPcdFile of a PCD held in memory (a tar member); `source` names it in
/// errors, e.g. "DIR/packs/00000.tar:00000012.cloud.pcd".
void ParsePcd(const std::string& bytes, const std::string& source, pcl::PCLPointCloud2* blob, Eigen::Vector4f* origin,
              Eigen::Quaternionf* orientation);

}  // namespace agpush::features
