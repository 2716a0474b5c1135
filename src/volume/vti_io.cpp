// VTK XML ImageData (.vti) reading: one scalar point-data array, ASCII or binary (inline base64
// or appended raw/base64), uncompressed or vtkZLibDataCompressor.
//
// The tags are scanned here rather than handed to an XML library: an appended-raw .vti is not XML
// after its "<AppendedData encoding="raw"> _" marker (arbitrary bytes follow), which is why VTK's
// own reader stops its XML parser there too. Only the handful of tags and attributes below are
// read; anything else is skipped. Base64 is decoded group by group (4 characters -> up to 3 bytes,
// '=' padding allowed in every group) because VTK encodes an array's size header and its data as
// separate base64 runs, each padded.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>

#include <fmt/format.h>
#include <zlib.h>

#include "common/error.hpp"
#include "volume/detail_byte_source.hpp"
#include "volume/volume.hpp"

namespace isocurate {
namespace {

struct Tag {
  std::string name;
  std::map<std::string, std::string> attrs;
  bool closing = false;      // </name>
  bool selfClosing = false;  // <name ... />
  std::size_t begin = 0, end = 0;  // [begin, end) of "<...>"
};

/// The next tag at or after pos, skipping comments and processing instructions; nullopt at the
/// end of the text.
std::optional<Tag> nextTag(std::string_view text, std::size_t pos, const std::string& file) {
  for (;;) {
    const std::size_t lt = text.find('<', pos);
    if (lt == std::string_view::npos) return std::nullopt;
    if (text.substr(lt, 4) == "<!--") {
      const std::size_t e = text.find("-->", lt);
      if (e == std::string_view::npos) throw InputError(file, "unterminated XML comment");
      pos = e + 3;
      continue;
    }
    if (text.substr(lt, 2) == "<?") {
      const std::size_t e = text.find("?>", lt);
      if (e == std::string_view::npos) throw InputError(file, "unterminated XML declaration");
      pos = e + 2;
      continue;
    }
    Tag t;
    t.begin = lt;
    std::size_t i = lt + 1;
    if (i < text.size() && text[i] == '/') {
      t.closing = true;
      ++i;
    }
    auto isName = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.'; };
    const std::size_t n0 = i;
    while (i < text.size() && isName(text[i])) ++i;
    t.name = std::string(text.substr(n0, i - n0));
    if (t.name.empty()) throw InputError(file, fmt::format("malformed XML tag at byte {}", lt));
    for (;;) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) throw InputError(file, fmt::format("unterminated XML tag <{}>", t.name));
      if (text[i] == '>') {
        t.end = i + 1;
        return t;
      }
      if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '>') {
        t.selfClosing = true;
        t.end = i + 2;
        return t;
      }
      const std::size_t a0 = i;
      while (i < text.size() && isName(text[i])) ++i;
      const std::string attr(text.substr(a0, i - a0));
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (attr.empty() || i >= text.size() || text[i] != '=')
        throw InputError(file, fmt::format("malformed attribute in XML tag <{}>", t.name));
      ++i;
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
        throw InputError(file, fmt::format("unquoted attribute {} in XML tag <{}>", attr, t.name));
      const char q = text[i++];
      const std::size_t v0 = i;
      while (i < text.size() && text[i] != q) ++i;
      if (i >= text.size()) throw InputError(file, fmt::format("unterminated attribute {}", attr));
      t.attrs[attr] = std::string(text.substr(v0, i - v0));
      ++i;
    }
  }
}

std::string attrOr(const Tag& t, const std::string& key, const std::string& fallback) {
  auto it = t.attrs.find(key);
  return it == t.attrs.end() ? fallback : it->second;
}

template <typename T>
std::vector<T> parseNumbers(std::string_view s, const std::string& file, const std::string& what) {
  std::vector<T> out;
  const char* p = s.data();
  const char* end = s.data() + s.size();
  for (;;) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end) break;
    T v{};
    auto [q, ec] = std::from_chars(p, end, v);
    if (ec != std::errc())
      throw InputError(file, fmt::format("{}: cannot parse '{}' as a number", what,
                                         std::string(p, std::min<std::size_t>(12, std::size_t(end - p)))));
    out.push_back(v);
    p = q;
  }
  return out;
}

