#include "metrics/text_lines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

template <class Lines>
std::vector<std::string> All(Lines& lines) {
  std::vector<std::string> out;
  std::string_view line;
  while (lines.Next(&line)) {
    out.emplace_back(line);
    EXPECT_EQ(lines.number(), static_cast<int>(out.size()));
  }
  return out;
}

TEST(TextLinesTest, SplitsAtNewlinesAndDropsCarriageReturns) {
  TextLines lines("a\r\n\nb c\nlast");
  EXPECT_EQ(All(lines), (std::vector<std::string>{"a", "", "b c", "last"}));
  TextLines ending("a\nb\n");
  EXPECT_EQ(All(ending), (std::vector<std::string>{"a", "b"}));
  TextLines empty("");
  EXPECT_TRUE(All(empty).empty());
}

TEST(TextLinesTest, RewindStartsAgain) {
  TextLines lines("x\ny\n");
  All(lines);
  lines.Rewind();
  EXPECT_EQ(lines.number(), 0);
  EXPECT_EQ(All(lines), (std::vector<std::string>{"x", "y"}));
}

class FileLinesTest : public TempDirTest {
 protected:
  std::filesystem::path Write(const std::string& text) {
    const std::filesystem::path path = root_ / "lines.txt";
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
};

TEST_F(FileLinesTest, SameLinesAsTheTextAcrossBlocks) {
  // Lines of growing length, up to nearly two blocks: lines cross block
  // boundaries, one is longer than the buffer, some end in "\r\n", and the
  // last has no newline.
  std::string text;
  for (std::size_t length = 0; length < 3 * FileLines::kBlockBytes; length = 2 * length + 7) {
    text += std::string(length, 'x') + (length % 2 ? "\r\n" : "\n");
    text += std::to_string(length) + "\n";
  }
  text += "no newline at the end";
  FileLines file(Write(text));
  TextLines memory(text);
  EXPECT_EQ(All(file), All(memory));
}

TEST_F(FileLinesTest, RewindReadsTheFileAgain) {
  std::string text;
  for (int k = 0; k < 40000; ++k) text += std::to_string(k) + ",a,b\n";  // several blocks
  FileLines lines(Write(text));
  const std::vector<std::string> first = All(lines);
  ASSERT_EQ(first.size(), 40000u);
  lines.Rewind();
  EXPECT_EQ(All(lines), first);
}

TEST_F(FileLinesTest, EstimatesTheLineCount) {
  // One block: exact (one more than the newlines, for a last line without one).
  FileLines small(Write("a\nb\nc\n"));
  EXPECT_EQ(small.EstimateLines(), 4u);
  // Many blocks of equal lines: the first block's rate, one eighth more.
  std::string text;
  for (int k = 0; k < 100000; ++k) text += "0123456789\n";
  FileLines large(Write(text));
  EXPECT_GE(large.EstimateLines(), 100000u);
  EXPECT_LE(large.EstimateLines(), 115000u);
}

TEST_F(FileLinesTest, RejectsMissingFilesAndFolders) {
  EXPECT_THAT([&] { FileLines lines(root_ / "missing.csv"); },
              ThrowsMessage<InputError>(HasSubstr("missing.csv: cannot open for reading")));
  EXPECT_THAT([&] { FileLines lines(root_); },
              ThrowsMessage<InputError>(HasSubstr("not a regular file")));
}

}  // namespace
}  // namespace footfall
