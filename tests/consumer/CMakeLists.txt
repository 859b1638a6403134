# A CMake project that uses an installed dragon: find_package(dragon) ->
# dragon::dragon (the shared library) and dragon::dragon_static (the static one).
cmake_minimum_required(VERSION 3.18)
project(dragon_consumer C)
find_package(dragon 0.2 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE dragon::dragon)
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE dragon::dragon_static)
