// The bad-input catalogue (tests/README.md): every case of cases.txt runs `mend` on one bad file or
// argument set, in a fresh directory, and must be refused at once: exit 2, one line on stderr
// that matches the case's pattern, no stack trace, and the directory exactly as it was (no file
// created, an existing results file byte for byte the same).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace mend::bad_inputs {
namespace {

namespace fs = std::filesystem;

const std::string kCatalogueDir = BAD_INPUTS_DIR;
const std::string kDataDir = MEND_TEST_DATA_DIR;

// One line of cases.txt: `NAME | SETUP | ARGUMENTS | PATTERN`.
struct Case {
  std::string name;
  std::string setup;  // what to make in the directory first (cases.txt explains)
  std::string args;   // mend's arguments, through the shell; @/ is tests/bad_inputs/files/
  std::string pattern;
};

// GoogleTest prints a case by its name (not its bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

std::vector<std::string> Split(const std::string& text, const std::string& separator) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t end; (end = text.find(separator, start)) != std::string::npos;
       start = end + separator.size()) {
    fields.push_back(text.substr(start, end - start));
  }
  fields.push_back(text.substr(start));
  return fields;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// `text` with \n, \r, \t, \s (a space) and \xHH made the bytes they name.
std::string Unescape(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char c = text[++i];
    if (c == 'x' && i + 2 < text.size()) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += c == 'n' ? '\n' : c == 'r' ? '\r' : c == 't' ? '\t' : c == 's' ? ' ' : c;
    }
  }
  return out;
}

std::vector<Case> LoadCases() {
  std::ifstream in(kCatalogueDir + "/cases.txt");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (Trim(line).empty() || Trim(line)[0] == '#') continue;
    // the pattern is the rest of the line: it may hold '|'
    std::vector<std::string> fields;
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
      const size_t bar = line.find('|', start);
      if (bar == std::string::npos) throw std::runtime_error("cases.txt: not 4 fields: " + line);
      fields.push_back(Trim(line.substr(start, bar - start)));
      start = bar + 1;
    }
    cases.push_back({fields[0], fields[1], fields[2], Trim(line.substr(start))});
  }
  return cases;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Everything under `dir`: each path with its kind and, for a regular file, its bytes.
std::map<std::string, std::string> Contents(const fs::path& dir) {
  std::map<std::string, std::string> contents;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (entry.is_fifo()) {
      contents[name] = "(fifo)";
    } else if (entry.is_directory()) {
      contents[name] = "(directory)";
    } else {
      contents[name] = "(file) " + ReadFile(entry.path());
    }
  }
  return contents;
}

// Makes what `setup` names in `dir`, a space-separated list of
//   dir:NAME                   an empty directory
//   fifo:NAME                  a FIFO with no writer
//   file:NAME[:TEXT]           a file of TEXT (escaped; default "results\n"), e.g. a results
//                              file that must be left untouched
//   repeat:NAME:N:TEXT         TEXT N times (huge files, long tokens)
//   nest:NAME:DEPTH:HEAD:TAIL  HEAD, DEPTH '(' and as many ')', TAIL (deep nesting)
//   scene:FILE:OLD:NEW         mjcf/ copied to scene/, OLD replaced by NEW in scene/FILE
void Prepare(const std::string& setup, const fs::path& dir) {
  std::istringstream in(setup);
  for (std::string item; in >> item;) {
    const std::vector<std::string> f = Split(item, ":");
    const fs::path path = dir / f.at(1);
    if (f[0] == "dir") {
      fs::create_directories(path);
    } else if (f[0] == "fifo") {
      ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
    } else if (f[0] == "file") {
      WriteFile(path, f.size() > 2 ? Unescape(f[2]) : "results\n");
    } else if (f[0] == "repeat") {
      std::string text;
      const std::string unit = Unescape(f.at(3));
      for (long i = std::stol(f.at(2)); i > 0; --i) text += unit;
      WriteFile(path, text);
    } else if (f[0] == "nest") {
      const size_t depth = std::stoul(f.at(2));
      WriteFile(path, Unescape(f.at(3)) + std::string(depth, '(') + std::string(depth, ')') +
                          Unescape(f.at(4)));
    } else if (f[0] == "scene") {
      fs::copy(kDataDir + "/mjcf", dir / "scene", fs::copy_options::recursive);
      const fs::path edited = dir / "scene" / f.at(1);
      const std::string before = ReadFile(edited);
      const std::string after = Replace(before, Unescape(f.at(2)), Unescape(f.at(3)));
      ASSERT_NE(before, after) << f[2] << " is not in " << f[1];
      WriteFile(edited, after);
    } else {
      FAIL() << "unknown setup " << item;
    }
  }
}

class BadInputTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    std::string base = (fs::temp_directory_path() / "mend_bad_input_XXXXXX").string();
    ASSERT_NE(::mkdtemp(base.data()), nullptr);
    base_ = base;
    work_ = base_ / "work";
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(base_); }

  fs::path base_;  // holds work_ and the captured output
  fs::path work_;  // mend's working directory: must be left as it was
};

TEST_P(BadInputTest, IsRefusedWithOneLine) {
  const Case& c = GetParam();
  Prepare(c.setup, work_);
  if (HasFatalFailure()) return;
  const std::map<std::string, std::string> before = Contents(work_);
  const std::string args = Replace(c.args, "@/", kCatalogueDir + "/files/");
  // a FIFO read by mistake blocks: the timeout turns that into a failure, not a hang
  const std::string command = "cd '" + work_.string() + "' && timeout 30 '" MEND_BINARY "' " +
                              args + " >'" + (base_ / "stdout").string() + "' 2>'" +
                              (base_ / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string err = ReadFile(base_ / "stderr");
  const std::string out = ReadFile(base_ / "stdout");
  SCOPED_TRACE("mend " + args + "\nstderr: " + err + "stdout: " + out);

  EXPECT_EQ(exit_code, 2);
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "not exactly one line";
  EXPECT_LT(err.size(), 1000u) << "a long token or the whole input echoed";
  EXPECT_TRUE(std::regex_search(err, std::regex(c.pattern))) << "does not match: " << c.pattern;
  EXPECT_EQ(err.find("internal error"), std::string::npos);
  EXPECT_EQ(err.find("terminate"), std::string::npos);
  // nothing on stdout but `mend check`'s count of errors: refused before any work
  EXPECT_TRUE(out.empty() || std::regex_match(out, std::regex("mend check: \\d+ errors? in \\d+ "
                                                              "files?\n")))
      << out;
  EXPECT_EQ(Contents(work_), before) << "the directory changed";
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputTest, ::testing::ValuesIn(LoadCases()), CaseName);

}  // namespace
}  // namespace mend::bad_inputs
