# render: OSMesa offscreen rendering, scene decoration, video/PNG sinks, plots.
# Depends on MuJoCo, OSMesa (loaded at run time), libpng, Eigen and threads; render_observer.{h,cc} (the run ->
# frames bridge) also on vmsim_sim (layering app -> render -> sim -> core).
find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET osmesa)
endif()
find_library(VMSIM_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS})
find_path(VMSIM_OSMESA_INCLUDE_DIR GL/osmesa.h HINTS ${OSMESA_INCLUDE_DIRS})
if(NOT VMSIM_OSMESA_LIBRARY OR NOT VMSIM_OSMESA_INCLUDE_DIR)
  message(FATAL_ERROR "OSMesa not found (Debian: apt-get install libosmesa6-dev)")
endif()

add_library(vmsim_render STATIC
  camera.cc
  frame_queue.cc
  log_replay.cc
  osmesa_context.cc
  osmesa_library.cc
  path_plot.cc
  plots.cc
  png_writer.cc
  progress_bar.cc
  render_observer.cc
  run_plots.cc
  scene_renderer.cc
  study_plots.cc
  subprocess.cc
  video_sink.cc
  framing.cc  # last, as in sim/CMakeLists.txt
)
target_include_directories(vmsim_render PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${VMSIM_OSMESA_INCLUDE_DIR})
# OSMesa is not linked: render/osmesa_library.cc loads it on first use (start-up stays fast).
target_link_libraries(vmsim_render
  PUBLIC vmsim_sim mujoco::mujoco Eigen3::Eigen PNG::PNG Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE vmsim_warnings)
target_compile_definitions(vmsim_render PRIVATE VMSIM_OSMESA_LIBRARY_PATH="${VMSIM_OSMESA_LIBRARY}")

