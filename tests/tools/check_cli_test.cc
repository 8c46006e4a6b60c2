// Tests for tools/cli/cmd_check.cc, through the binary: bad knowledge, plan and
// outcome-model files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunMend;

const std::string kRoot = MEND_TEST_DATA_DIR;

// A fresh directory for one test, removed at its end.
class CheckCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            ("mend_check_cli_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::string dir_;
};

TEST_F(CheckCliTest, ADirectoryIsAnErrorNotOneValidFile) {
  const std::string dir = dir_ + "/d.kb";  // was read as an empty file: "1 file valid"
  fs::create_directories(dir);
  auto result = RunMend("check '" + dir + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, dir +
                               ": error: cannot read the file: it is a directory\n"
                               "mend check: 1 error in 1 file\n");
}

TEST_F(CheckCliTest, AFifoIsRefusedAtOnce) {
  const std::string fifo = dir_ + "/pipe.kb";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // no writer: blocking on it would hang until CTest's timeout
  auto result = RunMend("check '" + fifo + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output,
              HasSubstr(fifo + ": error: cannot read the file: it is a FIFO (named pipe), not a "
                               "regular file\n"));
}

TEST_F(CheckCliTest, APlanAloneIsCheckedAgainstTheShippedActions) {
  const std::string plan =
      Write("p.plan", "FETCH = (rock) BEGIN\n  GRASP(rock, rock);\n  FLY(rock)\nEND\n");
  auto result = RunMend("check '" + plan + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(plan + ":2:3: error: action GRASP takes 1 argument "
                                              "(rock), got 2\n"));
  EXPECT_THAT(result.output,
              HasSubstr(plan + ":3:3: error: 'FLY' is neither an action nor a plan"));
  EXPECT_THAT(result.output, HasSubstr("mend check: 2 errors in 1 file\n"));
  // and the shipped plans are valid against it
  auto shipped = RunMend("check " + kRoot + "/core/knowledge/plans/pickup.plan");
  EXPECT_EQ(shipped.exit_code, 0) << shipped.output;
  EXPECT_EQ(shipped.output, "mend check: 1 file valid\n");
}

TEST_F(CheckCliTest, KbFlagNamesTheKnowledgePlansAreCheckedAgainst) {
  const std::string kb = Write("k.kb", "(ACTION-TYPE FLY (rock) EFFECTOR)\n");
  const std::string plan = Write("p.plan", "FETCH = (rock) BEGIN FLY(rock) END\n");
  auto result = RunMend("check --kb '" + kb + "' '" + plan + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  auto shipped = RunMend("check '" + plan + "'");
  EXPECT_EQ(shipped.exit_code, 2);
}

TEST_F(CheckCliTest, SeverityBeyondIntIsBadInputNotAnInternalError) {
  const std::string kb = Write("s.kb",
                               "(ACTION-TYPE LOCATE (rock) SENSOR)\n"
                               "(OPERATIONAL-ERROR LOCATE (rock) INACCURACY)\n"
                               "(SEVERITY (OPERATIONAL-ERROR LOCATE (rock) INACCURACY) "
                               "99999999999)\n");
  auto result = RunMend("check '" + kb + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(kb + ":3:56: error: SEVERITY '99999999999' is out of "
                                            "range -1000000..1000000\n"));
  EXPECT_THAT(result.output, Not(HasSubstr("internal error")));
}

TEST_F(CheckCliTest, DeeplyNestedKnowledgeAndOutcomeFilesAreBadInputNotACrash) {
  const std::string kb = Write("deep.kb", "(ACTION-TYPE X " + std::string(50000, '(') + "\n");
  auto result = RunMend("check '" + kb + "'");
  EXPECT_EQ(result.exit_code, 2) << result.output;  // was SIGSEGV
  EXPECT_THAT(result.output,
              HasSubstr(kb + ":1:79: error: lists nest more than 64 deep here; the form is left "
                             "out\n"));
  const std::string model =
      Write("deep_model.kb", "(OUTCOME-MODEL M (ACTION A ()) " + std::string(50000, '(') + "\n");
  auto check = RunMend("check '" + model + "'");
  EXPECT_EQ(check.exit_code, 2) << check.output;
  EXPECT_THAT(check.output, HasSubstr(model + ":1:95: error: lists nest more than 64 deep"));
  auto tests_min = RunMend("tests-min '" + model + "'");
  EXPECT_EQ(tests_min.exit_code, 2) << tests_min.output;
  EXPECT_THAT(tests_min.output, HasSubstr(model + ":1:95: error: lists nest more than 64 deep"));
}

TEST_F(CheckCliTest, CrOnlyAndByteOrderMarkFilesAreReadAsTheyAre) {
  std::string cr = "; comment\n(ACTION-TYPE OPEN () EFFECTOR)\n(RESULT OPEN () (OPEN-HAND))\n";
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  const std::string bad_cr = Write("cr.kb", cr + "(RESULT OPEN () )\r");
  auto result = RunMend("check '" + bad_cr + "'");  // was: valid, zero forms
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(bad_cr + ":4:2: error: wrong number of arguments"));
  const std::string bom =
      Write("bom.kb", "\xef\xbb\xbf(ACTION-TYPE OPEN () EFFECTOR)\n(RESULT OPEN () (OPEN-HAND))\n");
  auto bom_result = RunMend("check '" + bom + "'");
  EXPECT_EQ(bom_result.exit_code, 0) << bom_result.output;  // was an opaque error
}

TEST_F(CheckCliTest, ManyErrorsArePrintedCappedAndHugeFilesRefused) {
  std::string duplicates;
  for (int i = 0; i < 100000; ++i) duplicates += "(ACTION-TYPE A () EFFECTOR)\n";
  const std::string kb = Write("dup.kb", duplicates);
  auto result = RunMend("check '" + kb + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, EndsWith("80 more errors and 1 note not shown\n"
                                      "mend check: 100 errors in 1 file\n"));
  EXPECT_LT(result.output.size(), 4000u);  // was 137 MB for 50 MB
  const std::string big = Write("big.kb", std::string((4 << 20) + 1, ' '));
  auto refused = RunMend("check '" + big + "'");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output,
              HasSubstr(big + ": error: the file is larger than the limit of 4194304 bytes "
                              "(4 MiB)\n"));
}

TEST_F(CheckCliTest, HugeSymbolsAndControlBytesAreNotEchoed) {
  const std::string kb = Write(
      "sym.kb", "(ACTION-TYPE " + std::string(1 << 20, 'a') + " () EFFECTOR)\n(\x1b[2J\x07 X)\n");
  auto result = RunMend("check '" + kb + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_LT(result.output.size(), 1000u);
  EXPECT_THAT(result.output, HasSubstr("found '" + std::string(64, 'a') + "...'"));
  EXPECT_THAT(result.output, HasSubstr(R"(error: unknown relation '\x1b[2J\x07')"));
  EXPECT_EQ(result.output.find('\x1b'), std::string::npos);
}

TEST_F(CheckCliTest, TestsMinErrorsHaveOnePrefix) {
  const std::string csv = Write("m.csv", "x,A,B\nT1,1,2\n");
  auto result = RunMend("tests-min '" + csv + "'");
  EXPECT_EQ(result.exit_code, 2);
  // was "mend: error: F:2:6: error: ..."
  EXPECT_EQ(result.output, csv + ":2:6: error: entry '2' for test 'T1' is not 1, -1 or 0\n");
}

}  // namespace
}  // namespace mend::tools
