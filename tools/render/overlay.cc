#include "tools/render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/render/font.h"
#include "tools/render/palette.h"

namespace fleet::render {

std::string behavior_name(int8_t behavior) {
  switch (behavior) {
    case 0: return "GOAL";
    case 1: return "FORWARD";
    case 2: return "BACKWARD";
    case 3: return "WALL";
    case 4: return "CLOSE";
    case 5: return "STOP";
    default: return "?";
  }
}

std::string status_name(RobotStatus status) {
  switch (status) {
    case RobotStatus::kRunning: return "RUNNING";
    case RobotStatus::kReached: return "REACHED";
    case RobotStatus::kStuck: return "STUCK";
    case RobotStatus::kLost: return "LOST";
  }
  return "?";
}

void draw_overlay(Image& image, const Frame& frame, const std::string& view_label) {
  const int scale = std::max(1, image.height / 360);
  const int line_h = (kGlyphHeight + 3) * scale;
  const int pad = 4 * scale;
  constexpr size_t kMaxRobotLines = 12;
  const size_t shown = std::min(frame.robots.size(), kMaxRobotLines);
  const bool more = frame.robots.size() > shown;

  char head[160];
  std::snprintf(head, sizeof head, "T %7.2f S  TICK %lld  %s", frame.sim_time_s,
                static_cast<long long>(frame.tick), view_label.c_str());
  std::vector<std::string> lines{head};
  for (size_t i = 0; i < shown; ++i) {
    const Robot& robot = frame.robots[i];
    char line[160];
    std::snprintf(line, sizeof line, "R%-2d %-8s %-8s %5.2f M/S", robot.id,
                  status_name(robot.status).c_str(), behavior_name(robot.behavior).c_str(),
                  robot.speed_mps);
    lines.emplace_back(line);
  }
  if (more) lines.push_back("+" + std::to_string(frame.robots.size() - shown) + " MORE");

  int width = 0;
  for (const auto& line : lines) width = std::max(width, text_width(line, scale));
  const int swatch = 8 * scale;
  const int box_w = width + swatch + 3 * pad;
  const int box_h = static_cast<int>(lines.size()) * line_h + 2 * pad;
  fill_rect(image, pad, pad, pad + box_w, pad + box_h, {0.05f, 0.05f, 0.08f}, 0.6f);

  int y = 2 * pad;
  const int text_x = 2 * pad + swatch + pad;
  draw_text(image, 2 * pad, y, lines[0], {1, 1, 1}, scale);
  for (size_t i = 1; i < lines.size(); ++i) {
    y += line_h;
    if (i - 1 < shown) {
      const Robot& robot = frame.robots[i - 1];
      fill_rect(image, 2 * pad, y, 2 * pad + swatch, y + kGlyphHeight * scale,
                body_color(robot.id, robot.behavior));
    }
    draw_text(image, text_x, y, lines[i], {1, 1, 1}, scale);
  }
}

}  // namespace fleet::render
