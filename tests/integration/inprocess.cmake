# Golden test: the in-process match and minisim + keepaway_player processes over UDP give the same .kwy log.
if(TARGET keepaway_inprocess AND TARGET minisim AND TARGET keepaway_player)
  ka_add_test(inprocess_golden_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/inprocess/golden_test.cpp
    LIBS keepaway_inprocess)
  add_dependencies(inprocess_golden_test minisim keepaway_player)
endif()

# The evaluate_policy executable (in-process policy benchmark).
if(TARGET evaluate_policy)
  ka_add_test(evaluate_policy_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/inprocess/evaluate_policy_test.cpp
    LIBS ka_options)
  add_dependencies(evaluate_policy_test evaluate_policy)
endif()
