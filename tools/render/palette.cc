#include "tools/render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fleet::render {
namespace {

Rgb from_hsv(float hue, float saturation, float value) {
  const float h = (hue - std::floor(hue)) * 6.0f;
  const float c = value * saturation;
  const float x = c * (1.0f - std::fabs(std::fmod(h, 2.0f) - 1.0f));
  const float m = value - c;
  Rgb out;
  switch (static_cast<int>(h)) {
    case 0: out = {c, x, 0}; break;
    case 1: out = {x, c, 0}; break;
    case 2: out = {0, c, x}; break;
    case 3: out = {0, x, c}; break;
    case 4: out = {x, 0, c}; break;
    default: out = {c, 0, x}; break;
  }
  return {out.r + m, out.g + m, out.b + m};
}

// Sixteen hand-picked colours, none of them red (red means avoiding), none
// the moving obstacles' orange.
constexpr std::array<Rgb, 16> kTable{{
    {0.15f, 0.40f, 0.90f},  // blue
    {0.10f, 0.70f, 0.25f},  // green
    {0.55f, 0.25f, 0.80f},  // purple
    {0.05f, 0.65f, 0.65f},  // teal
    {0.65f, 0.75f, 0.10f},  // yellow-green
    {0.85f, 0.20f, 0.75f},  // magenta
    {0.35f, 0.70f, 0.95f},  // sky
    {0.55f, 0.40f, 0.20f},  // brown
    {0.10f, 0.15f, 0.50f},  // navy
    {0.05f, 0.40f, 0.15f},  // dark green
    {0.90f, 0.80f, 0.10f},  // gold
    {0.75f, 0.65f, 0.95f},  // lavender
    {0.40f, 0.45f, 0.10f},  // olive
    {0.40f, 0.45f, 0.55f},  // slate
    {0.45f, 0.90f, 0.65f},  // mint
    {0.45f, 0.10f, 0.40f},  // plum
}};

}  // namespace

Rgb robot_color(int robot_id) {
  if (robot_id >= 0 && robot_id < static_cast<int>(kTable.size())) {
    return kTable[static_cast<size_t>(robot_id)];
  }
  // Hues from 0.1 (orange) to 0.9 (pink): the red band stays reserved for avoiding.
  const float golden = 0.61803398875f;
  const float t = static_cast<float>(std::abs(robot_id)) * golden;
  return from_hsv(0.1f + 0.8f * (t - std::floor(t)), 0.75f, 0.85f);
}

bool is_avoiding(int8_t behavior) {
  // fleet::robot_command_t: 0 goal seeking, 1-4 the avoidance behaviors, 5 stop.
  return behavior >= 1 && behavior <= 4;
}

Rgb body_color(int robot_id, int8_t behavior) {
  const Rgb own = robot_color(robot_id);
  return is_avoiding(behavior) ? mix(own, kAvoidRed, 0.75f) : own;
}

Rgb mix(const Rgb& a, const Rgb& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

uint8_t to_byte(float channel) {
  // lround of a value in [0, 255]: the double sum is exact, so truncating it
  // rounds half away from zero as lround does, without its call (a hot path).
  const float scaled = std::clamp(channel, 0.0f, 1.0f) * 255.0f;
  return static_cast<uint8_t>(static_cast<int>(static_cast<double>(scaled) + 0.5));
}

}  // namespace fleet::render
