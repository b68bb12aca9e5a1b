# sim: the MuJoCo plant, low-level controllers, the experiment loop and its writers.
file(GLOB VMSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(vmsim_sim STATIC ${VMSIM_SIM_SOURCES})
target_link_libraries(vmsim_sim PUBLIC vmsim_core mujoco::mujoco nlohmann_json::nlohmann_json
  PRIVATE vmsim_warnings)
