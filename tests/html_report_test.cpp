// The HTML report's data and page (output/html_report.cpp): the display mesh decodes (with an
// independent base64 reader) to Σ_P, its labels to the features' walls and mouths; the drawn
// contour tree's threshold is the smallest that keeps it readable, and its marks agree with the
// topology stage; the page is self-contained, its data block parses back, and it is the same
// bytes for the same run. The browser side is tests/report_browser_test.mjs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "output/output.hpp"
#include "synth/synth.hpp"
#include "topology/topology.hpp"

namespace isocurate {
namespace {

using nlohmann::json;

std::vector<std::uint8_t> unbase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  EXPECT_EQ(s.size() % 4, 0u);
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 3 < s.size(); i += 4) {
    int v[4];
    for (int j = 0; j < 4; ++j) v[j] = s[i + j] == '=' ? 0 : value(s[i + j]);
    for (int j = 0; j < 4; ++j) EXPECT_GE(v[j], 0) << "bad base64 character";
    const std::uint32_t w = (v[0] << 18) | (v[1] << 12) | (v[2] << 6) | v[3];
    out.push_back(std::uint8_t(w >> 16));
    if (s[i + 2] != '=') out.push_back(std::uint8_t(w >> 8));
    if (s[i + 3] != '=') out.push_back(std::uint8_t(w));
  }
  return out;
}

std::vector<std::uint32_t> words(const std::string& b64) {
  const auto b = unbase64(b64);
  EXPECT_EQ(b.size() % 4, 0u);
  std::vector<std::uint32_t> w(b.size() / 4);
  for (std::size_t i = 0; i < w.size(); ++i)
    w[i] = b[4 * i] | (b[4 * i + 1] << 8) | (b[4 * i + 2] << 16) | (std::uint32_t(b[4 * i + 3]) << 24);
  return w;
}

struct Analysed {
  Shape shape;
  Volume padded;
  SurfaceAnalysis a;
};

const Analysed& throughHole() {
  static const Analysed r = [] {
    ShapeOptions so;
    so.kind = ShapeKind::ThroughHoleBlock;
    Analysed x{makeShape(so), {}, {}};
    x.padded = padVolume(x.shape.volume);
    x.a = analyzeSurface(x.padded, x.shape.isovalue);
    return x;
  }();
  return r;
}

TEST(DisplayMesh, DecodesToTheSurfaceAndItsFeatures) {
  const Analysed& r = throughHole();
  const RestrictedDelaunay& rd = r.a.restricted;
  const FeatureSet& fs = r.a.features;
  ASSERT_FALSE(fs.features.empty());
  const json m = displayMeshJson(rd, fs);
  const auto pos = words(m["positions"]);
  const auto idx = words(m["indices"]);
  const auto lab = words(m["labels"]);
  ASSERT_EQ(pos.size(), 3 * m["vertices"].get<std::size_t>());
  ASSERT_EQ(idx.size(), 3 * rd.surface.triangles.size());
  ASSERT_EQ(lab.size(), rd.surface.triangles.size());
  ASSERT_GE(m["vertices"].get<std::size_t>(), rd.surface.vertices.size());
  for (std::size_t v = 0; v < rd.surface.vertices.size(); ++v) {
    const Vec3 p = rd.surface.vertices[v];
    EXPECT_EQ(std::bit_cast<float>(pos[3 * v]), float(p.x));
    EXPECT_EQ(std::bit_cast<float>(pos[3 * v + 1]), float(p.y));
    EXPECT_EQ(std::bit_cast<float>(pos[3 * v + 2]), float(p.z));
  }
  for (std::size_t t = 0; t < rd.surface.triangles.size(); ++t)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(idx[3 * t + j], std::uint32_t(rd.surface.triangles[t][j]));
  // Labels: exactly each feature's wall, everything else 0.
  std::vector<std::size_t> count(fs.features.size() + 1, 0);
  for (std::uint32_t l : lab) {
    ASSERT_LE(l, fs.features.size());
    ++count[l];
  }
  std::size_t walls = 0;
  for (std::size_t k = 0; k < fs.features.size(); ++k) {
    EXPECT_EQ(count[k + 1], fs.features[k].wall.size()) << "feature " << fs.features[k].id;
    for (int w : fs.features[k].wall) EXPECT_EQ(lab[w], k + 1);
    walls += fs.features[k].wall.size();
  }
  EXPECT_EQ(count[0], rd.surface.triangles.size() - walls);
  // Mouths: every mouth triangle once, labelled by its feature, on the samples' positions.
  const auto mi = words(m["mouths"]["indices"]);
  const auto ml = words(m["mouths"]["labels"]);
  std::size_t expected = 0;
  for (const Feature& f : fs.features)
    for (const Mouth& mo : f.mouths) expected += mo.triangles.size();
  EXPECT_GT(expected, 0u);
  ASSERT_EQ(ml.size(), expected);
  ASSERT_EQ(mi.size(), 3 * expected);
  EXPECT_EQ(m["mouth_triangles"].get<std::size_t>(), expected);
  std::size_t t = 0;
  for (std::size_t k = 0; k < fs.features.size(); ++k)
    for (const Mouth& mo : fs.features[k].mouths)
      for (const auto& [c, i] : mo.triangles) {
        EXPECT_EQ(ml[t], k + 1);
        for (int j = 0; j < 3; ++j) {
          const Vec3 p = rd.del.points[rd.del.cells[c][kOutwardFacet[i][j]]];
          const std::uint32_t v = mi[3 * t + j];
          ASSERT_LT(3 * v + 2, pos.size());
          EXPECT_EQ(std::bit_cast<float>(pos[3 * v]), float(p.x));
          EXPECT_EQ(std::bit_cast<float>(pos[3 * v + 2]), float(p.z));
        }
        ++t;
      }
}

