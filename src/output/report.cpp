// JSON reports and PDB markers of the analysis. Schema: docs/report-schema.md.
#include <cstdio>
#include <sstream>

#include "common/atomic_file.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

using nlohmann::json;

json vec(Vec3 v) { return json::array({v.x, v.y, v.z}); }

json surfaceJson(const MeshTopology& t) {
  json genus = json::array();
  for (const ComponentTopology& c : t.components) genus.push_back(c.genus);
  return {{"vertices", t.vertices},       {"triangles", t.triangles},        {"components", t.components.size()},
          {"genus", t.totalGenus()},      {"genus_per_component", genus},    {"euler", t.euler},
          {"area", t.area},               {"volume", t.volume},              {"closed_manifold", t.closedManifold()},
          {"boundary_edges", t.boundaryEdges}, {"non_manifold_edges", t.nonManifoldEdges}};
}

}  // namespace

json samplingSettingsJson(const SamplingSettings& s) {
  return {{"decimate", s.decimation},
          {"feature_sensitivity", s.featureSensitivity},
          {"keep_below", s.keepBelow},
          {"size_bound_voxels", s.sizeBound},
          {"max_rounds", s.maxRounds}};
}

namespace {

json samplingJson(const SurfaceAnalysis& a) {
  const SamplingReport& r = a.restricted.report;
  json j = samplingSettingsJson(r.settings);
  j.update(json{{"isosurface_vertices", r.isosurfaceVertices},
                {"initial_samples", r.initialSamples},
                {"inserted_points", r.insertedPoints},
                {"samples", r.vertices},
                {"rounds", r.rounds},
                {"targeted_rounds", r.targetedRounds},
                {"uncovered_samples", r.uncoveredSamples},
                {"unmatched_components", r.unmatchedComponents},
                {"lost_components", r.lostComponents},
                {"closed_manifold", r.closedManifold},
                {"topology_matches", r.topologyMatches},
                {"ok", r.ok()},
                {"failure", r.failure},
                {"regularized", a.regularized},
                {"decimated_attempt_failed", a.sparseFallback},
                {"rounded_padding", a.roundedPadding}});
  return j;
}

json countsJson(const FlowComplex& fc) {
  int maxI = 0, maxE = 0, maxCut = 0, s2[3] = {0, 0, 0}, s1[3] = {0, 0, 0};
  for (const Maximum& m : fc.maxima) {
    if (m.atInfinity) continue;
    (m.location == Location::Interior ? maxI : maxE)++;
    maxCut += m.cut;
  }
  for (const IndexTwoSaddle& s : fc.saddles) ++s2[int(s.location)];
  for (const IndexOneSaddle& s : fc.indexOneSaddles) ++s1[int(s.location)];
  return {{"minima", fc.minima},
          {"index1_saddles", {{"interior", s1[0]}, {"exterior", s1[1]}, {"straddling", s1[2]}}},
          {"index2_saddles", {{"interior", s2[0]}, {"exterior", s2[1]}, {"straddling", s2[2]}}},
          {"maxima", {{"interior", maxI}, {"exterior", maxE}, {"at_infinity", 1}, {"cut_at_surface", maxCut}}},
          {"flow",
           {{"two_facet_cells", fc.stats.twoFacetCells},
            {"cut_outside_to_inside", fc.stats.cutOutsideToInside},
            {"cut_inside_to_outside", fc.stats.cutInsideToOutside},
            {"broken_cycles", fc.stats.brokenCycles}}}};
}

json featureJson(const Feature& f, const MolecularAnnotation* mol, const Model* model) {
  json mouths = json::array();
  for (const Mouth& m : f.mouths)
    mouths.push_back({{"area", m.area},
                      {"patch_area", m.patchArea},
                      {"opening_radius", m.openingRadius},
                      {"opening_from_saddle", m.openingFromSaddle},
                      {"centroid", vec(m.centroid)},
                      {"normal", vec(m.normal)},
                      {"saddles", m.saddles.size()}});
  json profile = json::array();
  for (const ProfilePoint& p : f.profile) profile.push_back({p.distance, p.radius, p.position.x, p.position.y, p.position.z});
  json j = {{"id", f.id},
            {"type", featureTypeName(f.type)},
            {"noise", f.noise},
            {"bridging", f.bridging()},
            {"importance", f.importance},
            {"volume", f.volume},
            {"wall_area", f.wallArea},
            {"mouth_area", f.mouthArea},
            {"opening_radius", f.openingRadius},
            {"bottleneck_radius", f.bottleneckRadius},
            {"inscribed_radius", f.inscribedRadius},
            {"depth", f.depth},
            {"length", f.length},
            {"centroid", vec(f.centroid)},
            {"axis", vec(f.axis)},
            {"mouths", mouths},
            {"maxima", f.maxima.size()},
            {"saddles", f.saddles.size()},
            {"cells", f.cells.size()},
            {"wall_triangles", f.wall.size()},
            {"wall_components", f.wallComponents},
            {"profile", profile}};
  if (f.principal.found()) {
    const PrincipalTunnel& p = f.principal;
    j["principal"] = {{"mouths", {p.mouths[0], p.mouths[1]}}, {"bottleneck_radius", p.bottleneckRadius},
                      {"maxima", p.maxima.size()}, {"volume", p.volume}, {"axis", vec(p.axis)}};
  }
  if (mol && model) {
    json residues = json::array();
    for (const LiningResidue& r : mol->residues)
      residues.push_back({{"chain", r.chain}, {"name", r.resName}, {"number", r.resSeq},
                          {"insertion", std::string(1, r.insertionCode)}, {"atoms", r.atoms}});
    json atoms = json::array();
    for (int a : mol->atoms) atoms.push_back(model->atoms[a].serial);
    j["lining"] = {{"residues", residues}, {"atom_serials", atoms}};
    if (f.type == FeatureType::Tunnel) {
      j["vdw_bottleneck_radius"] = mol->vdwBottleneckRadius;
      j["vdw_profile"] = mol->vdwProfile;
    }
  }
  return j;
}

}  // namespace

