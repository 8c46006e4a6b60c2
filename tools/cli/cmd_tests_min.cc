#include "tools/cli/cmd_tests_min.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/text_file.h"
#include "recovery/outcome_model_parser.h"
#include "recovery/test_matrix.h"
#include "recovery/test_policy.h"
#include "recovery/test_selection.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"

namespace mend::tools {
namespace {

// The exact search's default budget: about two seconds on a dense 64 x 200 matrix (the shipped
// matrices need a few hundred nodes).
constexpr int64_t kDefaultMaxNodes = 200'000;

// Progress lines on stderr, at most every this many seconds.
constexpr double kProgressSeconds = 2.0;

struct TestsMinOptions {
  std::string file;
  bool costs = false;
  bool priors = false;
  bool greedy = false;
  std::string json;
  std::string model;  // for an outcome-model file
  int64_t max_nodes = kDefaultMaxNodes;
};

struct TestsMinResult {
  std::vector<std::pair<int, int>> unseparated;
  recovery::TestSelection selection;
  std::optional<recovery::TestPolicy> policy;
};

// Reports `message` about the file of `options` (a diagnostic, printed without "mend: error:").
std::nullopt_t FileError(const TestsMinOptions& options, const std::string& message,
                         std::vector<core::Diagnostic>* errors) {
  errors->push_back(core::MakeError(core::SourceLocation{options.file, 0, 0}, message));
  return std::nullopt;
}

// The matrix of an outcome-model file (core/knowledge/outcomes/*.kb): the model named --model,
// or the file's only one; every test, feedback and information-gathering, with their costs.
std::optional<recovery::TestMatrix> LoadModelMatrix(const TestsMinOptions& options,
                                                    std::vector<core::Diagnostic>* errors) {
  if (options.priors) return FileError(options, "outcome models have no priors", errors);
  core::Parsed<std::string> text = core::ReadTextFile(options.file, core::kMaxKnowledgeFileBytes);
  if (!text.ok()) {
    *errors = std::move(text.diagnostics);
    return std::nullopt;
  }
  core::Parsed<recovery::OutcomeModels> models =
      recovery::ParseOutcomeModels(*text.value, options.file);
  if (!models.ok()) {
    *errors = std::move(models.diagnostics);
    return std::nullopt;
  }
  const std::vector<recovery::OutcomeModel>& all = models.value->models;
  const recovery::OutcomeModel* model = nullptr;
  std::string names;
  for (const recovery::OutcomeModel& m : all) names += (names.empty() ? "" : ", ") + m.name;
  if (!options.model.empty()) {
    model = models.value->FindByName(options.model);
    if (model == nullptr) {
      return FileError(options,
                       "no outcome model " +
                           core::EscapeInput(options.model, core::kMaxQuotedBytes) +
                           " (the file has " + names + ")",
                       errors);
    }
  } else if (all.size() == 1) {
    model = &all.front();
  } else {
    return FileError(
        options,
        std::to_string(all.size()) + " outcome models (" + names + "); choose one with --model",
        errors);
  }
  return recovery::WithObjective(model->Matrix(), options.costs, options.priors);
}

// The matrix of FILE, or nothing with the diagnostics in `errors`.
std::optional<recovery::TestMatrix> LoadMatrix(const TestsMinOptions& options,
                                               std::vector<core::Diagnostic>* errors) {
  if (std::filesystem::path(options.file).extension() == ".kb") {
    return LoadModelMatrix(options, errors);
  }
  if (!options.model.empty()) {
    throw campaign::UsageError("--model " + options.model + ": only for outcome-model (.kb) files");
  }
  recovery::TestMatrixLoad load = recovery::LoadTestMatrixFile(options.file);
  if (!load.matrix) {
    errors->push_back(load.diagnostic);
    return std::nullopt;
  }
  if (options.costs && !load.matrix->has_costs) {
    return FileError(options, "--costs given, but the file has no 'cost' column", errors);
  }
  if (options.priors && !load.matrix->has_priors) {
    return FileError(options, "--priors given, but the file has no 'prior' row", errors);
  }
  return recovery::WithObjective(*load.matrix, options.costs, options.priors);
}

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

void PrintText(const recovery::TestMatrix& m, const TestsMinOptions& options,
               const TestsMinResult& result) {
  std::cout << options.file << ": " << m.NumOutcomes() << " outcomes, " << m.NumTests()
            << " tests\n";
  if (result.unseparated.empty()) {
    std::cout << "sufficient: yes (every pair of outcomes is separated by a test)\n";
  } else {
    std::cout << "sufficient: no; " << result.unseparated.size() << " pair(s) no test separates:\n";
    for (auto [a, b] : result.unseparated) {
      std::cout << "  " << m.outcomes[a] << " / " << m.outcomes[b] << "\n";
    }
  }
  const auto& s = result.selection;
  std::cout << (options.greedy ? "greedy" : "minimum") << " test set ("
            << (result.unseparated.empty() ? "sufficient" : "separates every separable pair")
            << "): " << s.tests.size() << " test(s)";
  if (options.costs) std::cout << ", total cost " << Number(s.cost);
  std::cout << (s.optimal ? ", proven optimal" : ", not proven optimal");
  if (options.greedy) std::cout << " (greedy: within 1 + 2 ln n of the optimum)";
  if (!options.greedy && !s.optimal) {
    std::cout << " (the search stopped at --max-nodes " << options.max_nodes
              << "; the optimum is at least " << Number(s.lower_bound) << ")";
  }
  std::cout << "\n";
  for (int t : s.tests) std::cout << "  " << m.tests[t] << "\n";
  if (!result.policy) {
    std::cout << "policy: not computed (more than " << recovery::kMaxPolicyOutcomes
              << " outcomes)\n";
    return;
  }
  std::cout << "policy (least expected " << (options.costs ? "cost" : "number of tests")
            << " under " << (options.priors ? "the given" : "uniform")
            << " priors: " << Number(result.policy->expected_cost) << "):\n"
            << recovery::FormatTestPolicy(m, *result.policy);
}

nlohmann::json PolicyNodeJson(const recovery::TestMatrix& m, const recovery::TestPolicy& policy,
                              int index) {
  const recovery::PolicyNode& node = policy.nodes[index];
  nlohmann::json json;
  if (node.test < 0) {
    json["outcomes"] = nlohmann::json::array();
    for (int o : node.outcomes) json["outcomes"].push_back(m.outcomes[o]);
    return json;
  }
  json["test"] = m.tests[node.test];
  json["if_true"] = PolicyNodeJson(m, policy, node.if_true);
  json["if_false"] = PolicyNodeJson(m, policy, node.if_false);
  return json;
}

nlohmann::json ResultJson(const recovery::TestMatrix& m, const TestsMinOptions& options,
                          const TestsMinResult& result) {
  nlohmann::json json;
  json["file"] = options.file;
  json["outcomes"] = m.outcomes;
  json["tests"] = m.tests;
  json["sufficient"] = result.unseparated.empty();
  json["unseparated_pair"] = nullptr;
  if (!result.unseparated.empty()) {
    auto [a, b] = result.unseparated.front();
    json["unseparated_pair"] = {m.outcomes[a], m.outcomes[b]};
  }
  json["min_tests"] = nlohmann::json::array();
  for (int t : result.selection.tests) json["min_tests"].push_back(m.tests[t]);
  json["min_size"] = result.selection.tests.size();
  json["min_cost"] = result.selection.cost;
  json["optimal"] = result.selection.optimal;
  json["lower_bound"] = result.selection.lower_bound;
  json["nodes"] = result.selection.nodes;
  json["method"] = options.greedy ? "greedy" : "branch-and-bound";
  json["policy"] = nullptr;
  if (result.policy) {
    json["policy"] = {{"expected_cost", result.policy->expected_cost},
                      {"tree", PolicyNodeJson(m, *result.policy, 0)}};
  }
  return json;
}

// MinimumTestSet within --max-nodes, with a progress line on stderr every kProgressSeconds.
recovery::TestSelection ExactSearch(const recovery::TestMatrix& matrix,
                                    const TestsMinOptions& options) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  const auto progress = [&](int64_t nodes, double best) {
    if (std::chrono::duration<double>(Clock::now() - last).count() < kProgressSeconds) return;
    last = Clock::now();
    std::fprintf(stderr, "tests-min: %lld of --max-nodes %lld searched, best so far %s\n",
                 static_cast<long long>(nodes), static_cast<long long>(options.max_nodes),
                 Number(best).c_str());
  };
  return recovery::MinimumTestSet(matrix, options.max_nodes, progress);
}

int RunTestsMin(const TestsMinOptions& options) {
  if (!options.json.empty()) campaign::CheckOutputFile(options.json);
  std::vector<core::Diagnostic> errors;
  std::optional<recovery::TestMatrix> loaded = LoadMatrix(options, &errors);
  if (!loaded) {
    std::cerr << core::FormatDiagnostics(errors);
    return kExitBadInput;
  }
  const recovery::TestMatrix& matrix = *loaded;
  TestsMinResult result;
  result.unseparated = recovery::UnseparatedPairs(matrix);
  result.selection =
      options.greedy ? recovery::GreedyTestSet(matrix) : ExactSearch(matrix, options);
  if (matrix.NumOutcomes() <= recovery::kMaxPolicyOutcomes) {
    result.policy = recovery::OptimalTestPolicy(matrix);
  }
  PrintText(matrix, options, result);
  if (!options.json.empty()) {
    campaign::WriteOutputFile(options.json, ResultJson(matrix, options, result).dump(2) + "\n");
  }
  return kExitOk;
}

}  // namespace

