# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project: it knows the package only through find_package.
cmake_minimum_required(VERSION 3.16)
project(consumer CXX)
find_package(Sweep_mesher_3 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Sweep_mesher_3::Sweep_mesher_3)
