// Sequential plain/gzip reading and the checks shared by every volume reader.
#include <algorithm>
#include <bit>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "volume/detail_byte_source.hpp"

namespace isocurate::detail {

ByteSource::ByteSource(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(name_, "is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name_, "cannot open file (" + ec.message() + ")");
  fileSize_ = size;
  errno = 0;
  plain_ = std::fopen(name_.c_str(), "rb");
  if (!plain_)
    throw InputError(name_, std::string("cannot open file (") + std::strerror(errno) + ")");
  unsigned char magic[2] = {0, 0};
  const std::size_t got = std::fread(magic, 1, 2, plain_);
  compressed_ = got == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  if (!compressed_) {
    std::rewind(plain_);
    return;
  }
  std::fclose(plain_);
  plain_ = nullptr;
  gz_ = gzopen(name_.c_str(), "rb");
  if (!gz_)
    throw InputError(name_, std::string("cannot open file (") +
                                (errno ? std::strerror(errno) : "out of memory") + ")");
  gzbuffer(gz_, 256 * 1024);
}

ByteSource::~ByteSource() {
  if (gz_) gzclose_r(gz_);
  if (plain_) std::fclose(plain_);
}

std::size_t ByteSource::read(void* dst, std::size_t n) {
  auto* out = static_cast<char*>(dst);
  if (plain_) {
    const std::size_t got = std::fread(out, 1, n, plain_);
    if (got < n && std::ferror(plain_))
      throw InputError(name_, std::string("read error (") + std::strerror(errno) + ")");
    position_ += got;
    return got;
  }
  std::size_t done = 0;
  while (done < n) {
    // gzread takes an unsigned count; read in chunks well below its limit.
    const unsigned chunk = unsigned(std::min<std::size_t>(n - done, std::size_t(1) << 30));
    const int got = gzread(gz_, out + done, chunk);
    if (got < 0) {
      int err = 0;
      const char* msg = gzerror(gz_, &err);
      if (err == Z_ERRNO) throw InputError(name_, std::string("read error (") + std::strerror(errno) + ")");
      throw InputError(name_, std::string("corrupt gzip data (") + msg + ")");
    }
    done += std::size_t(got);
    position_ += std::uint64_t(got);
    if (unsigned(got) < chunk) {
      int err = 0;
      const char* msg = gzerror(gz_, &err);
      // zlib reports a gzip stream cut short as Z_BUF_ERROR once the input runs out.
      if (err == Z_BUF_ERROR)
        throw InputError(name_, "truncated gzip stream (the compressed file ends early)");
      if (err != Z_OK) throw InputError(name_, std::string("corrupt gzip data (") + msg + ")");
      break;
    }
  }
  return done;
}

std::uint64_t ByteSource::skip(std::uint64_t n) {
  std::vector<char> buf(std::size_t(std::min<std::uint64_t>(n, 1 << 20)));
  std::uint64_t done = 0;
  while (done < n) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(n - done, buf.size()));
    const std::size_t got = read(buf.data(), want);
    done += got;
    if (got < want) break;
  }
  return done;
}

bool ByteSource::atEnd() {
  char c;
  if (read(&c, 1) == 0) return true;
  if (plain_) std::ungetc(static_cast<unsigned char>(c), plain_);
  else gzungetc(static_cast<unsigned char>(c), gz_);
  --position_;
  return false;
}

std::uint64_t ByteSource::countRemaining() {
  std::vector<char> buf(1 << 20);
  std::uint64_t total = 0;
  for (;;) {
    const std::size_t got = read(buf.data(), buf.size());
    total += got;
    if (got < buf.size()) return total;
  }
}

