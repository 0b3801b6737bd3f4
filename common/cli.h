// Command lines with CLI11: each executable declares every option once, bound
// to the variable that holds its default, and --help is generated from the
// declarations (defaults shown from the code). Errors are one line that names
// the flag and points at --help.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace fleet::common {

// A flag value the parser accepted but the program cannot use (a rule across
// flags, a value out of range for this mode): exit 2 like a parse error.
class FlagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitBadFlags = 2;

// The conventions of every fleet executable: defaults shown in --help, long
// flags only, `--name value` and `--name=value`.
void use_fleet_conventions(CLI::App& app);

// Number checks whose message says the rule: "must be >= 0, got -1".
CLI::Validator at_least(double min);  // value >= min
CLI::Validator above(double min);     // value > min
CLI::Validator within(double min, double max);  // min <= value <= max

// NAME=VALUE of a --param flag; throws std::invalid_argument saying what is wrong.
std::pair<std::string, double> parse_name_value(const std::string& text);
// The check of a --param value, with parse_name_value's message.
CLI::Validator name_value();

// "A-B" (or "A") as the ids A..B, ascending; throws FlagError naming `flag`.
std::vector<int> parse_id_range(const std::string& text, const std::string& flag);

// A double as text that parses back to the same double (%.17g).
std::string exact_text(double value);

// Parses `args` (without the program name). Returns std::nullopt to go on, or
// the exit code to return now: 0 after --help (printed on stdout), 2 after a
// bad command line (one line "<app name>: <message> (see --help)" on stderr).
std::optional<int> parse_flags(CLI::App& app, std::vector<std::string> args);
std::optional<int> parse_flags(CLI::App& app, int argc, char** argv);

// The one-line message of a bad command line, without the program's name
// (for callers that parse without printing, as fleet-render's tests do).
std::string flag_error_message(const CLI::ParseError& error);

}  // namespace fleet::common
