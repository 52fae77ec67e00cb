# Each layer of src/ is a library target with a namespace alias (see docs/ARCHITECTURE.md).
# Sources are globbed per layer so a new file needs no edit here.

# core: the seed algorithms as pure code; Eigen only. MuJoCo must not leak in here.
teletwin_layer(core core Eigen3::Eigen)
get_target_property(core_links teletwin_core LINK_LIBRARIES)
if(core_links MATCHES "mujoco")
  message(FATAL_ERROR "teletwin_core must not link MuJoCo")
endif()
# twin: MuJoCo ownership, robot view, multi-rate loop
teletwin_layer(twin twin teletwin::core mujoco::mujoco)
# robots: the robot seam (twin robot, controller emulation)
teletwin_layer(robots robots teletwin::twin)
# devices: the operator seam (scripted operator models, replay)
teletwin_layer(devices devices teletwin::core yaml-cpp)
# importer: URDF + meshes -> MJCF
teletwin_layer(importer importer teletwin::twin urdfdom::urdfdom_model assimp::assimp)
# plugins: interaction methods wired into the loop
# (plugins draw their own overlays, so they see render/overlay.h; teletwin::render is defined in
# render/, after this folder, and resolved when CMake generates)
teletwin_layer(plugins plugins teletwin::twin teletwin::robots teletwin::devices teletwin::render)
# scenario: YAML -> composed trial, tasks, metrics, runner, experiments
teletwin_layer(scenario scenario teletwin::plugins yaml-cpp nlohmann_json::nlohmann_json)
