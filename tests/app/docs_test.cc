// Every shell command in README.md and docs/*.md runs as written, and the numbers the docs
// quote are what it prints or writes (so the docs cannot drift).
//
// The convention (docs/README: "Commands in the docs"): a code block (indented by 4 spaces, or
// a ``` fence) whose first command starts with `./build/` is run with bash, line by line
// (continuations with a trailing backslash joined), from a scratch directory that links
// configs/, mjcf/ and build/ of this checkout, so `out/...` lands there. HTML comments on the
// lines right before the block steer it:
//   <!-- docs-test: skip REASON -->        not run (other hosts, a scheduler, a long benchmark)
//   <!-- docs-test: set KEY=VALUE -->      appends `--set KEY=VALUE` to each vmsim run/render/
//                                          sweep/check command (shorter runs, e.g. sim.duration)
//   <!-- docs-test: exit N -->             the expected exit code of the last command (default 0)
//   <!-- docs-test: expect TEXT -->        TEXT appears in what the block prints (stdout + stderr)
//   <!-- docs-test: expect-in PATH TEXT --> TEXT appears in the file PATH the block wrote
// Blocks run in document order, README first, then docs/ by name; each file's blocks share
// the scratch directory (a block may use what an earlier one wrote).
// docs/performance.md's benchmark commands take minutes as written and their figures depend
// on the machine (measured, never asserted): its blocks run once, short, with `--seconds` and
// `--repeat` of `vmsim bench` / `vmsim bench-sweep` replaced by 0.05 and 1 (quickBench), so the
// commands stay runnable as written.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;

struct DocBlock {
  std::string file;
  int line = 0;                         // first line of the block (1-based)
  std::vector<std::string> commands;    // continuation lines joined
  std::vector<std::string> directives;  // the docs-test comments before it
};

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trimLeft(const std::string& s) {
  const std::size_t b = s.find_first_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b);
}

// The code blocks of a Markdown file whose first command starts with ./build/.
std::vector<DocBlock> shellBlocks(const std::string& path, const std::string& name) {
  std::vector<std::string> lines;
  std::istringstream in(readAll(path));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<DocBlock> blocks;
  std::size_t i = 0;
  while (i < lines.size()) {
    const bool fence = lines[i].rfind("```", 0) == 0;
    const bool indented = lines[i].rfind("    ", 0) == 0 && (i == 0 || trimLeft(lines[i - 1]).empty());
    if (!fence && !indented) {
      ++i;
      continue;
    }
    DocBlock b;
    b.file = name;
    b.line = static_cast<int>(i + 1);
    for (std::size_t k = i; k-- > 0;) {  // the comments (and blank lines) right before it
      const std::string t = trimLeft(lines[k]);
      if (t.rfind("<!-- docs-test:", 0) == 0)
        b.directives.insert(b.directives.begin(), t);
      else if (!t.empty())
        break;
    }
    std::vector<std::string> body;
    if (fence) {
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) body.push_back(lines[i]);
      ++i;
    } else {
      for (; i < lines.size() && (lines[i].rfind("    ", 0) == 0 || trimLeft(lines[i]).empty()); ++i) {
        body.push_back(lines[i].size() >= 4 ? lines[i].substr(4) : "");
      }
    }
    std::string joined;
    for (const std::string& l : body) {
      const std::string t = trimLeft(l);
      if (!joined.empty()) {
        joined += " " + t;
      } else if (t.empty() || t[0] == '#') {
        continue;
      } else {
        joined = t;
      }
      if (!joined.empty() && joined.back() == '\\') {
        joined.pop_back();
        while (!joined.empty() && joined.back() == ' ') joined.pop_back();
        continue;
      }
      b.commands.push_back(joined);
      joined.clear();
    }
    if (!b.commands.empty() && b.commands.front().rfind("./build/", 0) == 0) blocks.push_back(b);
  }
  return blocks;
}

std::string directiveArg(const std::string& d, const std::string& kind) {
  const std::string head = "<!-- docs-test: " + kind + " ";
  if (d.rfind(head, 0) != 0) return "";
  std::string rest = d.substr(head.size());
  const std::size_t end = rest.rfind("-->");
  rest = rest.substr(0, end);
  while (!rest.empty() && rest.back() == ' ') rest.pop_back();
  return rest;
}

