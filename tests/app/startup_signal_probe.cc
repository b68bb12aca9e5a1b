// Preloaded into vmsim (LD_PRELOAD) by Cli.ASignalWhileTheLibrariesStartExits130: raises SIGINT
// from a shared library's constructor, before main, as a Ctrl-C in vmsim's first milliseconds
// arrives while the libraries start.
#include <csignal>

namespace {

__attribute__((constructor)) void raiseSigintWhileTheLibrariesStart() { std::raise(SIGINT); }

}  // namespace
