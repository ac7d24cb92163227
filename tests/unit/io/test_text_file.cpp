#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "slamnav/common/Error.h"
#include "slamnav/io/TextFile.h"

using namespace slamnav;

namespace {
std::string tempFile(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}
}  // namespace

TEST(TextFile, ReadsPlainAndGzipIdentically) {
  const std::string text = "line one\r\nline two\nlast without newline";
  const std::string plain = tempFile("slamnav_io_text.txt", text);
  ASSERT_EQ(std::system(("gzip -c " + plain + " > " + plain + ".gz").c_str()), 0);
  EXPECT_EQ(io::readTextFile(plain), text);
  EXPECT_EQ(io::readTextFile(plain + ".gz"), text);
  EXPECT_TRUE(io::isGzipFile(plain + ".gz"));
  EXPECT_FALSE(io::isGzipFile(plain));
}

TEST(TextFile, LineReaderStripsLineEndsAndNoticesACutLastLine) {
  const std::string plain = tempFile("slamnav_io_lines.txt", "a\r\nbb\n\nccc");
  io::LineReader r(plain);
  EXPECT_EQ(*r.next(), "a");
  EXPECT_TRUE(r.lastLineTerminated());
  EXPECT_EQ(*r.next(), "bb");
  EXPECT_EQ(*r.next(), "");
  EXPECT_EQ(*r.next(), "ccc");
  EXPECT_EQ(r.lineNumber(), 4u);
  EXPECT_FALSE(r.lastLineTerminated());
  EXPECT_EQ(r.next(), nullptr);
  EXPECT_DOUBLE_EQ(r.fractionRead(), 1.0);
}

TEST(TextFile, LongLinesSurviveTheBuffer) {
  const std::string long_line(100000, 'x');
  io::LineReader r(tempFile("slamnav_io_long.txt", long_line + "\nend\n"));
  EXPECT_EQ(r.next()->size(), long_line.size());
  EXPECT_EQ(*r.next(), "end");
}

TEST(TextFile, MissingFileIsAnInputErrorNamingIt) {
  try {
    io::readTextFile("/nonexistent/file.txt");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.txt"), std::string::npos);
  }
  EXPECT_THROW(io::LineReader("/nonexistent/file.txt"), common::InputError);
}

TEST(TextFile, CorruptGzipIsATruncation) {
  const std::string plain = tempFile("slamnav_io_big.txt", std::string(200000, 'y') + "\n");
  ASSERT_EQ(std::system(("gzip -c " + plain + " > " + plain + ".gz").c_str()), 0);
  std::ifstream in(plain + ".gz", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = tempFile("slamnav_io_big_cut.txt.gz", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(io::readTextFile(cut), common::TruncatedInputError);
}
