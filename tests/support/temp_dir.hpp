#pragma once
/// \file temp_dir.hpp
/// Test-only: a temporary directory named after the test and the process (parallel test runs
/// do not collide), emptied when created and removed with its contents when it goes out of
/// scope, so that no test leaves files behind in the system's temporary directory.
#include <unistd.h>  // getpid

#include <filesystem>
#include <string>
#include <system_error>

namespace discern::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("discern_test_" + name + "_" + std::to_string(::getpid())))
                  .string()) {
    std::filesystem::remove_all(path_);
  }
  ~TempDir() {
    std::error_code ignored;  // a destructor must not throw
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  operator const std::string&() const { return path_; }

 private:
  std::string path_;
};

}  // namespace discern::test
