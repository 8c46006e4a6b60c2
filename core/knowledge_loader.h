// Loading MEND's knowledge: the knowledge base (.kb) and the plan library (.plan) together,
// each checked against the other.
#ifndef MEND_CORE_KNOWLEDGE_LOADER_H_
#define MEND_CORE_KNOWLEDGE_LOADER_H_

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"
#include "core/plan/plan.h"
#include "core/text_file.h"

namespace mend::core {

// Everything MEND knows before it runs: read-only during execution (thesis 3.2).
struct Knowledge {
  KnowledgeBase kb;
  PlanLibrary plans;
};

// Loads `paths` (.kb and .plan files, in any order) and checks them together: plan steps and
// the kb's TO-CORRECT/UNDO/REDO steps must name actions or plans, with the right arity;
// actions and plans defined twice across files are errors. When `require_kb` is false a set
// without any .kb file is accepted (steps are then left unchecked, with a note). The
// knowledge is returned only when no file has an error.
Parsed<Knowledge> LoadKnowledgeFiles(const std::vector<std::string>& paths, bool require_kb = true);

// Reads (ReadTextFile) each of `paths` that is a .kb or .plan file; the others come back with
// no text, for LoadKnowledgeTexts to report as of an unknown kind. What cannot be read, and a
// file that is empty (or only white space), is reported in `diagnostics` and left out.
std::vector<SourceText> ReadKnowledgeFiles(const std::vector<std::string>& paths,
                                           std::vector<Diagnostic>* diagnostics);

// As LoadKnowledgeFiles, for files already read (ReadTextFile). When `reference` is given and
// `files` hold no .kb file, plan steps are checked against its actions (its own steps are not
// checked against the plans); the knowledge returned then holds its actions.
Parsed<Knowledge> LoadKnowledgeTexts(const std::vector<SourceText>& files, bool require_kb,
                                     const KnowledgeBase* reference = nullptr);

// The shipped knowledge under `data_dir` (the repository root or the installed share/mend):
// core/knowledge/actions.kb and core/knowledge/plans/*.plan, sorted.
std::vector<std::string> DefaultKnowledgeFiles(const std::string& data_dir);

// Convenience: LoadKnowledgeFiles(DefaultKnowledgeFiles(data_dir)).
Parsed<Knowledge> LoadDefaultKnowledge(const std::string& data_dir);

}  // namespace mend::core

#endif  // MEND_CORE_KNOWLEDGE_LOADER_H_
