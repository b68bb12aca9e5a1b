# core: pure C++ + Eigen (+ yaml-cpp for the config schema). No MuJoCo here.
# The build's version (git describe), regenerated at every build, rewritten only on change.
set(VMSIM_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc)
add_custom_target(vmsim_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VMSIM_VERSION_CC}
          -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/vmsim_version.cmake
  BYPRODUCTS ${VMSIM_VERSION_CC}
  COMMENT "vmsim version from git describe")
add_library(vmsim_core STATIC
  abort_cleanup.cc
  atomic_file.cc
  config.cc
  config_schema.cc
  csv_row_writer.cc
  dh.cc
  dh_table_file.cc
  joint_limit_guard.cc
  joint_ranges.cc
  effective_config.cc
  floating_base_kinematics.cc
  geometric_jacobian.cc
  in_order_products.cc
  jacobian_measures.cc
  number_format.cc
  output_lock.cc
  rate_controller.cc
  resolved_rate.cc
  rotation.cc
  run_size.cc
  singular_values.cc
  solver.cc
  solver_dls.cc
  solver_inverse.cc
  solver_pinv.cc
  solver_transpose.cc
  target.cc
  task_config.cc
  task_priority.cc
  tasks/ee_task.cc
  tasks/joint_limits_task.cc
  tasks/manipulability_task.cc
  tasks/posture_task.cc
  tasks/task.cc
  tasks/task_stack.cc
  tasks/vehicle_attitude_task.cc
  tasks/vehicle_heading_task.cc
  task_space.cc
  text_file.cc
  tracking_metrics.cc
  unicycle.cc
  vehicle_pose.cc
  velocity_limits.cc
  ${VMSIM_VERSION_CC}
)
add_dependencies(vmsim_core vmsim_version_source)
target_include_directories(vmsim_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(vmsim_core PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads PRIVATE vmsim_warnings)
target_compile_definitions(vmsim_core PRIVATE VMSIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/configs/default.yaml")