// Adds --set KEY=VALUE to vmsim run/render/sweep/check commands (before a trailing comment).
std::string withSets(const std::string& cmd, const std::vector<std::string>& sets) {
  static const std::regex vmsim_cmd(R"(^\./build/vmsim (run|render|sweep|check) )");
  if (sets.empty() || !std::regex_search(cmd, vmsim_cmd)) return cmd;
  std::string main = cmd, comment;
  const std::size_t hash = cmd.find(" #");
  if (hash != std::string::npos) {
    main = cmd.substr(0, hash);
    while (!main.empty() && main.back() == ' ') main.pop_back();
    comment = cmd.substr(main.size());
  }
  for (const std::string& s : sets) main += " --set " + s;
  return main + comment;
}

// The quick form of a benchmark command: vmsim bench / bench-sweep with --seconds 0.05 (bench)
// and --repeat 1; any other command as it is.
std::string quickBench(const std::string& cmd) {
  static const std::regex bench(R"(^\./build/vmsim (bench|bench-sweep) )"), seconds(R"(--seconds \S+)"),
      repeat(R"(--repeat \S+)");
  std::smatch m;
  if (!std::regex_search(cmd, m, bench)) return cmd;
  std::string q = std::regex_replace(std::regex_replace(cmd, seconds, "--seconds 0.05"), repeat, "--repeat 1");
  if (q.find("--repeat ") == std::string::npos) q += " --repeat 1";
  if (m.str(1) == "bench" && q.find("--seconds ") == std::string::npos) q += " --seconds 0.05";
  return q;
}

void runFile(const std::string& rel, bool quick = false) {
  const std::string source = testing::repoPath("");
  const fs::path scratch = fs::path(::testing::TempDir()) / ("vmsim_docs_" + fs::path(rel).stem().string());
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  for (const char* d : {"configs", "mjcf"}) fs::create_directory_symlink(fs::path(source) / d, scratch / d);
  fs::create_directory_symlink(fs::path(VMSIM_BINARY).parent_path(), scratch / "build");
  const std::vector<DocBlock> blocks = shellBlocks(source + "/" + rel, rel);
  int run = 0;
  for (const DocBlock& b : blocks) {
    std::vector<std::string> sets, expects, expects_in;
    int exit_code = 0;
    bool skip = false;
    for (const std::string& d : b.directives) {
      skip = skip || !directiveArg(d, "skip").empty();
      if (!directiveArg(d, "set").empty()) sets.push_back(directiveArg(d, "set"));
      if (!directiveArg(d, "exit").empty()) exit_code = std::stoi(directiveArg(d, "exit"));
      if (!directiveArg(d, "expect").empty()) expects.push_back(directiveArg(d, "expect"));
      if (!directiveArg(d, "expect-in").empty()) expects_in.push_back(directiveArg(d, "expect-in"));
    }
    if (skip) continue;
    ++run;
    std::string script = "cd '" + scratch.string() + "'";
    for (const std::string& c : b.commands) script += " && { " + withSets(quick ? quickBench(c) : c, sets) + "\n}";
    std::ofstream(scratch / "block.sh") << script << "\n";  // a && b: the exit code of the first failing command
    const testing::CommandResult r = testing::runShell("bash '" + (scratch / "block.sh").string() + "'");
    const std::string where = b.file + ":" + std::to_string(b.line);
    EXPECT_EQ(r.exit_code, exit_code) << where << "\n" << script << "\n" << r.output;
    for (const std::string& e : expects)
      EXPECT_NE(r.output.find(e), std::string::npos) << where << ": expected '" << e << "' in\n" << r.output;
    for (const std::string& e : expects_in) {
      const std::size_t space = e.find(' ');
      const std::string file = e.substr(0, space), text = e.substr(space + 1);
      const std::string content = readAll((scratch / file).string());
      EXPECT_NE(content.find(text), std::string::npos) << where << ": expected '" << text << "' in " << file << "\n"
                                                       << content;
    }
  }
  ::testing::Test::RecordProperty("blocks_run", run);
  EXPECT_GT(run, 0) << rel << ": no command block was run";
  fs::remove_all(scratch);
}

