# Integration test of keepaway_player: 3 keepers and 2 takers (processes) on minisim over UDP, synchronous mode.
if(TARGET minisim AND TARGET keepaway_player)
  ka_add_test(keepaway_integration_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/keepaway/match_test.cpp
    LIBS ka_options nlohmann_json::nlohmann_json)
  add_dependencies(keepaway_integration_test minisim keepaway_player)
  ka_add_test(keepaway_player_cli_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/keepaway/player_cli_test.cpp
    LIBS ka_options keepaway)
  add_dependencies(keepaway_player_cli_test keepaway_player)
endif()
if(TARGET belief_errors)
  ka_add_test(belief_errors_cli_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/keepaway/belief_errors_cli_test.cpp
    LIBS ka_options)
  add_dependencies(belief_errors_cli_test belief_errors)
endif()
