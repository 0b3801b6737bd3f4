// Numbers and points as error messages show them: "(3, 4.5)".
#pragma once

#include <Eigen/Core>
#include <string>

namespace fleet::sim {

std::string format_number(double value);
std::string format_point(const Eigen::Vector2d& point);

}  // namespace fleet::sim
