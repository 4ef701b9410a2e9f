# The independent readers' tools from npm (the Khronos glTF validator, playwright-core to drive
# Chromium), installed into the build tree beside the scripts that use them.
set(CICERONE_TEST_TOOLS_DIR ${PROJECT_BINARY_DIR}/test-tools-npm)
cicerone_npm_install(cicerone_test_tools
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/tools OUTPUT_DIR ${CICERONE_TEST_TOOLS_DIR}
  FILES validate_gltf.mjs exhibit_check.mjs)

if(TARGET cicerone_export_tests)
  target_link_libraries(cicerone_export_tests PRIVATE assimp::assimp opencv_core opencv_imgcodecs SQLiteCpp SQLite::SQLite3)
  target_compile_definitions(cicerone_export_tests PRIVATE
    CICERONE_TEST_TOOLS_DIR="${CICERONE_TEST_TOOLS_DIR}")
  if(TARGET cicerone_test_tools)
    add_dependencies(cicerone_export_tests cicerone_test_tools)
  endif()
endif()

# VRML through VTK's importer and the exhibition package in headless Chromium.
if(TARGET VTK::IOImport)
  cicerone_gtest(cicerone_export_viewer_tests . cicerone_export cicerone_modeling
                 VTK::IOImport VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonCore)
  vtk_module_autoinit(TARGETS cicerone_export_viewer_tests
                      MODULES VTK::IOImport VTK::RenderingCore VTK::RenderingOpenGL2)
  target_compile_definitions(cicerone_export_viewer_tests PRIVATE
    CICERONE_TEST_TOOLS_DIR="${CICERONE_TEST_TOOLS_DIR}")
  foreach(tools cicerone_test_tools cicerone_exhibit_viewer)
    if(TARGET ${tools})
      add_dependencies(cicerone_export_viewer_tests ${tools})
    endif()
  endforeach()
endif()
