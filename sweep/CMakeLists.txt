# sweep: many runs of the experiment pipeline with keys overridden (orchestration, not
# simulation): spec, worker threads, results table, merge of shards. app -> sweep -> sim -> core.
add_library(vmsim_sweep STATIC
  sweep.cc
  sweep_merge.cc
  sweep_metrics.cc
  sweep_results.cc
  sweep_runner.cc
  sweep_spec.cc
)
target_link_libraries(vmsim_sweep PUBLIC vmsim_sim PRIVATE vmsim_warnings)
