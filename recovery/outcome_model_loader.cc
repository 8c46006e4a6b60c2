// Implements the loading half of recovery/outcome_model_parser.h: reading files, merging them
// and checking the models against the knowledge base and plans.
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <tuple>

#include "core/plan/plan_validator.h"
#include "core/suggest.h"
#include "recovery/outcome_model_parser.h"

namespace mend::recovery {
namespace {

using core::SourceLocation;

std::string Where(const SourceLocation& at) {
  return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

std::string ParamText(const std::vector<std::string>& params) {
  std::string text = "(";
  for (std::size_t i = 0; i < params.size(); ++i) text += (i ? " " : "") + params[i];
  return text + ")";
}

bool Contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Every failure reason name of `kb` (SERVO-ERROR, LOCATION, ...), each once.
std::vector<std::string> ReasonNames(const core::KnowledgeBase& kb) {
  std::vector<std::string> reasons;
  for (const std::string& name : kb.ActionNames()) {
    for (const core::FailureReason& reason : kb.FindAction(name)->failure_reasons) {
      if (!Contains(reasons, reason.what.name)) reasons.push_back(reason.what.name);
    }
  }
  return reasons;
}

}  // namespace

std::vector<core::Diagnostic> CheckOutcomeModels(const OutcomeModels& models,
                                                 const core::Knowledge& knowledge) {
  std::vector<core::Diagnostic> diagnostics;
  const core::KnowledgeBase& kb = knowledge.kb;
  const std::vector<std::string> reasons = ReasonNames(kb);
  for (const OutcomeModel& model : models.models) {
    const core::ActionModel* action = kb.FindAction(model.action);
    if (action == nullptr) {
      diagnostics.push_back(core::MakeError(
          model.action_where, "action '" + model.action + "' is not defined in the knowledge base" +
                                  core::DidYouMean(model.action, kb.ActionNames())));
    } else if (action->params.size() != model.params.size()) {
      diagnostics.push_back(core::MakeError(
          model.action_where,
          "action " + model.action + " takes " + std::to_string(action->params.size()) +
              " argument(s) " + ParamText(action->params) + ", got " +
              std::to_string(model.params.size()) + " " + ParamText(model.params)));
    }
    for (std::size_t i = 0; i < model.applies_to.size(); ++i) {
      if (Contains(reasons, model.applies_to[i])) continue;
      diagnostics.push_back(core::MakeError(model.applies_to_where[i],
                                            "'" + model.applies_to[i] +
                                                "' is not a failure reason of any action in the "
                                                "knowledge base" +
                                                core::DidYouMean(model.applies_to[i], reasons)));
    }
    for (const OutcomeRecovery& recovery : model.recoveries) {
      for (const core::Step& step : recovery.steps) {
        for (core::Diagnostic& d : core::CheckStepReference(step, kb, knowledge.plans)) {
          diagnostics.push_back(std::move(d));
        }
      }
    }
  }
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const core::Diagnostic& a, const core::Diagnostic& b) {
                     return std::tie(a.location.file, a.location.line, a.location.column) <
                            std::tie(b.location.file, b.location.line, b.location.column);
                   });
  return diagnostics;
}

core::Parsed<OutcomeModels> LoadOutcomeModelTexts(const std::vector<core::SourceText>& files,
                                                  const core::Knowledge& knowledge) {
  core::Parsed<OutcomeModels> loaded;
  OutcomeModels all;
  for (const core::SourceText& file : files) {
    core::Parsed<OutcomeModels> part = ParseOutcomeModels(file.text, file.path);
    for (core::Diagnostic& d : part.diagnostics) loaded.diagnostics.push_back(std::move(d));
    if (!part.ok()) continue;
    for (OutcomeModel& model : part.value->models) {
      if (const OutcomeModel* first = all.FindByName(model.name)) {
        loaded.diagnostics.push_back(core::MakeError(
            model.where, "outcome model '" + model.name + "' is defined twice; first defined at " +
                             Where(first->where)));
        continue;
      }
      all.models.push_back(std::move(model));
    }
  }
  for (core::Diagnostic& d : CheckOutcomeModels(all, knowledge)) {
    loaded.diagnostics.push_back(std::move(d));
  }
  if (!core::HasErrors(loaded.diagnostics)) loaded.value = std::move(all);
  return loaded;
}

core::Parsed<OutcomeModels> LoadOutcomeModelFiles(const std::vector<std::string>& paths,
                                                  const core::Knowledge& knowledge) {
  std::vector<core::Diagnostic> unread;
  const std::vector<core::SourceText> files =
      core::ReadTextFiles(paths, core::kMaxKnowledgeFileBytes, &unread);
  core::Parsed<OutcomeModels> loaded = LoadOutcomeModelTexts(files, knowledge);
  if (unread.empty()) return loaded;
  unread.insert(unread.end(), std::make_move_iterator(loaded.diagnostics.begin()),
                std::make_move_iterator(loaded.diagnostics.end()));
  loaded.diagnostics = std::move(unread);
  loaded.value.reset();
  return loaded;
}

std::vector<std::string> DefaultOutcomeModelFiles(const std::string& data_dir) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(data_dir) / "core" / "knowledge" / "outcomes";
  std::vector<std::string> paths;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(root, error)) {
    if (entry.path().extension() == ".kb") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace mend::recovery
