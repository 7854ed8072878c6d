# Test-case makers shared by the suites: drawn images with known corners and map cases (map_case.h).
find_package(SeamlessOpenCV REQUIRED)
find_package(CLI11 REQUIRED)

add_library(seamless_map_case STATIC map_case.cpp)
target_include_directories(seamless_map_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seamless_map_case PUBLIC SeamlessOpenCV::OpenCV)

# seamless-make-case -o DIR [--buildings N --size S --seed K --aa]: DIR/map.png, map.obj, vertices.json.
add_executable(seamless-make-case make_case_main.cpp)
target_link_libraries(seamless-make-case PRIVATE seamless_map_case CLI11::CLI11)
