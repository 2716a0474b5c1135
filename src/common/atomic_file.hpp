#pragma once
// Output files are written to a temporary sibling and renamed into place only when complete,
// so a failure never leaves a half-written file behind.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace isocurate {

/// Calls write(stream) on a temporary file next to `path`, then renames it to `path`.
/// On any exception the temporary is removed and the exception propagates.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, bool binary = true);

/// For writers that insist on a file name (gemmi, libpng): call write(tempPath) and commit.
void writePathAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path&)>& write);

}  // namespace isocurate