std::vector<unsigned char> decodeBase64(std::string_view s, const std::string& file) {
  static const auto table = [] {
    std::array<int, 256> t;
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(a[i])] = i;
    return t;
  }();
  std::vector<unsigned char> out;
  out.reserve(s.size() / 4 * 3);
  int group[4];
  int n = 0, pad = 0;
  for (char ch : s) {
    if (std::isspace(static_cast<unsigned char>(ch))) continue;
    if (ch == '=') {
      group[n++] = 0;
      ++pad;
    } else {
      const int v = table[static_cast<unsigned char>(ch)];
      if (v < 0 || pad > 0) throw InputError(file, "invalid base64 data in a DataArray");
      group[n++] = v;
    }
    if (n == 4) {
      if (pad > 2) throw InputError(file, "invalid base64 padding in a DataArray");
      const unsigned bits = unsigned(group[0] << 18 | group[1] << 12 | group[2] << 6 | group[3]);
      out.push_back(static_cast<unsigned char>(bits >> 16));
      if (pad < 2) out.push_back(static_cast<unsigned char>(bits >> 8));
      if (pad < 1) out.push_back(static_cast<unsigned char>(bits));
      n = 0;
      pad = 0;
    }
  }
  if (n != 0) throw InputError(file, "truncated base64 data in a DataArray");
  return out;
}

struct ScalarType {
  std::size_t width = 0;
  bool isFloat = false, isSigned = false;
};

std::optional<ScalarType> scalarType(const std::string& t) {
  if (t == "Int8" || t == "Char") return ScalarType{1, false, true};
  if (t == "UInt8" || t == "UnsignedChar") return ScalarType{1, false, false};
  if (t == "Int16") return ScalarType{2, false, true};
  if (t == "UInt16") return ScalarType{2, false, false};
  if (t == "Int32") return ScalarType{4, false, true};
  if (t == "UInt32") return ScalarType{4, false, false};
  if (t == "Int64") return ScalarType{8, false, true};
  if (t == "UInt64") return ScalarType{8, false, false};
  if (t == "Float32") return ScalarType{4, true, true};
  if (t == "Float64") return ScalarType{8, true, true};
  return std::nullopt;
}

float decodeSample(const unsigned char* p, ScalarType t) {
  switch (t.width) {
    case 1: return t.isSigned ? float(std::int8_t(p[0])) : float(p[0]);
    case 2: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      return t.isSigned ? float(std::int16_t(u)) : float(u);
    }
    case 4: {
      if (t.isFloat) { float f; std::memcpy(&f, p, 4); return f; }
      std::uint32_t u;
      std::memcpy(&u, p, 4);
      return t.isSigned ? float(std::int32_t(u)) : float(u);
    }
    default: {
      if (t.isFloat) { double d; std::memcpy(&d, p, 8); return float(d); }
      std::uint64_t u;
      std::memcpy(&u, p, 8);
      return t.isSigned ? float(std::int64_t(u)) : float(u);
    }
  }
}

/// Reads VTK's binary layout (a size header, then the data, optionally zlib blocks) from a byte
/// cursor and returns the uncompressed data bytes.
class BinaryBlock {
 public:
  BinaryBlock(const unsigned char* data, std::size_t size, std::size_t headerWidth, bool swap,
              const std::string& file)
      : p_(data), size_(size), width_(headerWidth), swap_(swap), file_(file) {}

  std::uint64_t headerInt() {
    need(width_, "size header");
    std::uint64_t v = 0;
    unsigned char b[8];
    std::memcpy(b, p_ + pos_, width_);
    if (swap_) std::reverse(b, b + width_);
    if (width_ == 4) {
      std::uint32_t u;
      std::memcpy(&u, b, 4);
      v = u;
    } else {
      std::memcpy(&v, b, 8);
    }
    pos_ += width_;
    return v;
  }

  std::vector<unsigned char> uncompressed(std::uint64_t expected) {
    const std::uint64_t n = headerInt();
    if (n != expected)
      throw InputError(file_, fmt::format("DataArray size header says {} bytes, the extent needs {}",
                                          n, expected));
    need(n, "data");
    std::vector<unsigned char> out(p_ + pos_, p_ + pos_ + n);
    pos_ += n;
    return out;
  }

  std::vector<unsigned char> zlib(std::uint64_t expected) {
    const std::uint64_t blocks = headerInt(), blockSize = headerInt(), lastSize = headerInt();
    const std::uint64_t total =
        blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize == 0 ? blockSize : lastSize);
    if (total != expected)
      throw InputError(file_, fmt::format("compressed DataArray holds {} bytes, the extent needs {}",
                                          total, expected));
    std::vector<std::uint64_t> sizes(blocks);
    for (auto& s : sizes) s = headerInt();
    std::vector<unsigned char> out(total);
    std::uint64_t at = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      need(sizes[b], "compressed block");
      const std::uint64_t want = (b + 1 == blocks && lastSize != 0) ? lastSize : blockSize;
      uLongf got = uLongf(want);
      if (uncompress(out.data() + at, &got, p_ + pos_, uLong(sizes[b])) != Z_OK || got != want)
        throw InputError(file_, fmt::format("corrupt zlib block {} of {} in a DataArray", b + 1,
                                            blocks));
      pos_ += sizes[b];
      at += want;
    }
    return out;
  }

 private:
  void need(std::uint64_t n, const char* what) {
    if (pos_ + n > size_)
      throw InputError(file_, fmt::format("truncated DataArray ({} runs past the end of the data)",
                                          what));
  }
  const unsigned char* p_;
  std::size_t size_, pos_ = 0, width_;
  bool swap_;
  const std::string& file_;
};

}  // namespace