TEST(Docs, ShellBlocksAreFoundWithTheirDirectives) {
  fs::create_directories(::testing::TempDir());  // TEST_TMPDIR may name one not made yet
  const std::string path = ::testing::TempDir() + "/vmsim_docs_parse.md";
  std::ofstream(path)
      << "text\n\n<!-- docs-test: set sim.duration=1 -->\n\n    ./build/vmsim run a.yaml \\\n"
         "      --out x   # note\n    # a comment\n    ./build/vmsim plot x\n\nmore\n\n    vmsim run CONFIG\n\n"
         "```bash\n./build/vmsim check a.yaml\n```\n";
  const std::vector<DocBlock> b = shellBlocks(path, "t.md");
  ASSERT_EQ(b.size(), 2u);
  ASSERT_EQ(b[0].commands.size(), 2u);
  EXPECT_EQ(b[0].commands[0], "./build/vmsim run a.yaml --out x   # note");
  EXPECT_EQ(withSets(b[0].commands[0], {"sim.duration=1"}),
            "./build/vmsim run a.yaml --out x --set sim.duration=1   # note");
  EXPECT_EQ(withSets(b[0].commands[1], {"sim.duration=1"}), "./build/vmsim plot x");
  EXPECT_EQ(quickBench("./build/vmsim bench --seconds 20 --repeat 30 configs/a.yaml"),
            "./build/vmsim bench --seconds 0.05 --repeat 1 configs/a.yaml");
  EXPECT_EQ(quickBench("./build/vmsim bench --tick"), "./build/vmsim bench --tick --repeat 1 --seconds 0.05");
  EXPECT_EQ(quickBench("./build/vmsim bench-sweep s.yaml --repeat 250 --jobs 2"),
            "./build/vmsim bench-sweep s.yaml --repeat 1 --jobs 2");
  EXPECT_EQ(quickBench("./build/vmsim run a.yaml --seconds 20"), "./build/vmsim run a.yaml --seconds 20");
  ASSERT_EQ(b[0].directives.size(), 1u);
  EXPECT_EQ(directiveArg(b[0].directives[0], "set"), "sim.duration=1");
  EXPECT_EQ(b[1].commands, std::vector<std::string>{"./build/vmsim check a.yaml"});
}

// The files the tests below run; every other Markdown file of docs/ must have no command block
// (docs/models.md, docs/architecture.md quote commands in text only), so a new doc with
// commands cannot go untested.
const char* const kRunFiles[] = {"README.md", "docs/render.md", "docs/sweep.md", "docs/vehicles.md"};
// Benchmark commands (minutes each; their figures depend on the machine, so they are measured,
// never asserted): every config or sweep file they name exists, also in skipped blocks, and
// the blocks run in their quick form (BenchmarkDocCommandsRunShort).
const char* const kBenchmarkFiles[] = {"docs/performance.md"};

TEST(Docs, EveryDocWithCommandBlocksIsRun) {
  const std::string source = testing::repoPath("");
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(source) / "docs")) {
    if (e.path().extension() != ".md") continue;
    ++files;
    const std::string rel = "docs/" + e.path().filename().string();
    const bool run = std::find(std::begin(kRunFiles), std::end(kRunFiles), rel) != std::end(kRunFiles);
    const bool bench =
        std::find(std::begin(kBenchmarkFiles), std::end(kBenchmarkFiles), rel) != std::end(kBenchmarkFiles);
    if (bench) {
      for (const auto& block : shellBlocks(e.path().string(), rel)) {
        for (const std::string& command : block.commands) {
          std::istringstream words(command);
          for (std::string w; words >> w;) {
            if (w.rfind("configs/", 0) == 0) {
              EXPECT_TRUE(fs::is_regular_file(fs::path(source) / w)) << rel << ": " << command;
            }
          }
        }
      }
    } else if (!run) {
      EXPECT_TRUE(shellBlocks(e.path().string(), rel).empty())
          << rel << " has ./build/ command blocks: add it to kRunFiles";
    }
  }
  EXPECT_GE(files, 5);
}

