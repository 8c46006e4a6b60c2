// Tests for tools/campaign/io/json_lines.cc.
#include "tools/campaign/io/json_lines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;

// The UsageError message ParseJsonLines throws for `text`, or "" when it throws none.
std::string ErrorOf(const std::string& text, bool drop_torn = false) {
  try {
    ParseJsonLines(text, "r.jsonl", drop_torn);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonLinesTest, ReadsCompleteLinesAndDropsATornOne) {
  const std::vector<nlohmann::json> lines =
      ParseJsonLines("{\"trial\":0}\n{\"trial\":1}\n{\"tri", "r.jsonl", true);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1]["trial"], 1);
  EXPECT_EQ(ErrorOf("{\"trial\":0}\n{\"tri"), "r.jsonl:2: the last line is incomplete");
}

TEST(JsonLinesTest, CrlfAndAByteOrderMarkAreAccepted) {
  const std::vector<nlohmann::json> lines =
      ParseJsonLines("\xef\xbb\xbf{\"a\":1}\r\n{\"a\":2}\r\n", "r.jsonl", false);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["a"], 1);
}

TEST(JsonLinesTest, DeepNestingIsAnErrorNotAStackOverflow) {
  EXPECT_EQ(ErrorOf(std::string(100000, '[') + "\n"),
            "r.jsonl:1: not a JSON record (arrays and objects nest more than 128 deep)");
  // brackets inside strings do not count
  EXPECT_EQ(ErrorOf("{\"s\":\"" + std::string(1000, '[') + "\\\"\"}\n"), "");
  EXPECT_EQ(ErrorOf(std::string(128, '[') + std::string(128, ']') + "\n"), "");
}

TEST(JsonLinesTest, BadRecordsAreNamedByLineWithTheirBytesEscaped) {
  const std::string message =
      ErrorOf("{\"a\":1}\nnot \x1b[31mjson " + std::string(5000, 'x') + "\n");
  EXPECT_THAT(message, ::testing::StartsWith("r.jsonl:2: not a JSON record ("));
  EXPECT_EQ(message.find('\x1b'), std::string::npos);
  EXPECT_LT(message.size(), 1200u);
}

TEST(JsonLinesTest, ReadJsonLinesRefusesWhatIsNotARegularFile) {
  const std::string fifo = (std::filesystem::temp_directory_path() /
                            ("mend_json_lines_" + std::to_string(::getpid()) + ".jsonl"))
                               .string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    ReadJsonLines(fifo, false);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              fifo + ": cannot read the file: it is a FIFO (named pipe), not a regular file");
  }
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace mend::campaign
