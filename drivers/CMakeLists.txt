# Where sensor data comes from: simulator, log playback, (later) real devices. QtCore only.
file(GLOB_RECURSE CICERONE_DRIVER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(cicerone_drivers STATIC ${CICERONE_DRIVER_SOURCES})
target_link_libraries(cicerone_drivers PUBLIC cicerone_core Qt6::Core PRIVATE cicerone_warnings)
