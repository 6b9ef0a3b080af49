# rcss_protocol: s-expression codec, typed messages and commands, parameters. No sockets.
add_library(rcss_protocol
  commands.cpp
  decode_error.cpp
  decode_hear.cpp
  decode_init.cpp
  decode_misc.cpp
  decode_params.cpp
  decode_see.cpp
  decode_see_global.cpp
  decode_sense_body.cpp
  decode_util.cpp
  decoder.cpp
  format_g.cpp
  game_log_reader.cpp
  landmarks.cpp
  params.cpp
  sexpr.cpp
)
target_link_libraries(rcss_protocol PUBLIC ka_options)
