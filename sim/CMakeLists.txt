# sim: the MuJoCo plant, vehicles, low-level controllers, the experiment loop and its writers.
# model/: reading robot models (MJCF, URDF, DH, the newer-MJCF rewrite table, chains, actuators,
#   the compiled-model cache); vehicles/: the vehicle kinds and their low-level loops;
#   drives/: dynamic mode's arm drives; log/: log.csv's columns, writer and reader.
find_package(tinyxml2 REQUIRED)
add_library(vmsim_sim STATIC
  arm_reach.cc
  clearance_guard.cc
  controller_setup.cc
  drives/arm_drive.cc
  drives/joint_velocity_controller.cc
  drives/mass_matrix_rows.cc
  distance_sensors.cc
  experiment.cc
  log/log_matches_config.cc
  log/run_log.cc
  log/run_summary.cc
  log/summary_file.cc
  model/actuator_inventory.cc
  model/drive_plan.cc
  model/end_effector.cc
  model/include_tree.cc
  model/keyframe.cc
  model/kinematic_chain.cc
  model/load_error.cc
  model/mjcf_compat.cc
  model/mjcf_from_dh.cc
  model/model_cache.cc
  model/model_file.cc
  model/model_joint_ranges.cc
  model/model_numbers.cc
  model/model_report.cc
  model/mujoco_model.cc
  model/urdf_check.cc
  model/urdf_meshes.cc
  model/xml_document.cc
  planar_workspace.cc
  plant.cc
  run_health.cc
  step_input_recorder.cc
  vehicles/buoyancy.cc
  vehicles/floating_base.cc
  vehicles/thrusters.cc
  vehicles/vehicle.cc
  vehicles/vehicle_velocity_controller.cc
  vehicles/wheeled_base.cc
  # new files last: one added in the middle moves others into other unity batches
  model/urdf_colors.cc
)
target_link_libraries(vmsim_sim PUBLIC vmsim_core mujoco::mujoco nlohmann_json::nlohmann_json tinyxml2::tinyxml2
  PRIVATE vmsim_warnings)
