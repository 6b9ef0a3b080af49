# ka_render (scenes from game logs, Cairo painting, PNG and GIF output) and the render executable.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)

add_library(ka_render
  field_painter.cpp
  gif_writer.cpp
  scene_builder.cpp
)
target_link_libraries(ka_render PUBLIC ka_options rcss_protocol keepaway trainer_core PkgConfig::CAIRO GIF::GIF)

add_executable(render render_main.cpp)
target_link_libraries(render PRIVATE ka_render CLI11::CLI11)
