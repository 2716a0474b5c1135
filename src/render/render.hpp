#pragma once
// Stage "render": pictures of a colored surface (issue 6, "Pictures"; colors of DESIGN.md §10),
// drawn off-screen by a small software rasterizer. No I/O here: output/ writes the PNG.
//
// Why a hand-written rasterizer: the tool runs on machines with neither a display nor a GPU;
// Debian's vtk9 is built without OSMesa, so VTK cannot render off-screen there, and an OpenGL
// context would need one anyway. A z-buffer rasterizer of indexed triangles is ~300 lines,
// needs nothing, and gives the same pixels on every machine (deterministic: fixed triangle order
// inside each tile, tiles independent), which the pixel tests rely on.
#include <cstdint>
#include <vector>

#include "output/output.hpp"

namespace isocurate {

/// A pinhole (perspective) or orthographic camera looking from eye at target.
struct Camera {
  Vec3 eye{0, 0, 100}, target{0, 0, 0}, up{0, 0, 1};
  double fovYDeg = 30;      // vertical field of view; ≤ 0: orthographic
  double orthoHeight = 0;   // orthographic: world height of the picture
  bool orthographic() const { return fovYDeg <= 0; }
};

/// 8-bit RGB, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb at(int x, int y) const {
    const std::size_t i = 3 * (std::size_t(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

struct RenderOptions {
  int width = 1000, height = 800;
  int supersample = 3;  // s×s samples per pixel, box-filtered (antialiasing)
  Rgb background{255, 255, 255};
  // Blinn-Phong with a headlight (slightly above and left of the eye) and ambient light.
  double ambient = 0.28, diffuse = 0.72, specular = 0.22, shininess = 48;
  /// Faces with a negative label are mouths (featureMesh): drawn over what lies behind them with
  /// this opacity (1: opaque patches, 0: hidden so the opening is seen through).
  double mouthOpacity = 0.7;
  bool outlines = true;  // dark lines at silhouettes and depth jumps
};

/// Draws the mesh with its face colors (attributes.faceColors; grey when absent), smooth-shaded
/// with per-vertex normals (area-weighted; mouths and surface normals kept apart so a mouth
/// does not bend the wall's shading). Lighting is two-sided: open meshes and patches look right
/// from either side. Perspective triangles with a vertex behind the eye's near plane are
/// skipped (autoCamera never makes any). Throws std::invalid_argument on bad sizes or
/// attributes that do not match the mesh. Parallel over tiles, deterministic.
Image renderMesh(const Mesh& mesh, const MeshAttributes& attributes, const Camera& camera,
                 const RenderOptions& options = {});

/// Where autoCamera looks, and from where (DESIGN.md §7 features as featureMesh labels them).
struct View {
  Vec3 target{};
  Vec3 direction{0, 0, 1};  // unit, from the target towards the eye
  int feature = 0;          // the label looked at; 0: the whole surface
  int mouths = 0;           // its mouth patches
};

/// The most important feature's view from the face labels of featureMesh (walls +id, mouths
/// −id, the rest 0; ids ranked, so the smallest positive id is the top one): a tunnel (≥ 2
/// mouths) is looked at along the line from its centroid out through its largest mouth (a
/// straight tunnel's axis), looking down the channel; a pocket
/// from outside its mouth (the mouth's vector area points out of the feature); a labelled patch
/// without mouths (a void wall, curatedMesh's filled patches) along its vector area when it has
/// a clear one. Otherwise the whole surface from an oblique default direction.
View autoView(const Mesh& mesh, const MeshAttributes& attributes);

struct ViewOptions {
  double azimuthDeg = 0;    // turn of the view about the up axis
  double elevationDeg = 0;  // tilt of the view towards the up axis
  double fovYDeg = 30;      // ≤ 0: orthographic
  double aspect = 1.25;     // width / height of the picture
};

/// A camera for the view: the direction turned by azimuth and elevation, up world z (y or x when the
/// view is nearly along z), and the eye as close as it can be with every vertex in the frame.
Camera autoCamera(const Mesh& mesh, const View& view, const ViewOptions& options = {});

/// The two images next to each other (same height required), a and then b.
Image sideBySide(const Image& a, const Image& b, Rgb gap = {255, 255, 255}, int gapWidth = 8);

}  // namespace isocurate
