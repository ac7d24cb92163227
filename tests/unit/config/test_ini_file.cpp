#include <gtest/gtest.h>

#include "slamnav/common/Error.h"
#include "slamnav/config/IniFile.h"

using namespace slamnav;

TEST(IniFile, RemembersLinesAndOrder) {
  const auto f = config::IniFile::fromString("; comment\n[a]\nx = 1\n\n[b]\ny = two words\n", "f.ini");
  EXPECT_EQ(f.sections(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(f.line("a", "x"), 3);
  EXPECT_EQ(f.line("b"), 5);
  EXPECT_EQ(f.value("b", "y").value_or(""), "two words");
  EXPECT_FALSE(f.value("a", "y"));
}

TEST(IniFile, RepeatedKeyIsAnError) {
  try {
    config::IniFile::fromString("[a]\nx = 1\nx = 2\n", "f.ini");
    FAIL() << "no error";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("f.ini:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("repeated"), std::string::npos) << e.what();
  }
}

TEST(IniFile, MissingFileIsATypedError) {
  EXPECT_THROW(config::IniFile::load("/nonexistent/x.ini"), common::ConfigError);
}

TEST(IniFile, KeyOutsideSectionIsAnError) {
  EXPECT_THROW(config::IniFile::fromString("x = 1\n", "f.ini"), common::ConfigError);
}
