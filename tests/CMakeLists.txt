# One test binary per layer; each tests/<layer>/<file>_test.cc mirrors <layer>/<file>.cc.
set(VMSIM_TEST_DEFS VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VMSIM_BINARY="$<TARGET_FILE:vmsim>")
# The tests' own code is compiled at -O1 in a Release build (the code under test keeps -O3):
# a test translation unit compiles in half the time (gtest's macros at -O3 were the slowest
# part of a fresh CI build), and the tests' arithmetic (reference values, finite differences)
# is the same at either level (no FMA contraction on the x86-64 baseline, no -ffast-math).
# The sanitizer build sets -O0 here (scripts/test-sanitizers.sh): 2.2x faster to compile
# under ASan than -O1; the code under test keeps its own level.
set(VMSIM_TEST_COMPILE_OPTIONS "$<$<CONFIG:Release>:-O1>" CACHE STRING
    "Compile options of the test binaries' own sources (the libraries under test keep theirs)")
set(VMSIM_TEST_OPT ${VMSIM_TEST_COMPILE_OPTIONS})

# vmsim_add_test_binary(<layer> <test sources...>): <layer>_tests linked against vmsim_<layer>.
function(vmsim_add_test_binary layer)
  add_executable(${layer}_tests ${ARGN})
  target_link_libraries(${layer}_tests PRIVATE vmsim_${layer} GTest::gtest_main vmsim_warnings)
  target_compile_options(${layer}_tests PRIVATE ${VMSIM_TEST_OPT})
  target_compile_definitions(${layer}_tests PRIVATE ${VMSIM_TEST_DEFS})
  if(layer STREQUAL "app")
    add_dependencies(${layer}_tests vmsim)  # app tests run the binary
  endif()
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

vmsim_add_test_binary(core
  core/io/abort_cleanup_test.cc
  core/io/atomic_file_test.cc
  core/choices_test.cc
  core/config/config_test.cc
  core/io/csv_row_writer_test.cc
  core/io/pooled_thread_test.cc
  core/kinematics/dh_test.cc
  core/config/effective_config_test.cc
  core/kinematics/floating_base_kinematics_test.cc
  core/kinematics/geometric_jacobian_test.cc
  core/solvers/jacobian_measures_test.cc
  core/control/joint_limit_guard_test.cc
  core/control/joint_ranges_test.cc
  core/io/output_lock_test.cc
  core/control/rate_controller_test.cc
  core/control/resolved_rate_test.cc
  core/kinematics/rotation_test.cc
  core/config/run_size_test.cc
  core/solvers/singular_values_test.cc
  core/solvers/tracked_extremes_test.cc
  core/solvers/solver_test.cc
  core/control/target_test.cc
  core/control/task_priority_test.cc
  core/tasks/ee_task_test.cc
  core/tasks/joint_limits_task_test.cc
  core/tasks/manipulability_task_test.cc
  core/tasks/posture_task_test.cc
  core/tasks/vehicle_attitude_task_test.cc
  core/tasks/vehicle_heading_task_test.cc
  core/kinematics/task_space_test.cc
  core/io/text_file_test.cc
  core/control/tracking_metrics_test.cc
  core/kinematics/unicycle_test.cc
  core/kinematics/vehicle_pose_test.cc
  core/control/thrust_allocation_test.cc
  core/control/velocity_limits_test.cc
  core/config/yaml_text_test.cc
  core/config/yaml_emit_test.cc
)

vmsim_add_test_binary(sim
  sim/drives/arm_drive_test.cc
  sim/vehicles/buoyancy_test.cc
  sim/controller_setup_test.cc
  sim/arm_reach_test.cc
  sim/clearance_guard_test.cc
  sim/distance_sensors_test.cc
  sim/experiment_inequality_test.cc
  sim/experiment_tasks_test.cc
  sim/experiment_stepping_test.cc
  sim/experiment_test.cc
  sim/vehicles/floating_base_test.cc
  sim/vehicles/thrusters_test.cc
  sim/drives/mass_matrix_rows_test.cc
  sim/model/mjcf_from_dh_test.cc
  sim/model/actuator_inventory_test.cc
  sim/model/drive_plan_test.cc
  sim/model/end_effector_test.cc
  sim/model/include_tree_test.cc
  sim/model/keyframe_test.cc
  sim/model/kinematic_chain_test.cc
  sim/model/library_arms_test.cc
  sim/model/load_error_test.cc
  sim/model/mjcf_compat_test.cc
  sim/model/model_file_test.cc
  sim/model/model_cache_test.cc
  sim/model/model_joint_ranges_test.cc
  sim/model/model_numbers_test.cc
  sim/model/urdf_check_test.cc
  sim/model/urdf_meshes_test.cc
  sim/plant_test.cc
  sim/run_health_test.cc
  sim/planar_workspace_test.cc
  sim/log/run_log_test.cc
  sim/step_input_recorder_test.cc
  sim/vehicles/vehicle_test.cc
  sim/vehicles/wheeled_base_test.cc
)

