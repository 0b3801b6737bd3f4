#include "tools/render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fleet::render {

Image::Image(int w, int h, const Rgb& fill_color) : width(w), height(h) {
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384) {
    throw std::invalid_argument("bad image size " + std::to_string(w) + "x" + std::to_string(h));
  }
  rgb.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  fill(*this, fill_color);
}

void fill(Image& image, const Rgb& color) {
  const uint8_t r = to_byte(color.r), g = to_byte(color.g), b = to_byte(color.b);
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    image.rgb[i] = r;
    image.rgb[i + 1] = g;
    image.rgb[i + 2] = b;
  }
}

void blend_pixel(Image& image, int x, int y, const Rgb& color, float alpha) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || alpha <= 0.0f) return;
  uint8_t* p = image.pixel(x, y);
  const float a = std::min(alpha, 1.0f);
  const float source[3] = {color.r, color.g, color.b};
  for (int c = 0; c < 3; ++c) {
    const float mixed = static_cast<float>(p[c]) / 255.0f * (1.0f - a) + source[c] * a;
    p[c] = to_byte(mixed);
  }
}

void fill_rect(Image& image, int x0, int y0, int x1, int y1, const Rgb& color, float alpha) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  if (alpha <= 0.0f || x0 >= x1 || y0 >= y1) return;
  // blend_pixel's arithmetic, term for term, with the old value's share looked
  // up per byte value and the new colour's share and rounding done once per rect.
  const float a = std::min(alpha, 1.0f);
  const float source[3] = {color.r * a, color.g * a, color.b * a};
  if (a >= 1.0f) {  // opaque (a glyph's dot, a swatch): the colour itself
    const uint8_t r = to_byte(source[0]), g = to_byte(source[1]), b = to_byte(source[2]);
    for (int y = y0; y < y1; ++y) {
      uint8_t* p = image.pixel(x0, y);
      for (int x = x0; x < x1; ++x, p += 3) {
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
    }
    return;
  }
  if ((x1 - x0) * (y1 - y0) < 256) {  // small: not worth a table
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) blend_pixel(image, x, y, color, alpha);
    }
    return;
  }
  uint8_t mixed[3][256];
  for (int c = 0; c < 3; ++c) {
    for (int v = 0; v < 256; ++v) mixed[c][v] = to_byte(static_cast<float>(v) / 255.0f * (1.0f - a) + source[c]);
  }
  for (int y = y0; y < y1; ++y) {
    uint8_t* p = image.pixel(x0, y);
    for (int x = x0; x < x1; ++x, p += 3) {
      p[0] = mixed[0][p[0]];
      p[1] = mixed[1][p[1]];
      p[2] = mixed[2][p[2]];
    }
  }
}

void fill_polygon(Image& image, const std::vector<Eigen::Vector2f>& corners, const Rgb& color,
                  float alpha) {
  if (corners.size() < 3) return;
  float min_y = corners[0].y(), max_y = corners[0].y();
  for (const auto& c : corners) {
    min_y = std::min(min_y, c.y());
    max_y = std::max(max_y, c.y());
  }
  const int y_begin = std::max(0, static_cast<int>(std::floor(min_y)));
  const int y_end = std::min(image.height, static_cast<int>(std::ceil(max_y)) + 1);
  std::vector<float> crossings;
  crossings.reserve(corners.size());
  for (int y = y_begin; y < y_end; ++y) {
    const float yc = static_cast<float>(y) + 0.5f;  // sample at pixel centres
    crossings.clear();
    for (size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2f& a = corners[i];
      const Eigen::Vector2f& b = corners[(i + 1) % corners.size()];
      if ((a.y() <= yc) == (b.y() <= yc)) continue;
      crossings.push_back(a.x() + (yc - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t i = 0; i + 1 < crossings.size(); i += 2) {
      const int x0 = std::max(0, static_cast<int>(std::ceil(crossings[i] - 0.5f)));
      const int x1 = std::min(image.width - 1, static_cast<int>(std::floor(crossings[i + 1] - 0.5f)));
      for (int x = x0; x <= x1; ++x) blend_pixel(image, x, y, color, alpha);
    }
  }
}

namespace {

// Coverage of a pixel centre at distance `d` from an edge at `radius`: one pixel of antialiasing.
float coverage(float d, float radius) { return std::clamp(radius - d + 0.5f, 0.0f, 1.0f); }

}  // namespace

void fill_circle(Image& image, const Eigen::Vector2f& center, float radius, const Rgb& color,
                 float alpha) {
  const int x0 = static_cast<int>(std::floor(center.x() - radius - 1));
  const int x1 = static_cast<int>(std::ceil(center.x() + radius + 1));
  const int y0 = static_cast<int>(std::floor(center.y() - radius - 1));
  const int y1 = static_cast<int>(std::ceil(center.y() + radius + 1));
  for (int y = std::max(y0, 0); y <= std::min(y1, image.height - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, image.width - 1); ++x) {
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      blend_pixel(image, x, y, color, alpha * coverage((p - center).norm(), radius));
    }
  }
}

void draw_circle(Image& image, const Eigen::Vector2f& center, float radius, float thickness,
                 const Rgb& color) {
  const float outer = radius + 0.5f * thickness;
  const float half = 0.5f * thickness;
  const int x0 = static_cast<int>(std::floor(center.x() - outer - 1));
  const int x1 = static_cast<int>(std::ceil(center.x() + outer + 1));
  const int y0 = static_cast<int>(std::floor(center.y() - outer - 1));
  const int y1 = static_cast<int>(std::ceil(center.y() + outer + 1));
  for (int y = std::max(y0, 0); y <= std::min(y1, image.height - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, image.width - 1); ++x) {
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float ring = std::fabs((p - center).norm() - radius);
      blend_pixel(image, x, y, color, coverage(ring, half));
    }
  }
}

void draw_line(Image& image, const Eigen::Vector2f& a, const Eigen::Vector2f& b, float thickness,
               const Rgb& color, float alpha) {
  const float half = 0.5f * thickness;
  const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - half - 1));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + half + 1));
  const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - half - 1));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + half + 1));
  const Eigen::Vector2f ab = b - a;
  const float length2 = ab.squaredNorm();
  for (int y = std::max(y0, 0); y <= std::min(y1, image.height - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, image.width - 1); ++x) {
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float t = length2 > 0.0f ? std::clamp((p - a).dot(ab) / length2, 0.0f, 1.0f) : 0.0f;
      const float d = (p - (a + t * ab)).norm();
      blend_pixel(image, x, y, color, alpha * coverage(d, half));
    }
  }
}

}  // namespace fleet::render
