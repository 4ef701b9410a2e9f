# The application: main window, session wiring, command-line tool. Thin by design.
set(CMAKE_AUTOMOC ON)
add_compile_definitions(CICERONE_VERSION="${PROJECT_VERSION}")

# Shared by the GUI and the CLI: command-line options of the simulator (QtCore only).
add_library(cicerone_app_options STATIC simulator_options_cli.cpp simulator_options_cli.h
  curator_script.cpp curator_script.h)
target_link_libraries(cicerone_app_options PUBLIC cicerone_core Qt6::Core PRIVATE cicerone_warnings)

add_executable(cicerone-cli cli/cli_main.cpp cli/commands.h cli/replay_command.cpp
  cli/simulate_command.cpp cli/slam_command.cpp cli/people_command.cpp cli/follow_report.cpp
  cli/floorplan_command.cpp cli/plan_image.cpp cli/plan_image.h
  cli/follow_report.h cli/ham_report.cpp cli/ham_report.h cli/session_command.cpp cli/input_messages.cpp cli/input_messages.h
  cli/export_command.cpp cli/mosaic_command.cpp cli/session_results_cli.cpp cli/session_results_cli.h
  cli/texture_command.cpp cli/completion_report.cpp cli/completion_report.h)
# QtGui only for QImage (PNG maps); the command-line tool opens no window.
target_link_libraries(cicerone-cli PRIVATE cicerone_drivers cicerone_app_options Qt6::Gui
  cicerone_warnings)

if(CICERONE_BUILD_GUI)
  add_library(cicerone_app STATIC main_window.cpp main_window_toolbars.cpp main_window.h session_controller.cpp
    session_controller.h node_dialog.cpp node_dialog.h topology_edit_command.h edit_list_command.h
    floor_plan_job.cpp floor_plan_job.h completion_controller.cpp completion_controller.h floor_plan_controller.cpp floor_plan_controller.h
    plan_edit_command.h session_files.cpp session_files.h session_rebuild_job.cpp session_rebuild_job.h
    texture_job.cpp texture_job.h wall_texture_controller.cpp wall_texture_controller.h)
  target_link_libraries(cicerone_app PUBLIC cicerone_widgets cicerone_drivers cicerone_app_options
    PRIVATE cicerone_warnings)

  add_executable(cicerone main.cpp)
  target_link_libraries(cicerone PRIVATE cicerone_app cicerone_warnings)

  file(GLOB CICERONE_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/*.ts)
  qt_add_translations(cicerone TS_FILES ${CICERONE_TS_FILES} RESOURCE_PREFIX /i18n
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main_window.cpp ${CMAKE_CURRENT_SOURCE_DIR}/main_window_toolbars.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/node_dialog.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/floor_plan_job.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/floor_plan_controller.cpp ${CMAKE_CURRENT_SOURCE_DIR}/session_files.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/wall_texture_controller.cpp
            ${PROJECT_SOURCE_DIR}/widgets/floor_plan_item.cpp
            ${PROJECT_SOURCE_DIR}/widgets/wall_inspector.cpp
            ${PROJECT_SOURCE_DIR}/widgets/node_inspector.cpp ${PROJECT_SOURCE_DIR}/widgets/node_category_box.cpp
            ${PROJECT_SOURCE_DIR}/widgets/lidar_view.cpp ${PROJECT_SOURCE_DIR}/widgets/camera_view.cpp
            ${PROJECT_SOURCE_DIR}/widgets/map_canvas.cpp ${PROJECT_SOURCE_DIR}/widgets/teleop_pad.cpp
            ${PROJECT_SOURCE_DIR}/widgets/model_view.cpp)
endif()
