# Benchmark programs: each bench_<name>.cpp is one executable. They are run by hand (see
# docs/performance.md), never as timed unit tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cicerone_core cicerone_drivers cicerone_warnings)
  target_compile_definitions(${name} PRIVATE CICERONE_DATASETS_DIR="${CICERONE_DATASETS_DIR}"
    CICERONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# GUI benchmarks (run under Xvfb: xvfb-run -a -s "-screen 0 1600x1000x24" ...).
if(CICERONE_BUILD_GUI)
  file(GLOB gui_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui_bench_*.cpp)
  foreach(src ${gui_bench_sources})
    get_filename_component(name ${src} NAME_WE)
    string(REPLACE "gui_bench_" "bench_gui_" name ${name})
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE cicerone_app cicerone_warnings)
  endforeach()
endif()

# The map-revision bench drives the same simulated loop as the topology tests.
if(TARGET bench_ham_revision)
  target_sources(bench_ham_revision PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/topology/loop_revision_scenario.cpp)
endif()

# The wall-texture bench compares textures with the simulator's by OpenCV's template matching.
if(TARGET bench_wall_texture)
  target_link_libraries(bench_wall_texture PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
endif()
