# One module per seed: src/seeds/<name>/ holds the seed's pure algorithms in pure/ (library
# teletwin::<name>_pure, Eigen and core only: MuJoCo must not leak in) and its plugins, operator
# models, factories, config readers and experiment (library teletwin::<name>), with one
# registration function Register_<name>(Registry&) in <name>/register.cpp. Adding a folder is
# all a new seed needs: the list of modules is generated here. A folder with only pure/ builds its
# pure library (for its tests) and registers nothing.
file(GLOB seed_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(seed_modules "")
foreach(dir ${seed_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB pure_srcs CONFIGURE_DEPENDS ${dir}/pure/*.cpp)
  if(pure_srcs)
    teletwin_module(${name}_pure ${pure_srcs} LINKS teletwin::core teletwin::robots)
    get_target_property(pure_links teletwin_${name}_pure LINK_LIBRARIES)
    if(pure_links MATCHES "mujoco")
      message(FATAL_ERROR "teletwin_${name}_pure must not link MuJoCo")
    endif()
    set(pure_target teletwin::${name}_pure)
  else()
    set(pure_target "")
  endif()
  # a seed whose pure algorithms have landed before its plugins has no register.cpp yet
  if(NOT EXISTS ${dir}/register.cpp)
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  teletwin_module(${name} ${srcs} LINKS ${pure_target} teletwin::scenario)
  string(APPEND seed_modules "TELETWIN_SEED(${name})\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/generated/teletwin_seed_modules.inc.tmp "${seed_modules}")
configure_file(${PROJECT_BINARY_DIR}/generated/teletwin_seed_modules.inc.tmp
               ${PROJECT_BINARY_DIR}/generated/teletwin_seed_modules.inc COPYONLY)
