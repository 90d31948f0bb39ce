#include "agpush/pipeline/generation/bag_reader.h"

#include "agpush/base/numbers.h"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

// A message with the stamp it is looked up by.
template <typename M>
struct Stamped {
  double t = 0;
  boost::shared_ptr<const M> msg;
};

struct Tip {
  double t = 0;
  Eigen::Vector3d p;
  std::string frame;
};

std::string Join(const std::map<std::string, std::string>& topics) {
  std::string out;
  for (const auto& [topic, type] : topics) out += (out.empty() ? "" : ", ") + topic + " (" + type + ")";
  return out.empty() ? "none" : out;
}

void CheckType(const std::string& file, const std::map<std::string, std::string>& topics, const std::string& topic,
               const std::vector<std::string>& wanted) {
  const auto it = topics.find(topic);
  if (it == topics.end()) throw std::invalid_argument(file + ": no topic " + topic + " (topics: " + Join(topics) + ")");
  if (it->second == "sensor_msgs/CompressedImage") {
    throw std::invalid_argument(file + ": " + topic +
                                " holds sensor_msgs/CompressedImage (compressed or compressedDepth): record the raw "
                                "depth sensor_msgs/Image (16UC1 or 32FC1)");
  }
  if (std::find(wanted.begin(), wanted.end(), it->second) == wanted.end()) {
    std::string w;
    for (const auto& x : wanted) w += (w.empty() ? "" : " or ") + x;
    throw std::invalid_argument(file + ": " + topic + " holds " + it->second + ", expected " + w);
  }
}

pcl::PointCloud<pcl::PointXYZ> CloudOf(const sensor_msgs::PointCloud2& m, const std::string& what) {
  int offset[3] = {-1, -1, -1};
  for (const auto& f : m.fields) {
    const int axis = f.name == "x" ? 0 : f.name == "y" ? 1 : f.name == "z" ? 2 : -1;
    if (axis >= 0 && f.datatype == sensor_msgs::PointField::FLOAT32 && f.count == 1) offset[axis] = static_cast<int>(f.offset);
  }
  if (offset[0] < 0 || offset[1] < 0 || offset[2] < 0) {
    throw std::invalid_argument(what + ": the PointCloud2 has no float32 x, y and z fields");
  }
  if (m.is_bigendian) throw std::invalid_argument(what + ": a big-endian PointCloud2 is not supported");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.width = m.width;
  cloud.height = m.height;
  cloud.is_dense = false;
  cloud.resize(static_cast<std::size_t>(m.width) * m.height);
  for (std::uint32_t r = 0; r < m.height; ++r) {
    for (std::uint32_t c = 0; c < m.width; ++c) {
      const std::uint8_t* at = m.data.data() + static_cast<std::size_t>(r) * m.row_step + static_cast<std::size_t>(c) * m.point_step;
      float xyz[3];
      for (int a = 0; a < 3; ++a) std::memcpy(&xyz[a], at + offset[a], sizeof(float));
      cloud[static_cast<std::size_t>(r) * m.width + c] = pcl::PointXYZ(xyz[0], xyz[1], xyz[2]);
    }
  }
  return cloud;
}

DepthCamera CameraOf(const sensor_msgs::CameraInfo& info, const std::string& what) {
  if (!info.distortion_model.empty() && info.distortion_model != "plumb_bob") {
    throw std::invalid_argument(what + ": CameraInfo distortion_model " + info.distortion_model +
                                " is not supported (plumb_bob: OpenCV's k1 k2 p1 p2 k3)");
  }
  DepthCamera c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.fx = info.K[0];
  c.fy = info.K[4];
  c.cx = info.K[2];
  c.cy = info.K[5];
  if (!info.D.empty() && info.D.size() != 5) {
    throw std::invalid_argument(what + ": CameraInfo has " + std::to_string(info.D.size()) +
                                " distortion coefficients; agpush takes OpenCV's five");
  }
  for (std::size_t i = 0; i < info.D.size(); ++i) c.distortion[i] = info.D[i];
  c.Validate(what + ": CameraInfo");
  return c;
}

