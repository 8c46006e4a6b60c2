// The sequential version of Appendix 2: which test to run next, given test costs and outcome
// priors, so that the expected cost of telling the outcomes apart is least (an optimal
// decision tree), by dynamic programming over sets of candidate outcomes.
#ifndef MEND_RECOVERY_TEST_POLICY_H_
#define MEND_RECOVERY_TEST_POLICY_H_

#include <string>
#include <vector>

#include "recovery/test_matrix.h"

namespace mend::recovery {

// The most outcomes OptimalTestPolicy accepts (its table has 2^n entries).
inline constexpr int kMaxPolicyOutcomes = 16;

// One node of the decision tree: a test with two branches, or a leaf.
struct PolicyNode {
  int test = -1;              // the test to run; -1 at a leaf
  int if_true = -1;           // index of the node after a true result
  int if_false = -1;          // index of the node after a false result
  std::vector<int> outcomes;  // the candidates here (at a leaf: what remains, ascending)
};

struct TestPolicy {
  std::vector<PolicyNode> nodes;  // nodes[0] is the root
  double expected_cost = 0;
};

// The policy of least expected cost (matrix.costs per test run, matrix.priors over the
// outcomes; see WithObjective). The state is the set S of candidates, with the priors
// restricted to S. Test t splits S when it is 1 on one candidate and -1 on another: a true
// result keeps the 1 and 0 candidates, a false one the -1 and 0; a 0 candidate goes either
// way with probability 1/2. A leaf is a set no test splits (one outcome when the matrix is
// sufficient). Ties go to the earlier test. Requires 1 <= n <= kMaxPolicyOutcomes.
TestPolicy OptimalTestPolicy(const TestMatrix& matrix);

// The tree as indented text, e.g. "HAND-ON-OBJECT?\n  true: LEFT-TOUCH\n  false: ...".
std::string FormatTestPolicy(const TestMatrix& matrix, const TestPolicy& policy);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_TEST_POLICY_H_
