# Shared shell functions for scripts that run keepaway matches: free ports, the classic set-up, process clean-up.
# Source it; it defines ka_free_port, ka_classic_server_args, ka_rcssserver_env, ka_join_gaps and ka_wait_udp_port.

# Prints a UDP port P such that P, P+1 and P+2 are free on 127.0.0.1.
ka_free_port() {
  python3 - <<'PY'
import random, socket
for _ in range(200):
    p = random.randint(20000, 60000)
    socks = []
    try:
        for q in (p, p + 1, p + 2):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", q)); socks.append(s)
        print(p); break
    except OSError:
        pass
    finally:
        for s in socks: s.close()
PY
}

# The classic keepaway set-up of the literature, as rcssserver tokens. $1 = port, $2 = log dir.
ka_classic_server_args() {
  local port=$1 logdir=$2
  echo "server::synch_mode=true server::keepaway=true server::keepaway_start=-1 server::keepaway_logging=true" \
       "server::keepaway_log_dir=$logdir server::keepaway_log_fixed=true server::keepaway_log_fixed_name=kwy" \
       "server::half_time=-1 server::use_offside=false server::forbid_kick_off_offside=false server::drop_ball_time=0" \
       "server::stamina_inc_max=3500 server::synch_offset=80 server::visible_angle=360" \
       "server::game_logging=false server::text_logging=false" \
       "server::port=$port server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2))"
}

# rcssserver writes server.conf, player.conf and CSVSaver.conf into ~/.rcssserver or $RCSS_CONF_DIR: prints the
# environment (for env) that keeps them in scratch dir $1, which it creates.
ka_rcssserver_env() {
  mkdir -p "$1"
  echo "HOME=$1 RCSS_CONF_DIR=$1"
}

# Prints $3 join gaps (thinks between one player's join and the next's, each 1, 2 or 3) of match seed $2, as every
# evaluator draws them (keepaway::join_gaps, through $1/keepaway_player --print-join-gaps): with the server's see
# ticks repeating every 3 cycles, the gaps mod 3 set how the players' see timers fall against each other (see
# keepaway_player --join-after and --signal-join).
ka_join_gaps() {
  "$1/keepaway_player" --print-join-gaps "$2" "$3"
}

# Waits until UDP port $1 is bound on this machine (a server that has started), at most $2 seconds; fails after.
ka_wait_udp_port() {
  local i
  for ((i = 0; i < $2 * 20; i++)); do
    if ss -Hlun "sport = :$1" 2>/dev/null | grep -q .; then return 0; fi
    sleep 0.05
  done
  return 1
}
