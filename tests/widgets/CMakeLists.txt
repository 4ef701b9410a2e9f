# Qt Test programs for the widgets. OpenGL widgets run only on the xcb platform under Xvfb
# (never QT_QPA_PLATFORM=offscreen: it cannot host a QOpenGLWidget), see STACK.md.
find_package(Qt6 REQUIRED COMPONENTS Test)

file(GLOB CICERONE_WIDGET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(cicerone_widget_tests ${CICERONE_WIDGET_TEST_SOURCES})
set_target_properties(cicerone_widget_tests PROPERTIES AUTOMOC ON)
target_link_libraries(cicerone_widget_tests PRIVATE
  cicerone_widgets Qt6::Test Qt6::Widgets Qt6::OpenGLWidgets cicerone_warnings ${VTK_LIBRARIES})
target_compile_definitions(cicerone_widget_tests PRIVATE
  CICERONE_ARTIFACTS_DIR="${CICERONE_ARTIFACTS_DIR}" CICERONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS cicerone_widget_tests MODULES ${VTK_LIBRARIES})

find_program(CICERONE_XVFB_RUN xvfb-run)
# One CTest test per test class, so a failure names its class. The test main picks the class.
function(cicerone_widget_test test_name test_class)
  if(CICERONE_XVFB_RUN)
    add_test(NAME ${test_name}
             COMMAND ${CICERONE_XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:cicerone_widget_tests> ${test_class})
  else()
    add_test(NAME ${test_name} COMMAND $<TARGET_FILE:cicerone_widget_tests> ${test_class})
  endif()
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;CICERONE_ARTIFACTS_DIR=${CICERONE_ARTIFACTS_DIR}"
    TIMEOUT 120 LABELS "widgets;gui")
endfunction()
cicerone_widget_test(widget_vtk_widget VtkWidgetTest)
cicerone_widget_test(widget_model_view ModelViewTest)
cicerone_widget_test(widget_status_field StatusFieldTest)
cicerone_widget_test(widget_people_overlay PeopleOverlayTest)
cicerone_widget_test(widget_topology_item TopologyItemTest)
cicerone_widget_test(widget_floor_plan_item FloorPlanItemTest)
cicerone_widget_test(widget_plan_model_view PlanModelViewTest)
cicerone_widget_test(widget_textured_walls TexturedWallsTest)
cicerone_widget_test(widget_wall_mosaic_panel WallMosaicPanelTest)

# ---- no_qt5_in_binaries ---------------------------------------------------------------------
# Fails if `ldd` of any listed binary names a Qt5 library (Debian builds VTK's Qt module,
# OpenCV's highgui and PCL's visualization against Qt5). Add binaries with
#   cicerone_check_no_qt5(<target>...)
# (the list is passed joined with "|") from any CMakeLists.txt processed after this one (e.g. tests/app), or by setting
# set_property(TARGET cicerone_no_qt5_binaries APPEND PROPERTY BINARIES $<TARGET_FILE:tgt>).
add_custom_target(cicerone_no_qt5_binaries)
function(cicerone_check_no_qt5)
  foreach(target IN LISTS ARGN)
    set_property(TARGET cicerone_no_qt5_binaries APPEND PROPERTY BINARIES $<TARGET_FILE:${target}>)
  endforeach()
endfunction()
cicerone_check_no_qt5(cicerone_widget_tests)
add_test(NAME no_qt5_in_binaries
         COMMAND ${CMAKE_COMMAND}
                 "-DBINARIES=$<JOIN:$<GENEX_EVAL:$<TARGET_PROPERTY:cicerone_no_qt5_binaries,BINARIES>>,|>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.cmake)
set_tests_properties(no_qt5_in_binaries PROPERTIES LABELS "widgets")
