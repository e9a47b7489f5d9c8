cmake_minimum_required(VERSION 3.16)
project(dual_crane_rig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RIG_WERROR "Treat warnings as errors" OFF)
option(RIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIG_BUILD_GUI "Build the SDL2/OpenGL processes (operator-console, render-proc)" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(RIG_WERROR)
  add_compile_options(-Werror)
endif()
if(RIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

enable_testing()

# Dependency order (no cycles):
#   lcmtypes            generated message types
#   libs/crane          closed-form crane model: DH kinematics, axis control, load chart, LMI (Eigen)
#   libs/physics        ODE suspension model, steel scene, broad phase, simulation state, plans
#   libs/config         YAML files -> the structs of crane and physics
#   libs/transport      LCM helpers, safe decoding, message <-> physics conversion
#   physics-proc, operator-console, render-proc, instructor-console: thin process mains
add_subdirectory(lcmtypes)
add_subdirectory(libs)
add_subdirectory(physics-proc)
add_subdirectory(instructor-console)
add_subdirectory(bench)
add_subdirectory(tests)

if(RIG_BUILD_GUI)
  add_subdirectory(render-proc)
  add_subdirectory(operator-console)
  add_subdirectory(replay)  # rig-replay (its window uses the console's ImGui window header)
  add_subdirectory(spy)  # rig-spy-window (the channel spy's window over tools/rig_spy.py --stream)
endif()
