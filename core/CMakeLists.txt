# core: pure C++ + Eigen (+ yaml-cpp for the config schema). No MuJoCo here.
file(GLOB VMSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*.cc)
add_library(vmsim_core STATIC ${VMSIM_CORE_SOURCES})
target_include_directories(vmsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE vmsim_warnings)
target_compile_definitions(vmsim_core PRIVATE VMSIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/configs/default.yaml")
