// Format dispatch (readVolume, isVolumeFile) and headerless raw samples (readRaw).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "common/error.hpp"
#include "volume/detail_byte_source.hpp"
#include "volume/volume.hpp"

namespace isocurate {
namespace {

enum class VolumeFormat { Unknown, Map, Vti };

/// The format named by the extension, looking through a trailing ".gz".
VolumeFormat formatOf(const std::filesystem::path& path) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  std::filesystem::path p = path;
  if (lower(p.extension().string()) == ".gz") p = p.stem();
  const std::string ext = lower(p.extension().string());
  if (ext == ".mrc" || ext == ".map" || ext == ".ccp4") return VolumeFormat::Map;
  if (ext == ".vti") return VolumeFormat::Vti;
  return VolumeFormat::Unknown;
}

std::size_t rawWidth(RawType t) {
  switch (t) {
    case RawType::Float32: return 4;
    case RawType::UInt8: return 1;
    case RawType::UInt16: return 2;
    case RawType::Int16: return 2;
  }
  return 0;
}

const char* rawName(RawType t) {
  switch (t) {
    case RawType::Float32: return "float32";
    case RawType::UInt8: return "uint8";
    case RawType::UInt16: return "uint16";
    case RawType::Int16: return "int16";
  }
  return "?";
}

template <typename T>
void convertRun(const char* src, std::size_t n, float* out) {
  for (std::size_t i = 0; i < n; ++i) {
    T t;
    std::memcpy(&t, src + i * sizeof(T), sizeof(T));
    out[i] = float(t);
  }
}

}  // namespace

bool isVolumeFile(const std::filesystem::path& path) {
  return formatOf(path) != VolumeFormat::Unknown;
}

Volume readVolume(const std::filesystem::path& path, const ReadOptions& opt) {
  switch (formatOf(path)) {
    case VolumeFormat::Map: return readMap(path, opt);
    case VolumeFormat::Vti: return readVti(path, opt);
    case VolumeFormat::Unknown: break;
  }
  throw InputError(path.string(), "unknown volume format (expected .mrc, .map or .ccp4, "
                                  "optionally .gz, or .vti; raw samples need explicit dimensions)");
}

Volume readRaw(const std::filesystem::path& path, const RawLayout& layout, const ReadOptions& opt) {
  detail::ByteSource src(path);
  const std::string& file = src.name();
  const auto& d = layout.dims;
  detail::checkVolumeSize(file, {d[0], d[1], d[2]}, opt, "raw grid");
  for (int a = 0; a < 3; ++a)
    if (!(layout.spacing[a] > 0) || !std::isfinite(layout.spacing[a]) ||
        !std::isfinite(layout.origin[a]))
      throw InputError(file, "raw layout needs positive finite spacing and a finite origin");
  const std::size_t width = rawWidth(layout.type);
  const std::uint64_t samples = std::uint64_t(d[0]) * std::uint64_t(d[1]) * std::uint64_t(d[2]);
  const std::uint64_t need = layout.headerBytes + samples * width;
  const auto describe = [&] {
    return fmt::format("{} x {} x {} {} samples after {} header bytes need {} bytes", d[0], d[1],
                       d[2], rawName(layout.type), layout.headerBytes, need);
  };
  if (!src.compressed() && src.fileSize() != need)
    throw InputError(file, fmt::format("file size {} does not match the raw layout: {}",
                                       src.fileSize(), describe()));
  if (src.skip(layout.headerBytes) < layout.headerBytes)
    throw InputError(file, fmt::format("truncated: {}", describe()));

  Volume v;
  v.dims = d;
  v.origin = layout.origin;
  v.axes = Mat3::diagonal(layout.spacing);
  v.values.resize(std::size_t(samples));
  const bool swap = width > 1 && layout.bigEndian == detail::hostIsLittleEndian();
  // One x-row at a time keeps the staging buffer small for any size.
  const std::size_t rowSamples = std::size_t(d[0]) * std::size_t(d[1]);
  std::vector<char> buf(rowSamples * width);
  for (std::size_t k = 0; k < std::size_t(d[2]); ++k) {
    const std::size_t got = src.read(buf.data(), buf.size());
    if (got < buf.size())
      throw InputError(file, fmt::format("truncated: {}, the data ends after {}", describe(),
                                         layout.headerBytes + k * buf.size() + got));
    if (swap) detail::byteSwapInPlace(buf.data(), rowSamples, width);
    float* out = v.values.data() + k * rowSamples;
    switch (layout.type) {
      case RawType::Float32: convertRun<float>(buf.data(), rowSamples, out); break;
      case RawType::UInt8: convertRun<std::uint8_t>(buf.data(), rowSamples, out); break;
      case RawType::UInt16: convertRun<std::uint16_t>(buf.data(), rowSamples, out); break;
      case RawType::Int16: convertRun<std::int16_t>(buf.data(), rowSamples, out); break;
    }
  }
  if (src.compressed() && !src.atEnd())
    throw InputError(file, fmt::format("file size does not match the raw layout: {}, the "
                                       "decompressed data has {} more",
                                       describe(), src.countRemaining()));
  detail::handleNonFinite(file, v, opt);
  return v;
}

}  // namespace isocurate
