#!/usr/bin/env python3
"""Generates rcss_client/protocol/params_table.inc from a real rcssserver 15.0.1 transcript and params_help.py.

Run once by hand when the parameter set changes; the output is committed. Every row carries the name, type,
rcssserver 15.0.1 default, unit, help text and allowed range (KA_NO_MIN / KA_NO_MAX when unbounded).
"""
import re, sys, pathlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import params_help

root = pathlib.Path(__file__).resolve().parents[2]
lines = (root / "tests/data/transcripts/rcssserver15/v15_player.txt").read_text().splitlines()
server = next(l for l in lines if l.startswith("(server_param"))
player = next(l for l in lines if l.startswith("(player_param"))
pat = re.compile(r'\(([a-z_0-9]+) ("[^"]*"|[^)]*)\)')

BOOL = {"auto_mode","back_passes","coach","coach_w_referee","forbid_kick_off_offside","fullstate_l","fullstate_r",
 "game_log_dated","game_log_fixed","game_logging","golden_goal","keepaway","keepaway_log_dated","keepaway_log_fixed",
 "keepaway_logging","log_times","old_coach_hear","pen_allow_mult_kicks","pen_coach_moves_players","pen_random_winner",
 "penalty_shoot_outs","profile","proper_goal_kicks","record_messages","send_comms","synch_mode","team_actuator_noise",
 "text_log_dated","text_log_fixed","text_logging","use_offside","verbose","wind_none","wind_random","allow_mult_default_type"}
INT = {"catch_ban_cycle","clang_advice_win","clang_define_win","clang_del_win","clang_info_win","clang_mess_delay",
 "clang_mess_per_cycle","clang_meta_win","clang_rule_win","clang_win_size","coach_port","connect_wait","drop_ball_time",
 "extra_half_time","foul_cycles","free_kick_faults","freeform_send_period","freeform_wait_period","game_log_compression",
 "game_log_version","game_over_wait","goalie_max_moves","half_time","hear_decay","hear_inc","hear_max","keepaway_start",
 "kick_off_wait","max_goal_kicks","nr_extra_halfs","nr_normal_halfs","olcoach_port","pen_before_setup_wait",
 "pen_max_extra_kicks","pen_nr_kicks","pen_ready_wait","pen_setup_wait","pen_taken_wait","point_to_ban",
 "point_to_duration","port","recv_step","say_coach_cnt_max","say_coach_msg_size","say_msg_size","send_step",
 "send_vi_step","sense_body_step","simulator_step","slow_down_factor","start_goal_l","start_goal_r","synch_micro_sleep",
 "synch_offset","synch_see_offset","tackle_cycles","text_log_compression","player_types","pt_max","random_seed","subs_max"}
UNITS = {"ball_decay":"per cycle","ball_size":"m","player_size":"m","kickable_margin":"m","player_speed_max":"m/cycle",
 "ball_speed_max":"m/cycle","visible_angle":"deg","visible_distance":"m","keepaway_length":"m","keepaway_width":"m",
 "simulator_step":"ms","send_step":"ms","sense_body_step":"ms","synch_offset":"ms","audio_cut_dist":"m",
 "control_radius":"m","maxmoment":"deg","minmoment":"deg","maxneckang":"deg","minneckang":"deg","maxneckmoment":"deg",
 "minneckmoment":"deg","dash_angle_step":"deg","max_dash_angle":"deg","min_dash_angle":"deg","goal_width":"m",
 "tackle_dist":"m","tackle_width":"m","tackle_back_dist":"m","catchable_area_l":"m","catchable_area_w":"m",
 "ball_stuck_area":"m","pen_dist_x":"m","pen_max_goalie_dist_x":"m","offside_active_area_size":"m",
 "offside_kick_margin":"m","ckick_margin":"m","ball_accel_max":"m/cycle^2","player_accel_max":"m/cycle^2",
 "synch_see_offset":"ms","recv_step":"ms","send_vi_step":"ms","half_time":"s","extra_half_time":"s",
 "keepaway_start":"s","drop_ball_time":"cycles","catch_ban_cycle":"cycles","tackle_cycles":"cycles",
 "point_to_ban":"cycles","point_to_duration":"cycles","foul_cycles":"cycles","say_msg_size":"chars",
 "max_dash_power":"","min_dash_power":"","wind_dir":"deg"}

# The transcript ran in keepaway synchronous mode on other ports; these are rcssserver 15.0.1's built-in defaults.
DEFAULTS = {"keepaway":"0","synch_mode":"0","port":"6000","coach_port":"6001","olcoach_port":"6002",
 "keepaway_log_fixed":"0","keepaway_log_dir":'"./"',"keepaway_log_fixed_name":'"rcssserver"',"drop_ball_time":"100",
 "half_time":"300","use_offside":"1","forbid_kick_off_offside":"1","game_logging":"1","text_logging":"1",
 "coach_w_referee":"0","random_seed":"-1"}

def typ(name, val):
    if val.startswith('"'): return "std::string"
    if name in BOOL: return "bool"
    if name in INT: return "int"
    return "double"

def bound(v, none):
    if v is None: return none
    v = float(v)
    return repr(v) if v != int(v) else f"{int(v)}.0"

def emit(kind, line):
    out = []
    body = line[line.index(" "):]
    for name, val in pat.findall(body):
        val = DEFAULTS.get(name, val)
        t = typ(name, val)
        lit = val if t == "std::string" else ("true" if (t == "bool" and val != "0") else ("false" if t == "bool" else val))
        if t == "double" and re.fullmatch(r"-?\d+", val): lit = val + ".0"
        table = params_help.SERVER if kind == "server" else params_help.PLAYER
        if name not in table: sys.exit(f"no help text for {kind}::{name} in params_help.py")
        help_text, lo, hi = table[name]
        if t in ("bool", "std::string"): lo = hi = None
        out.append((name, t, lit, UNITS.get(name, ""), help_text, bound(lo, "KA_NO_MIN"), bound(hi, "KA_NO_MAX")))
    return out

sp = emit("server", server)
pp = emit("player", player)
with open(root / "rcss_client/protocol/params_table.inc", "w") as f:
    f.write("// Generated by scripts/dev/gen_params.py from rcssserver 15.0.1's (server_param) and (player_param): do not edit.\n")
    f.write("// X(name, type, default, unit, help, min, max) for every parameter, in the order rcssserver sends them.\n")
    f.write("#define KA_SERVER_PARAMS(X) \\\n")
    f.write(" \\\n".join(f'  X({n}, {t}, {l}, "{u}", "{h}", {a}, {b})' for n, t, l, u, h, a, b in sp) + "\n\n")
    f.write("#define KA_PLAYER_PARAMS(X) \\\n")
    f.write(" \\\n".join(f'  X({n}, {t}, {l}, "{u}", "{h}", {a}, {b})' for n, t, l, u, h, a, b in pp) + "\n")
print(len(sp), len(pp))
