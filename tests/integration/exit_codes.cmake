# The README's exit-code table: one test per row, over every executable.
if(TARGET minisim AND TARGET keepaway_player AND TARGET trainer AND TARGET evaluate_policy AND TARGET learn_sarsa
   AND TARGET render AND TARGET belief_errors)
  ka_add_test(exit_codes_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cli/exit_codes_test.cpp LIBS ka_options)
  add_dependencies(exit_codes_test minisim keepaway_player trainer evaluate_policy learn_sarsa render belief_errors)
endif()
