#include "sim/scenario/text_format.h"

#include <iomanip>
#include <sstream>

namespace fleet::sim {

std::string format_number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << (value == 0.0 ? 0.0 : value);
  return out.str();
}

std::string format_point(const Eigen::Vector2d& point) {
  return "(" + format_number(point.x()) + ", " + format_number(point.y()) + ")";
}

}  // namespace fleet::sim
