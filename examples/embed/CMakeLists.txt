# An application that embeds ontoplan: built against the installed package, not its source.
#   cmake -S examples/embed -B build -G Ninja -DCMAKE_PREFIX_PATH=/opt/ontoplan
#   cmake --build build && build/embed
cmake_minimum_required(VERSION 3.25)
project(ontoplan_embed LANGUAGES CXX)

find_package(ontoplan 0.1 CONFIG REQUIRED)

add_executable(embed main.cpp)
target_compile_features(embed PRIVATE cxx_std_20)
target_link_libraries(embed PRIVATE ontoplan::knowledge ontoplan::planner ontoplan::compiler ontoplan::pddl)
# The installed rules, domain and map, found through the package.
target_compile_definitions(embed PRIVATE ONTOPLAN_DATA="${ontoplan_DATA_DIR}")
