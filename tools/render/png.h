// PNG encoding (8-bit RGB, zlib through the system zlib) and a small decoder
// for the same family (8-bit RGB/RGBA, non-interlaced, all five filters),
// enough for tests to read back what the renderer wrote.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/render/image.h"

namespace fleet::render {

// `level`: zlib compression level, 1 (fast, for frame sequences) to 9.
std::vector<uint8_t> encode_png(const Image& image, int level = 6);

// Throws std::runtime_error saying what is wrong with the data.
Image decode_png(const std::vector<uint8_t>& bytes);

// Throws std::runtime_error("cannot write PNG 'x': <reason>").
void write_png(const std::string& path, const Image& image, int level = 6);
Image read_png(const std::string& path);

}  // namespace fleet::render
