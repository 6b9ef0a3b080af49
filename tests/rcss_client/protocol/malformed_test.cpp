// A table of malformed, truncated and hostile messages: each gives the expected typed error, with context, and no
// crash.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rcss_client/protocol/decoder.hpp"

namespace rcss::protocol {
namespace {

struct Case {
  std::string name;
  std::string text;
  ErrorKind kind;
};

std::vector<Case> cases() {
  const std::string sb_head = "(sense_body 3 (view_mode high normal) ";
  std::vector<Case> c = {
      {"empty", "", ErrorKind::kEmpty},
      {"only_spaces", "   \n\t ", ErrorKind::kEmpty},
      {"only_nul", std::string(1, '\0'), ErrorKind::kEmpty},
      {"nul_first_then_message", std::string("\0(think)", 8), ErrorKind::kEmpty},
      {"unbalanced_open", "(see 1 ((f c) 1 2)", ErrorKind::kUnbalanced},
      {"truncated_sense_body", "(sense_body 3 (view_mode high normal) (stam", ErrorKind::kUnbalanced},
      {"nul_cuts_message", std::string("(see 1 ((f c)\0 1 2))", 20), ErrorKind::kUnbalanced},
      {"unexpected_close", "(think))", ErrorKind::kUnexpectedClose},
      {"close_first", ")(think)", ErrorKind::kUnexpectedClose},
      {"unterminated_string", "(hear 1 self \"abc)", ErrorKind::kUnterminatedString},
      {"bare_atom", "think", ErrorKind::kTrailingGarbage},
      {"text_after_message", "(think) x", ErrorKind::kTrailingGarbage},
      {"two_messages", "(think)(think)", ErrorKind::kTrailingGarbage},
      {"too_deep", std::string(40, '(') + std::string(40, ')'), ErrorKind::kTooDeep},
      {"garbage_64k", std::string(64 * 1024, 'x'), ErrorKind::kTooLong},
      {"unknown_message", "(frobnicate 1 2)", ErrorKind::kUnknownMessage},
      {"no_head", "(())", ErrorKind::kUnknownMessage},
      {"empty_list", "()", ErrorKind::kUnknownMessage},
      {"see_no_time", "(see)", ErrorKind::kMissingField},
      {"see_bad_time", "(see x ((f c) 1 2))", ErrorKind::kBadNumber},
      {"see_negative_time", "(see -5 ((f c) 1 2))", ErrorKind::kBadValue},
      {"see_unknown_object", "(see 1 ((z) 1 2))", ErrorKind::kBadValue},
      {"see_unknown_flag", "(see 1 ((f x y) 1 2))", ErrorKind::kBadValue},
      {"see_flag_60", "(see 1 ((f t l 60) 1 2))", ErrorKind::kBadValue},
      {"see_unknown_line", "(see 1 ((l x) 1 2))", ErrorKind::kBadValue},
      {"see_nan", "(see 1 ((b) nan 2))", ErrorKind::kBadNumber},
      {"see_inf", "(see 1 ((b) inf 2))", ErrorKind::kBadNumber},
      {"see_huge_number", "(see 1 ((b) 1e999 2))", ErrorKind::kBadNumber},
      {"see_hex_junk", "(see 1 ((b) 0x1g 2))", ErrorKind::kBadNumber},
      {"see_object_without_values", "(see 1 ((b)))", ErrorKind::kMissingField},
      {"see_ball_wrong_arity", "(see 1 ((b) 1 2 3))", ErrorKind::kBadValue},
      {"see_player_too_many", "(see 1 ((p \"A\" 1) 1 2 3 4 5 6 7 8))", ErrorKind::kBadValue},
      {"see_player_five_values", "(see 1 ((p \"A\" 1) 1 2 3 4 5))", ErrorKind::kBadValue},
      {"see_player_unum_0", "(see 1 ((p \"A\" 0) 1 2))", ErrorKind::kBadValue},
      {"see_player_unum_99", "(see 1 ((p \"A\" 99) 1 2))", ErrorKind::kBadValue},
      {"see_player_unquoted_team", "(see 1 ((p A 1) 1 2))", ErrorKind::kBadValue},
      {"see_player_bad_goalie", "(see 1 ((p \"A\" 1 keeper) 1 2))", ErrorKind::kBadValue},
      {"see_mark_not_last", "(see 1 ((p \"A\" 1) 1 2 k 3))", ErrorKind::kBadValue},
      {"see_mark_on_flag", "(see 1 ((f c) 1 2 k))", ErrorKind::kBadValue},
      {"see_two_balls", "(see 1 ((b) 1 2) ((b) 3 4))", ErrorKind::kBadValue},
      {"see_object_not_list", "(see 1 5)", ErrorKind::kBadValue},
      {"see_name_not_list", "(see 1 (b 1 2))", ErrorKind::kBadValue},
      {"sense_body_missing_stamina", sb_head + "(speed 0 0) (head_angle 0))", ErrorKind::kMissingField},
      {"sense_body_bad_view", "(sense_body 3 (view_mode ultra normal) (stamina 1 1) (speed 0 0) (head_angle 0))",
       ErrorKind::kBadValue},
      {"sense_body_stamina_arity", sb_head + "(stamina 1 2 3 4) (speed 0 0) (head_angle 0))", ErrorKind::kBadValue},
      {"sense_body_speed_arity", sb_head + "(stamina 1 1) (speed 0) (head_angle 0))", ErrorKind::kMissingField},
      {"sense_body_negative_count", sb_head + "(stamina 1 1) (speed 0 0) (head_angle 0) (kick -1))",
       ErrorKind::kBadValue},
      {"sense_body_count_overflow", sb_head + "(stamina 1 1) (speed 0 0) (head_angle 0) (kick 99999999999))",
       ErrorKind::kBadNumber},
      {"sense_body_fractional_count", sb_head + "(stamina 1 1) (speed 0 0) (head_angle 0) (dash 1.5))",
       ErrorKind::kBadNumber},
      {"sense_body_bad_card", sb_head + "(stamina 1 1) (speed 0 0) (head_angle 0) (foul (charged 0) (card blue)))",
       ErrorKind::kBadValue},
      {"sense_body_bad_collision", sb_head + "(stamina 1 1) (speed 0 0) (head_angle 0) (collision wall))",
       ErrorKind::kBadValue},
      {"sense_body_stamina_nan", sb_head + "(stamina NaN 1) (speed 0 0) (head_angle 0))", ErrorKind::kBadNumber},
      {"sense_body_item_not_list", sb_head + "stamina)", ErrorKind::kBadValue},
      {"hear_no_message", "(hear 5 referee)", ErrorKind::kMissingField},
      {"hear_no_sender", "(hear 5)", ErrorKind::kMissingField},
      {"hear_bad_direction", "(hear 5 abc our 1 \"x\")", ErrorKind::kBadNumber},
      {"hear_direction_out_of_range", "(hear 5 400 our 1 \"x\")", ErrorKind::kBadValue},
      {"hear_bad_unum", "(hear 5 10 our 12 \"x\")", ErrorKind::kBadValue},
      {"hear_trainer_bad_time", "(hear referee x play_on)", ErrorKind::kBadNumber},
      {"init_wrong_arity", "(init l 1)", ErrorKind::kMissingField},
      {"init_bad_side", "(init x 1 before_kick_off)", ErrorKind::kBadValue},
      {"init_bad_unum", "(init l 12 before_kick_off)", ErrorKind::kBadValue},
      {"init_too_many", "(init l 1 play_on extra)", ErrorKind::kBadValue},
      {"think_with_args", "(think 1)", ErrorKind::kBadValue},
      {"ok_nothing", "(ok)", ErrorKind::kMissingField},
      {"error_nothing", "(error)", ErrorKind::kMissingField},
      {"server_param_not_pair", "(server_param (ball_decay))", ErrorKind::kMissingField},
      {"server_param_bad_number", "(server_param (ball_decay fast))", ErrorKind::kBadNumber},
      {"server_param_int_fraction", "(server_param (half_time 1.5))", ErrorKind::kBadNumber},
      {"server_param_three", "(server_param (ball_decay 1 2))", ErrorKind::kBadValue},
      {"server_param_list_value", "(server_param (ball_decay (1)))", ErrorKind::kBadValue},
      {"player_type_no_id", "(player_type (player_decay 0.4))", ErrorKind::kMissingField},
      {"player_type_negative_id", "(player_type (id -1))", ErrorKind::kBadValue},
      {"player_type_inf", "(player_type (id 1)(player_decay inf))", ErrorKind::kBadNumber},
      {"see_global_player_arity", "(see_global 1 ((p \"A\" 1) 1 2 3))", ErrorKind::kBadValue},
      {"see_global_ball_arity", "(see_global 1 ((b) 1 2))", ErrorKind::kBadValue},
      {"see_global_unknown", "(see_global 1 ((q) 1 2))", ErrorKind::kBadValue},
      {"change_player_type_bad", "(change_player_type x)", ErrorKind::kBadNumber},
      {"change_player_type_negative", "(change_player_type 2 -3)", ErrorKind::kBadValue},
      {"score_arity", "(score 10 1)", ErrorKind::kMissingField},
      {"score_negative", "(score 10 -1 0)", ErrorKind::kBadValue},
  };
  return c;
}

TEST(Malformed, EachGivesItsTypedErrorWithContext) {
  const auto table = cases();
  ASSERT_GE(table.size(), 30u);
  MessageDecoder d;
  Message m;
  for (const auto& c : table) {
    const auto err = d.decode(c.text, m);
    ASSERT_TRUE(err.has_value()) << c.name << " decoded as " << message_name(m);
    EXPECT_EQ(err->kind, c.kind) << c.name << ": " << err->to_string();
    EXPECT_LE(err->offset, c.text.size()) << c.name;
    EXPECT_LE(err->snippet.size(), 4u * 40u) << c.name;
    EXPECT_FALSE(err->to_string().empty());
    if (c.kind != ErrorKind::kEmpty) {
      EXPECT_FALSE(err->snippet.empty()) << c.name;
    }
  }
  // The decoder still works after all that.
  EXPECT_FALSE(d.decode("(think)", m).has_value());
}

TEST(Malformed, ErrorPointsAtTheFault) {
  MessageDecoder d;
  Message m;
  const std::string text = "(see 1 ((f c) 1 2) ((b) 1 nan))";
  const auto err = d.decode(text, m);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->kind, ErrorKind::kBadNumber);
  EXPECT_EQ(err->offset, text.find("nan"));
  EXPECT_NE(err->snippet.find("nan"), std::string::npos);
}

TEST(Malformed, EveryPrefixOfARealSeeFailsCleanly) {
  const std::string see =
      "(see 5 ((f c) 12.9 6 -0.258 0.1) ((g r) 44.7 126) ((b) 22.2 5 -0.444 0) ((p \"keepers\" 2) 22.2 3 -0.444 0.2 "
      "170 160) ((P) 3 180) ((l t) 65.4 -42))";
  MessageDecoder d;
  Message m;
  for (std::size_t n = 0; n < see.size(); ++n) EXPECT_TRUE(d.decode(see.substr(0, n), m).has_value()) << n;
  EXPECT_FALSE(d.decode(see, m).has_value());
}

}  // namespace
}  // namespace rcss::protocol
