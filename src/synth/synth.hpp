#pragma once
// Stage "synth": analytic shapes with known answers (DESIGN.md §8) sampled as volumes.
// Every shape's field is positive inside and crosses 0 on the surface (iso = 0), scaled so
// that |∇f| ≈ 1 near the surface (a signed-distance-like field, in Å).
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "volume/volume.hpp"

namespace isocurate {

enum class ShapeKind {
  Sphere,
  Torus,
  DoubleTorus,
  ThroughHoleBlock,
  BlindHoleBlock,
  HollowBall,
  YChannelBlock,
  BallWithBlindHoles,
};

/// What a shape must yield: the named features a correct pipeline finds.
struct ExpectedFeature {
  std::string type;  // "tunnel", "pocket", "void"
  int mouths = 0;
  double volume = 0;     // analytic volume of the feature's region (Å³); 0 if not defined
  double mouthArea = 0;  // analytic area of each mouth (Å²) for straight holes; 0 otherwise
  double radius = 0;     // radius of the hole / cavity (Å)
  Vec3 center{};         // a point inside the feature (world coordinates, after rotation)
};

struct ShapeTruth {
  int components = 1;
  int genus = 0;
  int voids = 0;  // enclosed cavities
  double area = 0;    // analytic surface area (Å²), 0 when not closed-form
  double volume = 0;  // analytic enclosed volume (Å³), 0 when not closed-form
  std::vector<ExpectedFeature> features;  // ordered by decreasing volume
};

struct ShapeOptions {
  ShapeKind kind = ShapeKind::Sphere;
  double size = 20.0;       // characteristic size in Å (sphere radius, block edge/2, ...)
  double spacing = 1.0;     // grid spacing (Å)
  Vec3 rotationDeg{0, 0, 0};  // rotation about x, then y, then z (degrees)
  Vec3 offset{0, 0, 0};     // translation of the shape (Å), e.g. a sub-voxel grid offset
  double noise = 0.0;       // amplitude of small random bumps (Å); 0: none
  unsigned seed = 1;        // seed of the bumps
  double margin = 4.0;      // empty space around the shape (Å)
};

struct Shape {
  Volume volume;
  double isovalue = 0.0;
  ShapeTruth truth;
};

Shape makeShape(const ShapeOptions& opt);

std::optional<ShapeKind> parseShapeKind(const std::string& name);
std::string shapeName(ShapeKind kind);
std::vector<std::string> shapeNames();

}  // namespace isocurate