vmsim_add_test_binary(sweep
  sweep/sweep_metrics_test.cc
  sweep/sweep_results_test.cc
  sweep/sweep_runner_test.cc
  sweep/sweep_spec_test.cc
  sweep/sweep_theory_test.cc
)

vmsim_add_test_binary(render
  render/camera_test.cc
  render/osmesa_context_test.cc
  render/path_plot_test.cc
  render/plots_test.cc
  render/png_writer_test.cc
  render/progress_bar_test.cc
  render/render_observer_test.cc
  render/run_plots_test.cc
  render/scene_renderer_test.cc
  render/study_plots_test.cc
  render/subprocess_test.cc
  render/video_sink_test.cc
  render/framing_test.cc
  render/urdf_scene_test.cc
)

# Compiled on their own: their test helpers' names repeat those of other render tests.
set_source_files_properties(render/framing_test.cc render/urdf_scene_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

vmsim_add_test_binary(app
  app/bench_page_test.cc
  app/cli_test.cc
  app/docs_test.cc
  app/fault_cli_test.cc
  app/readme_test.cc
  app/render_cli_test.cc
  app/replay_cli_test.cc
  app/repo_hygiene_test.cc
  app/sweep_cli_test.cc
)
# Preloaded into vmsim by Cli.ASignalWhileTheLibrariesStartExits130: SIGINT from a library constructor.
add_library(vmsim_startup_signal_probe MODULE app/startup_signal_probe.cc)
target_link_libraries(vmsim_startup_signal_probe PRIVATE vmsim_warnings)
add_dependencies(app_tests vmsim_startup_signal_probe)
target_compile_definitions(app_tests PRIVATE
  VMSIM_STARTUP_SIGNAL_PROBE="$<TARGET_FILE:vmsim_startup_signal_probe>")

# The input fuzzer (tests/fuzz/fuzz.py, Python 3 standard library): a small fixed-seed batch
# with every suite run; .ci/run runs a larger batch on the sanitizer build.
add_test(NAME Fuzz.SmallFixedSeedBatch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.py --vmsim $<TARGET_FILE:vmsim>
          --cases 150 --seed 7 --jobs 1)

# A sharded sweep on a real Slurm (munge, slurmctld, slurmd on localhost); skipped with the
# reason (exit 77) where Slurm is missing or its daemons cannot start.
add_test(NAME Slurm.DocumentedArrayJobMergesToTheUnshardedSweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:vmsim>)
# COST: ctest starts the costliest tests first (on a fresh build it has no timings of its own), so
# the minute-long Slurm test runs beside the others instead of alone at the end.
set_tests_properties(Slurm.DocumentedArrayJobMergesToTheUnshardedSweep PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 1500 COST 1000)
set_tests_properties(Fuzz.SmallFixedSeedBatch PROPERTIES COST 100)

# Allocation counting: replaces malloc and the global operator new, so it is its own small
# binary (tests/no_alloc/). The sanitizer build (scripts/test-sanitizers.sh) turns it off:
# AddressSanitizer replaces malloc itself.
option(VMSIM_NO_ALLOC_TESTS "Build the allocation-counting test binary" ON)
if(VMSIM_NO_ALLOC_TESTS)
  add_executable(no_alloc_tests no_alloc/tick_loop_allocation_test.cc)
  target_link_libraries(no_alloc_tests PRIVATE vmsim_sim GTest::gtest_main vmsim_warnings)
  # (not at VMSIM_TEST_OPT: at -O1 GCC 12 inlines the replaced operator delete into gtest's
  # factory and reports a false -Wmismatched-new-delete; one small file, its own -O3)
  target_compile_definitions(no_alloc_tests PRIVATE ${VMSIM_TEST_DEFS})
  gtest_discover_tests(no_alloc_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# The Python module's suite (tests/python/, pytest), against the module in build/python and
# the CLI beside it: the README's test command and CI run it with the rest.
if(VMSIM_PYTHON)
  add_test(NAME Python.PytestSuite
    COMMAND ${VMSIM_PYTHON_EXECUTABLE} -m pytest -q tests/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.PytestSuite PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VMSIM_BINARY=$<TARGET_FILE:vmsim>"
    TIMEOUT 900 RUN_SERIAL TRUE)  # alone: its sweeps keep both cores busy, under the bench tests' timings
endif()
