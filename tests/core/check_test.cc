// Tests for core/check.cc (and core/knowledge_loader.cc, which it wraps).
#include "core/check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/knowledge_loader.h"

namespace mend::core {
namespace {

using ::testing::HasSubstr;

std::string Root() {
  return MEND_TEST_DATA_DIR;
}
std::string Data(const std::string& name) {
  return Root() + "/tests/core/data/" + name;
}

TEST(CheckTest, ShippedKnowledgeAndPlansAreValid) {
  const std::vector<Diagnostic> diagnostics = CheckFiles(DefaultKnowledgeFiles(Root()));
  EXPECT_FALSE(HasErrors(diagnostics)) << FormatDiagnostics(diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << FormatDiagnostics(diagnostics);
  EXPECT_EQ(DefaultKnowledgeFiles(Root()).size(), 4u);  // actions.kb + three plan files
}

TEST(CheckTest, KnowledgeFileAloneGetsOnlyANoteAboutPlanSteps) {
  const std::vector<Diagnostic> diagnostics = CheckFiles({Root() + "/core/knowledge/actions.kb"});
  EXPECT_FALSE(HasErrors(diagnostics));
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].severity, DiagnosticSeverity::kNote);
  EXPECT_THAT(diagnostics[0].message, HasSubstr("taken to be plans; not checked"));
}

TEST(CheckTest, PlanStepsAreCheckedAgainstTheKnowledgeFile) {
  const std::vector<Diagnostic> diagnostics =
      CheckFiles({Root() + "/core/knowledge/actions.kb", Data("typo.plan")});
  ASSERT_TRUE(HasErrors(diagnostics));
  // the shipped kb's own plan steps (LOC-ACC, MHTG-REC-PLAN1) now find no plan: reported too
  EXPECT_THAT(FormatDiagnostics(diagnostics),
              HasSubstr(Data("typo.plan") + ":5:3: error: 'GRAPS' is neither an action nor a "
                                            "plan; did you mean 'GRASP'?\n"));
  EXPECT_THAT(FormatDiagnostics(diagnostics),
              HasSubstr("'LOC-ACC' is neither an action nor a plan"));
}

TEST(CheckTest, KnowledgeStepsAreCheckedAgainstThePlans) {
  std::vector<Diagnostic> diagnostics = CheckFiles({Data("orphan_step.kb"), Data("typo.plan")});
  EXPECT_THAT(FormatDiagnostics(diagnostics),
              HasSubstr(Data("orphan_step.kb") +
                        ":4:56: error: 'REGRASP-PLAN' is neither an action nor a plan\n"));
  diagnostics = CheckFiles({Data("orphan_step.kb"), Data("regrasp.plan")});
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(FormatDiagnostic(diagnostics[0]),
            Data("orphan_step.kb") +
                ":4:56: error: plan REGRASP-PLAN takes 2 arguments (rock, station), got 1");
}

TEST(CheckTest, DefinitionsRepeatedAcrossFilesAndUnknownFilesAreErrors) {
  const std::string pickup = Root() + "/core/knowledge/plans/pickup.plan";
  const std::vector<Diagnostic> diagnostics =
      CheckFiles({Root() + "/core/knowledge/actions.kb", pickup, pickup, Data("notes.txt")});
  const std::string text = FormatDiagnostics(diagnostics);
  EXPECT_THAT(text,
              HasSubstr(pickup + ":10:1: error: plan 'PICKUP' is defined twice; first defined at " +
                        pickup + ":10:1\n"));
  EXPECT_THAT(text, HasSubstr(Data("notes.txt") +
                              ": error: unknown kind of file: knowledge files end in .kb, plans "
                              "in .plan\n"));
}

TEST(CheckTest, LoadKnowledgeFilesRequiresAKnowledgeFile) {
  const Parsed<Knowledge> loaded = LoadKnowledgeFiles({Data("typo.plan")});
  EXPECT_FALSE(loaded.ok());
  EXPECT_EQ(FormatDiagnostic(loaded.diagnostics.back()),
            "<files>: error: no knowledge file (.kb) given: plan steps cannot be checked against "
            "actions");
}

TEST(CheckTest, PlansAloneAreCheckedAgainstAReferenceKnowledgeFile) {
  const std::string actions = Root() + "/core/knowledge/actions.kb";
  // the reference's own plan steps are not this check's business: no note, no error
  EXPECT_TRUE(CheckFiles({Root() + "/core/knowledge/plans/pickup.plan"}, actions).empty());
  const std::vector<Diagnostic> typo = CheckFiles({Data("typo.plan")}, actions);
  ASSERT_EQ(typo.size(), 1u) << FormatDiagnostics(typo);
  EXPECT_EQ(FormatDiagnostic(typo[0]), Data("typo.plan") +
                                           ":5:3: error: 'GRAPS' is neither an action nor a plan; "
                                           "did you mean 'GRASP'?");
  // a bad reference is reported, and nothing is checked against it
  const std::vector<Diagnostic> missing = CheckFiles({Data("typo.plan")}, "/nonexistent/a.kb");
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(FormatDiagnostic(missing[0]),
            "/nonexistent/a.kb: error: cannot read the file: No such file or directory");
}

TEST(CheckTest, ADirectoryIsAnErrorNotAnEmptyValidFile) {
  const std::string dir = ::testing::TempDir() + "check_test_dir.kb";
  std::filesystem::create_directories(dir);
  const std::vector<Diagnostic> diagnostics = CheckFiles({dir});
  std::filesystem::remove(dir);
  ASSERT_EQ(diagnostics.size(), 1u) << FormatDiagnostics(diagnostics);
  EXPECT_EQ(FormatDiagnostic(diagnostics[0]),
            dir + ": error: cannot read the file: it is a directory");
}

}  // namespace
}  // namespace mend::core
