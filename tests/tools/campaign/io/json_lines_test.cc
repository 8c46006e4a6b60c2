// Tests for tools/campaign/io/json_lines.cc.
#include "tools/campaign/io/json_lines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

TEST(JsonLinesTest, BothReadersRefuseWhatIsNotARegularFileWithoutBlocking) {
  const std::string fifo = (std::filesystem::temp_directory_path() /
                            ("mend_json_lines_" + std::to_string(::getpid()) + ".jsonl"))
                               .string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string refused =
      fifo + ": cannot read the file: it is a FIFO (named pipe), not a regular file";
  try {
    ReadJsonLines(fifo, false);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), refused);
  }
  try {
    JsonLineReader reader(fifo, false);  // no writer: an open without O_NONBLOCK would hang
    ADD_FAILURE() << "no error";
  } catch (const JsonLineError& e) {
    EXPECT_EQ(std::string(e.what()), refused);  // said as ReadJsonLines says it
    EXPECT_EQ(e.line(), 0);
  }
  std::filesystem::remove(fifo);
}

//---------------------------------------------------------------------------------------------
// JsonLineReader

// A file of `text` in the temporary directory, removed when the test ends.
class TextFile {
 public:
  explicit TextFile(const std::string& text)
      : path_((std::filesystem::temp_directory_path() /
               ("mend_json_lines_" + std::to_string(::getpid()) + "_" + std::to_string(next_++) +
                ".jsonl"))
                  .string()) {
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TextFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  static inline int next_ = 0;
  std::string path_;
};

// Every record JsonLineReader reads from a file of `text`.
std::vector<nlohmann::json> ReadAll(const std::string& text, bool drop_torn,
                                    std::size_t max_line_bytes = kMaxJsonLineBytes) {
  const TextFile file(text);
  JsonLineReader reader(file.path(), drop_torn, max_line_bytes);
  std::vector<nlohmann::json> records;
  for (nlohmann::json record; reader.Next(&record);) records.push_back(record);
  return records;
}

// The message JsonLineReader throws on a file of `text` (its path written as "PATH"), or "".
std::string ReaderErrorOf(const std::string& text, bool drop_torn = false,
                          std::size_t max_line_bytes = kMaxJsonLineBytes) {
  const TextFile file(text);
  try {
    JsonLineReader reader(file.path(), drop_torn, max_line_bytes);
    for (nlohmann::json record; reader.Next(&record);) {
    }
  } catch (const JsonLineError& e) {
    std::string message = e.what();
    return message.rfind(file.path(), 0) == 0 ? "PATH" + message.substr(file.path().size())
                                              : message;
  }
  return "";
}

TEST(JsonLineReaderTest, ReadsWhatParseJsonLinesReads) {
  for (const std::string text :
       {"", "{\"a\":1}\n", "{\"a\":1}\n{\"a\":2}\n{\"a\"", "\xef\xbb\xbf{\"a\":1}\r\n[2]\r\n",
        "\xef\xbb\xbf", "{\"a\":\"\\r\"}\r\n3\n"}) {
    for (const bool drop_torn : {true, false}) {
      SCOPED_TRACE(::testing::PrintToString(text) + (drop_torn ? " drop" : " keep"));
      if (!drop_torn && !ErrorOf(text).empty()) continue;
      EXPECT_EQ(ReadAll(text, drop_torn), ParseJsonLines(text, "r.jsonl", drop_torn));
    }
  }
}

TEST(JsonLineReaderTest, DropsOrRefusesATornLastLineAndCountsTheCompleteBytes) {
  const std::string text = "{\"trial\":0}\r\n{\"trial\":1}\n{\"tri";
  const TextFile file(text);
  JsonLineReader reader(file.path(), true);
  nlohmann::json record;
  ASSERT_TRUE(reader.Next(&record));
  EXPECT_EQ(record["trial"], 0);
  ASSERT_TRUE(reader.Next(&record));
  EXPECT_EQ(record["trial"], 1);
  EXPECT_EQ(reader.line(), 2);
  EXPECT_FALSE(reader.Next(&record));
  EXPECT_EQ(reader.complete_bytes(), text.size() - 5);  // where the torn line starts
  EXPECT_FALSE(reader.Next(&record));
  EXPECT_EQ(ReaderErrorOf(text), "PATH:3: the last line is incomplete");
}

TEST(JsonLineReaderTest, NextLineGivesTheTextAndATornLastLineToo) {
  const TextFile file("\xef\xbb\xbf  \r\n\nlast");
  JsonLineReader reader(file.path(), false);
  std::string_view line;
  bool complete = false;
  ASSERT_TRUE(reader.NextLine(&line, &complete));
  EXPECT_EQ(line, "  ");  // without the byte-order mark and the CR
  EXPECT_TRUE(complete);
  ASSERT_TRUE(reader.NextLine(&line, &complete));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(reader.NextLine(&line, &complete));
  EXPECT_EQ(line, "last");
  EXPECT_FALSE(complete);
  EXPECT_EQ(reader.line(), 3);
  EXPECT_FALSE(reader.NextLine(&line, &complete));
}

TEST(JsonLineReaderTest, BadRecordsAreNamedByLine) {
  EXPECT_THAT(ReaderErrorOf("{\"a\":1}\n\n"), ::testing::StartsWith("PATH:2: not a JSON record ("));
  EXPECT_THAT(ReaderErrorOf("{\"a\":1}\n[1,\n"),
              ::testing::StartsWith("PATH:2: not a JSON record ("));
  EXPECT_EQ(ReaderErrorOf("1\n2\n" + std::string(200, '[') + "\n"),
            "PATH:3: not a JSON record (arrays and objects nest more than 128 deep)");
  try {
    const TextFile file("{}\nnope\n");
    JsonLineReader reader(file.path(), false);
    for (nlohmann::json record; reader.Next(&record);) {
    }
    ADD_FAILURE() << "no error";
  } catch (const JsonLineError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.reason(), ::testing::StartsWith("not a JSON record (")) << e.reason();
  }
}

TEST(JsonLineReaderTest, LinesLongerThanABlockAreWhole) {
  const std::string long_text(300000, 'x');  // several of the reader's 64 KiB blocks
  const std::vector<nlohmann::json> records =
      ReadAll("{\"s\":\"" + long_text + "\"}\n{\"s\":\"y\"}\n", false);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["s"], long_text);
  EXPECT_EQ(records[1]["s"], "y");
}

TEST(JsonLineReaderTest, ALineOverTheLimitIsRefusedWithItsNumber) {
  // the limit counts the newline: 10 bytes hold "[1,2,3,4]\n" and not one byte more
  EXPECT_EQ(ReadAll("[1,2,3,4]\n", false, 10).size(), 1u);
  EXPECT_EQ(ReaderErrorOf("[1]\n[1,2,3,45]\n", false, 10),
            "PATH:2: the line is longer than 10 bytes");
  // a torn last line over the limit too: it is refused before its end is read
  EXPECT_EQ(ReaderErrorOf("[1]\n" + std::string(100000, '7'), true, 1000),
            "PATH:2: the line is longer than 1000 bytes");
}

TEST(JsonLineReaderTest, AMissingFileIsNamed) {
  try {
    JsonLineReader reader("/nonexistent/r.jsonl", false);
    ADD_FAILURE() << "no error";
  } catch (const JsonLineError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/r.jsonl: cannot read the file: No such file or directory");
  }
}

}  // namespace
}  // namespace mend::campaign
