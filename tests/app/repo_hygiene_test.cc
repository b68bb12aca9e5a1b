// The docs, the sources, the tests and the scripts speak of the product only (history lives
// in git): no development-round words ("stop N", "round N", "issue N", the session or the
// change a text was written in), no paths of a developer's machine (absolute paths under
// work, root or home), and in README.md and docs/ no commit hashes. A hit fails with its
// file:line and the line.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/cli_test_support.h"
#include "tests/repo_path.h"
#include "tests/required_tools.h"

namespace vmsim::hygiene_test {
namespace {

namespace fs = std::filesystem;

struct Rule {
  const char* what;
  std::regex pattern;
  bool docs_only;  // only README.md and docs/*.md
};

// The patterns are spelled so that this file does not match them itself.
const std::vector<Rule>& rules() {
  static const std::vector<Rule> r = {
      {"development-round word", std::regex(R"(\b(stops?|rounds?|issues?)\s+#?[0-9]+\b)", std::regex::icase), false},
      {"development-round word", std::regex(R"(\bthis\s+session\b)", std::regex::icase), false},
      {"development-round word",
       std::regex(R"(\b(before|after)\s+this\s+(change|commit|stop|round|session)\b)", std::regex::icase), false},
      {"machine path", std::regex(R"((^|[^A-Za-z0-9_.~-])/(work|root|home)/)"), false},
      // A hexadecimal word of 7-40 characters with a digit and a letter: a commit hash.
      {"commit hash", std::regex(R"(\b(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b)", std::regex::icase), true},
  };
  return r;
}

// The hits of one line, as "what: matched text".
std::vector<std::string> lineHits(const std::string& line, bool is_doc) {
  std::vector<std::string> hits;
  for (const Rule& rule : rules()) {
    if (rule.docs_only && !is_doc) continue;
    std::smatch m;
    if (std::regex_search(line, m, rule.pattern)) hits.push_back(std::string(rule.what) + ": '" + m.str(0) + "'");
  }
  return hits;
}

bool isText(const std::string& content) { return content.find('\0') == std::string::npos; }

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// README.md, docs/*.md, the top-level CMakeLists.txt and every text file under the source,
// test, script, config and model directories, relative to the repository root.
std::vector<std::string> checkedFiles(const fs::path& root) {
  std::vector<std::string> files = {"README.md", "CMakeLists.txt"};
  for (const auto& e : fs::directory_iterator(root / "docs")) {
    if (e.path().extension() == ".md") files.push_back("docs/" + e.path().filename().string());
  }
  for (const char* dir : {"app", "core", "sim", "sweep", "render", "bench", "python", "examples", "tests", "scripts",
                          "cmake", "configs", "mjcf", ".ci"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> hitsIn(const fs::path& root, const std::string& rel) {
  const std::string content = readAll(root / rel);
  std::vector<std::string> hits;
  if (!isText(content)) return hits;
  const bool is_doc = rel == "README.md" || (rel.rfind("docs/", 0) == 0 && fs::path(rel).extension() == ".md");
  std::istringstream in(content);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    for (const std::string& h : lineHits(line, is_doc))
      hits.push_back(rel + ":" + std::to_string(n) + ": " + h + "\n    " + line);
  }
  return hits;
}

TEST(Hygiene, TheRulesFindRoundWordsPathsAndHashesAndLeaveProductTextAlone) {
  // Assembled from pieces so that this file holds none of them whole.
  const std::string work = std::string("/wo") + "rk/", root = std::string("/ro") + "ot/",
                    home = std::string("/ho") + "me/";
  for (const std::string& bad :
       {std::string("as measured at st") + "op 12", std::string("Ro") + "und 3 of the figures",
        std::string("fixed by is") + "sue 13", std::string("(is") + "sues #8)",
        std::string("measured this ses") + "sion", std::string("the log bef") + "ore this change",
        "scripts/x.sh " + work + "ref/vmsim", "cd " + root + "src", "`" + home + "me/vmsim`"}) {
    EXPECT_FALSE(lineHits(bad, false).empty()) << bad;
  }
  EXPECT_FALSE(lineHits(std::string("main before (01063") + "b6)", true).empty());
  EXPECT_TRUE(lineHits(std::string("main before (01063") + "b6)", false).empty())
      << "hashes are checked in the docs only";
  EXPECT_TRUE(lineHits("const char* digits = \"0123456789abcdef\";", false).empty())
      << "a hexadecimal constant in a source";
  for (const char* good : {"std::round(2.5) stops at the next control tick", "cp ../work/shards.sh .",
                           "the issue is the step size", "1000000 steps", "FNV-1a, 64 bit", "`0.1.0-g1ef6844-dirty`",
                           "seeds/001_27076bae9ab2a688.txt", "--out /tmp/x", "a round trip, 2 decimals", "deadbeef"}) {
    EXPECT_TRUE(lineHits(good, true).empty()) << good;
  }
}

TEST(Hygiene, DocsSourcesTestsAndScriptsHaveNoRoundWordsMachinePathsOrHashes) {
  const fs::path root = testing::repoPath("");
  const std::vector<std::string> files = checkedFiles(root);
  ASSERT_GT(files.size(), 100u) << "the repository was not found at " << root;
  std::string report;
  int hits = 0;
  for (const std::string& rel : files) {
    for (const std::string& h : hitsIn(root, rel)) {
      report += h + "\n";
      ++hits;
    }
  }
  EXPECT_EQ(hits, 0) << "the product speaks of the product only (history lives in git):\n" << report;
}

// No function (lambdas included) over 80 lines in app/ core/ sim/ sweep/ render/ bench/, as
// scripts/long-functions.sh counts them (Universal Ctags).
TEST(Hygiene, NoFunctionIsLongerThan80Lines) {
  const testing::CommandResult r = testing::runShell(testing::repoPath("scripts/long-functions.sh") + " 2>&1");
  if (r.exit_code == 77) GTEST_SKIP() << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Every C++ source is as clang-format (.clang-format: Google style, 120 columns) writes it.
TEST(Hygiene, SourcesAreClangFormatted) {
  VMSIM_SKIP_WITHOUT("clang-format", "clang-format");
  const std::string root = testing::repoPath("");
  const testing::CommandResult r = testing::runShell(
      "cd " + root +
      " && find app core sim sweep render bench tests python -name '*.cc' -o -name '*.h' 2>/dev/null | "
      "xargs clang-format --dry-run --Werror 2>&1 | grep -m 20 'error:'");
  EXPECT_TRUE(r.output.empty()) << "not clang-formatted (clang-format -i FILE):\n" << r.output;
}

}  // namespace
}  // namespace vmsim::hygiene_test