DepthFrame FrameOfImage(const sensor_msgs::Image& m, const DepthCamera& camera, double depth_scale,
                        const std::string& what) {
  const int w = static_cast<int>(m.width), h = static_cast<int>(m.height);
  if (m.is_bigendian) throw std::invalid_argument(what + ": a big-endian depth Image is not supported");
  if (m.encoding == "16UC1" || m.encoding == "mono16") {
    std::vector<std::uint16_t> units(static_cast<std::size_t>(w) * h);
    for (int v = 0; v < h; ++v) std::memcpy(&units[static_cast<std::size_t>(v) * w], &m.data[static_cast<std::size_t>(v) * m.step], w * 2);
    return DepthFrameFromUnits(units, w, h, depth_scale, camera, what);
  }
  if (m.encoding == "32FC1") {
    std::vector<float> metres(static_cast<std::size_t>(w) * h);
    for (int v = 0; v < h; ++v) std::memcpy(&metres[static_cast<std::size_t>(v) * w], &m.data[static_cast<std::size_t>(v) * m.step], w * 4);
    return DepthFrameFromMetres(metres, w, h, camera, what);
  }
  throw std::invalid_argument(what + ": depth Image encoding " + m.encoding +
                              " is not supported (16UC1 in depth_scale units, 32FC1 in metres)");
}

// The bag's topics with their message types.
std::map<std::string, std::string> TopicTypes(const rosbag::Bag& bag) {
  std::map<std::string, std::string> topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) topics[c->topic] = c->datatype;
  return topics;
}

// Each topic the source names must be in the bag with a type agpush reads.
void CheckSourceTopics(const std::string& file, const std::map<std::string, std::string>& topics, const BagSource& source) {
  if (!source.cloud_topic.empty()) {
    CheckType(file, topics, source.cloud_topic, {"sensor_msgs/PointCloud2"});
  } else {
    CheckType(file, topics, source.depth_topic, {"sensor_msgs/Image"});
    CheckType(file, topics, source.camera_info_topic, {"sensor_msgs/CameraInfo"});
  }
  if (!source.fingertip_topic.empty()) {
    CheckType(file, topics, source.fingertip_topic, {"geometry_msgs/PointStamped", "geometry_msgs/PoseStamped"});
  }
}

}  // namespace

bool BagSupportBuilt() { return true; }

const char* BagSupportPackages() {
  return "librosbag-dev libsensor-msgs-dev libgeometry-msgs-dev libtf2-dev libtf2-msgs-dev";
}

struct BagReader::Impl {
  BagSource source;
  std::vector<Stamped<sensor_msgs::PointCloud2>> clouds;
  std::vector<Stamped<sensor_msgs::Image>> images;
  std::vector<Stamped<sensor_msgs::CameraInfo>> infos;
  std::vector<Tip> tips;
  std::unique_ptr<tf2::BufferCore> tf;

  void Collect(const rosbag::MessageInstance& m, bool tf_topics);
  void CollectTf(const rosbag::MessageInstance& m);
  void SortByTime();
};

// Keeps a message of one of the source's topics; a topic name left empty
// matches none.
void BagReader::Impl::Collect(const rosbag::MessageInstance& m, bool tf_topics) {
  const std::string& topic = m.getTopic();
  if (topic == source.cloud_topic && !topic.empty()) {
    auto msg = m.instantiate<sensor_msgs::PointCloud2>();
    clouds.push_back({msg->header.stamp.toSec(), msg});
  } else if (topic == source.depth_topic && !topic.empty()) {
    auto msg = m.instantiate<sensor_msgs::Image>();
    images.push_back({msg->header.stamp.toSec(), msg});
  } else if (topic == source.camera_info_topic && !topic.empty()) {
    auto msg = m.instantiate<sensor_msgs::CameraInfo>();
    infos.push_back({msg->header.stamp.toSec(), msg});
  } else if (topic == source.fingertip_topic && !topic.empty()) {
    if (auto p = m.instantiate<geometry_msgs::PointStamped>()) {
      tips.push_back({p->header.stamp.toSec(), {p->point.x, p->point.y, p->point.z}, p->header.frame_id});
    } else if (auto q = m.instantiate<geometry_msgs::PoseStamped>()) {
      tips.push_back({q->header.stamp.toSec(), {q->pose.position.x, q->pose.position.y, q->pose.position.z},
                      q->header.frame_id});
    }
  } else if ((topic == "/tf" || topic == "/tf_static") && tf_topics) {
    CollectTf(m);
  }
}

// Every transform goes into the buffer (all of time: a push window may lie
// anywhere in the bag); one of the fingertip frame on /tf is also a tip.
void BagReader::Impl::CollectTf(const rosbag::MessageInstance& m) {
  const std::string& topic = m.getTopic();
  if (!tf) tf = std::make_unique<tf2::BufferCore>(ros::Duration(std::numeric_limits<std::int32_t>::max()));
  auto msg = m.instantiate<tf2_msgs::TFMessage>();
  for (const auto& t : msg->transforms) {
    tf->setTransform(t, "bag", topic == "/tf_static");
    if (!source.fingertip_frame.empty() && t.child_frame_id == source.fingertip_frame && topic == "/tf") {
      tips.push_back({t.header.stamp.toSec(), {t.transform.translation.x, t.transform.translation.y,
                                               t.transform.translation.z},
                      t.header.frame_id});
    }
  }
}

