// vmsim export's MJCF keyframes: a <mujoco><keyframe> file with one <key> (time, qpos, mocap
// pose) per --every seconds of a logged run and its last row, written so that MuJoCo loads it:
// every key's name unique ("t=0.500", more digits where ticks are closer than 1 ms), only
// finite values (a row with a non-finite state, as a diverged run's last one, is left out and
// counted), and an XML comment that stays a comment whatever the paths hold.
#pragma once

#include <string>

#include "render/log_replay.h"

namespace vmsim::app {

struct KeyframesXml {
  std::string xml;
  long keys = 0;
  long non_finite = 0;          // rows due a key but left out: their state is not finite
  double first_non_finite = 0;  // [s] t of the first of them
};

// every [s] between keys; 0: every logged tick. `run_dir` and `file_name` go into the comment.
KeyframesXml keyframesXml(render::LoggedRun& run, double every, const std::string& run_dir,
                          const std::string& file_name);

// --every's text as seconds: throws ConfigError "--every TEXT: ..." unless it is a decimal
// number, finite, 0 <= every <= 1e6.
double parseKeyInterval(const std::string& text);

}  // namespace vmsim::app
