# Benchmarks: small drivers that print figures (run by scripts/bench-*.sh, not by CI).
add_executable(kb_bench kb_bench.cpp)
target_link_libraries(kb_bench PRIVATE ontoplan::kb)
