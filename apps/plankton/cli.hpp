// SPDX-License-Identifier: MIT
/// @file apps/plankton/cli.hpp
/// The `plankton` program's shared command-line machinery: a command registry and a small declarative
/// argument parser (options, flags, positionals, numeric lists that may start with '-').
///
/// Every subcommand lives in its own `cmd_*.cpp` and registers itself with `PLANKTON_REGISTER_COMMAND`.
/// Exit codes shared by all commands: 0 success, 2 usage error (`cli::UsageError`), 3 input error
/// (`plankton::InputError`, printed as `file:line:col: error[id]: message`).
#pragma once

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace plankton::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  exit_ok = 0,           ///< success
  exit_failure = 1,      ///< the command ran but did not achieve its goal (see each command)
  exit_usage = 2,        ///< bad command line
  exit_input = 3,        ///< bad input file / values
};

/// Bad command line (unknown option, missing value, ...): exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A subcommand: name, one-line summary, entry point taking the arguments after the name.
struct Command {
  std::string name;                                      ///< e.g. "plan"
  std::string summary;                                   ///< one line for `plankton --help`
  std::function<int(const std::vector<std::string>&)> run;  ///< returns the exit code
  int order = 100;                                       ///< position in `plankton --help`
};

/// The registry of subcommands (filled by static registration in each cmd_*.cpp).
inline std::vector<Command>& commands() {
  static std::vector<Command> registry;
  return registry;
}

/// Registers a command at static-initialisation time.
struct Registrar {
  /// Add `c` to the registry.
  explicit Registrar(Command c) { commands().push_back(std::move(c)); }
};

/// True if `s` looks like a number (so "-0.5" is a value, not an option).
inline bool looks_numeric(std::string_view s) {
  if (s.empty()) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  return i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' ||
                          s.substr(i) == "nan" || s.substr(i) == "inf");
}

/// Parse a double, rejecting trailing garbage; NaN is returned as NaN (callers decide).
inline std::optional<double> parse_double(std::string_view s) {
  std::string tmp(s);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(tmp.c_str(), &end);
  if (tmp.empty() || end != tmp.c_str() + tmp.size() || errno == ERANGE) return std::nullopt;
  return v;
}

