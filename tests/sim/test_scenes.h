// Paths of the shipped scenes for the sim tests.
#ifndef MEND_TESTS_SIM_TEST_SCENES_H_
#define MEND_TESTS_SIM_TEST_SCENES_H_

#include <stdexcept>
#include <string>

#include "core/knowledge_loader.h"

namespace mend::sim::testing {

inline std::string MjcfPath(const std::string& file) {
  return std::string(MEND_TEST_DATA_DIR) + "/mjcf/" + file;
}

inline std::string TestDataPath(const std::string& file) {
  return std::string(MEND_TEST_DATA_DIR) + "/tests/sim/data/" + file;
}

// The shipped knowledge (core/knowledge/), loaded once per test binary.
inline const core::Knowledge& ShippedKnowledge() {
  static const core::Knowledge* knowledge = [] {
    auto loaded = core::LoadDefaultKnowledge(MEND_TEST_DATA_DIR);
    if (!loaded.ok()) throw std::runtime_error("the shipped knowledge does not load");
    return new core::Knowledge(std::move(*loaded.value));
  }();
  return *knowledge;
}

}  // namespace mend::sim::testing

#endif  // MEND_TESTS_SIM_TEST_SCENES_H_
