# bench: speed figures (measured, never asserted in tests; figures in docs/). The run and
# sweep benchmarks back `vmsim bench` / `vmsim bench-sweep`; vmsim_render_bench is its own tool.
add_library(vmsim_bench STATIC
  loop_bench.cc
  sweep_bench.cc
  tick_bench.cc
)
target_link_libraries(vmsim_bench PUBLIC vmsim_sweep PRIVATE vmsim_warnings)

# The KDL comparison builds only when Orocos KDL is installed
# (liborocos-kdl-dev, scripts/install-deps.sh: a benchmark-only dependency); vmsim bench
# --tick then prints it.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_library(vmsim_bench_kdl STATIC kdl_tick_comparison.cc)
  target_link_libraries(vmsim_bench_kdl PUBLIC vmsim_bench ${orocos_kdl_LIBRARIES} PRIVATE vmsim_warnings)
  target_compile_definitions(vmsim_bench_kdl PUBLIC VMSIM_HAVE_KDL=1)
  message(STATUS "Orocos KDL found: vmsim bench --tick compares the controller tick with KDL's")
else()
  message(STATUS "Orocos KDL not found: vmsim bench without the KDL comparison")
endif()

# Render/encode throughput benchmark (figures in docs/render.md).
add_executable(vmsim_render_bench render_bench_main.cc)
target_link_libraries(vmsim_render_bench PRIVATE vmsim_render vmsim_warnings)

# The start-up baseline of vmsim bench --all: a bare program that loads a model with MuJoCo.
add_executable(vmsim_bare_load bare_load_main.cc)
target_link_libraries(vmsim_bare_load PRIVATE mujoco::mujoco vmsim_warnings)
