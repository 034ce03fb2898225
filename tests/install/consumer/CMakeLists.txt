# A tiny outside project that uses an installed meo through find_package.
cmake_minimum_required(VERSION 3.20)
project(meo_consumer C)
find_package(meo 0.1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE meo::meo)
add_executable(edit_consumer edit.c)
target_link_libraries(edit_consumer PRIVATE meo::meo)
