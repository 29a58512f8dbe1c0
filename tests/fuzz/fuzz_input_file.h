// The readers under fuzzing take a path, so each input is written to a file first (in /dev/shm, memory-backed:
// a disk write per execution would dominate the run). One file per harness process, removed at exit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace edrive::fuzz {

class InputFile {
 public:
  // `name` ends the file name, e.g. "gearbox.json" (the readers' messages show it).
  explicit InputFile(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    path_ = (dir / ("edrive_fuzz_" + std::to_string(getpid()) + "_" + name)).string();
  }
  ~InputFile() { std::remove(path_.c_str()); }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }
  // Replaces the file's content with the input; a failed write aborts (a broken harness, not a finding).
  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) std::abort();
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace edrive::fuzz
