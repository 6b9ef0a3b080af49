// All client skills in one include: movement (turn_to_point, go_to_point, intercept, ...) and kicking (kick_to_point,
// hold_ball), each returning one BodyCommand for the cycle.
#pragma once

#include "rcss_client/skills/body_command.hpp"
#include "rcss_client/skills/command.hpp"
#include "rcss_client/skills/kick.hpp"
#include "rcss_client/skills/movement.hpp"
