// The outcome-model file parser and loader: core/knowledge/outcomes/*.kb -> OutcomeModels, or
// every diagnostic the files have; then checked against the knowledge base and plans.
#ifndef MEND_RECOVERY_OUTCOME_MODEL_PARSER_H_
#define MEND_RECOVERY_OUTCOME_MODEL_PARSER_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"
#include "core/knowledge_loader.h"
#include "core/text_file.h"
#include "recovery/outcome_model.h"

namespace mend::recovery {

// Parses the outcome-model file `text` (called `file` in diagnostics; at most
// kMaxKnowledgeFileBytes, lists nested at most kMaxNestingDepth deep): forms
// (OUTCOME-MODEL NAME clause...) with the clauses ACTION and OUTCOMES (once each), APPLIES-TO
// (at most once), FEEDBACK, ACQUIRE, ACQUIRE-WHEN and RECOVERY (one per outcome), in any
// order. Checks what the file can check alone: entries (one per outcome, each 1, -1 or 0),
// positive costs, names of outcomes and tests, step arguments (the ACTION's parameters or
// FAILURE-HAND), duplicates. The models are returned only when the whole file is error-free.
core::Parsed<OutcomeModels> ParseOutcomeModels(std::string_view text, const std::string& file);

// Diagnostics of `models` against `knowledge`: each ACTION must be an action of the kb with as
// many parameters, each APPLIES-TO reason the name of a failure reason of some kb action, and
// each RECOVERY step an action or plan with the right number of arguments.
std::vector<core::Diagnostic> CheckOutcomeModels(const OutcomeModels& models,
                                                 const core::Knowledge& knowledge);

// Reads and parses `paths` (a file that cannot be read is an error naming it), merges them
// (a model defined in two files is an error at the second) and checks them against
// `knowledge`. The models are returned only when there is no error at all.
core::Parsed<OutcomeModels> LoadOutcomeModelFiles(const std::vector<std::string>& paths,
                                                  const core::Knowledge& knowledge);

// As LoadOutcomeModelFiles, for files already read (core::ReadTextFile).
core::Parsed<OutcomeModels> LoadOutcomeModelTexts(const std::vector<core::SourceText>& files,
                                                  const core::Knowledge& knowledge);

// The shipped outcome models under `data_dir` (the repository root or the installed
// share/mend): core/knowledge/outcomes/*.kb, sorted.
std::vector<std::string> DefaultOutcomeModelFiles(const std::string& data_dir);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_OUTCOME_MODEL_PARSER_H_
