#pragma once

#include <CLI/CLI.hpp>

namespace drillcal::cli {

// Process exit codes shared by every sub-command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the command ran and its verdict is negative
inline constexpr int kExitBadInput = 2;  // malformed or unusable input; nothing was computed
inline constexpr int kExitDevice = 3;    // a device failed (timeout, error reply, garbage)

// Adds one sub-command to `app`; its callback stores the process exit code in `exit_code`.
using CommandSetup = void (*)(CLI::App& app, int& exit_code);

// Registers a sub-command; `order` fixes its position in --help. Call from a static initialiser.
bool RegisterCommand(int order, CommandSetup setup);

// Adds every registered sub-command to `app` in order.
void SetupRegisteredCommands(CLI::App& app, int& exit_code);

}  // namespace drillcal::cli
