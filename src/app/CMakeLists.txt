# the `teletwin` command line; every app/cmd_*.cpp registers one subcommand
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(teletwin ${app_srcs})
teletwin_unity(teletwin)
teletwin_sanitizer_defaults(teletwin)
get_property(teletwin_layers GLOBAL PROPERTY TELETWIN_LAYERS)
target_link_libraries(teletwin PRIVATE ${teletwin_layers})
target_include_directories(teletwin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# the binary sits at the top of the build folder, where the README's commands expect it
set_target_properties(teletwin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `teletwin report` runs this script, found next to the executable (here and in the installed bindir)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/teletwin_report.py ${PROJECT_BINARY_DIR}/teletwin_report.py COPYONLY)
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/teletwin_report.py DESTINATION ${CMAKE_INSTALL_BINDIR})
