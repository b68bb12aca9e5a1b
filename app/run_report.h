// The short human summary printed after a run (and after a render).
#pragma once

#include <ostream>
#include <string>

#include "app/render_args.h"
#include "core/config/config.h"
#include "sim/experiment.h"

namespace vmsim::app {

void printRunReport(std::ostream& out, const Config& config, const RunResult& r, const std::string& out_dir);

// The run's warnings, one per line, each once (nothing when there are none).
void printWarnings(std::ostream& out, const std::vector<RunWarning>& warnings);

// What `vmsim render` adds after printRunReport: the frames written (at fps, of `size`) and
// where (`written`), and the figures written (`plots`: "" = none).
void printRenderReport(std::ostream& out, long frames, double fps, FrameSize size, const std::string& written,
                       const std::string& plots);

}  // namespace vmsim::app
