#pragma once
/// @file A CPU z-buffer renderer of person labels: several people's triangle meshes drawn
/// into one camera view at a reduced resolution, giving per pixel the nearest person and
/// its depth. Used for occlusion-aware visibility tests (which keypoint of which person
/// can a camera see?) where a GPU is neither available nor needed: a body mesh at quarter
/// resolution covers a few thousand pixels.
///
/// Conventions (shared with Camera): pixel centres lie at integer coordinates, so a
/// full-resolution image spans [-0.5, W - 0.5) x [-0.5, H - 0.5). The output grid of
/// w x h pixels covers the same area; grid pixel (i, j) is the area of the full-resolution
/// image with floor((u + 0.5) w / W) = i and floor((v + 0.5) h / H) = j.
///
/// Rendering model, and why:
///  - Vertices are projected with Camera::Project (pinhole and lens distortion); triangle
///    edges are then straight lines between the distorted vertex positions. Body-mesh
///    triangles are 1-3 cm, far smaller than the scale on which lens distortion bends lines,
///    so the error is well below a reduced-resolution pixel.
///  - Triangles are clipped in camera space against the plane z = near (Sutherland-Hodgman
///    on that one plane; a triangle becomes 0, 1 or 2 triangles): the part in front of the
///    plane is drawn exactly, the rest is dropped. A mesh around or behind the camera thus
///    never wraps around through the projection's singularity.
///  - Coverage is sampled at pixel centres with the top-left fill rule, on vertex positions
///    snapped to 1/256 grid pixel with exact integer edge functions: two triangles sharing
///    an edge cover every pixel along it exactly once (no cracks, no double cover).
///  - Depth: 1/z is interpolated linearly in the image (barycentric weights, from the
///    unsnapped vertex positions). For a pinhole camera 1/z, not z, is an affine function
///    of the pixel on a planar triangle, so this is the exact perspective-correct depth;
///    interpolating z would bend depths on slanted triangles and let the wrong surface win
///    near intersections. (With lens distortion it is exact at the vertices and a close
///    approximation between them, like the straight edges.) The buffer holds 1/z as float
///    (larger is nearer, 0 is empty), turned into z once at the end.
///  - No back-face culling by default: both windings are drawn, so meshes may be open or
///    inconsistently wound (clipped, hand-made) and the z-test alone decides. A mesh marked
///    RenderMesh::closed skips its back faces (about half its triangles) without changing
///    the result, up to pixel centres exactly on a silhouette edge: seen from outside, the
///    first surface a ray meets on a closed mesh faces the camera. When any of its vertices
///    is behind the near plane the camera may see its inside, and all faces are drawn.
///  - Where two surfaces have exactly the same depth the smaller label wins, so the result
///    never depends on the order of `meshes`.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Settings of RenderLabels.
struct RenderOptions {
  /// Output size = full image size x scale, rounded to the nearest integer (at least 1).
  /// 0.25 (quarter resolution) is plenty for visibility tests. Range (0, 4].
  double scale = 0.25;
  /// Near clipping plane (m, camera z). Surface closer than this is not drawn. At least
  /// 0.002 m: Camera::Project refuses points within 1 mm of the camera.
  double near = 0.05;

  /// @throws std::invalid_argument naming the offending field and its allowed range.
  void Validate() const;
};

/// The rendered label and depth maps of one view, row-major, width x height.
struct LabelImage {
  int width = 0, height = 0;            ///< output grid size (pixels)
  int full_width = 0, full_height = 0;  ///< the camera's image size (pixels)
  double scale = 0.0;                   ///< RenderOptions::scale it was rendered with
  std::vector<int16_t> labels;          ///< RenderMesh::label of the nearest surface, -1 = background
  std::vector<float> depth;             ///< camera z (m) of the nearest surface, +inf = background

  /// Label at grid pixel (x, y); -1 outside the grid.
  int Label(int x, int y) const;
  /// Depth (m) at grid pixel (x, y); +inf outside the grid or where nothing was drawn.
  float Depth(int x, int y) const;
  /// The grid pixel containing full-resolution pixel `image_pixel` (camera pixel units).
  /// Returns false, leaving x and y unchanged, when it lies outside the image.
  bool ToGrid(const Eigen::Vector2d& image_pixel, int* x, int* y) const;
  /// Label at a full-resolution pixel position; -1 outside the image.
  int LabelAtImagePixel(const Eigen::Vector2d& image_pixel) const;
  /// Depth (m) at a full-resolution pixel position; +inf outside the image.
  float DepthAtImagePixel(const Eigen::Vector2d& image_pixel) const;
};

/// One mesh to draw. The pointers are borrowed for the duration of the call.
struct RenderMesh {
  int label = 0;                             ///< written to LabelImage::labels; 0..32767
  const Eigen::Matrix3Xd* vertices = nullptr;  ///< 3 x V, world frame (m)
  const Eigen::Matrix3Xi* faces = nullptr;     ///< 3 x F vertex indices (either winding unless `closed`)
  /// The mesh is closed and every face is wound counter-clockwise seen from outside
  /// (right-handed outward normals, as SMPL-X's faces): back faces are skipped (see the
  /// file comment). Wrong for open or inward-wound meshes, where it drops visible faces.
  bool closed = false;
};

/// Renders `meshes` into `camera`'s view at options.scale (see the file comment for the
/// exact model). Vertices that are not finite drop the triangles that use them; so do
/// vertices that project more than a million grid pixels outside the image (where
/// distortion models are meaningless anyway and the integer edge functions would overflow).
/// Cost: one Camera::Project per vertex plus a bounding-box scan per triangle. Four people
/// of 2,500 to 5,000 triangles each, 1920 x 1080 cameras at scale 0.25 (480 x 270), take
/// about 0.45 to 0.75 ms per view on one core, about 0.35 to 0.55 ms with `closed` meshes.
/// @throws std::invalid_argument for invalid options, a null pointer, a label outside
/// 0..32767 or a face index outside a mesh's vertices (naming the mesh).
LabelImage RenderLabels(const Camera& camera, const std::vector<RenderMesh>& meshes, const RenderOptions& options);

/// The same, drawing into `image` and reusing its buffers: for a render loop (every view of
/// every frame) this avoids allocating, and page-faulting, a fresh image per call. Vertex
/// projections use per-thread scratch memory that is kept, sized to the largest mesh seen.
/// @throws std::invalid_argument as above, or for a null `image`.
void RenderLabels(const Camera& camera, const std::vector<RenderMesh>& meshes, const RenderOptions& options,
                  LabelImage* image);

/// Whether `camera` sees `world_point`, a point of (or inside) the person drawn with
/// `label`, in the rendered `image` of that camera. Exactly: the point must be in front of
/// the camera (Camera::Project succeeds), project inside the image (Camera::InImage), and
/// the surface drawn at its grid pixel, of depth D and label L, must not occlude it, where
/// with d the point's camera depth:
///  - background (L = -1) never occludes;
///  - a surface of another label occludes when D < d (any nearer surface of someone else);
///  - a surface of the same label occludes when D < d - depth_tolerance_m, so a joint
///    inside its own limb (a few cm behind the skin) stays visible while a hand behind the
///    person's own torso does not. Pass label = -1 to treat every surface as someone else's.
/// The test is at grid resolution: near a silhouette the answer is that of the grid pixel.
/// @throws std::invalid_argument when `image` was not rendered at `camera`'s image size or
/// depth_tolerance_m is negative or not finite.
bool PointVisible(const LabelImage& image, const Camera& camera, const Eigen::Vector3d& world_point, int label,
                  double depth_tolerance_m);

}  // namespace tcap
