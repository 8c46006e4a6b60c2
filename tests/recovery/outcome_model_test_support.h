// Helpers shared by the outcome-model tests: reading shipped data, formatting diagnostics, and a
// small valid model to edit one line at a time.
#ifndef MEND_TESTS_RECOVERY_OUTCOME_MODEL_TEST_SUPPORT_H_
#define MEND_TESTS_RECOVERY_OUTCOME_MODEL_TEST_SUPPORT_H_

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/text_file.h"

namespace mend::recovery::test {

// `relative` under the repository root.
inline std::string DataPath(const std::string& relative) {
  return std::string(MEND_TEST_DATA_DIR) + "/" + relative;
}

// The text of the repository file `relative` (a test failure when it cannot be read).
inline std::string ReadData(const std::string& relative) {
  core::Parsed<std::string> text =
      core::ReadTextFile(DataPath(relative), core::kMaxKnowledgeFileBytes);
  EXPECT_TRUE(text.ok()) << relative;
  return text.value.value_or("");
}

// Each diagnostic as `file:line:col: error: message`.
inline std::vector<std::string> Messages(const std::vector<core::Diagnostic>& diagnostics) {
  std::vector<std::string> messages;
  for (const core::Diagnostic& d : diagnostics) messages.push_back(core::FormatDiagnostic(d));
  return messages;
}

// A valid model, one clause a line, so that each test edits one line of it. MOVE, STEP and the
// plan SEARCH are what the loader tests' small knowledge base defines.
inline const std::vector<std::string> kValid = {
    "(OUTCOME-MODEL M",                        // 1
    "  (ACTION MOVE (rock))",                  // 2
    "  (OUTCOMES LEFT RIGHT MISS)",            // 3
    "  (FEEDBACK F 1 -1 0)",                   // 4
    "  (ACQUIRE T 2 0 1 -1)",                  // 5
    "  (ACQUIRE-WHEN T LEFT RIGHT)",           // 6
    "  (RECOVERY LEFT STEP (rock))",           // 7
    "  (RECOVERY RIGHT NULL-PLAN)",            // 8
    "  (RECOVERY MISS STEP (FAILURE-HAND)))",  // 9
};

// kValid with line `line` (1-based; 0: none) replaced by `text`.
inline std::string Edited(int line, const std::string& text) {
  std::string out;
  for (int i = 1; i <= static_cast<int>(kValid.size()); ++i) {
    out += (i == line ? text : kValid[i - 1]) + "\n";
  }
  return out;
}

}  // namespace mend::recovery::test

#endif  // MEND_TESTS_RECOVERY_OUTCOME_MODEL_TEST_SUPPORT_H_
