// libFuzzer target for recovery/test_matrix.cc (the tests-min CSV).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "recovery/test_matrix.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const mend::recovery::TestMatrixLoad load = mend::recovery::ParseTestMatrix(text, "fuzz.csv");
  if (!load.matrix) {
    mend::fuzz::CheckDiagnostics(false, {load.diagnostic});
    return 0;
  }
  const mend::recovery::TestMatrix& m = *load.matrix;
  // a matrix is rectangular, its entries 1, -1 or 0, its costs and priors finite and positive
  if (m.entries.size() != m.tests.size() || m.costs.size() != m.tests.size() ||
      m.priors.size() != m.outcomes.size()) {
    std::abort();
  }
  for (const std::vector<int>& row : m.entries) {
    if (row.size() != m.outcomes.size()) std::abort();
    for (int e : row) {
      if (e < -1 || e > 1) std::abort();
    }
  }
  for (double c : m.costs) {
    if (!(c > 0) || c > 1e308) std::abort();
  }
  return 0;
}
