# The algorithms and the session model: plain C++20, no Qt.
# One static library per module (cicerone_<module>), so that a change in one module relinks
# only what depends on it; cicerone_core gathers them all.
function(cicerone_core_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "DEPENDS;PRIVATE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
  list(FILTER sources INCLUDE REGEX "\\.cpp$")
  if(sources)
    add_library(cicerone_${name} STATIC ${sources})
    target_link_libraries(cicerone_${name} PUBLIC cicerone_core_base ${ARG_DEPENDS}
                          PRIVATE cicerone_warnings ${ARG_PRIVATE})
  else()
    add_library(cicerone_${name} INTERFACE)
    target_link_libraries(cicerone_${name} INTERFACE cicerone_core_base ${ARG_DEPENDS})
  endif()
endfunction()

add_library(cicerone_core_base INTERFACE)
target_include_directories(cicerone_core_base INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cicerone_core_base INTERFACE Eigen3::Eigen Threads::Threads)

cicerone_core_module(common)
cicerone_core_module(geometry DEPENDS cicerone_common)
cicerone_core_module(sensors DEPENDS cicerone_geometry)
cicerone_core_module(io DEPENDS cicerone_sensors PRIVATE ZLIB::ZLIB BZip2::BZip2 SQLiteCpp SQLite::SQLite3
                      opencv_core opencv_imgproc opencv_imgcodecs)
cicerone_core_module(sim DEPENDS cicerone_sensors PRIVATE nlohmann_json::nlohmann_json)
cicerone_core_module(people DEPENDS cicerone_sensors)
# Image registration and mosaics (#7): Harris + NCC and SIFT/AKAZE/ORB, homographies out as Eigen.
cicerone_core_module(imaging DEPENDS cicerone_common cicerone_geometry cicerone_sensors PRIVATE opencv_core opencv_imgproc
                     opencv_imgcodecs opencv_features2d opencv_calib3d)
cicerone_core_module(slam DEPENDS cicerone_sensors cicerone_io cicerone_people PRIVATE Ceres::ceres)
cicerone_core_module(topology DEPENDS cicerone_geometry cicerone_sensors cicerone_slam PRIVATE nlohmann_json::nlohmann_json)
cicerone_core_module(pipeline DEPENDS cicerone_sensors cicerone_io cicerone_people cicerone_slam cicerone_topology cicerone_export)
cicerone_core_module(modeling DEPENDS cicerone_geometry cicerone_slam PRIVATE nlohmann_json::nlohmann_json)
# Wall textures (#7), the direct method: images rectified onto the plan's wall faces through the
# plane-induced homographies of their camera poses, blended, with coverage maps.
cicerone_core_module(texturing DEPENDS cicerone_modeling cicerone_imaging cicerone_sensors cicerone_geometry
                     PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
# Results out of Cicerone: 3D models (assimp, VRML by hand), 2D plans and maps, graphs.
cicerone_core_module(export DEPENDS cicerone_modeling cicerone_topology cicerone_slam cicerone_io cicerone_texturing
                     PRIVATE nlohmann_json::nlohmann_json assimp::assimp opencv_core opencv_imgproc opencv_imgcodecs)
# The exhibition package's viewer: three.js from npm, bundled into one classic script at build
# time (resources/exhibit); writeExhibitPackage copies it from here unless told another folder.
include(${PROJECT_SOURCE_DIR}/cmake/CiceroneNpm.cmake)
set(CICERONE_EXHIBIT_VIEWER_DIR ${PROJECT_BINARY_DIR}/exhibit-npm)
cicerone_npm_install(cicerone_exhibit_viewer
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/resources/exhibit OUTPUT_DIR ${CICERONE_EXHIBIT_VIEWER_DIR}
  FILES viewer.js BUILD_OUTPUT viewer.bundle.js)
target_compile_definitions(cicerone_export PRIVATE
  CICERONE_EXHIBIT_VIEWER_DIR="${CICERONE_EXHIBIT_VIEWER_DIR}")

add_library(cicerone_core INTERFACE)
target_link_libraries(cicerone_core INTERFACE
  cicerone_common cicerone_geometry cicerone_sensors cicerone_io cicerone_sim cicerone_people cicerone_imaging cicerone_pipeline
  cicerone_slam cicerone_topology cicerone_modeling cicerone_texturing cicerone_export)
