// Colours: robots by id, the thesis' red while avoiding, obstacles by kind.
#pragma once

#include <cstdint>

namespace fleet::render {

struct Rgb {
  float r{};
  float g{};
  float b{};
};

// Sixteen distinct colours; ids beyond them go around the hue circle by the
// golden angle, so neighbours stay apart. Never red: red means "avoiding" (thesis).
Rgb robot_color(int robot_id);

// Any behavior but goal seeking (and stop) is avoidance in the thesis' sense.
bool is_avoiding(int8_t behavior);

// The robot's body colour in a frame: its own colour, pulled to red while avoiding.
Rgb body_color(int robot_id, int8_t behavior);

inline constexpr Rgb kAvoidRed{0.90f, 0.10f, 0.08f};
inline constexpr Rgb kStaticBoxColor{0.62f, 0.58f, 0.52f};
inline constexpr Rgb kMovingObstacleColor{0.95f, 0.60f, 0.05f};
inline constexpr Rgb kContactColor{0.90f, 0.05f, 0.05f};  // an at-fault contact on the path picture
inline constexpr Rgb kPedestrianColor{0.70f, 0.25f, 0.75f};  // violet: apart from obstacles and robot ids
inline constexpr Rgb kGroundColor{0.86f, 0.87f, 0.84f};
inline constexpr Rgb kGridColor{0.70f, 0.72f, 0.70f};
inline constexpr Rgb kSkyColor{0.80f, 0.86f, 0.93f};
inline constexpr Rgb kRayColor{0.25f, 0.55f, 0.25f};
inline constexpr Rgb kActiveRayColor{1.00f, 0.15f, 0.10f};

Rgb mix(const Rgb& a, const Rgb& b, float t);
uint8_t to_byte(float channel);

}  // namespace fleet::render
