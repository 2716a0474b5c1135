// VTK XML PolyData (.vtp) of Σ_P with the features as cell data, for ParaView (issue 6).
// Written by hand rather than through VTK: the ASCII format is a few lines of XML, and the core
// library then needs no VTK (tests read the files back with Debian's VTK instead).
#include <fmt/format.h>

#include <cmath>

#include "common/atomic_file.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

const char* typeName(CellArray::Type t) {
  switch (t) {
    case CellArray::Type::UInt8: return "UInt8";
    case CellArray::Type::Int32: return "Int32";
    case CellArray::Type::Float64: return "Float64";
  }
  return "Float64";
}

int typeCode(const Feature& f) {
  return f.type == FeatureType::Void ? 1 : f.type == FeatureType::Pocket ? 2 : 3;
}

/// Values per line so the file stays readable and lines short.
constexpr int kPerLine = 12;

void writeArray(std::ostream& out, const CellArray& a) {
  out << "        <DataArray type=\"" << typeName(a.type) << "\" Name=\"" << a.name << "\" NumberOfComponents=\""
      << a.components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double v = a.values[i];
    if (a.type == CellArray::Type::Float64) out << fmt::format("{}", v);  // shortest round-trip form
    else out << std::llround(v);
    out << ((i + 1) % kPerLine == 0 || i + 1 == a.values.size() ? "\n" : " ");
  }
  out << "        </DataArray>\n";
}

void addColor(PolyData& pd, const std::vector<Rgb>& rgb) {
  CellArray c{"color", CellArray::Type::UInt8, 3, {}};
  for (const Rgb& x : rgb) c.values.insert(c.values.end(), {double(x[0]), double(x[1]), double(x[2])});
  pd.cellData.push_back(std::move(c));
}

}  // namespace

PolyData featurePolyData(const RestrictedDelaunay& rd, const FeatureSet& fs) {
  LabelledSurface ls = labelledSurface(rd, fs);
  const std::size_t n = ls.mesh.triangles.size();
  PolyData pd;
  pd.comment = "isocurate Sigma_P with the features (paper section 3.3) and their mouth patches as cells. "
               "feature_id: rank of the feature whose wall or mouth the cell is (0: none); feature_type: 0 none, "
               "1 void, 2 pocket, 3 tunnel; is_mouth: 1 on the mouth patches; mouth_index: 1-based (0: wall); "
               "noise: 1 on walls of features the cut-off marks as noise; color: the paper's colors; the other "
               "arrays are the feature's attributes (A, A^2, A^3; 0 where no feature).";
  CellArray id{"feature_id", CellArray::Type::Int32, 1, {}}, type{"feature_type", CellArray::Type::Int32, 1, {}},
      mouth{"is_mouth", CellArray::Type::UInt8, 1, {}}, mouthIndex{"mouth_index", CellArray::Type::Int32, 1, {}},
      noise{"noise", CellArray::Type::UInt8, 1, {}}, opening{"mouth_opening_radius", CellArray::Type::Float64, 1, {}},
      importance{"importance", CellArray::Type::Float64, 1, {}};
  const std::vector<std::string> names = attributeNames();
  std::vector<CellArray> attrs;
  for (const std::string& a : names) attrs.push_back({a, CellArray::Type::Float64, 1, {}});
  std::vector<Rgb> rgb;
  for (std::size_t t = 0; t < n; ++t) {
    const Feature* f = ls.feature[t] >= 0 ? &fs.features[ls.feature[t]] : nullptr;
    const int m = ls.mouth[t];
    id.values.push_back(f ? f->id : 0);
    type.values.push_back(f ? typeCode(*f) : 0);
    mouth.values.push_back(m >= 0);
    mouthIndex.values.push_back(m + 1);
    noise.values.push_back(f && f->noise);
    opening.values.push_back(f && m >= 0 ? f->mouths[m].openingRadius : 0.0);
    importance.values.push_back(f ? f->importance : 0.0);
    for (std::size_t k = 0; k < names.size(); ++k) attrs[k].values.push_back(f ? attribute(*f, names[k]) : 0.0);
    rgb.push_back(labelledColor(ls, fs, t));
  }
  pd.mesh = std::move(ls.mesh);
  for (CellArray* a : {&id, &type, &mouth, &mouthIndex, &noise, &opening, &importance}) pd.cellData.push_back(std::move(*a));
  for (CellArray& a : attrs) pd.cellData.push_back(std::move(a));
  addColor(pd, rgb);
  return pd;
}

PolyData curationPolyData(const Curation& cu) {
  PolyData pd;
  pd.comment = "isocurate curated Sigma_P (paper section 3.4): filled = 1 on the patches that close the filled "
               "features (blue), 0 on the original surface; color: the paper's colors.";
  pd.mesh = cu.curated.surface;
  CellArray filled{"filled", CellArray::Type::UInt8, 1, {}};
  std::vector<Rgb> rgb;
  for (std::uint8_t f : cu.filledPatch) {
    filled.values.push_back(f ? 1 : 0);
    rgb.push_back(f ? colors::kFilled : colors::kRest);
  }
  pd.cellData.push_back(std::move(filled));
  addColor(pd, rgb);
  return pd;
}

void writeVtp(const PolyData& pd, const std::filesystem::path& path) {
  const std::size_t nv = pd.mesh.vertices.size(), nt = pd.mesh.triangles.size();
  for (const CellArray& a : pd.cellData)
    if (a.components < 1 || a.values.size() != nt * std::size_t(a.components))
      throw std::invalid_argument(fmt::format("writeVtp: cell array '{}' has {} values for {} cells x {} components",
                                              a.name, a.values.size(), nt, a.components));
  for (const auto& tri : pd.mesh.triangles)
    for (int i : tri)
      if (i < 0 || std::size_t(i) >= nv) throw std::invalid_argument("writeVtp: vertex index out of range");
  for (const Vec3& p : pd.mesh.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("writeVtp: non-finite vertex coordinate");
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n";
    if (!pd.comment.empty()) out << "<!-- " << pd.comment << " -->\n";
    out << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                       "NumberOfPolys=\"{}\">\n",
                       nv, nt)
        << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& p : pd.mesh.vertices) out << fmt::format("{} {} {}\n", p.x, p.y, p.z);
    out << "        </DataArray>\n      </Points>\n      <Polys>\n"
        << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto& t : pd.mesh.triangles) out << fmt::format("{} {} {}\n", t[0], t[1], t[2]);
    out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t t = 0; t < nt; ++t) out << 3 * (t + 1) << ((t + 1) % kPerLine == 0 || t + 1 == nt ? "\n" : " ");
    out << "        </DataArray>\n      </Polys>\n";
    const char* scalars = pd.cellData.empty() ? "" : pd.cellData.front().name.c_str();
    out << "      <CellData Scalars=\"" << scalars << "\">\n";
    for (const CellArray& a : pd.cellData) writeArray(out, a);
    out << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  }, false);
}

}  // namespace isocurate