Volume readVti(const std::filesystem::path& path, const ReadOptions& opt) {
  const std::string file = path.string();
  // ASCII needs up to ~25 characters per float32 sample: allow the file that much room.
  const std::uint64_t fileLimit =
      opt.maxBytes > (std::uint64_t(1) << 58) ? opt.maxBytes : opt.maxBytes * 8 + (1 << 20);
  const std::vector<char> bytes = detail::readWholeFile(path, fileLimit);
  const std::string_view all(bytes.data(), bytes.size());

  // The XML part ends where appended data begins.
  const std::size_t appendedTag = all.find("<AppendedData");
  const std::string_view xml = all.substr(0, appendedTag == std::string_view::npos ? all.size()
                                                                                    : appendedTag);
  std::optional<Tag> vtkFile, image, piece, pointData;
  std::vector<std::pair<Tag, std::string_view>> arrays;  // tag and inline content
  bool inPointData = false;
  for (std::size_t pos = 0;;) {
    auto t = nextTag(xml, pos, file);
    if (!t) break;
    pos = t->end;
    if (t->closing) {
      if (t->name == "PointData") inPointData = false;
      continue;
    }
    if (t->name == "VTKFile") vtkFile = t;
    else if (t->name == "ImageData") image = t;
    else if (t->name == "Piece") {
      if (piece) throw InputError(file, "multi-piece ImageData is not supported (one Piece only)");
      piece = t;
    } else if (t->name == "PointData") {
      pointData = t;
      inPointData = !t->selfClosing;
    } else if (t->name == "DataArray" && inPointData) {
      std::string_view content;
      if (!t->selfClosing) {
        const std::size_t close = xml.find("</DataArray>", t->end);
        if (close == std::string_view::npos) throw InputError(file, "unterminated <DataArray>");
        content = xml.substr(t->end, close - t->end);
        pos = close;
      }
      arrays.emplace_back(*t, content);
    }
  }
  if (!vtkFile) throw InputError(file, "not a VTK XML file (no <VTKFile> element)");
  if (attrOr(*vtkFile, "type", "") != "ImageData")
    throw InputError(file, fmt::format("VTK file of type '{}', expected ImageData",
                                       attrOr(*vtkFile, "type", "")));
  if (!image) throw InputError(file, "no <ImageData> element");
  if (arrays.empty()) throw InputError(file, "no point-data DataArray (cell data is not read)");

  // Grid.
  const auto ext = parseNumbers<long long>(attrOr(*image, "WholeExtent", ""), file, "WholeExtent");
  if (ext.size() != 6) throw InputError(file, "WholeExtent needs 6 integers");
  if (piece) {
    const auto pext = parseNumbers<long long>(attrOr(*piece, "Extent", ""), file, "Extent");
    if (pext != ext) throw InputError(file, "the Piece Extent differs from WholeExtent (partial pieces are not supported)");
  }
  const std::array<long long, 3> dims{ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1};
  detail::checkVolumeSize(file, dims, opt, "WholeExtent grid");
  const auto origin = parseNumbers<double>(attrOr(*image, "Origin", "0 0 0"), file, "Origin");
  const auto spacing = parseNumbers<double>(attrOr(*image, "Spacing", "1 1 1"), file, "Spacing");
  const auto dir = parseNumbers<double>(attrOr(*image, "Direction", "1 0 0 0 1 0 0 0 1"), file, "Direction");
  if (origin.size() != 3 || spacing.size() != 3 || dir.size() != 9)
    throw InputError(file, "Origin and Spacing need 3 numbers, Direction 9");
  for (int a = 0; a < 3; ++a)
    if (!(spacing[a] > 0) || !std::isfinite(spacing[a]) || !std::isfinite(origin[a]))
      throw InputError(file, "Spacing must be positive and finite, Origin finite");
  Volume v;
  v.dims = {int(dims[0]), int(dims[1]), int(dims[2])};
  for (int c = 0; c < 3; ++c) v.axes.col[c] = Vec3{dir[c], dir[3 + c], dir[6 + c]} * spacing[c];
  if (!(std::abs(determinant(v.axes)) > 0) || !std::isfinite(determinant(v.axes)))
    throw InputError(file, "Direction is singular or not finite");
  v.origin = Vec3{origin[0], origin[1], origin[2]} +
             v.axes * Vec3{double(ext[0]), double(ext[2]), double(ext[4])};

  // The scalar array: the one PointData names as Scalars, else the first.
  const std::string wanted = pointData ? attrOr(*pointData, "Scalars", "") : "";
  const auto chosen = std::find_if(arrays.begin(), arrays.end(), [&](const auto& a) {
    return !wanted.empty() && attrOr(a.first, "Name", "") == wanted;
  });
  const auto& [tag, content] = chosen != arrays.end() ? *chosen : arrays.front();
  const std::string name = attrOr(tag, "Name", "(unnamed)");
  const std::string typeName = attrOr(tag, "type", "");
  const auto type = scalarType(typeName);
  if (!type) throw InputError(file, fmt::format("DataArray '{}' has unsupported type '{}'", name, typeName));
  if (attrOr(tag, "NumberOfComponents", "1") != "1")
    throw InputError(file, fmt::format("DataArray '{}' has {} components; one scalar is needed",
                                       name, attrOr(tag, "NumberOfComponents", "")));
  const std::size_t n = v.size();
  v.values.resize(n);
  const std::string format = attrOr(tag, "format", "ascii");

  if (format == "ascii") {
    const auto numbers = parseNumbers<double>(content, file, "DataArray '" + name + "'");
    if (numbers.size() != n)
      throw InputError(file, fmt::format("DataArray '{}' holds {} values, the extent needs {}",
                                         name, numbers.size(), n));
    for (std::size_t i = 0; i < n; ++i) v.values[i] = float(numbers[i]);
  } else if (format == "binary" || format == "appended") {
    const std::string order = attrOr(*vtkFile, "byte_order", "LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian")
      throw InputError(file, fmt::format("unknown byte_order '{}'", order));
    const bool swap = (order == "BigEndian") == detail::hostIsLittleEndian();
    const std::string headerType = attrOr(*vtkFile, "header_type", "UInt32");
    if (headerType != "UInt32" && headerType != "UInt64")
      throw InputError(file, fmt::format("unsupported header_type '{}'", headerType));
    const std::string compressor = attrOr(*vtkFile, "compressor", "");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
      throw InputError(file, fmt::format("unsupported compressor '{}' (only vtkZLibDataCompressor)",
                                         compressor));

    std::vector<unsigned char> decoded;  // holds base64-decoded bytes when needed
    const unsigned char* raw = nullptr;
    std::size_t rawSize = 0;
    if (format == "binary") {
      decoded = decodeBase64(content, file);
      raw = decoded.data();
      rawSize = decoded.size();
    } else {
      if (appendedTag == std::string_view::npos)
        throw InputError(file, "DataArray format=\"appended\" but no <AppendedData>");
      const auto at = nextTag(all, appendedTag, file);
      const std::size_t underscore = all.find('_', at->end);
      if (underscore == std::string_view::npos) throw InputError(file, "AppendedData lacks its '_' marker");
      const std::size_t start = underscore + 1;
      const auto offsets = parseNumbers<unsigned long long>(attrOr(tag, "offset", "0"), file, "offset");
      if (offsets.size() != 1 || offsets[0] > all.size() - start)
        throw InputError(file, "DataArray offset lies beyond the appended data");
      const std::string encoding = attrOr(*at, "encoding", "raw");
      if (encoding == "raw") {
        raw = reinterpret_cast<const unsigned char*>(all.data()) + start + offsets[0];
        rawSize = all.size() - start - offsets[0];
      } else if (encoding == "base64") {
        std::string_view rest = all.substr(start + offsets[0]);
        rest = rest.substr(0, std::min(rest.find('<'), rest.size()));
        decoded = decodeBase64(rest, file);
        raw = decoded.data();
        rawSize = decoded.size();
      } else {
        throw InputError(file, fmt::format("unknown AppendedData encoding '{}'", encoding));
      }
    }
    BinaryBlock block(raw, rawSize, headerType == "UInt64" ? 8 : 4, swap, file);
    const std::uint64_t expected = std::uint64_t(n) * type->width;
    std::vector<unsigned char> data = compressor.empty() ? block.uncompressed(expected)
                                                         : block.zlib(expected);
    if (swap) detail::byteSwapInPlace(data.data(), n, type->width);
    for (std::size_t i = 0; i < n; ++i) v.values[i] = decodeSample(data.data() + i * type->width, *type);
  } else {
    throw InputError(file, fmt::format("DataArray '{}' has unknown format '{}'", name, format));
  }
  detail::handleNonFinite(file, v, opt);
  return v;
}

}  // namespace isocurate
