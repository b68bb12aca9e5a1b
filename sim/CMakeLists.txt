# sim: the MuJoCo plant, vehicles, low-level controllers, the experiment loop and its writers.
# model/: reading robot models (MJCF, URDF, the newer-MJCF rewrite table, chains, actuators).
find_package(tinyxml2 REQUIRED)
add_library(vmsim_sim STATIC
  arm_drive.cc
  buoyancy.cc
  controller_setup.cc
  experiment.cc
  floating_base.cc
  joint_velocity_controller.cc
  mass_matrix_rows.cc
  mjcf_from_dh.cc
  model/actuator_inventory.cc
  model/drive_plan.cc
  model/end_effector.cc
  model/keyframe.cc
  model/kinematic_chain.cc
  model/mjcf_compat.cc
  model/model_file.cc
  model/model_report.cc
  model/xml_document.cc
  model_cache.cc
  model_joint_ranges.cc
  mujoco_model.cc
  planar_workspace.cc
  plant.cc
  run_log.cc
  step_input_recorder.cc
  vehicle.cc
  vehicle_velocity_controller.cc
  wheeled_base.cc
)
target_link_libraries(vmsim_sim PUBLIC vmsim_core mujoco::mujoco nlohmann_json::nlohmann_json tinyxml2::tinyxml2
  PRIVATE vmsim_warnings)
