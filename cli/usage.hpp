#pragma once
// The command table of `tandem`: each subcommand's name, the function that
// runs it and its usage text, in one place so that dispatch and help cannot
// disagree. main.cpp consults it before dispatching: `tandem help CMD`,
// `tandem CMD --help` and `tandem CMD -h` print the command's usage and exit
// 0 without running it. README.md's synopsis is `tandem --help` verbatim (the
// ctest cli.help.in_readme checks it), so edit both together.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::cli {

struct Command {
  std::string_view name;                             ///< as typed: "run", "serve-twin", ...
  int (*run)(const std::vector<std::string>& args);  ///< gets the arguments after the name
  std::string_view usage;                            ///< synopsis lines, then what it does; ends in '\n'
};

/// Every subcommand, in the order `tandem --help` lists them.
[[nodiscard]] std::span<const Command> commands();

/// The command called `name`, or nullptr when there is none.
[[nodiscard]] const Command* findCommand(std::string_view name);

/// The text of `tandem --help`: how to ask for help, every command's usage
/// (each followed by a blank line) and the exit codes.
[[nodiscard]] std::string overallUsage();

/// One line for an unknown command name, listing the commands there are.
[[nodiscard]] std::string unknownCommandMessage(std::string_view name);

/// Whether a command's arguments ask for its usage: "--help" or "-h" anywhere.
[[nodiscard]] bool asksForHelp(const std::vector<std::string>& args);

}  // namespace tandem::cli
