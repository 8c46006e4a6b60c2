#include "recovery/test_policy.h"

#include <bit>
#include <cstdint>
#include <stdexcept>

namespace mend::recovery {
namespace {

constexpr double kEpsilon = 1e-12;

// Memoised expected cost and best test for every set of candidates reached.
class PolicySolver {
 public:
  explicit PolicySolver(const TestMatrix& matrix) : matrix_(matrix) {
    const int n = matrix.NumOutcomes();
    cost_.assign(size_t{1} << n, -1);
    best_test_.assign(size_t{1} << n, -1);
    for (int t = 0; t < matrix.NumTests(); ++t) {
      uint32_t ones = 0, minus = 0;
      for (int o = 0; o < n; ++o) {
        if (matrix.entries[t][o] == 1) ones |= 1u << o;
        if (matrix.entries[t][o] == -1) minus |= 1u << o;
      }
      ones_.push_back(ones);
      minus_.push_back(minus);
    }
  }

  // The least expected cost of resolving `set`.
  double Cost(uint32_t set);

  int BestTest(uint32_t set) const { return best_test_[set]; }
  uint32_t TrueBranch(int t, uint32_t set) const { return set & ~minus_[t]; }
  uint32_t FalseBranch(int t, uint32_t set) const { return set & ~ones_[t]; }

 private:
  double Mass(uint32_t set) const {
    double mass = 0;
    for (int o = 0; o < matrix_.NumOutcomes(); ++o) {
      if ((set >> o) & 1) mass += matrix_.priors[o];
    }
    return mass;
  }

  const TestMatrix& matrix_;
  std::vector<uint32_t> ones_, minus_;  // per test, the outcomes where it is 1 / -1
  std::vector<double> cost_;            // per set; -1 until computed
  std::vector<int> best_test_;          // per set; -1 for a leaf
};

double PolicySolver::Cost(uint32_t set) {
  if (cost_[set] >= 0) return cost_[set];
  double best = 0;
  int best_test = -1;
  for (int t = 0; t < matrix_.NumTests(); ++t) {
    uint32_t ones = set & ones_[t], minus = set & minus_[t];
    if (ones == 0 || minus == 0) continue;  // t does not split the set
    uint32_t zeros = set & ~ones & ~minus;
    double p_true = (Mass(ones) + 0.5 * Mass(zeros)) / Mass(set);
    double cost = matrix_.costs[t] + p_true * Cost(TrueBranch(t, set)) +
                  (1 - p_true) * Cost(FalseBranch(t, set));
    if (best_test < 0 || cost < best - kEpsilon) {
      best = cost;
      best_test = t;
    }
  }
  cost_[set] = best;
  best_test_[set] = best_test;
  return best;
}

// Appends the subtree for `set` to `policy` and returns its index.
int BuildTree(PolicySolver* solver, uint32_t set, int n, TestPolicy* policy) {
  int index = static_cast<int>(policy->nodes.size());
  policy->nodes.emplace_back();
  for (int o = 0; o < n; ++o) {
    if ((set >> o) & 1) policy->nodes[index].outcomes.push_back(o);
  }
  solver->Cost(set);
  int t = solver->BestTest(set);
  if (t < 0) return index;
  int if_true = BuildTree(solver, solver->TrueBranch(t, set), n, policy);
  int if_false = BuildTree(solver, solver->FalseBranch(t, set), n, policy);
  policy->nodes[index].test = t;
  policy->nodes[index].if_true = if_true;
  policy->nodes[index].if_false = if_false;
  return index;
}

std::string OutcomeList(const TestMatrix& matrix, const std::vector<int>& outcomes) {
  std::string text;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    text += (i == 0 ? "" : ", ") + matrix.outcomes[outcomes[i]];
  }
  return outcomes.size() == 1 ? text : "{" + text + "} (no test tells these apart)";
}

void FormatNode(const TestMatrix& matrix, const TestPolicy& policy, int index, int depth,
                std::string* text) {
  const PolicyNode& node = policy.nodes[index];
  if (node.test < 0) {
    *text += OutcomeList(matrix, node.outcomes) + "\n";
    return;
  }
  const std::string indent(2 * (depth + 1), ' ');
  *text += matrix.tests[node.test] + "?\n";
  *text += indent + "true:  ";
  FormatNode(matrix, policy, node.if_true, depth + 1, text);
  *text += indent + "false: ";
  FormatNode(matrix, policy, node.if_false, depth + 1, text);
}

}  // namespace

TestPolicy OptimalTestPolicy(const TestMatrix& matrix) {
  const int n = matrix.NumOutcomes();
  if (n < 1 || n > kMaxPolicyOutcomes) {
    throw std::invalid_argument("OptimalTestPolicy: " + std::to_string(n) + " outcomes; 1 to " +
                                std::to_string(kMaxPolicyOutcomes) + " supported");
  }
  PolicySolver solver(matrix);
  uint32_t all = (1u << n) - 1;
  TestPolicy policy;
  policy.expected_cost = solver.Cost(all);
  BuildTree(&solver, all, n, &policy);
  return policy;
}

std::string FormatTestPolicy(const TestMatrix& matrix, const TestPolicy& policy) {
  std::string text;
  FormatNode(matrix, policy, 0, 0, &text);
  return text;
}

}  // namespace mend::recovery
