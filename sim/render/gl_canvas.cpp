#include "sim/render/gl_canvas.h"

// OSMesa's header declares the GL types it needs; GL/gl.h must come first for them.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace corridor::sim::render {

namespace {

constexpr int kMaxSidePx = 8192;

static_assert(sizeof(Rgb) == 3, "drawPoints hands Rgb arrays to GL as packed bytes");

void glColour(Rgb c) { glColor3ub(c.r, c.g, c.b); }

void glVertex(const Eigen::Vector3d& p) { glVertex3d(p.x(), p.y(), p.z()); }

// A fixed light from above and slightly behind the default camera, so that in any view tops are
// brightest and the two families of side faces differ.
Rgb faceLit(Rgb c, const Eigen::Vector3d& normal_world) {
  static const Eigen::Vector3d kLight = Eigen::Vector3d(0.35, 0.55, 1.0).normalized();
  const double k = 0.6 + 0.4 * std::abs(normal_world.dot(kLight));
  const auto scale = [k](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * k), 0L, 255L));
  };
  return {scale(c.r), scale(c.g), scale(c.b)};
}

}  // namespace

struct GlCanvas::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;
  int width = 0;
  int height = 0;
};

GlCanvas::GlCanvas() : impl_(std::make_unique<Impl>()) {
  // A compatibility context: the fixed-function pipeline draws these few flat primitives
  // without any shader code of ours.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            2,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            1,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  }
}

GlCanvas::~GlCanvas() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void GlCanvas::begin(int width, int height, Rgb background) {
  if (width < 1 || height < 1 || width > kMaxSidePx || height > kMaxSidePx) {
    throw std::invalid_argument("GlCanvas: picture size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1.." +
                                std::to_string(kMaxSidePx));
  }
  impl_->width = width;
  impl_->height = height;
  impl_->rgba.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->rgba.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }
  // Row 0 of the buffer is the top row, as in RgbImage and PNG.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glViewport(0, 0, width, height);
  // Exact colours: tests and readers compare pixels with the palette.
  glDisable(GL_DITHER);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POINT_SMOOTH);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void GlCanvas::setCamera(const Eigen::Matrix4d& projection, const Eigen::Matrix4d& view) {
  // Eigen's default storage is column-major, the order glLoadMatrixd expects.
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
}

void GlCanvas::drawBox(const Eigen::Isometry3d& pose_world_box,
                       const Eigen::Vector3d& half_extents_m, Rgb colour, Shading shading) {
  const Eigen::Vector3d& h = half_extents_m;
  const auto corner = [&](int sx, int sy, int sz) -> Eigen::Vector3d {
    return pose_world_box * Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z());
  };
  // Each face: its outward normal in box axes and its corners counter-clockwise seen from out.
  struct Face {
    Eigen::Vector3d normal;
    int c[4][3];
  };
  static const Face kFaces[6] = {
      {{0, 0, 1}, {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}},
      {{0, 0, -1}, {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}}},
      {{1, 0, 0}, {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}}},
      {{-1, 0, 0}, {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}}},
      {{0, 1, 0}, {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}}},
      {{0, -1, 0}, {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}},
  };
  glBegin(GL_QUADS);
  for (const Face& f : kFaces) {
    const Eigen::Vector3d normal_world = pose_world_box.linear() * f.normal;
    glColour(shading == Shading::kFaceLit ? faceLit(colour, normal_world) : colour);
    for (const auto& c : f.c) glVertex(corner(c[0], c[1], c[2]));
  }
  glEnd();
}

void GlCanvas::drawPolygon(const std::vector<Eigen::Vector3d>& corners, Rgb colour) {
  if (corners.size() < 3) return;
  glColour(colour);
  glBegin(GL_POLYGON);
  for (const auto& p : corners) glVertex(p);
  glEnd();
}

void GlCanvas::drawPolyline(const std::vector<Eigen::Vector3d>& points, Rgb colour, double width_px,
                            bool on_top) {
  if (points.size() < 2) return;
  if (on_top) glDisable(GL_DEPTH_TEST);
  glLineWidth(static_cast<GLfloat>(std::clamp(width_px, 1.0, 64.0)));
  glColour(colour);
  glBegin(GL_LINE_STRIP);
  for (const auto& p : points) glVertex(p);
  glEnd();
  if (on_top) glEnable(GL_DEPTH_TEST);
}

void GlCanvas::drawSegments(const std::vector<Eigen::Vector3d>& ends, Rgb colour, double width_px,
                            bool on_top) {
  if (ends.size() < 2) return;
  if (on_top) glDisable(GL_DEPTH_TEST);
  glLineWidth(static_cast<GLfloat>(std::clamp(width_px, 1.0, 64.0)));
  glColour(colour);
  glBegin(GL_LINES);
  for (std::size_t i = 0; i + 1 < ends.size(); i += 2) {
    glVertex(ends[i]);
    glVertex(ends[i + 1]);
  }
  glEnd();
  if (on_top) glEnable(GL_DEPTH_TEST);
}

void GlCanvas::drawPoints(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<Rgb>& colours, double size_px) {
  if (points.size() != colours.size()) {
    throw std::invalid_argument("GlCanvas::drawPoints: " + std::to_string(points.size()) +
                                " points but " + std::to_string(colours.size()) + " colours");
  }
  if (points.empty()) return;
  glPointSize(static_cast<GLfloat>(std::clamp(size_px, 1.0, 64.0)));
  // Vertex arrays: a cloud has hundreds of thousands of points, too many for glVertex calls.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Eigen::Vector3f), points.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Rgb), colours.data());
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

RgbImage GlCanvas::finish() {
  if (impl_->width == 0) throw std::logic_error("GlCanvas::finish before begin");
  glFinish();
  RgbImage image(impl_->width, impl_->height);
  auto& rgb = image.data();
  const std::size_t pixels = static_cast<std::size_t>(impl_->width) * impl_->height;
  for (std::size_t i = 0; i < pixels; ++i) {
    rgb[3 * i] = impl_->rgba[4 * i];
    rgb[3 * i + 1] = impl_->rgba[4 * i + 1];
    rgb[3 * i + 2] = impl_->rgba[4 * i + 2];
  }
  return image;
}

Eigen::Matrix4d GlCanvas::orthographic(double left, double right, double bottom, double top,
                                       double near_m, double far_m) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -2.0 / (far_m - near_m);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

Eigen::Matrix4d GlCanvas::perspective(double fov_y_rad, double aspect, double near_m,
                                      double far_m) {
  const double f = 1.0 / std::tan(0.5 * fov_y_rad);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d GlCanvas::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                 const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

}  // namespace corridor::sim::render
