#pragma once
/// @file
/// What the fuzz targets share (test/fuzz/README.md): how a target fails, and a scratch copy of
/// config/ so that a fuzzed file's relative paths (`types: ../types/navigation.yaml`) resolve as
/// they do for the file it was seeded from.
///
/// A target fails by calling Fail(): it prints why and aborts, which libFuzzer reports as a crash
/// and keeps the input. An exception that escapes LLVMFuzzerTestOneInput aborts the same way
/// (std::terminate), and so does any sanitizer report.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace iq::fuzz {

[[noreturn]] inline void Fail(const std::string& why) {
  std::fprintf(stderr, "fuzz target failed: %s\n", why.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void Check(bool ok, const std::string& why) {
  if (!ok) Fail(why);
}

/// A private directory holding links to every entry of config/ except `subdir`, which is a real
/// directory of links to that subdirectory's files plus the fuzzed file itself. Made once per
/// process; removed at exit.
class ConfigScratch {
 public:
  ConfigScratch(const std::string& config_dir, const std::string& subdir, const std::string& file_name) {
    namespace fs = std::filesystem;
    char tmpl[] = "/tmp/iq_fuzz_XXXXXX";
    if (!mkdtemp(tmpl)) Fail("mkdtemp failed");
    root_ = tmpl;
    for (const auto& e : fs::directory_iterator(config_dir)) {
      if (e.path().filename() == subdir) continue;
      fs::create_directory_symlink(e.path(), root_ / e.path().filename());
    }
    const fs::path sub = root_ / subdir;
    fs::create_directory(sub);
    if (fs::is_directory(fs::path(config_dir) / subdir)) {
      for (const auto& e : fs::directory_iterator(fs::path(config_dir) / subdir)) {
        if (e.path().filename() == file_name) continue;
        fs::create_symlink(e.path(), sub / e.path().filename());
      }
    }
    file_ = (sub / file_name).string();
  }
  ~ConfigScratch() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  ConfigScratch(const ConfigScratch&) = delete;
  ConfigScratch& operator=(const ConfigScratch&) = delete;

  /// Writes `size` bytes to the fuzzed file and returns its path.
  const std::string& Write(const uint8_t* data, size_t size) const {
    std::ofstream out(file_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) Fail("cannot write " + file_);
    return file_;
  }
  std::string root() const { return root_.string(); }
  const std::string& file() const { return file_; }

 private:
  std::filesystem::path root_;
  std::string file_;
};

/// A clear error names the file it is about: the fuzzed file or one it refers to.
inline void CheckNamesAFile(const std::string& what, const ConfigScratch& scratch, const std::string& config_dir,
                            const std::string& kind) {
  if (what.empty()) Fail(kind + " with an empty message");
  // Usually a file under the scratch directory (or config/); a path the fuzzed file itself gives
  // (`types: /../x.yaml`) is named as given, so any path counts.
  if (what.find(scratch.root()) == std::string::npos && what.find(config_dir) == std::string::npos &&
      what.find('/') == std::string::npos)
    Fail(kind + " that names no file: " + what);
}

}  // namespace iq::fuzz