// Stable: messages with one stamp keep their order in the bag.
void BagReader::Impl::SortByTime() {
  auto by_time = [](const auto& a, const auto& b) { return a.t < b.t; };
  std::stable_sort(clouds.begin(), clouds.end(), by_time);
  std::stable_sort(images.begin(), images.end(), by_time);
  std::stable_sort(infos.begin(), infos.end(), by_time);
  std::stable_sort(tips.begin(), tips.end(), by_time);
}

BagReader::BagReader(const BagSource& source) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.source = source;
  const std::string& file = source.file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(file + ": no such bag file");
  rosbag::Bag bag;
  try {
    bag.open(file, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(file + ": not a ROS bag (" + e.what() + ")");
  }
  const std::map<std::string, std::string> topics = TopicTypes(bag);
  CheckSourceTopics(file, topics, source);
  const bool tf_topics = topics.count("/tf") || topics.count("/tf_static");
  rosbag::View view(bag);
  for (const rosbag::MessageInstance& m : view) d.Collect(m, tf_topics);
  if (!source.fingertip_frame.empty() && (!d.tf || !d.tf->_frameExists(source.fingertip_frame))) {
    throw std::invalid_argument(file + ": TF frame " + source.fingertip_frame + " never appears on /tf or /tf_static");
  }
  d.SortByTime();
}

BagReader::~BagReader() = default;

const BagSource& BagReader::source() const { return impl_->source; }

BagPush BagReader::Read(double start, double end, const std::string& what) const {
  const Impl& d = *impl_;
  const BagSource& s = d.source;
  BagPush push;
  std::string camera_frame = s.camera_frame;
  double frame_t = 0;
  auto before = [&](const auto& list) {
    const auto it = std::lower_bound(list.begin(), list.end(), start, [](const auto& m, double t) { return m.t < t; });
    if (it == list.begin()) {
      throw std::invalid_argument(what + ": no frame on " + (s.cloud_topic.empty() ? s.depth_topic : s.cloud_topic) +
                                  " stamped before the window's start " + base::FormatG9(start));
    }
    return std::prev(it);
  };
  if (!s.cloud_topic.empty()) {
    const auto it = before(d.clouds);
    frame_t = it->t;
    if (camera_frame.empty()) camera_frame = it->msg->header.frame_id;
    push.frame.cloud_C = CloudOf(*it->msg, what + ": " + s.cloud_topic);
  } else {
    const auto it = before(d.images);
    frame_t = it->t;
    if (camera_frame.empty()) camera_frame = it->msg->header.frame_id;
    if (d.infos.empty()) throw std::invalid_argument(what + ": no message on " + s.camera_info_topic);
    const auto nearest = std::min_element(d.infos.begin(), d.infos.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.t - frame_t) < std::abs(b.t - frame_t);
    });
    push.frame = FrameOfImage(*it->msg, CameraOf(*nearest->msg, what + ": " + s.camera_info_topic), s.depth_scale,
                              what + ": " + s.depth_topic);
    push.has_pinhole = true;
  }
  const std::string& tip_source = s.fingertip_topic.empty() ? "TF frame " + s.fingertip_frame : s.fingertip_topic;
  for (const Tip& tip : d.tips) {
    if (tip.t < start || tip.t > end) continue;
    Eigen::Vector3d p = tip.p;
    if (s.carry_with_tf && !tip.frame.empty() && tip.frame != camera_frame) {
      if (!d.tf) {
        throw std::invalid_argument(what + ": " + tip_source + " is in frame " + tip.frame + ", not the camera's (" +
                                    camera_frame + "), and the bag has no /tf to carry it");
      }
      try {
        const auto T = d.tf->lookupTransform(camera_frame, tip.frame, ros::Time(tip.t));
        const auto& q = T.transform.rotation;
        const auto& x = T.transform.translation;
        p = Eigen::Quaterniond(q.w, q.x, q.y, q.z) * p + Eigen::Vector3d(x.x, x.y, x.z);
      } catch (const tf2::TransformException& e) {
        throw std::invalid_argument(what + ": TF cannot carry " + tip.frame + " into " + camera_frame + " at " +
                                    base::FormatG9(tip.t) + " (" + e.what() + ")");
      }
    }
    push.trajectory_C.push_back({tip.t - start, p});
  }
  if (push.trajectory_C.empty()) {
    throw std::invalid_argument(what + ": no fingertip message on " + tip_source + " inside the window [" +
                                base::FormatG9(start) + ", " + base::FormatG9(end) + "]");
  }
  return push;
}

}  // namespace agpush::pipeline
