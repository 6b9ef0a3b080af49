# Golden test: the in-process match and minisim + keepaway_player processes over UDP give the same .kwy log.
if(TARGET keepaway_inprocess AND TARGET minisim AND TARGET keepaway_player)
  ka_add_test(inprocess_golden_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/inprocess/golden_test.cpp
    LIBS keepaway_inprocess)
  add_dependencies(inprocess_golden_test minisim keepaway_player)
endif()
