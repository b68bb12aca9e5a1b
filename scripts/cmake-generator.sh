# Sourced by scripts/build.sh and scripts/test-sanitizers.sh: sets generator=(-G Ninja) for a
# build directory not configured yet ($1, default build) when ninja is installed, else ().
# CMake refuses to switch the generator of an existing build directory, so one configured
# with Make stays with Make.
generator=()
if [ ! -f "${1:-build}/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
