#pragma once
// The Monte Carlo subcommands of `freefloat campaign` (montecarlo_command.cpp); the cursor
// stands after their name.
#include "arguments.hpp"

namespace freefloat::apps {

int monteCarloCommand(ArgumentCursor& cursor);
int mergeCommand(ArgumentCursor& cursor);

}  // namespace freefloat::apps
