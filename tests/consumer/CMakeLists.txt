# A CMake project that uses an installed dragon: find_package(dragon) -> dragon::dragon.
cmake_minimum_required(VERSION 3.18)
project(dragon_consumer C)
find_package(dragon 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE dragon::dragon)
