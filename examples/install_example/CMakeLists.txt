# SPDX-License-Identifier: MIT
# A program of its own that uses the installed robomech package (README, "Use robomech from your
# own CMake project"). Configure with -DCMAKE_PREFIX_PATH=<the prefix robomech is installed in>.
cmake_minimum_required(VERSION 3.20)
project(robomech_install_example LANGUAGES CXX)

find_package(robomech REQUIRED)

add_executable(install_example main.cpp)
target_link_libraries(install_example PRIVATE robomech::robomech)
