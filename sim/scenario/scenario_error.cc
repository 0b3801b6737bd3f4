#include "sim/scenario/scenario_error.h"

namespace fleet::sim {
namespace {

std::string format(const std::string& source, int line, const std::string& field,
                   const std::string& message) {
  std::string text = source;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += field + ": ";
  return text + message;
}

}  // namespace

ScenarioError::ScenarioError(const std::string& source, int line, const std::string& field,
                             const std::string& message)
    : std::runtime_error(format(source, line, field, message)),
      source_(source),
      line_(line),
      field_(field),
      message_(message) {}

}  // namespace fleet::sim
