# Where sensor data comes from: simulator, log playback, (later) real devices. QtCore only.
file(GLOB_RECURSE CICERONE_DRIVER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(cicerone_drivers STATIC ${CICERONE_DRIVER_SOURCES})
target_link_libraries(cicerone_drivers PUBLIC cicerone_core Qt6::Core PRIVATE cicerone_warnings)

# The simulator worlds travel inside every program that links the drivers.
file(GLOB CICERONE_WORLD_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/worlds/*.json)
if(CICERONE_WORLD_FILES)
  qt_add_resources(cicerone_drivers cicerone_worlds PREFIX /worlds FILES ${CICERONE_WORLD_FILES}
    BASE ${PROJECT_SOURCE_DIR}/resources/worlds)
endif()
