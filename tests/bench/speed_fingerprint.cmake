# speed_fingerprint: a fixed-seed in-process match's .kwy and state hash (checks speed changes alter no result).
if(TARGET keepaway_inprocess)
  add_executable(speed_fingerprint ${CMAKE_CURRENT_LIST_DIR}/speed_fingerprint.cpp)
  target_link_libraries(speed_fingerprint PRIVATE keepaway_inprocess)
endif()
