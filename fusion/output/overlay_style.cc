#include "fusion/output/overlay_style.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

std::string_view MeshStyleName(MeshStyle style) {
  switch (style) {
    case MeshStyle::kOff: return "off";
    case MeshStyle::kWire: return "wire";
    case MeshStyle::kShade: return "shade";
  }
  return "?";
}

std::optional<MeshStyle> ParseMeshStyle(std::string_view name) {
  for (MeshStyle style : {MeshStyle::kOff, MeshStyle::kWire, MeshStyle::kShade})
    if (MeshStyleName(style) == name) return style;
  return std::nullopt;
}

void OverlayOptions::Validate() const {
  if (!(scale > 0 && scale <= 4))
    throw std::invalid_argument("OverlayOptions.scale must be in (0, 4], got " + std::to_string(scale));
  if (line_width < 1 || line_width > 20)
    throw std::invalid_argument("OverlayOptions.line_width must be in [1, 20], got " + std::to_string(line_width));
  if (!(mesh_opacity >= 0 && mesh_opacity <= 1))
    throw std::invalid_argument("OverlayOptions.mesh_opacity must be in [0, 1], got " + std::to_string(mesh_opacity));
}

cv::Scalar TrackColour(int id) {
  // BGR. Bright and far apart in hue, so that they stay apart over skin, clothes and walls.
  static const cv::Scalar kPalette[] = {
      {64, 64, 255},   {255, 200, 64}, {80, 230, 80},  {0, 200, 255},  {255, 90, 220},
      {200, 230, 0},   {180, 130, 255}, {60, 255, 170}, {40, 140, 255}, {255, 140, 120},
  };
  constexpr int kCount = sizeof(kPalette) / sizeof(kPalette[0]);
  if (id < 0) return {160, 160, 160};
  return kPalette[id % kCount];
}

cv::Scalar Tint(const cv::Scalar& colour, double amount) {
  cv::Scalar tinted;
  for (int c = 0; c < 3; ++c) tinted[c] = colour[c] + amount * (255.0 - colour[c]);
  return tinted;
}

bool Drawable(const cv::Point2d& p, const cv::Size& size) {
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= -size.width && p.x <= 2.0 * size.width &&
         p.y >= -size.height && p.y <= 2.0 * size.height;
}

}  // namespace tcap
