# core: pure C++ + Eigen (+ yaml-cpp for the config schema). No MuJoCo here.
file(GLOB VMSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The build's version (git describe), regenerated at every build, rewritten only on change.
set(VMSIM_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc)
add_custom_target(vmsim_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VMSIM_VERSION_CC}
          -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/vmsim_version.cmake
  BYPRODUCTS ${VMSIM_VERSION_CC}
  COMMENT "vmsim version from git describe")
add_library(vmsim_core STATIC ${VMSIM_CORE_SOURCES} ${VMSIM_VERSION_CC})
add_dependencies(vmsim_core vmsim_version_source)
target_include_directories(vmsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE vmsim_warnings)
target_compile_definitions(vmsim_core PRIVATE VMSIM_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/configs/default.yaml")
