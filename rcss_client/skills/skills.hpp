// All client skills in one include: movement (turn_to, go_to_point, intercept) and kicking (kick_to_point, hold_ball).
#pragma once

#include "rcss_client/skills/command.hpp"
#include "rcss_client/skills/kick.hpp"
#include "rcss_client/skills/movement.hpp"
