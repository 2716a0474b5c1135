// Mesh formats: PLY (binary little-endian and ASCII, with per-vertex colours, per-face labels and
// per-face colours), OBJ, OFF and binary STL; a PLY reader for round trips.
//
// Written here rather than through CGAL::IO: CGAL's polygon-soup writers carry no attributes,
// and its Surface_mesh writer would need a copy of the mesh with property maps of CGAL's naming;
// each format here is a page of code with an exact, tested header. Coordinates are stored in
// single precision in every format (PLY float, STL's 32-bit floats; OBJ/OFF print the shortest
// decimal that reads back to the same float), far below any grid spacing.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

// ---- writing ---------------------------------------------------------------------------------

/// Appends bytes and flushes them to the stream in chunks, so huge meshes need no huge buffer.
class Sink {
 public:
  explicit Sink(std::ostream& out) : out_(out) {}
  ~Sink() = default;
  fmt::memory_buffer& buffer() { return buf_; }
  template <class T>
  void binary(T value) {
    static_assert(std::is_arithmetic_v<T>);
    auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
    if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
    buf_.append(bytes.data(), bytes.data() + sizeof(T));
    maybeFlush();
  }
  template <class... Args>
  void text(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(buf_), f, std::forward<Args>(args)...);
    maybeFlush();
  }
  void flush() {
    out_.write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }

 private:
  void maybeFlush() {
    if (buf_.size() >= (std::size_t(1) << 20)) flush();
  }
  std::ostream& out_;
  fmt::memory_buffer buf_;
};

void checkMesh(const Mesh& mesh, const MeshAttributes& attr) {
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  if (!attr.vertexColors.empty() && attr.vertexColors.size() != nv)
    throw std::invalid_argument(
        fmt::format("writeMesh: {} vertex colours for {} vertices", attr.vertexColors.size(), nv));
  if (!attr.faceLabels.empty() && attr.faceLabels.size() != nt)
    throw std::invalid_argument(
        fmt::format("writeMesh: {} face labels for {} triangles", attr.faceLabels.size(), nt));
  if (!attr.faceColors.empty() && attr.faceColors.size() != nt)
    throw std::invalid_argument(
        fmt::format("writeMesh: {} face colours for {} triangles", attr.faceColors.size(), nt));
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i < 0 || std::size_t(i) >= nv)
        throw std::invalid_argument(
            fmt::format("writeMesh: vertex index {} out of range (mesh has {} vertices)", i, nv));
  for (const Vec3& p : mesh.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("writeMesh: non-finite vertex coordinate");
}

std::string plyHeader(const Mesh& mesh, const MeshAttributes& attr, bool binary) {
  std::string h = "ply\n";
  h += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  h += "comment written by isocurate\n";
  h += fmt::format("element vertex {}\n", mesh.vertices.size());
  h += "property float x\nproperty float y\nproperty float z\n";
  if (!attr.vertexColors.empty())
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  h += fmt::format("element face {}\n", mesh.triangles.size());
  h += "property list uchar int vertex_indices\n";
  if (!attr.faceLabels.empty()) h += "property int label\n";
  if (!attr.faceColors.empty())
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  h += "end_header\n";
  return h;
}

void writePly(std::ostream& out, const Mesh& mesh, const MeshAttributes& attr, bool binary) {
  Sink sink(out);
  const std::string header = plyHeader(mesh, attr, binary);
  sink.buffer().append(header.data(), header.data() + header.size());
  const bool vc = !attr.vertexColors.empty(), fl = !attr.faceLabels.empty(),
             fc = !attr.faceColors.empty();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    if (binary) {
      sink.binary(float(p.x));
      sink.binary(float(p.y));
      sink.binary(float(p.z));
      if (vc)
        for (std::uint8_t c : attr.vertexColors[i]) sink.binary(c);
    } else {
      sink.text("{} {} {}", float(p.x), float(p.y), float(p.z));
      if (vc) {
        const Rgb& c = attr.vertexColors[i];
        sink.text(" {} {} {}", c[0], c[1], c[2]);
      }
      sink.text("\n");
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (binary) {
      sink.binary(std::uint8_t(3));
      for (int i : tri) sink.binary(std::int32_t(i));
      if (fl) sink.binary(std::int32_t(attr.faceLabels[t]));
      if (fc)
        for (std::uint8_t c : attr.faceColors[t]) sink.binary(c);
    } else {
      sink.text("3 {} {} {}", tri[0], tri[1], tri[2]);
      if (fl) sink.text(" {}", attr.faceLabels[t]);
      if (fc) {
        const Rgb& c = attr.faceColors[t];
        sink.text(" {} {} {}", c[0], c[1], c[2]);
      }
      sink.text("\n");
    }
  }
  sink.flush();
}

