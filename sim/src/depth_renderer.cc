#include "agpush/sim/depth_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace agpush::sim {
namespace {

std::atomic<bool> g_any_context_created{false};

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 p_C;
uniform mat4 clip_from_camera;
out float z_C;
void main() {
  z_C = p_C.z;
  gl_Position = clip_from_camera * vec4(p_C, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in float z_C;
layout(location = 0) out float depth;
void main() { depth = z_C; }
)";

GLuint Compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("depth renderer: shader compilation failed: ") + log);
  }
  return shader;
}

// Column-major clip-from-camera matrix. Pixel (u, v) of camera.h has its
// centre at GL window coordinates (u + 0.5, v + 0.5): the y axis is flipped
// with respect to GL's usual bottom-up convention so that the first row
// glReadPixels returns is image row 0 (the top). w_clip = z_C.
void ClipFromCamera(const CameraIntrinsics& k, double clip_near, double clip_far, float out[16]) {
  const double W = k.width, H = k.height, n = clip_near, f = clip_far;
  double m[4][4] = {{2 * k.fx / W, 0, (2 * k.cx + 1 - W) / W, 0},
                    {0, 2 * k.fy / H, (2 * k.cy + 1 - H) / H, 0},
                    {0, 0, (f + n) / (f - n), -2 * f * n / (f - n)},
                    {0, 0, 1, 0}};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m[r][c]);
}

TriangleMesh MakeTableMesh(const TableRectangle& t) {
  TriangleMesh m;
  m.vertices = {{t.x_min, t.y_min, 0}, {t.x_max, t.y_min, 0}, {t.x_max, t.y_max, 0}, {t.x_min, t.y_max, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Throws unless every triangle of the mesh indexes its vertices; `item`
// names the render item.
void CheckTriangles(const TriangleMesh& mesh, std::size_t item) {
  const auto n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      if (i < 0 || i >= n) {
        throw std::invalid_argument("depth renderer: render item " + std::to_string(item) + ": vertex index " +
                                    std::to_string(i) + " out of range (" + std::to_string(n) + " vertices)");
      }
    }
  }
}

// Appends the mesh's vertices in the camera frame, as floats, and its
// triangles' indices, which CheckTriangles has checked.
void AppendMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X_CM, std::vector<float>* vertices_C,
                std::vector<unsigned>* indices) {
  const auto offset = static_cast<unsigned>(vertices_C->size() / 3);
  for (const auto& p_M : mesh.vertices) {
    const Eigen::Vector3d p_C = X_CM * p_M;
    vertices_C->push_back(static_cast<float>(p_C.x()));
    vertices_C->push_back(static_cast<float>(p_C.y()));
    vertices_C->push_back(static_cast<float>(p_C.z()));
  }
  for (const auto& t : mesh.triangles) {
    for (int i : t) indices->push_back(offset + static_cast<unsigned>(i));
  }
}

// The framebuffer's red channel as a depth image, NaN outside [near, far]
// (which also covers the cleared value 0, "no surface").
DepthImage ReadDepth(const CameraIntrinsics& intrinsics) {
  DepthImage image;
  image.width = intrinsics.width;
  image.height = intrinsics.height;
  image.z.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, image.width, image.height, GL_RED, GL_FLOAT, image.z.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw std::runtime_error("depth renderer: OpenGL error " + std::to_string(error));
  const float near = static_cast<float>(intrinsics.near), far = static_cast<float>(intrinsics.far);
  for (float& z : image.z) {
    if (!(z >= near && z <= far)) z = std::numeric_limits<float>::quiet_NaN();
  }
  return image;
}

}  // namespace

void TableRectangle::Validate() const {
  if (!(std::isfinite(x_min) && std::isfinite(x_max) && x_min < x_max)) {
    throw std::invalid_argument("table rectangle: x_min must be < x_max, got " + std::to_string(x_min) + " and " +
                                std::to_string(x_max));
  }
  if (!(std::isfinite(y_min) && std::isfinite(y_max) && y_min < y_max)) {
    throw std::invalid_argument("table rectangle: y_min must be < y_max, got " + std::to_string(y_min) + " and " +
                                std::to_string(y_max));
  }
}

void DepthRendererOptions::Validate() const { table.Validate(); }

struct DepthRenderer::Context {
  OSMesaContext context = nullptr;
  // OSMesaMakeCurrent needs a colour buffer; everything is drawn into the
  // framebuffer object of Target, so one pixel suffices.
  unsigned char pixel[4] = {0, 0, 0, 0};

  Context() {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    g_any_context_created = true;
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw std::runtime_error("depth renderer: OSMesa could not create an OpenGL 3.3 core context");
    MakeCurrent();
  }
  ~Context() { OSMesaDestroyContext(context); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, pixel, GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("depth renderer: OSMesaMakeCurrent failed");
  }

  // Leaves no thread holding this context, so that the renderer may be used
  // or destroyed next by another thread (a worker pool's slot moves between
  // threads from one loop to the next).
  static void Release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

  // Current on the calling thread for one scope.
  class Scope {
   public:
    explicit Scope(Context& c) { c.MakeCurrent(); }
    ~Scope() { Release(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };
};

struct DepthRenderer::Pipeline {
  GLuint program = 0, vao = 0, vbo = 0, ebo = 0;
  GLint clip_from_camera = -1;

