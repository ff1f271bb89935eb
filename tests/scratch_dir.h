#pragma once
// Where a test writes its files: a fresh empty directory under the system's temporary
// directory, removed with the object, so a test run leaves nothing behind, also when an
// assertion ends the test early. ctest runs tests as separate processes, possibly at once,
// so the name carries the process id, and a counter for several in one test.
#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

namespace evo::test {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("evq_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;  // a test that failed half-way must not throw from here
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // How many files and directories it holds at the top level.
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace evo::test
