#include "recovery/policy.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace mend::recovery {
namespace {

// The registry: a function-local static, so that registrations from any file's static
// initialisation find it constructed.
std::vector<PolicyEntry>& Registry() {
  static std::vector<PolicyEntry> entries;
  return entries;
}

}  // namespace

const OutcomeModels& PolicyOptions::models() const {
  static const OutcomeModels kNoModels;
  return outcome_models != nullptr ? *outcome_models : kNoModels;
}

bool RegisterPolicy(PolicyEntry entry) {
  const char* problem = entry.name.empty()       ? "a policy with no name"
                        : !entry.make            ? "a policy with no factory"
                        : FindPolicy(entry.name) ? "a second policy of that name"
                                                 : nullptr;
  if (problem != nullptr) {
    std::fprintf(stderr, "mend: cannot register policy '%s': %s\n", entry.name.c_str(), problem);
    std::abort();
  }
  Registry().push_back(std::move(entry));
  return true;
}

const PolicyEntry* FindPolicy(std::string_view name) {
  for (const PolicyEntry& entry : Registry()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::vector<const PolicyEntry*> RegisteredPolicies() {
  std::vector<const PolicyEntry*> all;
  for (const PolicyEntry& entry : Registry()) all.push_back(&entry);
  std::sort(all.begin(), all.end(), [](const PolicyEntry* a, const PolicyEntry* b) {
    return a->rank != b->rank ? a->rank < b->rank : a->name < b->name;
  });
  return all;
}

std::vector<std::string> PolicyNames() {
  std::vector<std::string> names;
  for (const PolicyEntry* entry : RegisteredPolicies()) names.push_back(entry->name);
  return names;
}

bool UsesOutcomeModels(std::string_view name) {
  const PolicyEntry* entry = FindPolicy(name);
  return entry != nullptr && entry->uses_outcome_models;
}

std::unique_ptr<RecordingRecoveryHandler> MakeRecoveryHandler(std::string_view name,
                                                              const PolicyOptions& options) {
  const PolicyEntry* entry = FindPolicy(name);
  if (entry == nullptr) throw std::invalid_argument("unknown policy '" + std::string(name) + "'");
  return entry->make(options);
}

}  // namespace mend::recovery
