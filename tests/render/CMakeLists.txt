# Tests of ka_render: pixel checks on constructed logs, GIF frame counts, the render CLI.
ka_add_test(render_test SOURCES render_test.cpp LIBS ka_render)
add_dependencies(render_test render)
