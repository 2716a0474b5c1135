#pragma once
// A shape in its own frame: the signed distance (negative inside), the box it fits in and the
// truth with local coordinates. synth.cpp rotates, offsets, bumps and samples it.
#include <functional>

#include "synth/synth.hpp"

namespace isocurate::synth_detail {

struct LocalShape {
  std::function<double(Vec3)> sd;  // exact-distance-like, negative inside, 1-Lipschitz
  Vec3 halfExtent;                 // the solid lies in [-halfExtent, halfExtent]
  double boundingRadius = 0;       // ... and in the ball of this radius around the origin
  ShapeTruth truth;                // centres and axes in the local frame
};

/// The shape of the given kind and characteristic size s (Å), see the table in synth.hpp.
LocalShape buildLocalShape(ShapeKind kind, double s);

/// Volume and area of the Minkowski sum of a convex polyhedron (volume V, area S, integral of
/// mean curvature M) with a ball of radius rho: Steiner's formula.
struct SteinerMeasures {
  double volume, area;
};
SteinerMeasures roundedConvex(double V, double S, double M, double rho);

/// The channel of the Y block: three arms of radius r from the centre along 0°, 120°, 240° in
/// the mid-plane, each of length A (centre to face). Volume and wall area of their union, by
/// quadrature of the overlap near the junction (relative error below 1e-6).
struct YChannelMeasures {
  double volume, wallArea;
};
YChannelMeasures yChannelMeasures(double r, double A);

}  // namespace isocurate::synth_detail
