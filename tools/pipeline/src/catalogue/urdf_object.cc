#include "agpush/pipeline/catalogue/urdf_object.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

// urdfdom reports through console_bridge, whose handler is process-wide:
// collect its text for agpush's error instead of letting it reach stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr ParseQuietly(const std::string& xml, std::string* messages) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  *messages = handler.text();
  return model;
}

Eigen::Isometry3d PoseOf(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

const urdf::Mesh* MeshOf(const urdf::GeometrySharedPtr& g) {
  return g && g->type == urdf::Geometry::MESH ? static_cast<const urdf::Mesh*>(g.get()) : nullptr;
}

std::string Resolve(const fs::path& folder, std::string filename) {
  if (filename.rfind("file://", 0) == 0) filename = filename.substr(7);
  const fs::path p(filename);
  return (p.is_absolute() ? p : folder / p).lexically_normal().string();
}

double UniformScale(const urdf::Mesh& m, const std::string& where) {
  if (m.scale.x != m.scale.y || m.scale.y != m.scale.z) {
    throw std::invalid_argument(where + ": mesh scale " + base::FormatG9(m.scale.x) + " " + base::FormatG9(m.scale.y) +
                                " " + base::FormatG9(m.scale.z) + " is not uniform; agpush catalogues scale "
                                "both meshes by one mesh_scale");
  }
  if (!(m.scale.x > 0)) throw std::invalid_argument(where + ": mesh scale must be > 0, got " + base::FormatG9(m.scale.x));
  return m.scale.x;
}

bool IsFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool IsMeshFile(const fs::path& p) {
  static const char* kExtensions[] = {".obj", ".ply", ".stl", ".dae", ".glb", ".gltf", ".off"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(std::begin(kExtensions), std::end(kExtensions), ext) != std::end(kExtensions);
}

// Another mesh of the folder for a visual mesh it lacks: the first by name
// that is not the collision mesh, else the collision mesh itself.
std::string FallbackVisual(const fs::path& folder, const std::string& collision) {
  std::vector<std::string> candidates;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (e.is_regular_file(ec) && IsMeshFile(e.path()) && e.path().lexically_normal().string() != collision) {
      candidates.push_back(e.path().lexically_normal().string());
    }
  }
  std::sort(candidates.begin(), candidates.end());
  if (!candidates.empty()) return candidates.front();
  return IsFile(collision) ? collision : "";
}

// The object is the link that carries geometry; a collection's objects
// have exactly one.
urdf::LinkSharedPtr MeshLink(const urdf::ModelInterface& model, const std::string& urdf_path) {
  std::vector<urdf::LinkSharedPtr> links;
  model.getLinks(links);
  urdf::LinkSharedPtr link;
  for (const auto& l : links) {
    if ((l->visual && MeshOf(l->visual->geometry)) || (l->collision && MeshOf(l->collision->geometry))) {
      if (link) {
        throw std::invalid_argument(urdf_path + ": links '" + link->name + "' and '" + l->name +
                                    "' both have meshes; agpush imports one rigid object per URDF");
      }
      link = l;
    }
  }
  if (!link) throw std::invalid_argument(urdf_path + ": no link with a mesh (" + std::to_string(links.size()) + " links)");
  return link;
}

// Stands in for a mesh the URDF lacks or names but the folder does not hold:
// the visual mesh for the collision mesh, another mesh of the folder for the
// visual one. Each substitution is a note.
void SubstituteMissingMeshes(UrdfObject& o, bool has_visual, bool has_collision, const fs::path& folder,
                             const std::string& urdf_path) {
  if (!has_collision || !IsFile(o.collision.path)) {
    if (has_collision) o.notes.push_back("collision mesh " + o.collision.path + " is missing; using the visual mesh");
    o.collision = o.visual;
    o.collision.path = has_visual ? o.visual.path : "";
  }
  if (!has_visual || !IsFile(o.visual.path)) {
    const std::string named = has_visual ? fs::path(o.visual.path).filename().string() : "";
    const std::string fallback = FallbackVisual(folder, o.collision.path);
    if (fallback.empty()) {
      throw std::invalid_argument(urdf_path + ": no usable mesh: " +
                                  (named.empty() ? std::string("the link names none") : named + " is missing") +
                                  " and the folder holds no other mesh");
    }
    o.notes.push_back((named.empty() ? std::string("no visual mesh") : "visual mesh " + named + " is missing") +
                      "; using " + fs::path(fallback).filename().string());
    const UrdfMesh kept = has_visual ? o.visual : o.collision;
    o.visual = {fallback, kept.scale, kept.origin};
  }
  if (!IsFile(o.collision.path)) o.collision = o.visual;
}

}  // namespace

UrdfObject ReadUrdfObject(const std::string& urdf_path) {
  const std::string xml = base::ReadTextFile(urdf_path, "URDF");
  std::string messages;
  const urdf::ModelInterfaceSharedPtr model = ParseQuietly(xml, &messages);
  if (!model) {
    throw std::invalid_argument(urdf_path + ": not a URDF" + (messages.empty() ? "" : " (urdfdom: " + messages + ")"));
  }
  const urdf::LinkSharedPtr link = MeshLink(*model, urdf_path);

  const fs::path folder = fs::absolute(urdf_path).lexically_normal().parent_path();
  UrdfObject o;
  o.urdf = urdf_path;
  o.name = folder.filename().string();
  const urdf::Mesh* visual = link->visual ? MeshOf(link->visual->geometry) : nullptr;
  const urdf::Mesh* collision = link->collision ? MeshOf(link->collision->geometry) : nullptr;
  if (visual) {
    o.visual = {Resolve(folder, visual->filename), UniformScale(*visual, urdf_path + ": visual"),
                PoseOf(link->visual->origin)};
  }
  if (collision) {
    o.collision = {Resolve(folder, collision->filename), UniformScale(*collision, urdf_path + ": collision"),
                   PoseOf(link->collision->origin)};
  }
  SubstituteMissingMeshes(o, visual != nullptr, collision != nullptr, folder, urdf_path);
  if (o.visual.scale != o.collision.scale) {
    throw std::invalid_argument(urdf_path + ": the visual mesh is scaled by " + base::FormatG9(o.visual.scale) +
                                " and the collision mesh by " + base::FormatG9(o.collision.scale) +
                                "; agpush catalogues scale both by one mesh_scale");
  }
  if (link->inertial) o.urdf_mass = link->inertial->mass;
  return o;
}

std::vector<std::string> FindUrdfs(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {path};
  if (!fs::is_directory(path, ec)) throw std::invalid_argument(path + ": no such URDF file or folder");
  std::vector<std::string> out;
  const auto scan = [&](const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.is_regular_file(ec) && e.path().extension() == ".urdf") out.push_back(e.path().lexically_normal().string());
    }
  };
  scan(path);
  for (const auto& e : fs::directory_iterator(path, ec)) {
    if (e.is_directory(ec)) scan(e.path());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw std::invalid_argument(path + ": no *.urdf file in the folder or its subfolders");
  return out;
}

}  // namespace agpush::pipeline
