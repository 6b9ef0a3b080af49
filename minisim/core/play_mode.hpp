// Play modes of rcssserver 15 and their names as the referee says them ("play_on", "kick_off_l").
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace minisim {

/// rcssserver's PlayMode, in its order.
enum class PlayMode : std::uint8_t {
  kNull,
  kBeforeKickOff,
  kTimeOver,
  kPlayOn,
  kKickOffLeft,
  kKickOffRight,
  kKickInLeft,
  kKickInRight,
  kFreeKickLeft,
  kFreeKickRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kAfterGoalLeft,
  kAfterGoalRight,
  kDropBall,
  kOffSideLeft,
  kOffSideRight,
  kPenaltyKickLeft,
  kPenaltyKickRight,
  kFirstHalfOver,
  kPause,
  kHuman,
  kFoulChargeLeft,
  kFoulChargeRight,
  kFoulPushLeft,
  kFoulPushRight,
  kFoulMultipleAttackerLeft,
  kFoulMultipleAttackerRight,
  kFoulBallOutLeft,
  kFoulBallOutRight,
  kBackPassLeft,
  kBackPassRight,
  kFreeKickFaultLeft,
  kFreeKickFaultRight,
  kCatchFaultLeft,
  kCatchFaultRight,
  kIndFreeKickLeft,
  kIndFreeKickRight,
  kPenaltySetupLeft,
  kPenaltySetupRight,
  kPenaltyReadyLeft,
  kPenaltyReadyRight,
  kPenaltyTakenLeft,
  kPenaltyTakenRight,
  kPenaltyMissLeft,
  kPenaltyMissRight,
  kPenaltyScoreLeft,
  kPenaltyScoreRight,
  kIllegalDefenseLeft,
  kIllegalDefenseRight,
  kPenaltyOnfieldLeft,
  kPenaltyOnfieldRight,
  kPenaltyFoulLeft,
  kPenaltyFoulRight,
  kGoalieCatchLeft,
  kGoalieCatchRight,
  kMax
};

/// The play mode's name as rcssserver writes it in (init ...) and (hear T referee ...), e.g. "play_on".
std::string_view play_mode_name(PlayMode mode);

/// The play mode of a name as a trainer's (change_mode NAME) gives it; nullopt when unknown.
std::optional<PlayMode> play_mode_from_name(std::string_view name);

}  // namespace minisim
