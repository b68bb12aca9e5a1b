# python: the pybind11 module `vmsim` (docs/python.md), a thin layer over the library the CLI
# uses (runExperiment, Experiment, runSweep). Built into build/python/vmsim/: the package's
# Python files beside the compiled part, so PYTHONPATH=build/python imports it.
set(VMSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/vmsim)
pybind11_add_module(vmsim_python_core MODULE NO_EXTRAS
  bindings.cc
  interruptible.cc
  run_bindings.cc
  simulation_bindings.cc
  sweep_bindings.cc
)
target_include_directories(vmsim_python_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_python_core PRIVATE vmsim_sweep vmsim_warnings)
set_target_properties(vmsim_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${VMSIM_PYTHON_DIR}
  UNITY_BUILD OFF)

# The package's Python files, copied at every build (so an edit reaches build/python).
set(VMSIM_PYTHON_FILES __init__.py)
set(copied)
foreach(f ${VMSIM_PYTHON_FILES})
  add_custom_command(OUTPUT ${VMSIM_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vmsim/${f} ${VMSIM_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vmsim/${f})
  list(APPEND copied ${VMSIM_PYTHON_DIR}/${f})
endforeach()
add_custom_target(vmsim_python ALL DEPENDS vmsim_python_core ${copied})
