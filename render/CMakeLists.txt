# render: off-screen rendering (OSMesa), overlays, PNG stills and H.264/MP4 trial videos.
# libpng comes from Debian's libpng-dev (deps/debian-packages.txt).
find_package(PNG REQUIRED)
teletwin_layer(render . teletwin::twin PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG Threads::Threads)
# headers are included as "render/xxx.h": the include root is the project source dir
target_include_directories(teletwin_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