/// A busy tree: the through-hole block with random bumps.
Volume bumpy() {
  ShapeOptions so;
  so.kind = ShapeKind::BallWithBlindHoles;
  so.noise = 0.5;
  so.seed = 3;
  return makeShape(so).volume;
}

TEST(ReadableTree, SmallestThresholdThatFits) {
  const Volume v = bumpy();
  const ContourTree tree = computeContourTree(v);
  auto arcs = [&](double p) {
    SimplificationOptions o;
    o.minPersistence = p;
    return simplifyContourTree(tree, v.voxelVolume(), o).arcs.size();
  };
  ASSERT_GT(tree.arcs.size(), 40u);
  for (std::size_t maxArcs : {std::size_t(40), std::size_t(15), std::size_t(5)}) {
    const double t = readablePersistence(tree, v.voxelVolume(), maxArcs);
    EXPECT_GT(t, 0);
    EXPECT_LE(arcs(t), maxArcs) << maxArcs;
    // One ulp less keeps the branch the threshold was set to prune: too many arcs again.
    EXPECT_GT(arcs(std::nextafter(t, 0.0)), maxArcs) << maxArcs;
  }
  EXPECT_EQ(readablePersistence(tree, v.voxelVolume(), tree.arcs.size()), 0.0);
}

TEST(ContourTreeJson, MarksAgreeWithTheTopologyStage) {
  const Volume v = bumpy();
  const ContourTree tree = computeContourTree(v);
  const double iso = 0.0;
  const double chosenIso[] = {iso};
  const SpectrumRow row = topologySpectrum(v, tree, chosenIso).front();
  ASSERT_GE(row.largestArc, 0);
  const double p = readablePersistence(tree, v.voxelVolume(), 30);
  SimplificationOptions o;
  o.minPersistence = p;
  const SimplifiedTree s = simplifyContourTree(tree, v.voxelVolume(), o);
  const json j = contourTreeJson(tree, s, v.voxelVolume(), iso, row.largestArc, p, true);
  ASSERT_EQ(j["arcs"].size(), s.arcs.size());
  ASSERT_EQ(j["nodes"].size(), s.nodes.size());
  const std::vector<int> crossing = s.arcsCrossing(tree, iso);
  int marked = 0, chosen = 0;
  for (std::size_t a = 0; a < s.arcs.size(); ++a) {
    const json& arc = j["arcs"][a];
    const double up = j["nodes"][arc["upper"].get<int>()]["value"], lo = j["nodes"][arc["lower"].get<int>()]["value"];
    EXPECT_GE(up, lo);
    const bool isCrossing = std::find(crossing.begin(), crossing.end(), int(a)) != crossing.end();
    EXPECT_EQ(arc["crossing"].get<bool>(), isCrossing) << a;
    marked += isCrossing;
    if (arc["chosen"].get<bool>()) {
      ++chosen;
      EXPECT_EQ(int(a), s.arcOf[row.largestArc]);
      EXPECT_TRUE(isCrossing);
    }
  }
  EXPECT_EQ(chosen, 1);
  EXPECT_GE(marked, 1);
  EXPECT_LE(marked, row.components);
  EXPECT_EQ(j["chosen_arc"].get<int>(), s.arcOf[row.largestArc]);
}

