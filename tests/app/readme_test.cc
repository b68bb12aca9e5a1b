// The README's config reference is the schema itself (scripts/update-readme-schema.sh).
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/app/cli_test_support.h"

namespace vmsim {
namespace {

TEST(Readme, ConfigReferenceEqualsTheSchema) {
  std::ifstream in(testing::repoPath("README.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string begin = "<!-- schema:begin -->\n", end = "<!-- schema:end -->";
  const size_t b = text.find(begin), e = text.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string section = text.substr(b + begin.size(), e - b - begin.size());
  const auto r = testing::runVmsim("schema");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(section, r.output) << "README.md is out of date: run scripts/update-readme-schema.sh";
}

}  // namespace
}  // namespace vmsim