// Expands {a,b} alternatives: "core/io/atomic_file.{h,cc}" is core/io/atomic_file.h and .cc.
std::vector<std::string> expandBraces(const std::string& p) {
  const std::size_t open = p.find('{'), close = open == std::string::npos ? open : p.find('}', open);
  if (close == std::string::npos) return {p};
  std::vector<std::string> out;
  const std::string alternatives = p.substr(open + 1, close - open - 1);
  for (std::size_t start = 0;;) {
    const std::size_t comma = alternatives.find(',', start);
    for (const std::string& q :
         expandBraces(p.substr(0, open) + alternatives.substr(start, comma - start) + p.substr(close + 1))) {
      out.push_back(q);
    }
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// Whether a path the docs name is in the repository: a file or a directory, a source named
// without its extension (sweep/sweep_spec), or a glob (tests/core/tasks/*_test.cc) that
// matches a file.
bool repositoryHas(const fs::path& root, const std::string& rel) {
  const std::size_t star = rel.find('*');
  if (star == std::string::npos) {
    return fs::exists(root / rel) || fs::exists(root / (rel + ".h")) || fs::exists(root / (rel + ".cc"));
  }
  const std::size_t slash = rel.rfind('/', star);
  const std::string dir = rel.substr(0, slash);
  if (!fs::is_directory(root / dir)) return false;
  std::string pattern;
  for (const char c : rel.substr(slash + 1)) {
    if (c == '*')
      pattern += "[^/]*";
    else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '-')
      pattern += c;
    else
      pattern += std::string("\\") + c;
  }
  const std::regex glob(pattern);
  for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
    if (std::regex_match(fs::relative(e.path(), root / dir).generic_string(), glob)) return true;
  }
  return false;
}

// The repository paths in README.md and docs/*.md (core/..., sim/..., tests/..., configs/...,
// braces and globs included) exist, so a move or a rename of a file cannot leave the docs
// pointing at nothing. Placeholders are left out: <name>, and all-capital components (NAME.yaml).
TEST(Docs, EveryRepositoryPathTheDocsNameExists) {
  const fs::path root = testing::repoPath("");
  static const std::regex path(
      R"((core|sim|render|sweep|app|bench|tests|scripts|configs|mjcf)/[A-Za-z0-9_./*{},<>-]*)");
  static const std::regex placeholder(R"((^|/)[A-Z][A-Z0-9_]*(\.[a-z]+)?(/|$))");
  std::vector<std::string> files = {"README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs")) {
    if (e.path().extension() == ".md") files.push_back("docs/" + e.path().filename().string());
  }
  int checked = 0;
  for (const std::string& rel : files) {
    std::istringstream in(readAll((root / rel).string()));
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), path); it != std::sregex_iterator(); ++it) {
        const std::size_t at = static_cast<std::size_t>(it->position(0));
        const char before = at > 0 ? line[at - 1] : ' ';
        if (std::isalnum(static_cast<unsigned char>(before)) || std::strchr("_./-", before) != nullptr)
          continue;  // build/tests/..., vmsim/...
        std::string p = it->str(0);
        while (!p.empty() && (p.back() == '.' || p.back() == ',')) p.pop_back();
        if (p.find_first_of("<>") != std::string::npos) continue;
        for (std::string q : expandBraces(p)) {
          while (!q.empty() && (q.back() == '.' || q.back() == ',')) q.pop_back();
          if (std::regex_search(q, placeholder)) continue;
          ++checked;
          EXPECT_TRUE(repositoryHas(root, q))
              << rel << ":" << n << ": " << q << " is not in the repository\n    " << line;
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Docs, ReadmeCommandsRunAsWritten) { runFile("README.md"); }
TEST(Docs, RenderDocCommandsRunAsWritten) { runFile("docs/render.md"); }
TEST(Docs, SweepDocCommandsRunAsWritten) { runFile("docs/sweep.md"); }
TEST(Docs, VehiclesDocCommandsRunAsWritten) { runFile("docs/vehicles.md"); }
TEST(Docs, BenchmarkDocCommandsRunShort) {
  for (const char* rel : kBenchmarkFiles) runFile(rel, /*quick=*/true);
}

}  // namespace
}  // namespace vmsim
