# One test binary per layer; each *_test.cc under tests/<layer>/ mirrors <layer>/<file>.cc.
set(VMSIM_TEST_DEFS VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VMSIM_BINARY="$<TARGET_FILE:vmsim>")

function(vmsim_add_test_binary layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${layer}_tests ${sources} ${ARGN})
  target_link_libraries(${layer}_tests PRIVATE vmsim_${layer} GTest::gtest_main vmsim_warnings)
  target_compile_definitions(${layer}_tests PRIVATE ${VMSIM_TEST_DEFS})
  if(layer STREQUAL "app")
    add_dependencies(${layer}_tests vmsim)  # app tests run the binary
  endif()
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

vmsim_add_test_binary(core)
vmsim_add_test_binary(sim)
vmsim_add_test_binary(render)
vmsim_add_test_binary(app)

# Allocation counting: replaces the global operator new, so it is its own small binary.
add_executable(no_alloc_tests no_alloc/tick_loop_allocation_test.cc)
target_link_libraries(no_alloc_tests PRIVATE vmsim_sim GTest::gtest_main vmsim_warnings)
target_compile_definitions(no_alloc_tests PRIVATE ${VMSIM_TEST_DEFS})
gtest_discover_tests(no_alloc_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
