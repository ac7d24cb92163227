#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace fs = std::filesystem;
using namespace slamnav::common;

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "slamnav_atomic_test";
  fs::remove_all(dir);
  ensureDirectory((dir / "a/b").string());
  const std::string p = (dir / "a/b/out.txt").string();
  writeFileAtomically(p, "hello\n");
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "hello");
  int n = 0;
  for (auto& e : fs::directory_iterator(dir / "a/b")) (void)e, ++n;
  EXPECT_EQ(n, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryIsATypedError) {
  EXPECT_THROW(writeFileAtomically("/proc/nonexistent/dir/x.txt", "x"), Error);
}

#include "slamnav/common/MarkedSection.h"

TEST(MarkedSection, ReplacesOnlyItsOwnSection) {
  const fs::path p = fs::temp_directory_path() / "slamnav_marked.md";
  writeFileAtomically(p.string(), "# Title\n");
  replaceMarkedSection(p.string(), "a", "table A1\n");
  replaceMarkedSection(p.string(), "b", "table B1\n");
  replaceMarkedSection(p.string(), "a", "table A2\n");
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  EXPECT_EQ(s.find("A1"), std::string::npos);
  EXPECT_NE(s.find("table A2"), std::string::npos);
  EXPECT_NE(s.find("table B1"), std::string::npos);
  EXPECT_LT(s.find("A2"), s.find("B1"));
  EXPECT_EQ(s.rfind("# Title", 0), 0u);
  fs::remove(p);
}
