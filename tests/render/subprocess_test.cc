#include "render/subprocess.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vmsim::render {
namespace {

TEST(FindExecutable, FindsShellAndNotNonsense) {
  EXPECT_FALSE(findExecutable("sh").empty());
  EXPECT_TRUE(findExecutable("vmsim-no-such-program-xyz").empty());
}

TEST(Subprocess, FeedsStdinAndReportsExitStatusAndStderr) {
  Subprocess child({"sh", "-c", "read x; echo \"got $x\" >&2; exit 3"}, "test");
  const std::string line = "hello\n";
  EXPECT_TRUE(child.writeAll(line.data(), line.size()));
  EXPECT_EQ(child.wait(), 3);
  EXPECT_EQ(child.stderrText(), "got hello");
}

TEST(Subprocess, WritingToAnExitedChildFailsWithoutKillingUs) {
  Subprocess child({"true"}, "test");
  std::vector<char> big(1 << 20, 'x');
  bool ok = true;
  for (int i = 0; i < 8 && ok; ++i) ok = child.writeAll(big.data(), big.size());
  EXPECT_FALSE(ok);  // EPIPE, no SIGPIPE death
  EXPECT_EQ(child.wait(), 0);
}

TEST(Subprocess, MissingProgramIsAClearError) {
  try {
    Subprocess child({"vmsim-no-such-program-xyz"}, "do a thing");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vmsim-no-such-program-xyz"), std::string::npos) << what;
    EXPECT_NE(what.find("do a thing"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace vmsim::render
