// SPDX-License-Identifier: MIT
/// @file apps/plankton/main.cpp
/// Entry point of the `plankton` program: dispatches to the registered subcommands.
#include <plankton/version.hpp>
#include <plankton/core/error.hpp>

#include "cli.hpp"

namespace {

void print_help(std::ostream& os) {
  auto cmds = plankton::cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  os << "plankton " << plankton::version_string << " -- hierarchical task and motion planning for plank structures\n\n"
     << "usage: plankton <command> [options]\n\ncommands:\n";
  for (const auto& c : cmds)
    os << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << "\n";
  os << "\nRun 'plankton <command> --help' for the options of a command.\n"
     << "Exit codes: 0 success; 1 goal not achieved (see each command); 2 usage error; 3 input error\n"
     << "(printed as file:line:col: error[id]: message); other codes are documented per command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_help(std::cerr);
    return plankton::cli::exit_usage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(std::cout);
    return plankton::cli::exit_ok;
  }
  if (args[0] == "--version") {
    std::cout << "plankton " << plankton::version_string << "\n";
    return plankton::cli::exit_ok;
  }
  const auto& cmds = plankton::cli::commands();
  auto it = std::find_if(cmds.begin(), cmds.end(), [&](const auto& c) { return c.name == args[0]; });
  if (it == cmds.end()) {
    std::cerr << "plankton: unknown command '" << args[0] << "'\n\n";
    print_help(std::cerr);
    return plankton::cli::exit_usage;
  }
  try {
    return it->run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const plankton::cli::UsageError& e) {
    std::cerr << e.what() << "\n";
    return plankton::cli::exit_usage;
  } catch (const plankton::InputError& e) {
    std::cerr << e.what() << "\n";
    return plankton::cli::exit_input;
  } catch (const plankton::Error& e) {
    std::cerr << "plankton: error[" << e.id() << "]: " << e.what() << "\n";
    return plankton::cli::exit_input;
  } catch (const std::exception& e) {
    std::cerr << "plankton: internal error: " << e.what() << "\n";
    return 4;
  }
}
