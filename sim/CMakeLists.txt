# sim: the MuJoCo plant, vehicles, low-level controllers, the experiment loop and its writers.
add_library(vmsim_sim STATIC
  buoyancy.cc
  controller_setup.cc
  experiment.cc
  floating_base.cc
  joint_velocity_controller.cc
  mjcf_from_dh.cc
  mujoco_model.cc
  plant.cc
  run_log.cc
  vehicle.cc
  vehicle_velocity_controller.cc
  wheeled_base.cc
)
target_link_libraries(vmsim_sim PUBLIC vmsim_core mujoco::mujoco nlohmann_json::nlohmann_json
  PRIVATE vmsim_warnings)
