// Tests that need an external program (ffmpeg, ffprobe, gnuplot) skip with the reason where
// it is not on PATH, never fail: scripts/install-deps.sh installs them, a minimal machine may not.
#pragma once

#include <gtest/gtest.h>

#include "render/subprocess.h"

// In a test body (or a fixture's SetUp): skips the test unless `program` is on PATH.
#define VMSIM_SKIP_WITHOUT(program, package)                                           \
  if (::vmsim::render::findExecutable(program).empty())                                \
  GTEST_SKIP() << "'" << (program) << "' is not on PATH (Debian package " << (package) \
               << "; scripts/install-deps.sh installs it)"