json criticalReport(const SurfaceAnalysis& a, bool listPoints) {
  json j = {{"isovalue", a.isovalue}, {"surface", surfaceJson(analyzeMesh(a.restricted.surface))},
            {"isosurface", surfaceJson(a.isosurfaceTopology)}, {"sampling", samplingJson(a)},
            {"critical_points", countsJson(a.flow)}};
  if (listPoints) {
    json maxima = json::array(), saddles = json::array();
    for (const Maximum& m : a.flow.maxima)
      if (!m.atInfinity)
        maxima.push_back({{"position", vec(m.position)}, {"h", m.h}, {"class", locationName(m.location)}, {"cut", m.cut}});
    for (const IndexTwoSaddle& s : a.flow.saddles)
      saddles.push_back({{"position", vec(s.position)}, {"h", s.h}, {"class", locationName(s.location)},
                         {"maxima", {s.maxima[0], s.maxima[1]}}});
    j["maxima"] = maxima;
    j["index2_saddles"] = saddles;
    j["incidence"] = {{"red", a.flow.graph.red.size()}, {"green", a.flow.graph.green.size()},
                      {"blue", a.flow.graph.blue.size()}};
  }
  return j;
}

json featureReport(const SurfaceAnalysis& a, const std::vector<MolecularAnnotation>& molecular, const Model* model) {
  const FeatureSet& fs = a.features;
  const TopologyCheck& ck = fs.check;
  json features = json::array();
  for (std::size_t k = 0; k < fs.features.size(); ++k)
    features.push_back(featureJson(fs.features[k], k < molecular.size() ? &molecular[k] : nullptr, model));
  json chamberless = json::array();
  for (const ChamberlessTunnel& c : fs.chamberless)
    chamberless.push_back({{"throat", vec(a.flow.saddles[c.throatSaddle].position)}, {"bottleneck_radius", c.bottleneckRadius}});
  json times = json::object();
  for (const StepTime& t : a.times) times[t.step] = t.seconds;
  return {{"schema", "isocurate-features"},
          {"version", kFeatureReportVersion},
          {"isovalue", a.isovalue},
          {"importance", fs.importanceName},
          {"surface", surfaceJson(analyzeMesh(a.restricted.surface))},
          {"sampling", samplingJson(a)},
          {"critical_points", countsJson(a.flow)},
          {"topology_check",
           {{"genus", ck.genus}, {"tunnel_term", ck.tunnelTerm}, {"chamberless", ck.chamberless},
            {"leftover", ck.leftover}, {"leftover_reason", ck.leftoverReason}, {"void_features", ck.voidFeatures},
            {"enclosed_cavities", ck.enclosedCavities},
            {"significant_cavities", ck.significantCavities}, {"outside_b1", ck.outsideB1}, {"ok", ck.ok()}}},
          {"chamberless_tunnels", chamberless},
          {"features", features},
          {"times", times}};
}

void writeCriticalPointsPdb(const SurfaceAnalysis& a, const std::filesystem::path& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    int serial = 0;
    auto line = [&](const char* res, Vec3 p, double h) {
      ++serial;
      char buf[96];
      std::snprintf(buf, sizeof buf, "HETATM%5d  X   %3s X%4d    %8.3f%8.3f%8.3f  1.00%6.2f           X\n",
                    serial % 100000, res, serial % 10000, p.x, p.y, p.z, std::min(h, 999.99));
      out << buf;
    };
    out << "REMARK   1 isocurate critical points of h_P: B-factor = h; residue MXI/MXE interior/exterior\n"
           "REMARK   1 maximum, S2I/S2E/S2S interior/exterior/straddling index-2 saddle\n";
    for (const Maximum& m : a.flow.maxima)
      if (!m.atInfinity) line(m.location == Location::Interior ? "MXI" : "MXE", m.position, m.h);
    for (const IndexTwoSaddle& s : a.flow.saddles)
      line(s.location == Location::Interior ? "S2I" : s.location == Location::Exterior ? "S2E" : "S2S", s.position, s.h);
    out << "END\n";
  }, false);
}

}  // namespace isocurate
