# flatslide_process: what every process main of the distributed system
# shares (signals, incarnation, heartbeat, log lines, the common command
# line). Knows no process: their settings are composed in cluster/.
add_library(flatslide_process src/process.cc)
target_include_directories(flatslide_process PUBLIC include)
target_link_libraries(flatslide_process PUBLIC flatslide_transport PRIVATE flatslide_cli flatslide_warnings)