  Pipeline() {
    const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
    GLuint fs = 0;
    try {
      fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
    } catch (...) {
      glDeleteShader(vs);
      throw;
    }
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[2048] = {0};
      glGetProgramInfoLog(program, sizeof(log) - 1, nullptr, log);
      glDeleteProgram(program);
      throw std::runtime_error(std::string("depth renderer: shader link failed: ") + log);
    }
    clip_from_camera = glGetUniformLocation(program, "clip_from_camera");
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glEnableVertexAttribArray(0);
  }
  // Draws the triangles through the camera's projection into the bound
  // framebuffer.
  void Draw(const CameraIntrinsics& intrinsics, const std::vector<float>& vertices_C,
            const std::vector<unsigned>& indices) const {
    // The clip planes only bound the depth test; [near, far] is applied to
    // the read-back values. 0.05 m keeps the float depth buffer resolution
    // near 0.02 mm at 4 m.
    const double clip_near = std::min(0.05, 0.5 * intrinsics.near);
    const double clip_far = std::max(10.0, 2.0 * intrinsics.far);
    float clip[16];
    ClipFromCamera(intrinsics, clip_near, clip_far, clip);
    glUseProgram(program);
    glUniformMatrix4fv(clip_from_camera, 1, GL_FALSE, clip);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_C.size() * sizeof(float)), vertices_C.data(),
                 GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(),
                 GL_STREAM_DRAW);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  }

  ~Pipeline() {
    glDeleteBuffers(1, &ebo);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
  }
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;
};

struct DepthRenderer::Target {
  GLuint fbo = 0, colour = 0, depth = 0;
  int width = 0, height = 0;

  Target(int w, int h) {
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &colour);
    glGenRenderbuffers(1, &depth);
    Resize(w, h);
  }
  ~Target() {
    glDeleteRenderbuffers(1, &depth);
    glDeleteRenderbuffers(1, &colour);
    glDeleteFramebuffers(1, &fbo);
  }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;

  // Binds the target, grown to hold a width × height image if it is smaller,
  // and clears that much of it.
  void Begin(int w, int h) {
    if (w > width || h > height) Resize(std::max(w, width), std::max(h, height));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0);  // z = 0 marks "no surface"
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  void Resize(int w, int h) {
    width = w;
    height = h;
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32F, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("depth renderer: the " + std::to_string(w) + "x" + std::to_string(h) +
                               " float render target is incomplete (status " + std::to_string(status) + ")");
    }
  }
};

DepthRenderer::DepthRenderer(const CameraIntrinsics& intrinsics, const DepthRendererOptions& options)
    : intrinsics_(intrinsics), options_(options) {
  intrinsics_.Validate();
  options_.Validate();
  table_ = MakeTableMesh(options_.table);
  context_ = std::make_unique<Context>();
  const GLubyte* name = glGetString(GL_RENDERER);
  gl_renderer_ = name ? reinterpret_cast<const char*>(name) : "";
  pipeline_ = std::make_unique<Pipeline>();
  target_ = std::make_unique<Target>(intrinsics_.width, intrinsics_.height);
  glDisable(GL_CULL_FACE);  // meshes need not be closed or consistently wound
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  Context::Release();
}

DepthRenderer::~DepthRenderer() {
  // The GL objects are deleted in the members' destructors, which need the
  // context current on this thread.
  if (context_) {
    try {
      context_->MakeCurrent();
    } catch (...) {
      // Nothing sensible remains to do; the context goes away next.
    }
  }
}

DepthImage DepthRenderer::Render(const std::vector<RenderItem>& items, const Eigen::Isometry3d& X_WC) {
  return Render(items, X_WC, intrinsics_);
}

DepthImage DepthRenderer::Render(const std::vector<RenderItem>& items, const Eigen::Isometry3d& X_WC,
                                 const CameraIntrinsics& intrinsics) {
  intrinsics.Validate();
  // Vertices go to the camera frame on the CPU in double precision; the GPU
  // only projects, so large world coordinates cost no float precision.
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  vertices_C_.clear();
  indices_.clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].mesh) throw std::invalid_argument("depth renderer: render item " + std::to_string(i) + " has no mesh");
    CheckTriangles(*items[i].mesh, i);
    AppendMesh(*items[i].mesh, X_CW * items[i].X_WM, &vertices_C_, &indices_);
  }
  if (options_.draw_table) AppendMesh(table_, X_CW * Eigen::Isometry3d::Identity(), &vertices_C_, &indices_);

  const Context::Scope current(*context_);
  target_->Begin(intrinsics.width, intrinsics.height);
  if (!indices_.empty()) pipeline_->Draw(intrinsics, vertices_C_, indices_);
  return ReadDepth(intrinsics);
}

void ConfigureRasterizerThreads(int threads) {
  if (threads < 0) throw std::invalid_argument("rasteriser threads must be >= 0, got " + std::to_string(threads));
  if (g_any_context_created) {
    throw std::logic_error(
        "ConfigureRasterizerThreads: an OSMesa context already exists in this process; llvmpipe has read "
        "LP_NUM_THREADS already, so call it at the start of main");
  }
  ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
}

}  // namespace agpush::sim
