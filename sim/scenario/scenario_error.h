// The one error type of scenario handling: where (file, line, field path) and
// what, in a single line: "<source>:<line>: <field.path>: <message>". Line 0
// (not from a file line) and an empty field are left out of what().
#pragma once

#include <stdexcept>
#include <string>

namespace fleet::sim {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& source, int line, const std::string& field,
                const std::string& message);

  const std::string& source() const { return source_; }
  int line() const { return line_; }  // 1-based; 0 when not tied to a line
  std::string field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  int line_;
  std::string field_;
  std::string message_;
};

}  // namespace fleet::sim
