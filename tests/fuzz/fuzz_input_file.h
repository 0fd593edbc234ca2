// For fuzz targets whose reader takes a path (assimp and OCCT open files themselves): the input is
// written to one temporary file per process, named with the extension that selects the format.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace vcrf::fuzz {

class InputFile {
 public:
  /// `extension` with its dot: ".ply".
  explicit InputFile(const std::string& extension)
      : path_(std::filesystem::temp_directory_path() /
              ("vcrf-fuzz-" + padded(::getpid()) + extension)) {}
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }

  /// Replaces the file's contents with the input; returns its path.
  const std::filesystem::path& write(const uint8_t* data, size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::perror("vcrf fuzz: cannot write the input file");
      std::abort();
    }
    return path_;
  }

 private:
  /// The same length whatever the process: the path's length must not change what the fuzzer sees.
  static std::string padded(pid_t pid) {
    std::string digits = std::to_string(pid);
    return std::string(digits.size() < 10 ? 10 - digits.size() : 0, '0') + digits;
  }

  std::filesystem::path path_;
};

}  // namespace vcrf::fuzz
