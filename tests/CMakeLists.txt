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

# The input fuzzer (tests/fuzz/fuzz.py, Python 3 standard library): a small fixed-seed batch
# with every suite run; .ci/run runs a larger batch on the sanitizer build.
add_test(NAME Fuzz.SmallFixedSeedBatch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.py --vmsim $<TARGET_FILE:vmsim>
          --cases 150 --seed 7 --jobs 1)

# A sharded sweep on a real Slurm (munge, slurmctld, slurmd on localhost); skipped with the
# reason (exit 77) where Slurm is missing or its daemons cannot start.
add_test(NAME Slurm.DocumentedArrayJobMergesToTheUnshardedSweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:vmsim>)
set_tests_properties(Slurm.DocumentedArrayJobMergesToTheUnshardedSweep PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 1500)
