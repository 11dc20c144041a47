#pragma once
/// @file How overlays look (overlay_drawing.h, overlay_mesh.h): the options, the track
/// palette, and the map from camera pixels to overlay pixels.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>

namespace tcap {

/// How the fitted meshes are drawn.
enum class MeshStyle {
  kOff,    ///< not at all
  kWire,   ///< the triangle edges of the surface the camera sees (z-buffered wireframe)
  kShade,  ///< a semi-transparent, shaded, z-buffered silhouette with its outline
};

/// "off", "wire" or "shade".
std::string_view MeshStyleName(MeshStyle style);
/// The style called `name` ("off", "wire", "shade"), or nothing.
std::optional<MeshStyle> ParseMeshStyle(std::string_view name);

/// Settings of the overlay drawing.
struct OverlayOptions {
  /// Overlay image pixels per camera pixel (the frame is resized by it). 0.5 halves a
  /// 1080 x 1920 phone frame: enough to judge a fit, a quarter of the pixels to encode.
  /// Range (0, 4].
  double scale = 0.5;
  /// Width of skeleton limbs in overlay pixels; joints, hand and face chains, mesh
  /// outlines and labels are sized from it. Range [1, 20].
  int line_width = 2;
  /// How meshes are drawn.
  MeshStyle mesh = MeshStyle::kShade;
  /// Weight of the mesh colour over the frame (shade and wire), in [0, 1]: 0.45 lets the
  /// person show through, so that one sees whether the surface sits on the body.
  double mesh_opacity = 0.45;
  /// Draw the 2D body candidates of each view (small grey dots): what the edges detected,
  /// to compare with the 3D skeleton's projection. Off by default: they clutter.
  bool draw_detections = false;

  /// @throws std::invalid_argument naming the offending field and its allowed range.
  void Validate() const;
};

/// The colour (BGR) of track `id`: a fixed palette of 10 distinct bright colours indexed
/// by id modulo 10, so a person keeps its colour in every view and frame; grey for id < 0.
cv::Scalar TrackColour(int id);

/// `colour` mixed with white, `amount` in [0, 1] (0: unchanged): a lighter tint of a
/// person's colour for their hands and face.
cv::Scalar Tint(const cv::Scalar& colour, double amount);

/// Where camera pixel `camera_pixel` lies in an overlay of scale `scale`: the overlay
/// pixel whose area covers it, scale * (p + 0.5) - 0.5 (pixel centres at integers).
inline cv::Point2d OverlayPixel(const Eigen::Vector2d& camera_pixel, double scale) {
  return {scale * (camera_pixel.x() + 0.5) - 0.5, scale * (camera_pixel.y() + 0.5) - 0.5};
}

/// Whether overlay point `p` is close enough to an image of `size` to be drawn: within
/// one image size of it on every side. Points far outside (a joint projected through the
/// lens model's edge) would only draw long stray lines, and overflow OpenCV's fixed-point
/// drawing.
bool Drawable(const cv::Point2d& p, const cv::Size& size);

}  // namespace tcap
