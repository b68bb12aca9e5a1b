# app: the thin CLI. Commands parse, load, call the library, and map errors to exit codes.
file(GLOB VMSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_library(vmsim_app STATIC ${VMSIM_APP_SOURCES})
target_link_libraries(vmsim_app PUBLIC vmsim_sim vmsim_bench vmsim_render CLI11::CLI11 PRIVATE vmsim_warnings)
if(TARGET vmsim_bench_kdl)
  target_link_libraries(vmsim_app PUBLIC vmsim_bench_kdl)  # vmsim bench --tick compares with KDL
endif()
add_executable(vmsim main.cc)
target_link_libraries(vmsim PRIVATE vmsim_app vmsim_warnings)
set_target_properties(vmsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