HtmlReport smallReport(const std::string& title) {
  const Analysed& r = throughHole();
  const ContourTree tree = computeContourTree(r.shape.volume);
  const double iso[] = {r.shape.isovalue};
  const std::vector<double> samples = spectrumSamples(tree, 20);
  SpectrumOptions noLargest;
  noLargest.largestComponent = false;
  const SpectrumRow chosen = topologySpectrum(r.shape.volume, tree, iso).front();
  const SimplifiedTree s = simplifyContourTree(tree, r.shape.volume.voxelVolume(), {});
  HtmlReport h;
  h.title = title;
  h.features = featureReport(r.a, {}, nullptr);
  h.mesh = displayMeshJson(r.a.restricted, r.a.features);
  h.spectrum = spectrumJson(tree, topologySpectrum(r.shape.volume, tree, samples, noLargest), chosen);
  h.contourTree = contourTreeJson(tree, s, r.shape.volume.voxelVolume(), r.shape.isovalue, chosen.largestArc, 0, false);
  h.parameters = {{"input", title}, {"isovalue", r.shape.isovalue}};
  return h;
}

TEST(HtmlPage, SelfContainedAndItsDataParsesBack) {
  const std::string title = "odd <title> & \"</script>\"";
  const HtmlReport h = smallReport(title);
  const std::string page = htmlReport(h);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("default-src 'none'"), std::string::npos) << "no content security policy";
  EXPECT_NE(page.find("<title>isocurate report: odd &lt;title&gt; &amp; &quot;&lt;/script&gt;&quot;</title>"), std::string::npos);
  // Nothing loaded from elsewhere: no external scripts, styles, images or frames.
  for (const std::string tag : {"<script", "<img", "<iframe", "<link", "<object", "<embed"})
    for (std::size_t at = page.find(tag); at != std::string::npos; at = page.find(tag, at + 1)) {
      const std::string t = page.substr(at, page.find('>', at) - at);
      EXPECT_EQ(t.find("src="), std::string::npos) << t;
      EXPECT_EQ(t.find("href="), std::string::npos) << t;
    }
  // Exactly the two scripts and the one style, each closed once.
  auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t at = page.find(needle); at != std::string::npos; at = page.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<script"), 2u);
  EXPECT_EQ(count("</script>"), 2u);
  EXPECT_EQ(count("</style>"), 1u);
  const std::string open = "<script type=\"application/json\" id=\"isocurate-data\">";
  const std::size_t a = page.find(open) + open.size(), b = page.find("</script>", a);
  ASSERT_NE(a, std::string::npos);
  std::string block = page.substr(a, b - a);
  for (char c : block) ASSERT_LT(static_cast<unsigned char>(c), 128u) << "the data block is ASCII";
  const json data = json::parse(block);  // "<\/" is "</" in JSON
  EXPECT_EQ(data, htmlReportData(h));
  EXPECT_EQ(data["schema"], "isocurate-report");
  EXPECT_EQ(data["version"], kHtmlReportVersion);
  EXPECT_EQ(data["title"], title);
  EXPECT_FALSE(data["features"].contains("times")) << "step times would make the page differ between runs";
  EXPECT_EQ(data["features"]["features"].size(), throughHole().a.features.features.size());
  EXPECT_EQ(data["colors"]["tunnel_mouth"], json::array({colors::kTunnelMouth[0], colors::kTunnelMouth[1], colors::kTunnelMouth[2]}));
  // The script is the web bundle (three.js inside).
  EXPECT_NE(page.find("Three.js Authors"), std::string::npos);
  EXPECT_EQ(htmlReport(smallReport(title)), page);
}

}  // namespace
}  // namespace isocurate
