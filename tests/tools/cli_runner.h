// Runs the built mend binary and captures its exit code and output, for CLI tests.
#ifndef MEND_TESTS_TOOLS_CLI_RUNNER_H_
#define MEND_TESTS_TOOLS_CLI_RUNNER_H_

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mend::tools::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// A GoogleTest parameter name for a scenario name: "moa-left-touch" -> "moa_left_touch".
struct ScenarioParamName {
  template <typename Info>
  std::string operator()(const Info& info) const {
    std::string name = info.param.scenario;
    for (char& c : name) c = c == '-' ? '_' : c;
    return name;
  }
};

// Runs `mend ARGS` through the shell from directory `cwd`; with `search_data_dir`, without
// MEND_DATA_DIR (which CTest sets), so the binary must find its files itself.
inline CliResult RunMend(const std::string& args, const std::string& cwd = "/tmp",
                         bool search_data_dir = false) {
  std::string command = "cd '" + cwd + "' && " + (search_data_dir ? "env -u MEND_DATA_DIR " : "") +
                        "'" MEND_BINARY "' " + args + " 2>&1";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// The bytes of the file at `path` ("" when it cannot be read).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// An empty folder of its own for this process: TMPDIR/mend_NAME_PID, emptied if it was there.
inline std::string FreshTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mend_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace mend::tools::testing

#endif  // MEND_TESTS_TOOLS_CLI_RUNNER_H_
