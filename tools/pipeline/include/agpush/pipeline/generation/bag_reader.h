#pragma once
/// @file
/// Pushes recorded in a ROS 1 bag, read with Debian's ROS libraries
/// (librosbag, the sensor_msgs, geometry_msgs and tf2 messages, tf2's
/// buffer). Optional: built when those libraries are installed
/// (BagSupportBuilt()); otherwise import-real refuses a bag manifest saying
/// what to install.
///
/// Times are message header stamps [s]. For a push's window [start, end]:
/// the cloud is the last frame stamped before `start` (a PointCloud2 with
/// float32 x, y, z fields, organised or not; other fields are ignored; or a
/// depth Image, 16UC1 in `depth_scale` units or 32FC1 in metres, with the
/// CameraInfo stamped nearest it, undistorted as depth_frame.h does); the
/// trajectory is every fingertip message stamped inside the window
/// (geometry_msgs PointStamped or PoseStamped, or the TF transform of a child
/// frame), carried into the camera frame through TF when it is in another
/// frame (or left in its frame for a given transform to carry), and written
/// at its own stamps, t = stamp - start: not resampled.
/// CompressedImage and compressedDepth are refused.

#include "agpush/features/trajectory.h"
#include "agpush/pipeline/generation/depth_frame.h"

#include <memory>
#include <optional>
#include <string>

namespace agpush::pipeline {

/// Whether this build reads bags.
bool BagSupportBuilt();

/// What to install to read bags, for the error of a build without them.
const char* BagSupportPackages();

struct BagSource {
  std::string file;
  std::string cloud_topic;        ///< sensor_msgs/PointCloud2, or ...
  std::string depth_topic;        ///< ... sensor_msgs/Image with
  std::string camera_info_topic;  ///< sensor_msgs/CameraInfo
  double depth_scale = 0.001;     ///< metres per unit of a 16UC1 image
  std::string fingertip_topic;    ///< geometry_msgs/PointStamped or PoseStamped, or ...
  std::string fingertip_frame;    ///< ... a TF child frame (/tf, /tf_static)
  /// The frame trajectories are carried into; empty = the cloud's or depth
  /// image's header.frame_id.
  std::string camera_frame;
  /// false: the fingertip messages stay in their own frame, which a given
  /// transform carries (the manifest's `tracker`), and TF is not consulted.
  bool carry_with_tf = true;
};

struct BagPush {
  DepthFrame frame;          ///< camera-frame cloud; its pinhole only for a depth image
  bool has_pinhole = false;
  features::Trajectory trajectory_C;  ///< in the camera frame; in the messages' own with carry_with_tf false
};

/// An opened bag with the source's messages read once.
class BagReader {
 public:
  /// Throws std::runtime_error for a missing file or one that is not a bag,
  /// std::invalid_argument naming the file and topic for a missing topic or
  /// one of the wrong message type (CompressedImage named), or a TF frame
  /// that never appears.
  explicit BagReader(const BagSource& source);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// The push in [start, end]; `what` names it in errors: no frame stamped
  /// before start, no fingertip message inside, an unsupported encoding, a
  /// transform TF cannot give.
  BagPush Read(double start, double end, const std::string& what) const;

  const BagSource& source() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agpush::pipeline
