cmake_minimum_required(VERSION 3.25)
# C is enabled as well: Debian's VTK is built with MPI and VTK::InteractionStyle reaches MPI::MPI_C.
project(Cicerone VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(CICERONE_BUILD_GUI "Build the Qt6 GUI (widgets, app)" ON)
option(CICERONE_BUILD_TESTS "Build the tests and benchmarks" ON)

# Warnings for our own code only (set per target through this interface library).
add_library(cicerone_warnings INTERFACE)
target_compile_options(cicerone_warnings INTERFACE -Wall -Wextra -Wpedantic)

# ---- Dependencies --------------------------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(SQLiteCpp 3 REQUIRED)
find_package(assimp 5.2 REQUIRED)
# Only these components: highgui would load Debian's Qt5 into the process (see STACK.md).
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
if(CICERONE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets LinguistTools)
  # Only these components: GUISupportQt/RenderingQt would pull Debian's Qt5 build of VTK.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersCore FiltersSources
    FiltersGeneral RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle IOImage IOImport)
endif()
if(TARGET Qt5::Core)
  message(FATAL_ERROR "A Qt5 target was imported; Cicerone must never link Qt5 (see STACK.md).")
endif()

if(CICERONE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# ---- The house ------------------------------------------------------------------------------
add_subdirectory(core)
add_subdirectory(drivers)
if(CICERONE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(CICERONE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
