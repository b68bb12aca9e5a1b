# app: the thin CLI. Commands parse, load, call the library, and map errors to exit codes.
add_library(vmsim_app STATIC
  bench_page.cc
  cmd_bench.cc
  cmd_bench_sweep.cc
  cmd_check.cc
  cmd_inspect.cc
  cmd_merge.cc
  cmd_mjcf.cc
  cmd_render.cc
  cmd_replay.cc
  cmd_run.cc
  cmd_schema.cc
  cmd_sweep.cc
  guarded_command.cc
  inspect_report.cc
  keyframes_export.cc
  render_args.cc
  replay_paths.cc
  run_report.cc
  sweep_outputs.cc
  sweep_report.cc
)
target_link_libraries(vmsim_app PUBLIC vmsim_sweep vmsim_bench vmsim_render CLI11::CLI11 PRIVATE vmsim_warnings)
if(TARGET vmsim_bench_kdl)
  target_link_libraries(vmsim_app PUBLIC vmsim_bench_kdl)  # vmsim bench --tick compares with KDL
endif()
add_executable(vmsim main.cc)
target_link_libraries(vmsim PRIVATE vmsim_app vmsim_warnings)
set_target_properties(vmsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