void AddTestsMinCommand(CLI::App* app, const GlobalOptions* /*global*/, int* exit_code) {
  auto options = std::make_shared<TestsMinOptions>();
  CLI::App* command = app->add_subcommand(
      "tests-min",
      "Minimal test selection (thesis Appendix 2) for a test-by-outcome matrix in CSV: first "
      "row outcome names, first column test names, entries 1 (must be true), -1 (must be "
      "false), 0 (either); optional 'cost' column and 'prior' row. Prints whether the matrix "
      "is sufficient (else the pairs no test separates), a minimum test set proven optimal by "
      "branch and bound, and the test policy of least expected cost as a decision tree. FILE "
      "may also be an outcome model (core/knowledge/outcomes/*.kb): its feedback tests and "
      "information-gathering actions, with their costs.\n"
      "Example: mend tests-min core/knowledge/outcomes/move_hand_to_grasp.kb --costs");
  command->add_option("FILE", options->file, "Test matrix (.csv) or outcome model (.kb)")
      ->required();
  command->add_option("--model", options->model,
                      "The outcome model of a .kb file with several (by name)");
  command->add_flag("--costs", options->costs,
                    "Minimise total cost (the 'cost' column) instead of the number of tests");
  command->add_flag("--priors", options->priors,
                    "Use the 'prior' row as outcome priors for the policy (default uniform)");
  command->add_flag("--greedy", options->greedy,
                    "Greedy set cover instead of the exact search, for large inputs: within "
                    "1 + 2 ln n of the optimum (n outcomes)");
  command
      ->add_option("--max-nodes", options->max_nodes,
                   "Budget of the exact search, in branch-and-bound nodes: when it runs out the "
                   "best set found is printed as not proven optimal, with a lower bound on the "
                   "optimum (JSON: \"optimal\": false, lower_bound), and the exit code is 0")
      ->transform(IntegerIn(1, std::numeric_limits<int64_t>::max()))
      ->capture_default_str();
  command->add_option("--json", options->json,
                      "Also write the result as JSON to this file (- for stdout; a link is written "
                      "through to its file)");
  command->callback([=] { *exit_code = RunTestsMin(*options); });
}

}  // namespace mend::tools
