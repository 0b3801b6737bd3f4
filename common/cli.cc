#include "common/cli.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace fleet::common {

void use_fleet_conventions(CLI::App& app) {
  app.option_defaults()->always_capture_default();
  app.get_formatter()->column_width(30);
}

namespace {

CLI::Validator number_check(double min, bool inclusive) {
  const std::string rule = std::string(inclusive ? ">= " : "> ") + CLI::detail::to_string(min);
  return CLI::Validator(
      [min, inclusive, rule](std::string& text) {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return "expected a number, got '" + text + "'";
        if (inclusive ? value >= min : value > min) return std::string();
        return "must be " + rule + ", got " + text;
      },
      "", "");
}

}  // namespace

CLI::Validator at_least(double min) { return number_check(min, true); }

CLI::Validator within(double min, double max) {
  const std::string rule = "in [" + CLI::detail::to_string(min) + ", " + CLI::detail::to_string(max) + "]";
  return CLI::Validator(
      [min, max, rule](std::string& text) {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return "expected a number " + rule + ", got '" + text + "'";
        if (value >= min && value <= max) return std::string();
        return "must be " + rule + ", got " + text;
      },
      "", "");
}

std::pair<std::string, double> parse_name_value(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("expects NAME=VALUE, got '" + text + "'");
  const std::string value = text.substr(eq + 1);
  size_t used = 0;
  double number = 0.0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) {
    throw std::invalid_argument(text.substr(0, eq) + ": expected a number, got '" + value + "'");
  }
  return {text.substr(0, eq), number};
}

std::vector<int> parse_id_range(const std::string& text, const std::string& flag) {
  const size_t dash = text.find('-');
  const std::string first = text.substr(0, dash);
  const std::string last = dash == std::string::npos ? first : text.substr(dash + 1);
  auto number = [&](const std::string& part) {
    size_t used = 0;
    int value = -1;
    try {
      value = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || value < 0) {
      throw FlagError(flag + " '" + text + "': expected A-B with robot ids 0 <= A <= B");
    }
    return value;
  };
  const int a = number(first);
  const int b = number(last);
  if (b < a) throw FlagError(flag + " '" + text + "': expected A-B with robot ids 0 <= A <= B");
  std::vector<int> ids;
  for (int id = a; id <= b; ++id) ids.push_back(id);
  return ids;
}

std::string exact_text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

CLI::Validator name_value() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parse_name_value(text);
        } catch (const std::invalid_argument& error) {
          return std::string(error.what());
        }
        return std::string();
      },
      "", "NAME=VALUE");
}

CLI::Validator above(double min) { return number_check(min, false); }

std::string flag_error_message(const CLI::ParseError& error) {
  std::string message = error.what();
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message + " (see --help)";
}

std::optional<int> parse_flags(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& error) {
    std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), flag_error_message(error).c_str());
    return kExitBadFlags;
  }
  return std::nullopt;
}

std::optional<int> parse_flags(CLI::App& app, int argc, char** argv) {
  return parse_flags(app, std::vector<std::string>(argv + 1, argv + argc));
}

}  // namespace fleet::common
