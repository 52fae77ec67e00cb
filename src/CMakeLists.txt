# Each layer of src/ is a library target with a namespace alias (see docs/ARCHITECTURE.md).
# Sources are globbed per layer so a new file needs no edit here.

# a layer that must stay free of MuJoCo (pure code: Eigen and core only)
function(teletwin_check_pure target)
  get_target_property(links ${target} LINK_LIBRARIES)
  if(links MATCHES "mujoco")
    message(FATAL_ERROR "${target} must not link MuJoCo")
  endif()
endfunction()

# core: generic pure algorithms and vocabulary types; Eigen only
teletwin_layer(core core Eigen3::Eigen)
teletwin_check_pure(teletwin_core)
# net: POSIX sockets for drivers and controller emulators (non-blocking, timeouts); pure
teletwin_layer(net net teletwin::core)
teletwin_check_pure(teletwin_net)
# robots: the robot seam (RobotPort, typed commands, the link) and one module per robot
# (robots/<id>/: its numbers, kinematics, controller emulation, drivers); pure
teletwin_layer(robots robots teletwin::core teletwin::net)
teletwin_check_pure(teletwin_robots)
# twin: MuJoCo ownership, robot view, multi-rate loop, the twin robot (robot driver `twin`)
teletwin_layer(twin twin teletwin::robots mujoco::mujoco)
# devices: the operator seam (OperatorDevice, OperatorFeedback, scripted operator, replay); pure
teletwin_layer(devices devices teletwin::core)
teletwin_check_pure(teletwin_devices)
# the SpaceMouse driver reads spacenavd through Debian's libspnav (libspnav-dev) when it is there
find_library(TELETWIN_SPNAV_LIBRARY spnav)
find_path(TELETWIN_SPNAV_INCLUDE spnav.h)
if(TELETWIN_SPNAV_LIBRARY AND TELETWIN_SPNAV_INCLUDE)
  target_link_libraries(teletwin_devices PUBLIC ${TELETWIN_SPNAV_LIBRARY})
  target_compile_definitions(teletwin_devices PUBLIC TELETWIN_HAVE_SPNAV=1)
  message(STATUS "teletwin: SpaceMouse driver with ${TELETWIN_SPNAV_LIBRARY}")
else()
  message(STATUS "teletwin: libspnav not found: operator driver `spacemouse` is not built (apt-get install libspnav-dev)")
endif()
# the Phantom haptic adapter needs 3D Systems' OpenHaptics (HD/hd.h, libHD), which Debian does not
# ship: built only when it is found (-DCMAKE_PREFIX_PATH=/opt/OpenHaptics or its install prefix)
find_path(TELETWIN_OPENHAPTICS_INCLUDE HD/hd.h)
find_library(TELETWIN_OPENHAPTICS_HD HD)
if(TELETWIN_OPENHAPTICS_INCLUDE AND TELETWIN_OPENHAPTICS_HD)
  target_include_directories(teletwin_devices PRIVATE ${TELETWIN_OPENHAPTICS_INCLUDE})
  target_link_libraries(teletwin_devices PUBLIC ${TELETWIN_OPENHAPTICS_HD})
  target_compile_definitions(teletwin_devices PRIVATE TELETWIN_HAVE_OPENHAPTICS=1)
  message(STATUS "teletwin: haptic adapter `phantom` with OpenHaptics ${TELETWIN_OPENHAPTICS_HD}")
else()
  message(STATUS "teletwin: OpenHaptics not found: haptic adapter `phantom` is not built")
endif()
# the OpenXR driver links Debian's loader (libopenxr-dev) when it is there
# (by path, not the imported target, so the installed teletwin package needs no OpenXR config)
find_library(TELETWIN_OPENXR_LIBRARY openxr_loader)
find_path(TELETWIN_OPENXR_INCLUDE openxr/openxr.h)
if(TELETWIN_OPENXR_LIBRARY AND TELETWIN_OPENXR_INCLUDE)
  target_link_libraries(teletwin_devices PUBLIC ${TELETWIN_OPENXR_LIBRARY})
  target_compile_definitions(teletwin_devices PUBLIC TELETWIN_HAVE_OPENXR=1)
  message(STATUS "teletwin: OpenXR driver with the OpenXR loader")
else()
  message(STATUS "teletwin: OpenXR loader not found: operator driver `openxr` is not built (apt-get install libopenxr-dev)")
endif()
# importer: URDF + meshes -> MJCF
teletwin_layer(importer importer teletwin::twin urdfdom::urdfdom_model assimp::assimp)
# plugins: generic interaction plugins on the loop (overlay types are the light core/overlay.h)
teletwin_layer(plugins plugins teletwin::twin teletwin::devices)
# scenario: YAML -> composed trial, the registry, result files, video capture, experiment tables
# (teletwin::render is defined in render/, after this folder, and resolved when CMake generates)
teletwin_layer(scenario scenario teletwin::plugins teletwin::render yaml-cpp nlohmann_json::nlohmann_json)
# view: the live view (`teletwin run --view`), a GLFW window drawn by the render layer's Renderer.
# Its own layer, so the other layers and a build without it (-DTELETWIN_VIEW=OFF, or no GLFW)
# never link GLFW; Debian's libglfw3-dev (by path, like OpenXR: the installed package needs no
# glfw3 config). Without it `teletwin run --view` is refused, naming the reason.
option(TELETWIN_VIEW "build the live view (GLFW)" ON)
if(TELETWIN_VIEW)
  find_library(TELETWIN_GLFW_LIBRARY glfw)
  find_path(TELETWIN_GLFW_INCLUDE GLFW/glfw3.h)
  if(TELETWIN_GLFW_LIBRARY AND TELETWIN_GLFW_INCLUDE)
    teletwin_layer(view view teletwin::scenario ${TELETWIN_GLFW_LIBRARY} Threads::Threads)
    target_compile_definitions(teletwin_view PUBLIC TELETWIN_HAVE_VIEW=1)
    message(STATUS "teletwin: live view with ${TELETWIN_GLFW_LIBRARY}")
  else()
    message(STATUS "teletwin: GLFW not found: the live view (teletwin run --view) is not built (apt-get install libglfw3-dev)")
  endif()
endif()
# seeds: one module per seed (src/seeds/<name>/)
add_subdirectory(seeds)
# modules: the registry with every module registered (teletwin::modules links them all)
get_property(teletwin_seed_targets GLOBAL PROPERTY TELETWIN_LAYERS)
list(FILTER teletwin_seed_targets INCLUDE REGEX "^teletwin_seed")
file(GLOB modules_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/modules/*.cpp)
teletwin_module(modules ${modules_srcs} LINKS teletwin::scenario ${teletwin_seed_targets})
