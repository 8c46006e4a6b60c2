// Tests for core/text_file.cc.
#include "core/text_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace mend::core {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system's temporary one, removed at the end of the test.
class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mend_text_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string Error(const Parsed<std::string>& read) {
    EXPECT_FALSE(read.ok());
    return read.diagnostics.empty() ? "" : FormatDiagnostic(read.diagnostics.front());
  }

  fs::path dir_;
};

TEST_F(TextFileTest, ReadsARegularFileWhole) {
  const Parsed<std::string> read = ReadTextFile(Write("a.kb", "(A)\n(B)\n"), 100);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(*read.value, "(A)\n(B)\n");
  EXPECT_TRUE(read.diagnostics.empty());
}

TEST_F(TextFileTest, ByteOrderMarkAndCrAndCrlfLineEndsAreNormalised) {
  EXPECT_EQ(*ReadTextFile(Write("bom.kb", "\xef\xbb\xbf(A)\n"), 100).value, "(A)\n");
  EXPECT_EQ(*ReadTextFile(Write("cr.kb", "; c\r(A)\r(B)"), 100).value, "; c\n(A)\n(B)");
  EXPECT_EQ(*ReadTextFile(Write("crlf.kb", "(A)\r\n\r\n(B)\r\n"), 100).value, "(A)\n\n(B)\n");
  // a BOM only counts at the start; kBytes keeps everything
  EXPECT_EQ(*ReadTextFile(Write("mid.kb", "(A)\xef\xbb\xbf"), 100).value, "(A)\xef\xbb\xbf");
  EXPECT_EQ(*ReadTextFile(Write("raw.kb", "\xef\xbb\xbf(A)\r\n"), 100, TextMode::kBytes).value,
            "\xef\xbb\xbf(A)\r\n");
}

TEST_F(TextFileTest, DirectoryIsRefused) {
  EXPECT_EQ(Error(ReadTextFile(dir_.string(), 100)),
            dir_.string() + ": error: cannot read the file: it is a directory");
}

TEST_F(TextFileTest, FifoIsRefusedWithoutBlocking) {
  const std::string fifo = (dir_ / "pipe.kb").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // no writer ever opens it: a blocking open or read would hang this test
  EXPECT_EQ(Error(ReadTextFile(fifo, 100)),
            fifo + ": error: cannot read the file: it is a FIFO (named pipe), not a regular file");
}

TEST_F(TextFileTest, DeviceIsRefused) {
  EXPECT_EQ(Error(ReadTextFile("/dev/zero", 100)),
            "/dev/zero: error: cannot read the file: it is a device, not a regular file");
}

TEST_F(TextFileTest, MissingFileNamesTheReason) {
  EXPECT_EQ(
      Error(ReadTextFile((dir_ / "none.kb").string(), 100)),
      (dir_ / "none.kb").string() + ": error: cannot read the file: No such file or directory");
}

TEST_F(TextFileTest, FileAboveTheLimitIsRefused) {
  const std::string path = Write("big.kb", std::string(101, 'x'));
  EXPECT_EQ(Error(ReadTextFile(path, 100)),
            path + ": error: the file is larger than the limit of 100 bytes");
  EXPECT_TRUE(ReadTextFile(path, 101).ok());
  EXPECT_EQ(ByteCount(kMaxKnowledgeFileBytes), "4194304 bytes (4 MiB)");
}

TEST_F(TextFileTest, ReadTextFilesLeavesOutWhatCannotBeRead) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<SourceText> files =
      ReadTextFiles({Write("a.kb", "(A)"), dir_.string(), Write("b.plan", "P")}, 100, &diagnostics);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1].text, "P");
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].location.file, dir_.string());
}

TEST(NormaliseTextTest, PrepareTextCopiesOnlyWhenItMust) {
  std::string storage;
  const std::string_view normal = "(A)\n";
  EXPECT_EQ(PrepareText(normal, &storage).data(), normal.data());
  EXPECT_EQ(PrepareText("\r\r\n", &storage), "\n\n");
  EXPECT_EQ(NormaliseText("\xef\xbb\xbf"), "");
  EXPECT_EQ(NormaliseText("a\r"), "a\n");
}

}  // namespace
}  // namespace mend::core
