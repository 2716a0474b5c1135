#pragma once
// Stage "pipeline": the composition surface -> samples -> flow complex -> features that the CLI,
// the benchmarks and the tests share, with the time of each step. No algorithm lives here.
#include <string>
#include <vector>

#include "delaunay/delaunay.hpp"
#include "features/features.hpp"
#include "flow/flow.hpp"
#include "isosurface/isosurface.hpp"
#include "volume/volume.hpp"

namespace isocurate {

struct StepTime {
  std::string step;
  double seconds = 0;
};

struct PipelineOptions {
  /// regularizeNearIsovalue fraction applied to a copy of the volume before extraction: 0 off,
  /// negative "auto" (first without; if Σ_P fails its guard, again with kAutoRegularize). The
  /// level set's topology is unchanged; Σ_P then converges on rough molecular surfaces.
  double regularize = -1;
  static constexpr double kAutoRegularize = 0.2;
  SamplingOptions sampling;
  /// With a decimated sampling: when Σ_P fails its guard (after the regularization retry), sample
  /// again with every marching-tetrahedra vertex (SurfaceAnalysis::sparseFallback says why).
  bool fullSamplingFallback = true;
  /// When Σ_P still fails and the level set reaches the map's box: once more with the closing
  /// cap rounded (roundedPadding), kept if its Σ_P passes (SurfaceAnalysis::roundedPadding).
  bool roundBoxCrease = true;
  /// When Σ_P still fails: once more with this regularizeNearIsovalue fraction (and the rounded
  /// cap of a box-cut level set), kept if its Σ_P passes; 0: off. Thin necks at near-critical
  /// samples that 0.2 leaves too thin for any sampling open up (3PQR X-ray map at 0.5σ).
  double lastResortRegularize = 0.5;
  /// The features read the flow, basins, saddles and the index-1 saddles' counts, never the
  /// stable-manifold patches or blue edges (only `isocurate critical` reports those): off here,
  /// where they were a third of computeFlow on large inputs (GroEL 256: ~3.8 of 10.4 s).
  FlowOptions flow{.computePatches = false};
  FeatureOptions features;
  ProgressFn progress;
};

struct SurfaceAnalysis {
  double isovalue = 0;  // the effective isovalue used (effectiveIsovalue)
  Volume volume;        // the (regularized) padded volume every step used
  double regularized = 0;  // the regularizeNearIsovalue fraction used (0: none)
  Mesh isosurface;
  MeshTopology isosurfaceTopology;
  RestrictedDelaunay restricted;
  FlowComplex flow;
  FeatureSet features;
  std::vector<StepTime> times;
  /// Non-empty when a decimated sampling's Σ_P failed its guard and this is the full sampling's
  /// result: the decimated attempt's failure.
  std::string sparseFallback;
  /// Layers of roundedPadding around the data when the box-cut surface needed them (0: none).
  int roundedPadding = 0;
};

/// Marching tetrahedra on `padded` at `iso`, restricted Delaunay surface, flow complex, features.
/// Throws InputError-free std::runtime_error when the level set is empty.
SurfaceAnalysis analyzeSurface(const Volume& padded, double iso, const PipelineOptions& opt = {});

}  // namespace isocurate
