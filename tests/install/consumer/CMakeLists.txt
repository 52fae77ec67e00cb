# A user's own project against an installed teletwin: find_package(teletwin) and link a layer.
cmake_minimum_required(VERSION 3.25)
project(teletwin_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(teletwin 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE teletwin::modules)
