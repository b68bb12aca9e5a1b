# sim: the MuJoCo plant, low-level controllers, the experiment loop and its writers.
# model/: reading robot models (MJCF, URDF, the newer-MJCF rewrite table, chains, actuators).
file(GLOB VMSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cc)
find_package(tinyxml2 REQUIRED)
add_library(vmsim_sim STATIC ${VMSIM_SIM_SOURCES})
target_link_libraries(vmsim_sim PUBLIC vmsim_core mujoco::mujoco nlohmann_json::nlohmann_json tinyxml2::tinyxml2
  PRIVATE vmsim_warnings)
