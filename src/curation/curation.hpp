#pragma once
// Stage "curation": fill the insignificant features (paper §3.4): relabel their regions inside,
// recompute Σ_P, and raise the map inside the filled regions so any viewer contouring the curated
// map at the isovalue sees the curated topology.
#include <vector>

#include "delaunay/delaunay.hpp"
#include "features/features.hpp"
#include "volume/volume.hpp"

namespace isocurate {

struct Curation {
  RestrictedDelaunay curated;   // the labelled triangulation with filled regions inside
  std::vector<int> filledIds;   // ids of the filled features
  /// Per triangle of curated.surface: true where it bounds a filled region (the paper's blue
  /// patches), false on the original surface.
  std::vector<std::uint8_t> filledPatch;
  int filledCells = 0;
  int repairCells = 0;  // region cells left outside to keep Σ_P a 2-manifold (see curation.cpp)
  std::vector<std::uint8_t> filled;  // per cell: filled by the curation (regions and repairs)
};

/// The ids of the features the cut-off marked as noise whose wall is one connected patch: filling
/// a bridging region (several wall patches) would add handles, and filling a region that does not
/// touch the surface would add a floating component.
std::vector<int> noiseFeatureIds(const FeatureSet& features);

/// Relabels the regions of the features with the given ids as inside and recomputes Σ_P.
Curation fillFeatures(const RestrictedDelaunay& rd, const FeatureSet& features, const std::vector<int>& ids);

/// The map with every grid sample inside a cell the curation filled raised to at least iso + raise (raise > 0;
/// default half the median step of the map across its level set, see curation.cpp; at least a
/// millionth of the value range and float precision). `volume` is the map the
/// restricted Delaunay surface was built from (padded or not: positions are world coordinates).
/// Pass the isovalue the curated map will be contoured at (the user's), not the analysis's
/// effectiveIsovalue: that one is nudged below it, and samples raised just above it would stay
/// outside the user's level set.
Volume curateMap(const Volume& volume, double iso, const Curation& curation, double raise = 0);

}  // namespace isocurate
