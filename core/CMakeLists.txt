# core: pure C++, no MuJoCo. Three libraries, so the link shows the layering:
#   vmsim_control  kinematics/, solvers/, tasks/, control/: the control core, Eigen only, typed
#                  parameters (no YAML, no config, no files); asserts its preconditions.
#   vmsim_io       io/: atomic files, output locks, the CSV row writer, number formatting,
#                  input files, the abort clean-up; the build's version.
#   vmsim_config   config/: the schema, the parser and its one validation pass, the effective
#                  config, DH table files, the run-size preflight (yaml-cpp).
# vmsim_core is all three (what sim/ and the tests link).

# The build's version (git describe), regenerated at every build, rewritten only on change.
set(VMSIM_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc)
add_custom_target(vmsim_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VMSIM_VERSION_CC}
          -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/vmsim_version.cmake
  BYPRODUCTS ${VMSIM_VERSION_CC}
  COMMENT "vmsim version from git describe")

add_library(vmsim_control STATIC
  control/joint_limit_guard.cc
  control/joint_ranges.cc
  control/rate_controller.cc
  control/resolved_rate.cc
  control/target.cc
  control/task_priority.cc
  control/tracking_metrics.cc
  control/thrust_allocation.cc
  control/velocity_limits.cc
  kinematics/dh.cc
  kinematics/floating_base_kinematics.cc
  kinematics/geometric_jacobian.cc
  kinematics/rotation.cc
  kinematics/task_space.cc
  kinematics/unicycle.cc
  kinematics/vehicle_pose.cc
  solvers/jacobian_measures.cc
  solvers/singular_values.cc
  solvers/tracked_extremes.cc
  solvers/solver.cc
  solvers/solver_dls.cc
  solvers/solver_inverse.cc
  solvers/solver_pinv.cc
  solvers/solver_sdls.cc
  solvers/solver_transpose.cc
  tasks/ee_task.cc
  tasks/inequality_task.cc
  tasks/joint_limits_task.cc
  tasks/manipulability_task.cc
  tasks/posture_task.cc
  tasks/sensed_distance_task.cc
  tasks/task.cc
  tasks/task_stack.cc
  tasks/vehicle_attitude_task.cc
  tasks/vehicle_heading_task.cc
)
target_include_directories(vmsim_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_control PUBLIC Eigen3::Eigen PRIVATE vmsim_warnings)

find_package(Threads REQUIRED)
add_library(vmsim_io STATIC
  io/abort_cleanup.cc
  io/atomic_file.cc
  io/csv_row_writer.cc
  io/number_format.cc
  io/pooled_thread.cc
  io/output_lock.cc
  io/text_file.cc
  ${VMSIM_VERSION_CC}
)
add_dependencies(vmsim_io vmsim_version_source)
target_include_directories(vmsim_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_io PUBLIC Threads::Threads PRIVATE vmsim_warnings)

add_library(vmsim_config STATIC
  config/config.cc
  config/config_schema.cc
  config/dh_table_file.cc
  config/effective_config.cc
  config/yaml_emit.cc
  config/run_size.cc
  config/task_config.cc
  config/yaml_text.cc
)
target_include_directories(vmsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_config PUBLIC vmsim_control vmsim_io yaml-cpp PRIVATE vmsim_warnings)
target_compile_definitions(vmsim_config PRIVATE VMSIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/configs/default.yaml")

add_library(vmsim_core INTERFACE)
target_link_libraries(vmsim_core INTERFACE vmsim_control vmsim_io vmsim_config)
