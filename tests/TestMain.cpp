// main() of every test binary: ctest runs each test case as its own process,
// two at a time, and many tests write scratch files under temp_directory_path().
// Giving each process its own TMPDIR keeps parallel cases from sharing files.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  std::string base = (std::filesystem::temp_directory_path() / "slamnav-test-XXXXXX").string();
  const char* dir = mkdtemp(base.data());
  if (dir) setenv("TMPDIR", dir, 1);
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  if (dir) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return rc;
}
