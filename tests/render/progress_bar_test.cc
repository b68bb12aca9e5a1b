#include "render/progress_bar.h"

#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

namespace vmsim::render {
namespace {

std::string drain(int fd) {
  std::string out;
  char buffer[4096];
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, 50) > 0 && (p.revents & POLLIN)) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

TEST(ProgressBar, FormatsBarPercentCountAndEta) {
  EXPECT_EQ(ProgressBar::formatLine("render", 5, 10, 10.0, 10), "render [#####-----]  50%  5/10  ETA 0:10");
  EXPECT_EQ(ProgressBar::formatLine("", 0, 4, 1.0, 4), "[----]   0%  0/4  ETA --:--");
  EXPECT_EQ(ProgressBar::formatLine("sweep", 3, 3, 3725.0, 3, true), "sweep [###] 100%  3/3  took 1:02:05");
}

TEST(ProgressBar, SilentWhenOutputIsNotATerminal) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  {
    ProgressBar bar(10, "quiet", fds[1]);
    EXPECT_FALSE(bar.enabled());
    for (long i = 0; i <= 10; ++i) bar.update(i);
    bar.finish();
  }
  close(fds[1]);
  EXPECT_EQ(drain(fds[0]), "");
  close(fds[0]);
}

TEST(ProgressBar, DrawsOnATerminalAndEndsTheLine) {
  // A pseudo-terminal needs /dev/ptmx and a mounted /dev/pts, which minimal containers lack.
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) GTEST_SKIP() << "no pseudo-terminal: posix_openpt failed (" << std::strerror(errno) << ")";
  const char* name = grantpt(master) == 0 && unlockpt(master) == 0 ? ptsname(master) : nullptr;
  const int slave = name ? open(name, O_RDWR | O_NOCTTY) : -1;
  if (slave < 0) {
    const std::string why = std::strerror(errno);
    close(master);
    GTEST_SKIP() << "no pseudo-terminal: cannot open the pty slave (" << (name ? name : "no /dev/pts name") << ": "
                 << why << ")";
  }
  {
    ProgressBar bar(4, "frames", slave);
    EXPECT_TRUE(bar.enabled());
    bar.update(4);
    bar.finish();
    bar.finish();  // idempotent
  }
  const std::string out = drain(master);
  EXPECT_NE(out.find("frames ["), std::string::npos) << out;
  EXPECT_NE(out.find("100%  4/4  took"), std::string::npos) << out;
  EXPECT_EQ(out.find("took"), out.rfind("took")) << "finish() drew twice: " << out;
  EXPECT_NE(out.find('\n'), std::string::npos);
  close(slave);
  close(master);
}

}  // namespace
}  // namespace vmsim::render
