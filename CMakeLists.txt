cmake_minimum_required(VERSION 3.25)
project(uavtb VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(UAVTB_BUILD_TESTS "Build the test suite" ON)
option(UAVTB_BUILD_BENCH "Build the benchmarks" ON)

# Debian's mujocoConfig.cmake names qhull's header folder as an include path,
# which only exists with libqhull-dev; MuJoCo's own headers need none of it, so
# we locate the library and headers directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
file(STRINGS ${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h _mj_ver REGEX "#define mjVERSION_HEADER")
if(NOT _mj_ver MATCHES "mjVERSION_HEADER 222")
  message(FATAL_ERROR "uavtb needs MuJoCo 2.2.2 (Debian 12 libmujoco-dev); found: ${_mj_ver}")
endif()
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio features2d video calib3d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings apply to our targets only (third-party headers are system includes).
add_library(uavtb_warnings INTERFACE)
target_compile_options(uavtb_warnings INTERFACE -Wall -Wextra)

# Source root, used to find worlds/ and scenarios/ at run time from the build tree.
set(UAVTB_SOURCE_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(scenarios)
add_subdirectory(workflows)
add_subdirectory(app)

if(UAVTB_BUILD_TESTS OR UAVTB_BUILD_BENCH)
  find_package(GTest REQUIRED)
  add_subdirectory(tests/support)
endif()
if(UAVTB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UAVTB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
