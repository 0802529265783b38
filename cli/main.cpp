// tandem: plan and run human-aware manipulation tasks.
#include "commands.hpp"
#include "usage.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/twin/input_error.hpp>

#include <exception>
#include <iostream>

namespace {

/// `tandem help [COMMAND]`: the usage of COMMAND, or of every command.
int helpCommand(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cout << tandem::cli::overallUsage();
    return 0;
  }
  if (args.size() > 1) {
    std::cerr << "tandem help: expects one COMMAND, got " << args.size() << " arguments\n";
    return 2;
  }
  const tandem::cli::Command* command = tandem::cli::findCommand(args[0]);
  if (!command) {
    std::cerr << "tandem help: " << tandem::cli::unknownCommandMessage(args[0]) << "\n";
    return 2;
  }
  std::cout << command->usage;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << tandem::cli::overallUsage();
    return 2;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  if (name == "-h" || name == "--help") return helpCommand({});
  if (name == "help") return helpCommand(args);
  const tandem::cli::Command* command = tandem::cli::findCommand(name);
  if (!command) {
    std::cerr << "tandem: " << tandem::cli::unknownCommandMessage(name) << "\n";
    return 2;
  }
  if (tandem::cli::asksForHelp(args)) {
    std::cout << command->usage;
    return 0;
  }
  try {
    return command->run(args);
  } catch (const tandem::cli::UsageError& e) {
    std::cerr << "tandem " << name << ": " << e.message << "\n" << command->usage;
    return 2;
  } catch (const tandem::twin::InputError& e) {
    std::cerr << "tandem: " << e.what() << "\n";
    return 2;
  } catch (const tandem::behaviors::JournalError& e) {
    std::cerr << "tandem: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tandem: error: " << e.what() << "\n";
    return 1;
  }
}
