// An 8-bit RGB image, top row first, and the few software drawing operations
// the path picture and the overlay need (alpha-blended, clipped to the image).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tools/render/palette.h"

namespace fleet::render {

struct Image {
  int width{};
  int height{};
  std::vector<uint8_t> rgb;  // width * height * 3, row-major from the top

  Image() = default;
  Image(int w, int h, const Rgb& fill = {0, 0, 0});
  uint8_t* pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  const uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

void fill(Image& image, const Rgb& color);
void blend_pixel(Image& image, int x, int y, const Rgb& color, float alpha);
void fill_rect(Image& image, int x0, int y0, int x1, int y1, const Rgb& color, float alpha = 1.0f);
// Fills a convex or concave simple polygon (even-odd rule) given in pixel coordinates.
void fill_polygon(Image& image, const std::vector<Eigen::Vector2f>& corners, const Rgb& color,
                  float alpha = 1.0f);
void fill_circle(Image& image, const Eigen::Vector2f& center, float radius, const Rgb& color,
                 float alpha = 1.0f);
void draw_circle(Image& image, const Eigen::Vector2f& center, float radius, float thickness,
                 const Rgb& color);
// A line `thickness` pixels wide with round ends.
void draw_line(Image& image, const Eigen::Vector2f& a, const Eigen::Vector2f& b, float thickness,
               const Rgb& color, float alpha = 1.0f);

}  // namespace fleet::render
