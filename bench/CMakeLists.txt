# bench: speed figures (measured, never asserted in tests; figures in docs/). The run and
# sweep benchmarks back `vmsim bench` / `vmsim bench-sweep`; vmsim_render_bench is its own tool.
add_library(vmsim_bench STATIC
  run_bench.cc
  sweep_bench.cc
)
target_link_libraries(vmsim_bench PUBLIC vmsim_sweep PRIVATE vmsim_warnings)

# Render/encode throughput benchmark (figures in docs/render.md).
add_executable(vmsim_render_bench render_bench_main.cc)
target_link_libraries(vmsim_render_bench PRIVATE vmsim_render vmsim_warnings)
