#include "core/knowledge_loader.h"

#include <algorithm>
#include <filesystem>

#include "core/kb/kb_parser.h"
#include "core/plan/plan_parser.h"
#include "core/plan/plan_validator.h"
#include "core/text_file.h"

namespace mend::core {
namespace {

bool EndsWith(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Where(const SourceLocation& at) {
  return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

// Adds each of `names` from a file's definitions (`in_part`) to the set so far (`in_all`,
// `add`); one already defined is reported, not replaced.
template <typename FindPart, typename FindAll, typename Add>
void MergeDefinitions(std::string_view kind, const std::vector<std::string>& names,
                      FindPart in_part, FindAll in_all, Add add,
                      std::vector<Diagnostic>* diagnostics) {
  for (const std::string& name : names) {
    const auto* definition = in_part(name);
    if (const auto* first = in_all(name)) {
      diagnostics->push_back(
          MakeError(definition->location, std::string(kind) + " '" + name +
                                              "' is defined twice; first defined at " +
                                              Where(first->location)));
      continue;
    }
    add(*definition);
  }
}

void MergeKb(const KnowledgeBase& part, KnowledgeBase* all, std::vector<Diagnostic>* diagnostics) {
  MergeDefinitions(
      "action", part.ActionNames(), [&](const std::string& n) { return part.FindAction(n); },
      [&](const std::string& n) { return all->FindAction(n); },
      [&](const ActionModel& model) { all->Add(model); }, diagnostics);
  for (const Step& step : part.UnresolvedSteps()) all->AddUnresolvedStep(step);
}

void MergePlans(const PlanLibrary& part, PlanLibrary* all, std::vector<Diagnostic>* diagnostics) {
  MergeDefinitions(
      "plan", part.Names(), [&](const std::string& n) { return part.Find(n); },
      [&](const std::string& n) { return all->Find(n); },
      [&](const PlanDefinition& plan) { all->Add(plan); }, diagnostics);
}

}  // namespace

namespace {

// Cross-file checks. Plans that parsed are checked against a kb that loaded cleanly; the kb's
// corrective steps against the plans only when every plan file loaded (else: noise).
void CrossCheck(const Knowledge& knowledge, bool have_plans, bool plans_complete,
                std::vector<Diagnostic>* diagnostics) {
  for (Diagnostic& d : ValidatePlans(knowledge.plans, knowledge.kb)) {
    diagnostics->push_back(std::move(d));
  }
  const std::vector<Step>& unresolved = knowledge.kb.UnresolvedSteps();
  if (!have_plans && !unresolved.empty()) {
    Diagnostic note = MakeError(unresolved.front().location,
                                std::to_string(unresolved.size()) + " step(s) such as '" +
                                    unresolved.front().name +
                                    "' name no action and are taken to be plans; not checked: "
                                    "no .plan file given");
    note.severity = DiagnosticSeverity::kNote;
    diagnostics->push_back(std::move(note));
    return;
  }
  if (!plans_complete) return;
  for (const Step& step : unresolved) {
    for (Diagnostic& d : CheckStepReference(step, knowledge.kb, knowledge.plans)) {
      diagnostics->push_back(std::move(d));
    }
  }
}

}  // namespace

Parsed<Knowledge> LoadKnowledgeTexts(const std::vector<SourceText>& files, bool require_kb,
                                     const KnowledgeBase* reference) {
  Parsed<Knowledge> parsed;
  Knowledge knowledge;
  bool have_kb = false;
  bool kb_ok = true;
  bool have_plans = false;
  bool plans_ok = true;
  for (const SourceText& file : files) {
    if (EndsWith(file.path, ".kb")) {
      have_kb = true;
      Parsed<KnowledgeBase> kb = ParseKnowledgeBase(file.text, file.path);
      for (Diagnostic& d : kb.diagnostics) parsed.diagnostics.push_back(std::move(d));
      if (kb.ok()) MergeKb(*kb.value, &knowledge.kb, &parsed.diagnostics);
      kb_ok = kb_ok && kb.ok();
    } else if (EndsWith(file.path, ".plan")) {
      have_plans = true;
      std::vector<Diagnostic> found;
      const PlanLibrary plans = ParsePlansPartially(file.text, file.path, &found);
      plans_ok = plans_ok && !HasErrors(found);
      for (Diagnostic& d : found) parsed.diagnostics.push_back(std::move(d));
      MergePlans(plans, &knowledge.plans, &parsed.diagnostics);
    } else {
      parsed.diagnostics.push_back(
          MakeError(SourceLocation{file.path, 0, 0},
                    "unknown kind of file: knowledge files end in .kb, plans in .plan"));
    }
  }
  if (!have_kb && reference != nullptr) {
    // the plans against the reference's actions only: its plan steps are not this check's
    for (const std::string& name : reference->ActionNames()) {
      knowledge.kb.Add(*reference->FindAction(name));
    }
    CrossCheck(knowledge, have_plans, plans_ok, &parsed.diagnostics);
  } else if (!have_kb) {
    Diagnostic d = MakeError(SourceLocation{"<files>", 0, 0},
                             "no knowledge file (.kb) given: plan steps cannot be checked "
                             "against actions");
    if (!require_kb) d.severity = DiagnosticSeverity::kNote;
    parsed.diagnostics.push_back(std::move(d));
  } else if (kb_ok) {
    CrossCheck(knowledge, have_plans, plans_ok, &parsed.diagnostics);
  }
  if (!HasErrors(parsed.diagnostics)) parsed.value = std::move(knowledge);
  return parsed;
}

std::vector<SourceText> ReadKnowledgeFiles(const std::vector<std::string>& paths,
                                           std::vector<Diagnostic>* diagnostics) {
  std::vector<SourceText> files;
  for (const std::string& path : paths) {
    if (!EndsWith(path, ".kb") && !EndsWith(path, ".plan")) {
      files.push_back(SourceText{path, ""});  // reported as of an unknown kind, not read
      continue;
    }
    for (SourceText& file : ReadTextFiles({path}, kMaxKnowledgeFileBytes, diagnostics)) {
      // a file given to be read that holds nothing is a mistake (a wrong or truncated file)
      if (file.text.find_first_not_of(" \t\n") == std::string::npos) {
        diagnostics->push_back(MakeError(SourceLocation{path, 0, 0}, "the file is empty"));
        continue;
      }
      files.push_back(std::move(file));
    }
  }
  return files;
}

Parsed<Knowledge> LoadKnowledgeFiles(const std::vector<std::string>& paths, bool require_kb) {
  std::vector<Diagnostic> unread;
  const std::vector<SourceText> files = ReadKnowledgeFiles(paths, &unread);
  Parsed<Knowledge> parsed = LoadKnowledgeTexts(files, require_kb);
  if (unread.empty()) return parsed;
  unread.insert(unread.end(), std::make_move_iterator(parsed.diagnostics.begin()),
                std::make_move_iterator(parsed.diagnostics.end()));
  parsed.diagnostics = std::move(unread);
  parsed.value.reset();
  return parsed;
}

std::vector<std::string> DefaultKnowledgeFiles(const std::string& data_dir) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(data_dir) / "core" / "knowledge";
  std::vector<std::string> paths{(root / "actions.kb").string()};
  std::vector<std::string> plans;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(root / "plans", error)) {
    if (entry.path().extension() == ".plan") plans.push_back(entry.path().string());
  }
  std::sort(plans.begin(), plans.end());
  paths.insert(paths.end(), plans.begin(), plans.end());
  return paths;
}

Parsed<Knowledge> LoadDefaultKnowledge(const std::string& data_dir) {
  return LoadKnowledgeFiles(DefaultKnowledgeFiles(data_dir));
}

}  // namespace mend::core
