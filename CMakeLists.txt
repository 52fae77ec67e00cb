cmake_minimum_required(VERSION 3.25)
project(teletwin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Digital twin and test bench for robot teleoperation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# build type Sanitize, for -DTELETWIN_SANITIZE=ON (scripts/quickstart.sh test): -O1 with line
# tables only, which the sanitizers' reports need, at a fraction of a debug build's compile time
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(teletwin_line_tables -gline-tables-only)
else()
  set(teletwin_line_tables -g1)
endif()
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 ${teletwin_line_tables}")
set(CMAKE_C_FLAGS_SANITIZE "-O1 ${teletwin_line_tables}")

option(TELETWIN_BUILD_TESTS "build the GoogleTest suite" ON)
option(TELETWIN_BUILD_BENCH "build the Google Benchmark targets" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for every target (docs/RELIABILITY.md); tests run
# with the committed LeakSanitizer suppressions (tests/sanitizers/lsan.supp: by library only, Mesa's
# libOSMesa and the OpenXR loader; nothing of teletwin)
option(TELETWIN_SANITIZE "build with -fsanitize=address,undefined" OFF)
# libFuzzer targets of the input parsers (fuzz/CMakeLists.txt; clang only)
option(TELETWIN_FUZZ "build the libFuzzer targets (clang)" OFF)
# Unity build (CMake's UNITY_BUILD, batches of TELETWIN_UNITY_BATCH sources of one target in one
# translation unit): a fresh build compiles each heavy header (Eigen, nlohmann/json, yaml-cpp,
# GoogleTest, MuJoCo) once per batch instead of once per file. scripts/quickstart.sh (and so CI)
# builds this way; off by default because an edit then recompiles the whole batch.
option(TELETWIN_UNITY_BUILD "compile each target's sources in batches (fresh builds, CI)" OFF)
set(TELETWIN_UNITY_BATCH 8 CACHE STRING "sources per unity batch (TELETWIN_UNITY_BUILD)")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# every library comes from Debian 12 packages (deps/debian-packages.txt)
# Debian's mujoco target names /usr/include/libqhull_r, hence libqhull-dev in the package list
find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(TELETWIN_SANITIZE)
  set(TELETWIN_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${TELETWIN_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # what a test process (and the teletwin it starts) runs with: ASAN_OPTIONS from ctest (one
  # variable: a list would be split into properties by gtest_discover_tests), the LeakSanitizer
  # suppressions and UBSan's options compiled into every executable (teletwin_sanitizer_defaults)
  set(TELETWIN_SANITIZE_ENV "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0")
  add_library(teletwin_sanitizer_defaults INTERFACE)
  set(TELETWIN_SANITIZER_DEFAULTS_SRC ${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
  target_sources(teletwin_sanitizer_defaults INTERFACE ${TELETWIN_SANITIZER_DEFAULTS_SRC})
endif()
# links the sanitizers' defaults into an executable of a TELETWIN_SANITIZE build (compiled on its
# own, outside the target's unity batches)
function(teletwin_sanitizer_defaults target)
  if(TARGET teletwin_sanitizer_defaults)
    target_link_libraries(${target} PRIVATE teletwin_sanitizer_defaults)
    set_source_files_properties(${TELETWIN_SANITIZER_DEFAULTS_SRC} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
      COMPILE_DEFINITIONS TELETWIN_LSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
  endif()
endfunction()

set(TELETWIN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/teletwin_version.h @ONLY)

include(cmake/TeletwinLayer.cmake)
add_subdirectory(src)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(src/app)

if(TELETWIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(TELETWIN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(TELETWIN_FUZZ)
  add_subdirectory(fuzz)
endif()

# install: libraries, headers, models, config, scenarios, and a CMake package config
get_property(teletwin_layers GLOBAL PROPERTY TELETWIN_LAYERS)
install(TARGETS ${teletwin_layers}
        EXPORT teletwinTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/teletwin)
install(TARGETS teletwin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/teletwin
        FILES_MATCHING PATTERN "*.h" PATTERN "app" EXCLUDE)
install(DIRECTORY render/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/teletwin/render
        FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/teletwin_version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/teletwin)
install(DIRECTORY models config scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/teletwin)
install(EXPORT teletwinTargets NAMESPACE teletwin::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teletwin)
configure_package_config_file(cmake/teletwinConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/teletwinConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teletwin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/teletwinConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/teletwinConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/teletwinConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teletwin)
