# Reusable Qt6 views. No mapping logic, no drivers.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE CICERONE_WIDGET_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(cicerone_widgets STATIC ${CICERONE_WIDGET_SOURCES})
target_link_libraries(cicerone_widgets
  PUBLIC cicerone_core Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE cicerone_warnings ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS cicerone_widgets MODULES ${VTK_LIBRARIES})
