#include "tools/campaign/pictures/failure_tree_files.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "recovery/failure_tree_dot.h"
#include "tools/campaign/io/atomic_file.h"

namespace mend::campaign {

std::vector<std::string> WriteFailureTreeFiles(const recovery::FailureTree& tree,
                                               const recovery::Explanation* chosen,
                                               const std::string& dot_path) {
  WriteFileAtomically(dot_path, recovery::FailureTreeToDot(tree, chosen));
  std::vector<std::string> written{dot_path};
  static const bool have_dot = std::system("command -v dot >/dev/null 2>&1") == 0;
  if (!have_dot) return written;
  const std::string svg = std::filesystem::path(dot_path).replace_extension(".svg").string();
  const std::string temp = svg + ".tmp";
  const std::string command = "dot -Tsvg '" + dot_path + "' -o '" + temp + "' 2>/dev/null";
  if (std::system(command.c_str()) == 0 && std::rename(temp.c_str(), svg.c_str()) == 0) {
    written.push_back(svg);
  } else {
    std::remove(temp.c_str());
  }
  return written;
}

}  // namespace mend::campaign
