#pragma once
// Errors that reach the user. An InputError names the file and the problem in one line; the CLI
// prints it and exits non-zero. Algorithms throw std::invalid_argument / std::runtime_error for
// programming or parameter errors.
#include <stdexcept>
#include <string>

namespace isocurate {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : std::runtime_error(file.empty() ? problem : file + ": " + problem), file_(file) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace isocurate
