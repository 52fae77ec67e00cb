# teletwin_unity(TARGET): the target's sources in unity batches when TELETWIN_UNITY_BUILD is on;
# a source that cannot share a translation unit sets SKIP_UNITY_BUILD_INCLUSION
function(teletwin_unity target)
  if(TELETWIN_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${TELETWIN_UNITY_BATCH})
  endif()
endfunction()

# teletwin_layer(NAME DIR DEPS...): a static library from DIR/**/*.cpp (DIR relative to the
# calling CMakeLists), include root = the calling directory, alias teletwin::NAME, installed and
# exported. A layer without sources yet is skipped with a status message.
function(teletwin_layer name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    message(STATUS "teletwin: layer ${name} has no sources yet")
    return()
  endif()
  add_library(teletwin_${name} STATIC ${srcs})
  add_library(teletwin::${name} ALIAS teletwin_${name})
  set_target_properties(teletwin_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(teletwin_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/teletwin>)
  target_link_libraries(teletwin_${name} PUBLIC ${ARGN})
  set_property(GLOBAL APPEND PROPERTY TELETWIN_LAYERS teletwin_${name})
  teletwin_unity(teletwin_${name})
endfunction()

# teletwin_module(NAME SOURCES... LINKS DEPS...): a static library from explicit sources (a seed
# module's or the modules list's), include root src/, alias teletwin::NAME, installed and exported.
function(teletwin_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS")
  add_library(teletwin_${name} STATIC ${arg_UNPARSED_ARGUMENTS})
  add_library(teletwin::${name} ALIAS teletwin_${name})
  set_target_properties(teletwin_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(teletwin_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/teletwin>)
  target_link_libraries(teletwin_${name} PUBLIC ${arg_LINKS})
  set_property(GLOBAL APPEND PROPERTY TELETWIN_LAYERS teletwin_${name})
  teletwin_unity(teletwin_${name})
endfunction()
