# Reading finished runs back, and drawing them (OpenCV, off-screen).
add_library(sim_render src/draw.cpp src/plots.cpp src/run_data.cpp src/run_images.cpp src/scene.cpp)
target_include_directories(sim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(sim_render PUBLIC sim_io ${OpenCV_LIBS})
