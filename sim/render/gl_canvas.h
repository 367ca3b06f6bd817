#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

/// How a solid's faces are lit: flat colour, or darkened by the angle between each face and a
/// fixed light from above (so that walls, tops and sides read apart in perspective).
enum class Shading { kFlat, kFaceLit };

/// An off-screen OpenGL canvas on OSMesa (software rendering: no display, no GPU, no EGL). The
/// context is expensive to create (Mesa compiles its pipeline on first use), so make one and draw
/// many pictures with it. Not thread-safe: one canvas per thread, used from the thread that made
/// it. All coordinates are in metres in whatever world frame the camera is set up for.
class GlCanvas {
 public:
  /// Creates the OSMesa context. Throws std::runtime_error if OSMesa cannot make one.
  GlCanvas();
  ~GlCanvas();
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  /// Starts a picture of width x height pixels cleared to `background` (colour and depth), and
  /// makes this canvas's context current. Throws std::invalid_argument for a size outside
  /// [1, 8192] and std::runtime_error if OSMesa refuses the buffer.
  void begin(int width, int height, Rgb background);

  /// Sets the camera: `projection` (clip from eye) and `view` (eye from world), column-vector
  /// convention as in OpenGL.
  void setCamera(const Eigen::Matrix4d& projection, const Eigen::Matrix4d& view);

  /// Draws the box of half extents `half_extents_m` at `pose_world_box` with depth testing.
  void drawBox(const Eigen::Isometry3d& pose_world_box, const Eigen::Vector3d& half_extents_m,
               Rgb colour, Shading shading = Shading::kFlat);
  /// Draws a filled planar polygon (convex, corners in order) with depth testing.
  void drawPolygon(const std::vector<Eigen::Vector3d>& corners, Rgb colour);
  /// Draws a connected line through `points`, `width_px` pixels wide. With `on_top` it ignores
  /// the depth buffer (overlays such as trajectories stay visible over everything).
  void drawPolyline(const std::vector<Eigen::Vector3d>& points, Rgb colour, double width_px,
                    bool on_top = false);
  /// Draws separate segments: points 2i and 2i+1 are the ends of segment i.
  void drawSegments(const std::vector<Eigen::Vector3d>& ends, Rgb colour, double width_px,
                    bool on_top = false);
  /// Draws square points of `size_px` pixels with depth testing; `colours` is one per point.
  /// Throws std::invalid_argument if the sizes differ.
  void drawPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<Rgb>& colours,
                  double size_px);

  /// Waits for the drawing and returns the picture, top row first.
  [[nodiscard]] RgbImage finish();

  /// Projection for an orthographic view of the box [left, right] x [bottom, top] x [near, far]
  /// of eye coordinates (glOrtho).
  [[nodiscard]] static Eigen::Matrix4d orthographic(double left, double right, double bottom,
                                                    double top, double near_m, double far_m);
  /// Projection for a perspective view with vertical field of view `fov_y_rad` (gluPerspective).
  [[nodiscard]] static Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near_m,
                                                   double far_m);
  /// View matrix of an eye at `eye` looking at `target` with `up` upwards (gluLookAt).
  [[nodiscard]] static Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye,
                                              const Eigen::Vector3d& target,
                                              const Eigen::Vector3d& up);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::render
