# Benchmarks: programs that print figures; the last line of each is one JSON
# object. Run them through deploy/bench.sh NAME.
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE flatslide_sim flatslide_scenegen flatslide_config flatslide_warnings)

flatslide_help_test(sim_bench)
