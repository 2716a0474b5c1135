#include "common/atomic_file.hpp"

#include <fstream>
#include <random>

#include "common/error.hpp"

namespace isocurate {
namespace {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  std::random_device rd;
  auto tmp = path;
  tmp += ".tmp." + std::to_string(rd() % 1000000);
  return tmp;
}

void commit(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path.string(), "cannot write output file (rename failed)");
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, bool binary) {
  const auto tmp = temporarySibling(path);
  try {
    {
      std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
      if (!out) throw InputError(path.string(), "cannot open output file for writing");
      write(out);
      out.flush();
      if (!out) throw InputError(path.string(), "write failed (disk full?)");
    }
    commit(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void writePathAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path&)>& write) {
  const auto tmp = temporarySibling(path);
  try {
    write(tmp);
    commit(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

}  // namespace isocurate
