#include "render/rasterizer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "base/check.h"

namespace footfall {

namespace {
constexpr double kNear_m = 0.05;
constexpr double kFar_m = 1000.0;

// Vertex buffers of one mesh: positions, shaded colours, instance codes.
struct Buffers {
  GLuint position{0};
  GLuint colour{0};
  GLuint instance{0};
  GLsizei vertices{0};

  void Create() {
    glGenBuffers(1, &position);
    glGenBuffers(1, &colour);
    glGenBuffers(1, &instance);
  }
  void Destroy() {
    const GLuint names[3] = {position, colour, instance};
    glDeleteBuffers(3, names);
  }
  void Upload(const RenderMesh& mesh, GLenum usage) {
    vertices = static_cast<GLsizei>(mesh.positions_W.size());
    auto upload = [&](GLuint buffer, const void* data, std::size_t bytes) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
    };
    upload(position, mesh.positions_W.data(), mesh.positions_W.size() * sizeof(Eigen::Vector3f));
    upload(colour, mesh.colours.data(), mesh.colours.size() * 4);
    upload(instance, mesh.instances.data(), mesh.instances.size() * 4);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  void Draw(Rasterizer::Pass pass) const {
    if (vertices == 0) return;
    glBindBuffer(GL_ARRAY_BUFFER, position);
    glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, pass == Rasterizer::Pass::kColour ? colour : instance);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, vertices);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
};
}  // namespace

struct Rasterizer::Impl {
  OSMesaContext context{nullptr};
  std::vector<std::uint8_t> buffer;  // RGBA, OSMesa renders here
  Buffers static_mesh;
  Buffers dynamic_mesh;

  void MakeCurrent(const CameraIntrinsics& c) {
    FOOTFALL_CHECK(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, c.width_px,
                                     c.height_px) == GL_TRUE);
  }
};

Rasterizer::Rasterizer(const CameraIntrinsics& canvas)
    : canvas_(canvas), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  FOOTFALL_CHECK(s.context != nullptr);
  s.buffer.assign(static_cast<std::size_t>(canvas.width_px) * canvas.height_px * 4, 0);
  s.MakeCurrent(canvas_);
  s.static_mesh.Create();
  s.dynamic_mesh.Create();
  glViewport(0, 0, canvas.width_px, canvas.height_px);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // walls are seen from both sides
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_LIGHTING);
  glDisable(GL_MULTISAMPLE);
  glShadeModel(GL_FLAT);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  // Camera frame (OpenCV axes) to clip coordinates, see the header.
  const double W = canvas.width_px, H = canvas.height_px;
  const double a = (kFar_m + kNear_m) / (kFar_m - kNear_m);
  const double b = -2.0 * kFar_m * kNear_m / (kFar_m - kNear_m);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * canvas.fx_px / W;
  P(0, 2) = (2.0 * canvas.cx_px + 1.0) / W - 1.0;
  P(1, 1) = 2.0 * canvas.fy_px / H;
  P(1, 2) = (2.0 * canvas.cy_px + 1.0) / H - 1.0;
  P(2, 2) = a;
  P(2, 3) = b;
  P(3, 2) = 1.0;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(P.data());  // Eigen is column-major, as OpenGL
  glMatrixMode(GL_MODELVIEW);
}

Rasterizer::~Rasterizer() {
  Impl& s = *impl_;
  s.MakeCurrent(canvas_);
  s.static_mesh.Destroy();
  s.dynamic_mesh.Destroy();
  OSMesaDestroyContext(s.context);
}

void Rasterizer::SetStatic(const RenderMesh& mesh) {
  impl_->MakeCurrent(canvas_);
  impl_->static_mesh.Upload(mesh, GL_STATIC_DRAW);
}

void Rasterizer::SetDynamic(const RenderMesh& mesh) {
  impl_->MakeCurrent(canvas_);
  impl_->dynamic_mesh.Upload(mesh, GL_STREAM_DRAW);
}

void Rasterizer::Draw(const Eigen::Isometry3d& X_WC, Pass pass,
                      const std::array<std::uint8_t, 3>& background, std::vector<std::uint8_t>* rgb,
                      std::vector<float>* depth_m) {
  Impl& s = *impl_;
  s.MakeCurrent(canvas_);
  const Eigen::Matrix4d X_CW = X_WC.inverse().matrix();
  glLoadMatrixd(X_CW.data());
  if (pass == Pass::kColour) {
    glClearColor(background[0] / 255.0f, background[1] / 255.0f, background[2] / 255.0f, 1.0f);
  } else {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  s.static_mesh.Draw(pass);
  s.dynamic_mesh.Draw(pass);
  glFinish();

  const std::size_t n = static_cast<std::size_t>(canvas_.width_px) * canvas_.height_px;
  rgb->resize(n * 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) (*rgb)[3 * i + c] = s.buffer[4 * i + c];
  }
  if (depth_m != nullptr) {
    depth_m->resize(n);
    glReadPixels(0, 0, canvas_.width_px, canvas_.height_px, GL_DEPTH_COMPONENT, GL_FLOAT,
                 depth_m->data());
    const double a = (kFar_m + kNear_m) / (kFar_m - kNear_m);
    const double b = -2.0 * kFar_m * kNear_m / (kFar_m - kNear_m);
    for (float& d : *depth_m) {
      d = d >= 1.0f ? std::numeric_limits<float>::infinity()
                    : static_cast<float>(b / ((2.0 * d - 1.0) - a));
    }
  }
}

}  // namespace footfall