/// Parse a signed 64-bit integer, rejecting trailing garbage.
inline std::optional<long long> parse_int(std::string_view s) {
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

/// Declarative parser for one (sub)command. Declare, then `parse()`; `--help`/`-h` prints help.
class Parser {
 public:
  /// `usage_name` like "plankton plan"; `description` is printed under the usage line.
  Parser(std::string usage_name, std::string description)
      : name_(std::move(usage_name)), description_(std::move(description)) {}

  /// Boolean flag (`--json`).
  Parser& flag(std::string name, std::string help, bool* out) {
    opts_.push_back({std::move(name), "", std::move(help), Kind::flag, out, nullptr, nullptr, 0});
    return *this;
  }
  /// Option with one string value (`--search ff`).
  Parser& option(std::string name, std::string metavar, std::string help, std::string* out) {
    opts_.push_back({std::move(name), std::move(metavar), std::move(help), Kind::string, nullptr, out, nullptr, 1});
    return *this;
  }
  /// Option with a list of numbers: `count` values exactly, or all following numeric tokens when count = 0.
  Parser& numbers(std::string name, std::string metavar, std::string help, std::vector<double>* out,
                  int count = 0) {
    opts_.push_back({std::move(name), std::move(metavar), std::move(help), Kind::numbers, nullptr, nullptr, out, count});
    return *this;
  }
  /// Required positional argument (in declaration order).
  Parser& positional(std::string metavar, std::string help, std::string* out) {
    pos_.push_back({std::move(metavar), std::move(help), out, false});
    return *this;
  }
  /// Optional positional argument.
  Parser& optional_positional(std::string metavar, std::string help, std::string* out) {
    pos_.push_back({std::move(metavar), std::move(help), out, true});
    return *this;
  }
  /// Collect all remaining positionals (e.g. joint values `Q...`, numbers allowed).
  Parser& rest(std::string metavar, std::string help, std::vector<std::string>* out) {
    rest_meta_ = std::move(metavar);
    rest_help_ = std::move(help);
    rest_ = out;
    return *this;
  }
  /// Extra text printed at the end of `--help` (exit codes, examples).
  Parser& epilog(std::string text) {
    epilog_ = std::move(text);
    return *this;
  }

  /// Parse; returns false when help was printed (caller returns exit_ok). Throws UsageError.
  bool parse(const std::vector<std::string>& args) {
    std::size_t npos = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--help" || a == "-h") {
        std::cout << help();
        return false;
      }
      if (a.size() > 1 && a[0] == '-' && !looks_numeric(a)) {
        std::string key = a, inline_value;
        bool has_inline = false;
        if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
          key = a.substr(0, eq);
          inline_value = a.substr(eq + 1);
          has_inline = true;
        }
        auto it = std::find_if(opts_.begin(), opts_.end(), [&](const Opt& o) { return o.name == key; });
        if (it == opts_.end()) throw UsageError(name_ + ": unknown option '" + key + "' (see --help)");
        switch (it->kind) {
          case Kind::flag:
            if (has_inline) throw UsageError(name_ + ": option " + key + " takes no value");
            *it->flag_out = true;
            break;
          case Kind::string:
            if (has_inline) {
              *it->string_out = inline_value;
            } else {
              if (i + 1 >= args.size()) throw UsageError(name_ + ": option " + key + " needs a value " + it->metavar);
              *it->string_out = args[++i];
            }
            break;
          case Kind::numbers: {
            it->numbers_out->clear();
            auto push = [&](const std::string& tok) {
              auto v = parse_double(tok);
              if (!v) throw UsageError(name_ + ": option " + key + ": '" + tok + "' is not a number");
              it->numbers_out->push_back(*v);
            };
            if (has_inline) {
              std::stringstream ss(inline_value);
              std::string tok;
              while (std::getline(ss, tok, ',')) push(tok);
            } else if (it->count > 0) {
              for (int k = 0; k < it->count; ++k) {
                if (i + 1 >= args.size())
                  throw UsageError(name_ + ": option " + key + " needs " + std::to_string(it->count) + " values");
                push(args[++i]);
              }
            } else {
              while (i + 1 < args.size() && looks_numeric(args[i + 1])) push(args[++i]);
              if (it->numbers_out->empty()) throw UsageError(name_ + ": option " + key + " needs numeric values");
            }
            break;
          }
        }
        seen_.push_back(key);
        continue;
      }
      if (npos < pos_.size()) {
        *pos_[npos++].out = a;
      } else if (rest_) {
        rest_->push_back(a);
      } else {
        throw UsageError(name_ + ": unexpected argument '" + a + "' (see --help)");
      }
    }
    for (std::size_t k = npos; k < pos_.size(); ++k)
      if (!pos_[k].optional) throw UsageError(name_ + ": missing argument " + pos_[k].metavar + " (see --help)");
    return true;
  }

  /// True if the option was given on the command line.
  [[nodiscard]] bool given(std::string_view name) const {
    return std::find(seen_.begin(), seen_.end(), name) != seen_.end();
  }

  /// The `--help` text.
  [[nodiscard]] std::string help() const {
    std::ostringstream os;
    os << "usage: " << name_;
    for (const auto& o : opts_)
      os << " [" << o.name << (o.metavar.empty() ? "" : " " + o.metavar) << "]";
    for (const auto& p : pos_) os << (p.optional ? " [" + p.metavar + "]" : " " + p.metavar);
    if (rest_) os << " " << rest_meta_;
    os << "\n\n" << description_ << "\n";
    if (!pos_.empty() || rest_) {
      os << "\narguments:\n";
      for (const auto& p : pos_) row(os, p.metavar, p.help);
      if (rest_) row(os, rest_meta_, rest_help_);
    }
    os << "\noptions:\n";
    for (const auto& o : opts_) row(os, o.name + (o.metavar.empty() ? "" : " " + o.metavar), o.help);
    row(os, "-h, --help", "show this help and exit");
    if (!epilog_.empty()) os << "\n" << epilog_ << (epilog_.back() == '\n' ? "" : "\n");
    return os.str();
  }

 private:
  enum class Kind { flag, string, numbers };
  struct Opt {
    std::string name, metavar, help;
    Kind kind;
    bool* flag_out;
    std::string* string_out;
    std::vector<double>* numbers_out;
    int count;
  };
  struct Pos {
    std::string metavar, help;
    std::string* out;
    bool optional;
  };
  static void row(std::ostringstream& os, const std::string& left, const std::string& right) {
    os << "  " << left;
    if (left.size() < 26) {
      os << std::string(26 - left.size(), ' ');
    } else {
      os << "\n  " << std::string(26, ' ');
    }
    os << right << "\n";
  }
  std::string name_, description_, epilog_, rest_meta_, rest_help_;
  std::vector<Opt> opts_;
  std::vector<Pos> pos_;
  std::vector<std::string>* rest_ = nullptr;
  std::vector<std::string> seen_;
};

/// Dispatch a command with sub-commands (`plankton structure info ...`): the first argument picks one.
inline int dispatch(const std::string& prefix, const std::vector<Command>& subs, const std::vector<std::string>& args) {
  auto print = [&](std::ostream& os) {
    os << "usage: " << prefix << " <subcommand> [options]\n\nsubcommands:\n";
    for (const auto& c : subs) os << "  " << c.name << std::string(c.name.size() < 14 ? 14 - c.name.size() : 1, ' ') << c.summary << "\n";
    os << "\nRun '" << prefix << " <subcommand> --help' for details.\n";
  };
  if (args.empty()) {
    print(std::cerr);
    throw UsageError(prefix + ": missing subcommand");
  }
  if (args[0] == "--help" || args[0] == "-h") {
    print(std::cout);
    return exit_ok;
  }
  for (const auto& c : subs)
    if (c.name == args[0]) return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
  throw UsageError(prefix + ": unknown subcommand '" + args[0] + "' (see --help)");
}

}  // namespace plankton::cli

#define PLANKTON_CLI_CONCAT2(a, b) a##b
#define PLANKTON_CLI_CONCAT(a, b) PLANKTON_CLI_CONCAT2(a, b)
/// Register a top-level subcommand: PLANKTON_REGISTER_COMMAND("plan", "solve a PDDL problem", 10, run_plan);
#define PLANKTON_REGISTER_COMMAND(name, summary, order, fn) \
  static const ::plankton::cli::Registrar PLANKTON_CLI_CONCAT(plankton_cmd_, __COUNTER__){  \
      ::plankton::cli::Command{name, summary, fn, order}}