void writeObj(std::ostream& out, const Mesh& mesh) {
  Sink sink(out);
  sink.text("# written by isocurate: {} vertices, {} triangles\n", mesh.vertices.size(),
            mesh.triangles.size());
  for (const Vec3& p : mesh.vertices) sink.text("v {} {} {}\n", float(p.x), float(p.y), float(p.z));
  for (const auto& t : mesh.triangles) sink.text("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  sink.flush();
}

void writeOff(std::ostream& out, const Mesh& mesh, const MeshAttributes& attr) {
  // Vertex colours make it COFF (x y z r g b a); face colours follow the indices as 0–255
  // integers, as Geomview, MeshLab and CGAL read them.
  Sink sink(out);
  const bool vc = !attr.vertexColors.empty(), fc = !attr.faceColors.empty();
  sink.text("{}\n{} {} 0\n", vc ? "COFF" : "OFF", mesh.vertices.size(), mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    sink.text("{} {} {}", float(p.x), float(p.y), float(p.z));
    if (vc) {
      const Rgb& c = attr.vertexColors[i];
      sink.text(" {} {} {} 255", c[0], c[1], c[2]);
    }
    sink.text("\n");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    sink.text("3 {} {} {}", tri[0], tri[1], tri[2]);
    if (fc) {
      const Rgb& c = attr.faceColors[t];
      sink.text(" {} {} {}", c[0], c[1], c[2]);
    }
    sink.text("\n");
  }
  sink.flush();
}

void writeStl(std::ostream& out, const Mesh& mesh) {
  // Binary STL: 80-byte header (not starting with "solid", which readers take for ASCII), a
  // 32-bit triangle count, then per triangle the unit normal, three vertices and 2 spare bytes.
  if (mesh.triangles.size() > 0xffffffffu)
    throw std::invalid_argument("writeMesh: too many triangles for binary STL");
  Sink sink(out);
  std::array<char, 80> header{};
  const char text[] = "binary STL written by isocurate";
  std::memcpy(header.data(), text, sizeof(text) - 1);
  sink.buffer().append(header.data(), header.data() + header.size());
  sink.binary(std::uint32_t(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Vec3 n = normalized(cross(b - a, c - a));
    for (const Vec3& p : {n, a, b, c}) {
      sink.binary(float(p.x));
      sink.binary(float(p.y));
      sink.binary(float(p.z));
    }
    sink.binary(std::uint16_t(0));
  }
  sink.flush();
}

// ---- reading PLY -----------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> plyType(const std::string& name) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, t] : names)
    if (name == n) return t;
  return std::nullopt;
}

std::size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool isIntegral(PlyType t) {
  return t != PlyType::Float32 && t != PlyType::Float64;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;
  bool list = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// Reads values from the body: ASCII tokens or little-endian binary. Errors name the file.
class PlyCursor {
 public:
  PlyCursor(const std::string& file, const std::string& data, std::size_t pos, bool binary)
      : file_(file), data_(data), pos_(pos), binary_(binary) {}

  double read(PlyType t, const char* what) {
    if (binary_) {
      const std::size_t n = plySize(t);
      if (pos_ + n > data_.size())
        throw InputError(file_, fmt::format("truncated PLY body (while reading {})", what));
      std::array<char, 8> b{};
      std::memcpy(b.data(), data_.data() + pos_, n);
      if constexpr (std::endian::native == std::endian::big) std::reverse(b.begin(), b.begin() + n);
      pos_ += n;
      switch (t) {
        case PlyType::Int8: return double(std::bit_cast<std::int8_t>(b[0]));
        case PlyType::UInt8: return double(std::uint8_t(b[0]));
        case PlyType::Int16: return double(load<std::int16_t>(b));
        case PlyType::UInt16: return double(load<std::uint16_t>(b));
        case PlyType::Int32: return double(load<std::int32_t>(b));
        case PlyType::UInt32: return double(load<std::uint32_t>(b));
        case PlyType::Float32: return double(load<float>(b));
        case PlyType::Float64: return load<double>(b);
      }
      return 0;
    }
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size())
      throw InputError(file_, fmt::format("truncated PLY body (while reading {})", what));
    std::size_t end = pos_;
    while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
    // A float property is parsed as a float (the nearest float to the decimal), as it would be
    // stored in binary; parsing it as a double would give a different value.
    double v = 0;
    std::from_chars_result res;
    if (t == PlyType::Float32) {
      float f = 0;
      res = std::from_chars(data_.data() + pos_, data_.data() + end, f);
      v = f;
    } else {
      res = std::from_chars(data_.data() + pos_, data_.data() + end, v);
    }
    if (res.ec != std::errc() || res.ptr != data_.data() + end)
      throw InputError(
          file_, fmt::format("bad number '{}' in PLY body (while reading {})",
                             data_.substr(pos_, std::min<std::size_t>(end - pos_, 20)), what));
    if (isIntegral(t) && v != std::floor(v))
      throw InputError(file_, fmt::format("non-integer value for {} in PLY body", what));
    pos_ = end;
    return v;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  /// True when only whitespace (ASCII) or nothing (binary) is left.
  bool atEnd() const {
    if (binary_) return pos_ == data_.size();
    return std::all_of(data_.begin() + std::ptrdiff_t(pos_), data_.end(),
                       [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  }

 private:
  template <class T>
  static T load(const std::array<char, 8>& b) {
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }
  const std::string& file_;
  const std::string& data_;
  std::size_t pos_;
  bool binary_;
};

std::uint8_t toColor(double v, PlyType t) {
  if (!isIntegral(t)) v *= 255.0;  // float colours are in [0, 1]
  return std::uint8_t(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

std::optional<MeshFormat> meshFormatFromPath(const std::filesystem::path& path, bool asciiPly) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") return asciiPly ? MeshFormat::PlyAscii : MeshFormat::PlyBinary;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".stl") return MeshFormat::Stl;
  return std::nullopt;
}

void writeMesh(const Mesh& mesh, const std::filesystem::path& path, MeshFormat format,
               const MeshAttributes& attributes) {
  checkMesh(mesh, attributes);  // before any file is created
  writeFileAtomically(path, [&](std::ostream& out) {
    switch (format) {
      case MeshFormat::PlyBinary: writePly(out, mesh, attributes, true); break;
      case MeshFormat::PlyAscii: writePly(out, mesh, attributes, false); break;
      case MeshFormat::Obj: writeObj(out, mesh); break;
      case MeshFormat::Off: writeOff(out, mesh, attributes); break;
      case MeshFormat::Stl: writeStl(out, mesh); break;
    }
  });
}

Mesh readPly(const std::filesystem::path& path, MeshAttributes* attributes) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string data = std::move(ss).str();

  // Header: lines up to "end_header".
  std::size_t pos = 0;
  auto nextLine = [&]() -> std::string {
    const std::size_t end = data.find('\n', pos);
    if (end == std::string::npos) throw InputError(file, "PLY header has no end_header line");
    std::string line = data.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    return line;
  };
  if (data.compare(0, 4, "ply\n") != 0 && data.compare(0, 5, "ply\r\n") != 0)
    throw InputError(file, "not a PLY file (no 'ply' magic line)");
  nextLine();
  bool binary = false, sawFormat = false;
  std::vector<PlyElement> elements;
  for (;;) {
    const std::string line = nextLine();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") break;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string fmtName, version;
      words >> fmtName >> version;
      if (fmtName == "ascii")
        binary = false;
      else if (fmtName == "binary_little_endian")
        binary = true;
      else
        throw InputError(file, fmt::format("unsupported PLY format '{}'", fmtName));
      sawFormat = true;
    } else if (key == "element") {
      PlyElement e;
      long long count = -1;
      words >> e.name >> count;
      if (!words || count < 0) throw InputError(file, fmt::format("bad PLY line '{}'", line));
      e.count = std::uint64_t(count);
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) throw InputError(file, "PLY property before any element");
      PlyProperty p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType >> p.name;
        const auto ct = plyType(countType), it = plyType(itemType);
        if (!ct || !it || !isIntegral(*ct))
          throw InputError(file, fmt::format("bad PLY list property '{}'", line));
        p.list = true;
        p.countType = *ct;
        p.type = *it;
      } else {
        words >> p.name;
        const auto t = plyType(type);
        if (!t) throw InputError(file, fmt::format("unknown PLY property type '{}'", type));
        p.type = *t;
      }
      if (p.name.empty()) throw InputError(file, fmt::format("bad PLY line '{}'", line));
      elements.back().properties.push_back(p);
    } else {
      throw InputError(file, fmt::format("unexpected PLY header line '{}'", line));
    }
  }
  if (!sawFormat) throw InputError(file, "PLY header has no format line");

  Mesh mesh;
  MeshAttributes attr;
  PlyCursor cursor(file, data, pos, binary);
  bool sawVertices = false;
  for (const PlyElement& e : elements) {
    // Refuse counts the body cannot hold before allocating for them (≥ 1 byte per element).
    if (e.count > cursor.remaining())
      throw InputError(file, fmt::format("PLY header declares {} {} elements but the body has only "
                                         "{} bytes left",
                                         e.count, e.name, cursor.remaining()));
    auto find = [&](const char* name) -> int {
      for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].name == name && !e.properties[i].list) return int(i);
      return -1;
    };
    if (e.name == "vertex") {
      const int ix = find("x"), iy = find("y"), iz = find("z");
      if (ix < 0 || iy < 0 || iz < 0) throw InputError(file, "PLY vertex element lacks x, y or z");
      const int ir = find("red"), ig = find("green"), ib = find("blue");
      const bool colors = ir >= 0 && ig >= 0 && ib >= 0;
      mesh.vertices.resize(e.count);
      if (colors) attr.vertexColors.resize(e.count);
      std::vector<double> values(e.properties.size());
      for (std::uint64_t n = 0; n < e.count; ++n) {
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const PlyProperty& p = e.properties[k];
          if (p.list) {
            const double len = cursor.read(p.countType, "a list length");
            for (long m = 0; m < long(len); ++m) cursor.read(p.type, "a list item");
          } else {
            values[k] = cursor.read(p.type, "a vertex");
          }
        }
        const Vec3 v{values[ix], values[iy], values[iz]};
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
          throw InputError(file, fmt::format("vertex {} has a non-finite coordinate", n));
        mesh.vertices[n] = v;
        if (colors)
          attr.vertexColors[n] = {toColor(values[ir], e.properties[ir].type),
                                  toColor(values[ig], e.properties[ig].type),
                                  toColor(values[ib], e.properties[ib].type)};
      }
      sawVertices = true;
    } else if (e.name == "face") {
      int il = -1;
      for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].list &&
            (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          il = int(i);
      if (il < 0) throw InputError(file, "PLY face element lacks vertex_indices");
      const int ilabel = find("label"), ir = find("red"), ig = find("green"), ib = find("blue");
      const bool colors = ir >= 0 && ig >= 0 && ib >= 0;
      std::vector<double> values(e.properties.size());
      std::vector<int> polygon;
      for (std::uint64_t n = 0; n < e.count; ++n) {
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const PlyProperty& p = e.properties[k];
          if (!p.list) {
            values[k] = cursor.read(p.type, "a face");
            continue;
          }
          const double len = cursor.read(p.countType, "a list length");
          if (int(k) == il) {
            if (len < 3) throw InputError(file, fmt::format("face {} has {} vertices", n, len));
            if (len > double(cursor.remaining()))
              throw InputError(file, fmt::format("face {} claims {} vertices: truncated", n, len));
            polygon.assign(std::size_t(len), 0);
          }
          for (long m = 0; m < long(len); ++m) {
            const double idx = cursor.read(p.type, "a vertex index");
            if (int(k) != il) continue;
            if (!sawVertices || idx < 0 || idx >= double(mesh.vertices.size()))
              throw InputError(file, fmt::format("face {} refers to vertex {} (of {})", n, idx,
                                                 mesh.vertices.size()));
            polygon[m] = int(idx);
          }
        }
        // Polygons become triangle fans, each triangle carrying the polygon's attributes.
        for (std::size_t m = 1; m + 1 < polygon.size(); ++m) {
          mesh.triangles.push_back({polygon[0], polygon[m], polygon[m + 1]});
          if (ilabel >= 0) attr.faceLabels.push_back(int(values[ilabel]));
          if (colors)
            attr.faceColors.push_back({toColor(values[ir], e.properties[ir].type),
                                       toColor(values[ig], e.properties[ig].type),
                                       toColor(values[ib], e.properties[ib].type)});
        }
      }
    } else {
      for (std::uint64_t n = 0; n < e.count; ++n)
        for (const PlyProperty& p : e.properties) {
          const double len = p.list ? cursor.read(p.countType, "a list length") : 1;
          for (long m = 0; m < long(len); ++m) cursor.read(p.type, e.name.c_str());
        }
    }
  }
  if (!sawVertices) throw InputError(file, "PLY file has no vertex element");
  if (!cursor.atEnd())
    throw InputError(file, fmt::format("PLY body has {} bytes beyond the elements its header "
                                       "declares",
                                       cursor.remaining()));
  if (attributes) *attributes = std::move(attr);
  return mesh;
}

}  // namespace isocurate
