# minisim_integration_test: the minisim executable over UDP against rcssserver 15.0.1's transcripts (free ports,
# child processes always reaped).
if(TARGET minisim)
  ka_add_test(minisim_integration_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/minisim/minisim_e2e_test.cpp
    LIBS ka_options)
  add_dependencies(minisim_integration_test minisim)
endif()
