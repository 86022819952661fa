# The one adapter to SUMO (libsumo in-process, libtraci for a separate process).
add_library(sim_sumo src/sumo_world.cpp src/sumo_world_traci.cpp)
target_include_directories(sim_sumo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_sumo PUBLIC sim_loop PRIVATE ${SUMOCPP} ${TRACICPP})
