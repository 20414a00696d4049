# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project that asks for the CAD component: it knows the package only through find_package.
cmake_minimum_required(VERSION 3.16)
project(consumer_cad CXX)
find_package(Sweep_mesher_3 REQUIRED COMPONENTS CAD)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Sweep_mesher_3::CAD)
