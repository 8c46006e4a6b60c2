// The knowledge-file parser: text -> KnowledgeBase, or every diagnostic the whole file has.
#ifndef MEND_CORE_KB_KB_PARSER_H_
#define MEND_CORE_KB_KB_PARSER_H_

#include <string>
#include <string_view>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"

namespace mend::core {

// The trigger names PTRIG accepts: NTRIG, FINISH-UP (a failed postcondition) and the failure
// completion messages (TOLERANCE-EXCEEDED, SATURATION, NOT-REACHABLE, NOT-FOUND).
const std::vector<std::string>& KnownTriggers();

// Parses the knowledge file `text` (called `file` in diagnostics; at most kMaxKnowledgeFileBytes,
// CR, CRLF and a byte-order mark allowed). The whole file is checked first, up to
// kMaxErrorsPerFile errors: the knowledge base is returned only when no error was found. Step
// names that are not actions are kept in KnowledgeBase::UnresolvedSteps() for the plan library
// to resolve.
Parsed<KnowledgeBase> ParseKnowledgeBase(std::string_view text, const std::string& file);

// Reads (ReadTextFile, core/text_file.h) and parses the file at `path`; a file that cannot be
// read is a diagnostic too.
Parsed<KnowledgeBase> LoadKnowledgeBaseFile(const std::string& path);

}  // namespace mend::core

#endif  // MEND_CORE_KB_KB_PARSER_H_
