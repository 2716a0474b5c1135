// The interactive HTML report: data for the page (display mesh, contour tree, spectrum) and the
// page itself. The script and style come from web/dist (see web/README.md), embedded by
// cmake/embed_report_assets.cmake into output/report_assets.hpp at build time.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "common/atomic_file.hpp"
#include "output/detail_markup.hpp"
#include "output/output.hpp"
#include "output/report_assets.hpp"

namespace isocurate {
namespace {

using nlohmann::json;

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | bytes[i + 2];
    out += kBase64[v >> 18], out += kBase64[(v >> 12) & 63], out += kBase64[(v >> 6) & 63], out += kBase64[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = std::uint32_t(bytes[i]) << 16;
    out += kBase64[v >> 18], out += kBase64[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8);
    out += kBase64[v >> 18], out += kBase64[(v >> 12) & 63], out += kBase64[(v >> 6) & 63], out += '=';
  }
  return out;
}

/// Little-endian bytes of 32-bit words, whatever the host.
class Words {
 public:
  void put(std::uint32_t w) {
    for (int s = 0; s < 32; s += 8) bytes_.push_back(std::uint8_t(w >> s));
  }
  void putFloat(double x) { put(std::bit_cast<std::uint32_t>(float(x))); }
  void putInt(int x) { put(std::bit_cast<std::uint32_t>(std::int32_t(x))); }
  std::string encoded() const { return base64(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

json rgb(const Rgb& c) { return json::array({c[0], c[1], c[2]}); }

std::string lowerKind(NodeKind k) { return nodeKindName(k); }


}  // namespace

json displayMeshJson(const RestrictedDelaunay& rd, const FeatureSet& fs) {
  const Mesh& s = rd.surface;
  std::vector<Vec3> vertices = s.vertices;
  std::unordered_map<int, int> vertexOfSample;
  for (std::size_t v = 0; v < rd.surfaceSample.size(); ++v) vertexOfSample.emplace(rd.surfaceSample[v], int(v));
  auto vertexOf = [&](int sample) {
    auto [it, fresh] = vertexOfSample.emplace(sample, int(vertices.size()));
    if (fresh) vertices.push_back(rd.del.points[sample]);
    return it->second;
  };

  std::vector<int> label(s.triangles.size(), 0);
  for (std::size_t k = 0; k < fs.features.size(); ++k)
    for (int w : fs.features[k].wall)
      if (w >= 0 && std::size_t(w) < label.size()) label[w] = int(k) + 1;
  Words indices, labels;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    for (int v : s.triangles[t]) indices.put(std::uint32_t(v));
    labels.putInt(label[t]);
  }

  Words mouthIndices, mouthLabels;
  std::size_t mouthTriangles = 0;
  for (std::size_t k = 0; k < fs.features.size(); ++k)
    for (const Mouth& m : fs.features[k].mouths)
      for (const auto& [c, i] : m.triangles) {
        for (int j = 0; j < 3; ++j) mouthIndices.put(std::uint32_t(vertexOf(rd.del.cells[c][kOutwardFacet[i][j]])));
        mouthLabels.putInt(int(k) + 1);
        ++mouthTriangles;
      }

  Words positions;
  for (const Vec3& p : vertices) positions.putFloat(p.x), positions.putFloat(p.y), positions.putFloat(p.z);
  return {{"vertices", vertices.size()},
          {"triangles", s.triangles.size()},
          {"mouth_triangles", mouthTriangles},
          {"positions", positions.encoded()},
          {"indices", indices.encoded()},
          {"labels", labels.encoded()},
          {"mouths", {{"indices", mouthIndices.encoded()}, {"labels", mouthLabels.encoded()}}}};
}

double readablePersistence(const ContourTree& tree, double voxelVolume, std::size_t maxArcs) {
  auto arcs = [&](double p) {
    SimplificationOptions o;
    o.minPersistence = p;
    return simplifyContourTree(tree, voxelVolume, o).arcs.size();
  };
  if (arcs(0) <= maxArcs) return 0;
  // Pruning removes branches of persistence below the threshold: the candidates are just above
  // each branch persistence. The arc count does not grow with the threshold: bisect.
  std::vector<double> candidates;
  for (const Branch& b : branchDecomposition(tree))
    if (b.parent >= 0) candidates.push_back(std::nextafter(b.persistence, std::numeric_limits<double>::infinity()));
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  if (candidates.empty()) return 0;
  std::size_t lo = 0, hi = candidates.size() - 1;
  if (arcs(candidates[hi]) > maxArcs) return candidates[hi];
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (arcs(candidates[mid]) <= maxArcs) hi = mid;
    else lo = mid + 1;
  }
  return candidates[lo];
}

json contourTreeJson(const ContourTree& tree, const SimplifiedTree& simplified, double voxelVolume, double iso,
                     int chosenArc, double minPersistence, bool automaticPersistence) {
  std::unordered_map<int, int> index;
  json nodes = json::array();
  for (int n : simplified.nodes) {
    const ContourTreeNode& v = tree.nodes[n];
    const Vec3 p = tree.position(n);
    index.emplace(n, int(nodes.size()));
    nodes.push_back({{"node", n},
                     {"kind", lowerKind(v.kind)},
                     {"value", v.value},
                     {"position", json::array({p.x, p.y, p.z})}});
  }
  json arcs = json::array();
  int chosen = -1;
  for (std::size_t a = 0; a < simplified.arcs.size(); ++a) {
    const SimplifiedArc& s = simplified.arcs[a];
    int gmin = std::numeric_limits<int>::max(), gmax = 0, crossing = -1;
    bool holdsChosen = false;
    for (int o : s.chain) {
      gmin = std::min(gmin, tree.arcs[o].genus());
      gmax = std::max(gmax, tree.arcs[o].genus());
      if (tree.crosses(o, iso)) crossing = o;
      holdsChosen |= o == chosenArc;
    }
    if (s.chain.empty()) gmin = 0;
    if (holdsChosen) chosen = int(a);
    arcs.push_back({{"upper", index.at(s.upper)},
                    {"lower", index.at(s.lower)},
                    {"chain", s.chain.size()},
                    {"swept_volume", double(s.vertices) * voxelVolume},
                    {"genus_min", gmin},
                    {"genus_max", gmax},
                    {"crossing", crossing >= 0},
                    {"crossing_arc", crossing},
                    {"chosen", holdsChosen}});
  }
  return {{"nodes", nodes},
          {"arcs", arcs},
          {"isovalue", iso},
          {"min", tree.minValue},
          {"max", tree.maxValue},
          {"original_nodes", tree.nodes.size()},
          {"original_arcs", tree.arcs.size()},
          {"pruned_branches", simplified.prunedBranches},
          {"min_persistence", minPersistence},
          {"min_persistence_auto", automaticPersistence},
          {"chosen_original_arc", chosenArc},
          {"chosen_arc", chosen}};
}

json spectrumJson(const ContourTree& tree, const std::vector<SpectrumRow>& rows, const SpectrumRow& chosen) {
  auto row = [](const SpectrumRow& r) {
    return json{{"isovalue", r.isovalue}, {"components", r.components}, {"solids", r.solids}, {"genus", r.genus},
                {"voids", r.voids},       {"area", r.area},             {"volume", r.volume}};
  };
  json list = json::array();
  for (const SpectrumRow& r : rows) list.push_back(row(r));
  json c = row(chosen);
  if (chosen.largestArc >= 0)
    c["largest"] = {{"arc", chosen.largestArc}, {"genus", chosen.largestGenus}, {"area", chosen.largestArea},
                    {"volume", chosen.largestVolume}};
  return {{"rows", list}, {"chosen", c}, {"min", tree.minValue}, {"max", tree.maxValue}};
}

json htmlReportData(const HtmlReport& r) {
  json features = r.features;
  features.erase("times");
  return {{"schema", "isocurate-report"},
          {"version", kHtmlReportVersion},
          {"version_string", report_assets::kVersion},
          {"title", r.title},
          {"colors",
           {{"tunnel_wall", rgb(colors::kTunnelWall)},
            {"tunnel_mouth", rgb(colors::kTunnelMouth)},
            {"pocket_wall", rgb(colors::kPocketWall)},
            {"pocket_mouth", rgb(colors::kPocketMouth)},
            {"void_wall", rgb(colors::kVoidWall)},
            {"filled", rgb(colors::kFilled)},
            {"rest", rgb(colors::kRest)}}},
          {"features", features},
          {"mesh", r.mesh},
          {"spectrum", r.spectrum},
          {"contour_tree", r.contourTree},
          {"parameters", r.parameters}};
}

std::string htmlReport(const HtmlReport& r) {
  // ASCII JSON; "</" written as "<\/" (the same string in JSON) so the block cannot close early.
  std::string data = htmlReportData(r).dump(-1, ' ', true);
  std::string safe;
  safe.reserve(data.size() + 64);
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += data[i];
    }
  }
  std::string page;
  page.reserve(safe.size() + std::strlen(report_assets::kScript) + std::strlen(report_assets::kStyle) + 1024);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
          "style-src 'unsafe-inline'; img-src data: blob:\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"isocurate " + std::string(report_assets::kVersion) + "\">\n";
  page += "<title>isocurate report: " + detail::markupEscape(r.title) + "</title>\n<style>";
  page += report_assets::kStyle;
  page += "</style>\n</head>\n<body>\n<div id=\"app\"></div>\n<noscript>This report needs JavaScript.</noscript>\n";
  page += "<script type=\"application/json\" id=\"isocurate-data\">";
  page += safe;
  page += "</script>\n<script>";
  page += report_assets::kScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

void writeHtmlReport(const std::filesystem::path& path, const HtmlReport& r) {
  const std::string page = htmlReport(r);
  writeFileAtomically(path, [&](std::ostream& out) { out.write(page.data(), std::streamsize(page.size())); });
}

}  // namespace isocurate