std::vector<char> readWholeFile(const std::filesystem::path& path, std::uint64_t limit) {
  ByteSource src(path);
  std::vector<char> data;
  if (!src.compressed()) {
    if (src.fileSize() > limit)
      throw InputError(src.name(), fmt::format("file of {} is larger than the memory limit of {}",
                                               humanBytes(double(src.fileSize())),
                                               humanBytes(double(limit))));
    data.resize(std::size_t(src.fileSize()));
    const std::size_t got = src.read(data.data(), data.size());
    data.resize(got);
    return data;
  }
  std::size_t used = 0;
  data.resize(std::max<std::size_t>(std::size_t(src.fileSize()) * 4, 1 << 16));
  for (;;) {
    if (used == data.size()) {
      if (data.size() >= limit)
        throw InputError(src.name(), fmt::format("decompressed data exceeds the memory limit of {}",
                                                 humanBytes(double(limit))));
      data.resize(std::size_t(std::min<std::uint64_t>(limit, 2 * std::uint64_t(data.size()))));
    }
    const std::size_t want = data.size() - used;
    const std::size_t got = src.read(data.data() + used, want);
    used += got;
    if (got < want) break;
  }
  data.resize(used);
  return data;
}

std::string humanBytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  if (u == 0) return fmt::format("{:.0f} bytes", bytes);
  if (bytes >= 1e6) return fmt::format("{:.3g} {}", bytes, units[u]);
  return fmt::format("{:.4g} {}", bytes, units[u]);
}

std::optional<std::string> volumeSizeProblem(std::array<long long, 3> dims, const ReadOptions& opt,
                                             const std::string& what) {
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
    return fmt::format("invalid {} {} x {} x {}: every dimension must be positive", what, dims[0],
                       dims[1], dims[2]);
  if (dims[0] > INT_MAX || dims[1] > INT_MAX || dims[2] > INT_MAX)
    return fmt::format("{} {} x {} x {} has a dimension above {}", what, dims[0], dims[1],
                       dims[2], INT_MAX);
  // In floating point: the product of three 31-bit numbers overflows 64 bits.
  const double bytes = double(dims[0]) * double(dims[1]) * double(dims[2]) * sizeof(float);
  if (bytes > double(opt.maxBytes) || bytes > double(std::numeric_limits<std::ptrdiff_t>::max()))
    return fmt::format("{} {} x {} x {} would need {} as float32, more than the memory limit of "
                       "{} (absurd dimensions?)",
                       what, dims[0], dims[1], dims[2], humanBytes(bytes),
                       humanBytes(double(opt.maxBytes)));
  return std::nullopt;
}

void checkVolumeSize(const std::string& file, std::array<long long, 3> dims,
                     const ReadOptions& opt, const std::string& what) {
  if (auto problem = volumeSizeProblem(dims, opt, what)) throw InputError(file, *problem);
}

void handleNonFinite(const std::string& file, Volume& v, const ReadOptions& opt) {
  // Fast pass: NaN and Inf are the floats whose exponent bits are all set. Counting them on the
  // bits vectorises; std::isfinite in a branchy loop made this scan cost more than the read.
  std::size_t count = 0;
  for (float f : v.values) count += (std::bit_cast<std::uint32_t>(f) & 0x7f800000u) == 0x7f800000u;
  if (count == 0) return;
  std::size_t first = v.values.size();
  float finiteMin = INFINITY;
  for (std::size_t i = 0; i < v.values.size(); ++i) {
    const float f = v.values[i];
    if (std::isfinite(f)) finiteMin = std::min(finiteMin, f);
    else if (first == v.values.size()) first = i;
  }
  if (count == 0) return;
  const std::size_t nx = std::size_t(v.dims[0]), nxy = nx * std::size_t(v.dims[1]);
  const auto at = fmt::format("({}, {}, {})", first % nx, (first % nxy) / nx, first / nxy);
  if (opt.rejectNonFinite)
    throw InputError(file, fmt::format("{} of {} samples are NaN or infinite, the first at grid "
                                       "index {} (x, y, z)",
                                       count, v.values.size(), at));
  if (!std::isfinite(finiteMin))
    throw InputError(file, "every sample is NaN or infinite");
  for (float& f : v.values)
    if (!std::isfinite(f)) f = finiteMin;
}

}  // namespace isocurate::detail
