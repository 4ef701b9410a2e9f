# The algorithms and the session model: plain C++20, no Qt.
file(GLOB_RECURSE CICERONE_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(cicerone_core STATIC ${CICERONE_CORE_SOURCES})
target_include_directories(cicerone_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cicerone_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE cicerone_warnings nlohmann_json::nlohmann_json ZLIB::ZLIB BZip2::BZip2)
