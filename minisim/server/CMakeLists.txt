# minisim_server: handshake, sessions, per-version encoding, clocks, UDP front end; and the minisim executable.
