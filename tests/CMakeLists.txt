include(GoogleTest)

# Data the tests read: the public benchmark logs beside the repository (../shared/datasets).
set(CICERONE_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH "Benchmark datasets")
set(CICERONE_ARTIFACTS_DIR "${PROJECT_BINARY_DIR}/test-artifacts")
file(MAKE_DIRECTORY ${CICERONE_ARTIFACTS_DIR})

function(cicerone_gtest name subdir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${subdir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main cicerone_warnings)
  target_compile_definitions(${name} PRIVATE
    CICERONE_DATASETS_DIR="${CICERONE_DATASETS_DIR}"
    CICERONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CICERONE_ARTIFACTS_DIR="${CICERONE_ARTIFACTS_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# One test program per core module, so a module's tests build without the others.
foreach(module common geometry io sim people imaging pipeline slam topology modeling texturing export)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/${module})
    cicerone_gtest(cicerone_${module}_tests core/${module} cicerone_${module})
  endif()
endforeach()
# The people tests score the tracker against the simulator's ground truth.
if(TARGET cicerone_people_tests)
  target_link_libraries(cicerone_people_tests PRIVATE cicerone_sim)
endif()
# The map-revision tests drive the simulated corridor loop (tests/core/topology/loop_revision_scenario).
if(TARGET cicerone_topology_tests)
  target_link_libraries(cicerone_topology_tests PRIVATE cicerone_sim)
endif()
# The floor-plan tests drive a guided tour through the simulator and the engine.
if(TARGET cicerone_modeling_tests)
  target_link_libraries(cicerone_modeling_tests PRIVATE cicerone_sim cicerone_pipeline)
endif()
# The texturing tests render their own walls and check the simulator's against its textures.
if(TARGET cicerone_texturing_tests)
  target_link_libraries(cicerone_texturing_tests PRIVATE cicerone_sim)
endif()
cicerone_gtest(cicerone_driver_tests drivers cicerone_drivers)
# End-to-end tests across core modules (simulator + SLAM + ...).
cicerone_gtest(cicerone_e2e_tests core/e2e cicerone_core)

add_subdirectory(bench)
if(CICERONE_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
# Readers of the 3D exports and the exhibition package that need more than assimp: the glTF
# validator and headless Chromium (npm, at build time), VTK's VRML importer.
add_subdirectory(export)

# The 2D export tests (#8) read back what the exporters write with independent readers: SVG and
# GraphML through Python's XML parser (tests/tools/xml_summary.py), JSON through nlohmann, PNG
# through OpenCV.
if(TARGET cicerone_export_tests)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  target_link_libraries(cicerone_export_tests PRIVATE nlohmann_json::nlohmann_json opencv_core
                        opencv_imgcodecs)
  target_compile_definitions(cicerone_export_tests PRIVATE
    CICERONE_PYTHON3="${Python3_EXECUTABLE}"
    CICERONE_XML_SUMMARY="${CMAKE_CURRENT_SOURCE_DIR}/tools/xml_summary.py")
endif()
