# bench targets: each module adds its own fragment tests/bench/<module>.cmake, included here in name order.
file(GLOB ka_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT ka_fragments)
foreach(fragment IN LISTS ka_fragments)
  include(${fragment})
endforeach()
