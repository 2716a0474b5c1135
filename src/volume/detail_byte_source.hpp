#pragma once
// Internal to the volume readers: sequential bytes from a plain or gzip-compressed file, and the
// checks every reader shares (memory limit, byte order, non-finite samples). Not a public API.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <zlib.h>

#include "volume/volume.hpp"

namespace isocurate::detail {

/// Reads a file front to back. Compression is recognised by the gzip magic bytes, not by the
/// name, so a gzipped "map.mrc" and a plain "map.mrc.gz" both read correctly. Plain files are read
/// with stdio (large reads go straight into the caller's buffer), gzip streams with zlib.
class ByteSource {
 public:
  /// Throws InputError(file, "cannot open ...") when the file cannot be opened.
  explicit ByteSource(const std::filesystem::path& path);
  ~ByteSource();
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  const std::string& name() const { return name_; }
  bool compressed() const { return compressed_; }
  /// Size of the file on disk; for a plain file this is the number of bytes read() can give.
  std::uint64_t fileSize() const { return fileSize_; }
  /// Bytes delivered so far (after decompression).
  std::uint64_t position() const { return position_; }

  /// Reads up to n bytes into dst and returns how many were read; fewer than n only at the end of
  /// the data. Throws InputError on corrupt or truncated gzip data and on I/O errors.
  std::size_t read(void* dst, std::size_t n);
  /// Reads and discards up to n bytes; returns how many were skipped.
  std::uint64_t skip(std::uint64_t n);
  /// True when no byte is left.
  bool atEnd();
  /// Counts the bytes left (reads them); used to report by how much a file is too long.
  std::uint64_t countRemaining();

 private:
  std::string name_;
  gzFile gz_ = nullptr;
  std::FILE* plain_ = nullptr;
  bool compressed_ = false;
  std::uint64_t fileSize_ = 0;
  std::uint64_t position_ = 0;
};

/// Reads a whole file (decompressing gzip). Refuses files whose decompressed size exceeds
/// `limit` bytes before growing beyond it.
std::vector<char> readWholeFile(const std::filesystem::path& path, std::uint64_t limit);

/// Why a volume of these dimensions cannot be read: a non-positive dimension, or more memory as
/// float32 than opt.maxBytes (checked before anything is allocated). `what` names the source of
/// the dimensions, e.g. "header grid" or "WholeExtent". Empty when the size is acceptable.
std::optional<std::string> volumeSizeProblem(std::array<long long, 3> dims, const ReadOptions& opt,
                                             const std::string& what);
/// Throws InputError(file, volumeSizeProblem(...)) if there is a problem.
void checkVolumeSize(const std::string& file, std::array<long long, 3> dims,
                     const ReadOptions& opt, const std::string& what);

/// Applies ReadOptions::rejectNonFinite: throws InputError naming the count and the first bad
/// sample (x, y, z) or replaces every NaN/Inf by the finite minimum.
void handleNonFinite(const std::string& file, Volume& v, const ReadOptions& opt);

inline bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

inline void byteSwapInPlace(void* data, std::size_t count, std::size_t width) {
  auto* p = static_cast<unsigned char*>(data);
  for (std::size_t i = 0; i < count; ++i, p += width)
    for (std::size_t a = 0, b = width - 1; a < b; ++a, --b) std::swap(p[a], p[b]);
}

std::string humanBytes(double bytes);

}  // namespace isocurate::detail
