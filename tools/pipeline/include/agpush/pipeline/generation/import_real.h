#pragma once
/// @file
/// `agpush import-real`: brings human-collected pushes (Kinect clouds, a
/// tracked fingertip, a hand label) into agpush's dataset layout, so that
/// real and simulated data go through the same reader, segmentation and
/// descriptors.
///
/// A manifest (YAML) lists the pushes; paths are relative to it:
/// ```yaml
/// name: kinect-tabletop                 # [A-Za-z0-9_-]+
/// camera: fit_table                     # derive X_WC by fitting the table plane (the default) ...
/// # camera: {xyz: [0, 0, 0.46], quaternion_wxyz: [w, x, y, z]}   # ... or give it (camera pose in W)
/// tracker: camera                       # the trajectory frame: camera (registered to the Kinect,
///                                       # the default), table, or {xyz: [...], rpy: [...]} for X_WT
/// samples:
///   - cloud: scene.pcd                  # camera frame: a whole scene (segmented here) or ...
///     segmented: false                  # ... true for a cloud holding only the object
///     trajectory: push1.csv             # t,x,y,z [s, m], in the tracker frame, ~60 Hz
///     label: translate                  # topple | translate | rotate_left | rotate_right
///     object: milk                      # required: the object × label matrix and --group-by object
///     pose: upright                     # optional
///     push_category: centre             # optional
///     camera: ...                       # optional: this sample's own camera (same forms)
///   - depth: frame.png                  # instead of cloud: a 16-bit depth PNG (TUM, BOP, Azure
///     depth_scale: 0.001                #   Kinect, RealSense tools); metres per unit (0.001 = mm,
///                                       #   the default; 0.0002 = TUM's 5000 per metre)
///     intrinsics: {fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5,
///                  distortion: [k1, k2, p1, p2, k3]}   # distortion optional (OpenCV's five) ...
///     # intrinsics: camera_info.yaml    # ... or a ROS camera_info or OpenCV calibration YAML
///     trajectory: push2.csv
///     label: topple
///     object: milk
/// ```
/// Or the pushes of a ROS 1 bag (bag_reader.h; a build with the ROS
/// libraries): `bag:` names the file and topics, and each sample gives its
/// time window instead of cloud/depth and trajectory. TF carries the
/// fingertip into the camera frame; with `tracker:` given (table or
/// {xyz, rpy}), the fingertip messages are taken in that frame instead:
/// ```yaml
/// bag:
///   file: session.bag
///   depth: /camera/depth/image_raw        # sensor_msgs/Image 16UC1 or 32FC1, with ...
///   camera_info: /camera/depth/camera_info  # ... its sensor_msgs/CameraInfo; or instead:
///   # cloud: /camera/depth/points          # sensor_msgs/PointCloud2 (float32 x, y, z)
///   depth_scale: 0.001                    # metres per unit of 16UC1 (the default)
///   fingertip: /tracker/fingertip         # geometry_msgs/PointStamped or PoseStamped, or:
///   # fingertip_frame: fingertip           # a TF child frame on /tf
///   camera_frame: camera_depth_optical_frame  # optional: default the frame's header.frame_id
/// samples:
///   - {window: [12.0, 13.5], label: translate, object: milk}   # header stamps [s]
/// ```
/// A depth image is undistorted (nearest neighbour) and back-projected by the
/// code that makes simulated clouds (depth_frame.h) into an organised camera-
/// frame cloud, then handled as a PCD would be; depth/ keeps the undistorted
/// image in millimetres (finer units are rounded there; the cloud comes from
/// the original values) and cameras.csv its pinhole.
/// The minimum a real dataset needs: per push, one camera-frame cloud that
/// shows the object before the push (and the table, unless the camera pose
/// is given), a fingertip trajectory through the contact in a frame agpush
/// can carry into the table frame, and a label.
///
/// Each sample's cloud is segmented with sim::SegmentObject (the cluster
/// nearest the fingertip line, as for simulated data) unless marked
/// segmented; an organised cloud also gives the depth image, and the pinhole
/// fitted to it goes to DIR/cameras.csv (id,width,height,fx,fy,cx,cy), since
/// recordings may come from several cameras. There is no
/// object pose trajectory for real data: poses/<id>.csv holds the header only,
/// and the continuous outcome columns of samples.csv are empty. A sample whose
/// table or object cannot be found is an invalid row with its reason.

#include "agpush/pipeline/dataset/layout.h"

#include <cstdint>
#include <string>

namespace agpush::pipeline {

struct ImportOptions {
  std::string out_dir;
  bool write_depth = true;
  void Validate() const;
};

struct ImportSummary {
  std::int64_t samples = 0, valid = 0;
};

/// Throws std::invalid_argument naming the manifest, line and key for a bad
/// manifest, std::runtime_error for an unreadable cloud or trajectory, or an
/// output directory that is not empty.
ImportSummary ImportReal(const std::string& manifest_path, const ImportOptions& options);

}  // namespace agpush::pipeline
