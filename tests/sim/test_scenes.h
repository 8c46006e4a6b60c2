// Paths of the shipped scenes for the sim tests.
#ifndef MEND_TESTS_SIM_TEST_SCENES_H_
#define MEND_TESTS_SIM_TEST_SCENES_H_

#include <string>

namespace mend::sim::testing {

inline std::string MjcfPath(const std::string& file) {
  return std::string(MEND_TEST_DATA_DIR) + "/mjcf/" + file;
}

inline std::string TestDataPath(const std::string& file) {
  return std::string(MEND_TEST_DATA_DIR) + "/tests/sim/data/" + file;
}

}  // namespace mend::sim::testing

#endif  // MEND_TESTS_SIM_TEST_SCENES_H_
