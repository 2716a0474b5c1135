#pragma once
// Stage "synth": analytic shapes with known answers (DESIGN.md §8) sampled as volumes.
// Every shape's field is positive inside and crosses 0 on the surface (iso = 0), scaled so
// that |∇f| ≈ 1 near the surface (a signed-distance-like field, in Å).
//
// Shapes are built from exact signed-distance primitives combined by min/max (constructive solid
// geometry), so the field is 1-Lipschitz (|f(p)| never exceeds the distance of p to the surface)
// and |∇f| = 1 wherever it is differentiable. With s = ShapeOptions::size (Å):
//
//   sphere                 radius s
//   torus                  ring radius 0.7 s, tube radius 0.3 s (hole radius 0.4 s)
//   double-torus           two rings (ring 0.4 s, tube 0.2 s) whose centre circles touch at the
//                          centre, holes of radius 0.2 s at x = ±0.4 s, the crease blended (0.05 s)
//   through-hole-block     2s × 2s × s block (edges rounded by 0.1 s), hole radius 0.25 s along z
//   blind-hole-block       the same block, hole radius 0.25 s and depth 0.6 s from the top face
//   hollow-ball            outer radius s, cavity radius 0.5 s
//   y-channel-block        hexagonal prism (apothem s, height s, edges rounded by 0.1 s) with a
//                          channel of radius 0.25 s: three arms from the centre at 0°, 120°, 240°
//                          in the mid-plane, each leaving through the face it is normal to
//   ball-with-blind-holes  ball of radius s with three radial flat-bottomed holes along +z, +x,
//                          −y of radius 0.25 s, 0.2 s, 0.15 s and depth 0.6 s, 0.5 s, 0.4 s
//
// At the default s = 20 Å the holes have radii 3–5 Å, sized for molecular-scale grids of
// 0.5–1 Å. Rotations and offsets move the shape, not the grid: the grid lattice is always the
// multiples of the spacing, so an offset is a genuine sub-voxel translation.
//
// Accuracy of the truth. Areas and volumes are exact for the shape as defined (rounded block
// edges by Steiner's formula; the Y channel's junction by quadrature, relative error < 1e-5);
// the double torus has none (its blend moves the surface by at most 0.05 s / 4 near the
// junction). What a grid recovers, measured at s = 20 over three rotations: counting samples in
// {f >= 0} is within 0.3% of the volume; the marching-tetrahedra surface is within 1% (area)
// and 0.6% (volume) at 1 Å, half that at 0.5 Å (tests/synth_surface_test.cpp). Feature volumes
// follow the definitions in shapes.cpp (πr²L for a straight tunnel, πr²d for a blind hole
// below its face); a pipeline's jagged regions should land within the 30% later stages allow.
#include <functional>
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
  /// Unit direction of a straight hole (into the solid for a pocket, along the hole for a
  /// tunnel), after rotation; zero when there is no single axis (voids, rings, the Y channel).
  Vec3 axis{};
  double length = 0;  // depth of a pocket / length of a straight tunnel (Å); 0 otherwise
  /// The hole of a ring (torus): it has no chamber of its own, so a pipeline may report it as a
  /// 2-mouth tunnel or as a loop of the outside basin (DESIGN.md §7 "chamber-less tunnel").
  bool ring = false;
};

struct ShapeTruth {
  int components = 1;
  int genus = 0;      // total over components
  int voids = 0;      // enclosed cavities
  double area = 0;    // analytic surface area (Å²), 0 when not closed-form (e.g. with noise)
  double volume = 0;  // analytic enclosed volume (Å³), 0 when not closed-form (e.g. with noise)
  std::vector<ExpectedFeature> features;  // ordered by decreasing volume (rings last)
  /// Smallest length the shape depends on (hole radius, wall thickness, gap between holes, Å):
  /// the grid spacing must be at most half of it, the noise amplitude at most a quarter.
  double minFeatureSize = 0;
  int noiseBumps = 0;  // number of bumps actually placed
};

struct ShapeOptions {
  ShapeKind kind = ShapeKind::Sphere;
  double size = 20.0;         // characteristic size in Å (see the table above)
  double spacing = 1.0;       // grid spacing (Å)
  Vec3 rotationDeg{0, 0, 0};  // rotation about x, then y, then z (degrees)
  Vec3 offset{0, 0, 0};       // translation of the shape (Å), e.g. a sub-voxel grid offset
  /// Amplitude of small random bumps (Å); 0: none. Each bump is a Gaussian of width noiseWidth
  /// centred on the surface with a random height in ±[0.5, 1] × noise (outward bumps and inward
  /// dents). Limited to maxNoiseAmplitude() so that the bumped surface stays a normal graph over
  /// the smooth one and the named features survive.
  double noise = 0.0;
  unsigned seed = 1;  // seed of the bumps (the standard mt19937 stream: same seed, same bumps)
  double noiseWidth = 2.0;  // Gaussian σ of a bump (Å); at least the grid spacing
  /// At most this many bumps; 0: as many as fit 3σ apart (about one per 13σ² of surface: 94
  /// on the default sphere at σ = 2 Å).
  int noiseBumps = 0;
  double margin = 4.0;      // empty space around the shape (Å), at least one spacing
};

struct Shape {
  Volume volume;
  double isovalue = 0.0;
  ShapeTruth truth;
};

/// Samples the shape's field on a grid. Throws std::invalid_argument for bad options (a
/// non-positive size, a spacing too coarse for the shape, noise above the limit, a grid beyond
/// 2^30 samples). Deterministic; parallel over slabs.
Shape makeShape(const ShapeOptions& opt);

/// The continuous field makeShape samples (world coordinates, rotation, offset and bumps
/// applied), for exact inside/outside tests at arbitrary points.
std::function<double(Vec3)> shapeField(const ShapeOptions& opt);

/// The truth alone (cheap: no grid). Validates the options like makeShape.
ShapeTruth shapeTruth(const ShapeOptions& opt);

/// Largest allowed ShapeOptions::noise for these options: min(0.8 σ, minFeatureSize / 4). A
/// bump of height a and width σ tilts the surface by at most 0.61 a/σ < 1, so the level set
/// stays a graph over the unbumped one.
double maxNoiseAmplitude(const ShapeOptions& opt);

std::optional<ShapeKind> parseShapeKind(const std::string& name);
std::string shapeName(ShapeKind kind);
std::vector<std::string> shapeNames();
/// One line describing the shape (for --list).
std::string shapeDescription(ShapeKind kind);

}  // namespace isocurate
