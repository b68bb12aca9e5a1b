# render: OSMesa offscreen rendering, scene decoration, video/PNG sinks, plots.
file(GLOB VMSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(VMSIM_RENDER_SOURCES)
  add_library(vmsim_render STATIC ${VMSIM_RENDER_SOURCES})
else()
  add_library(vmsim_render INTERFACE)
endif()
