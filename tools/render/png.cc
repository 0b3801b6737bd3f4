#include "tools/render/png.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace fleet::render {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put_u32(std::vector<uint8_t>& out, uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

uint32_t get_u32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

void put_chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  put_u32(out, static_cast<uint32_t>(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(size + 4));
  put_u32(out, static_cast<uint32_t>(crc));
}

uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<uint8_t>(a);
  return static_cast<uint8_t>(pb <= pc ? b : c);
}

[[noreturn]] void bad(const std::string& why) { throw std::runtime_error("bad PNG: " + why); }

}  // namespace

std::vector<uint8_t> encode_png(const Image& image, int level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("encode_png: image size and pixel buffer disagree");
  }
  // Filter "sub" on every row: cheap, and it helps zlib on flat colour runs.
  const size_t stride = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> raw((stride + 1) * static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* row = image.rgb.data() + static_cast<size_t>(y) * stride;
    uint8_t* out = raw.data() + static_cast<size_t>(y) * (stride + 1);
    out[0] = 1;
    for (size_t i = 0; i < stride; ++i) {
      out[1 + i] = static_cast<uint8_t>(row[i] - (i >= 3 ? row[i - 3] : 0));
    }
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()),
                std::clamp(level, 1, 9)) != Z_OK) {
    throw std::runtime_error("encode_png: zlib failed");
  }

  std::vector<uint8_t> png(kSignature, kSignature + 8);
  std::vector<uint8_t> header;
  put_u32(header, static_cast<uint32_t>(image.width));
  put_u32(header, static_cast<uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, truecolour, deflate, filters, no interlace
  put_chunk(png, "IHDR", header.data(), header.size());
  put_chunk(png, "IDAT", packed.data(), packed_size);
  put_chunk(png, "IEND", nullptr, 0);
  return png;
}

Image decode_png(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) bad("no PNG signature");
  size_t at = 8;
  uint32_t width = 0, height = 0;
  int channels = 0;
  std::vector<uint8_t> packed;
  bool ended = false;
  while (!ended) {
    if (at + 12 > bytes.size()) bad("cut before IEND");
    const uint32_t size = get_u32(&bytes[at]);
    if (size > bytes.size() - at - 12) bad("chunk longer than the file");
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    const uint8_t* data = &bytes[at + 8];
    const uint32_t crc = get_u32(&bytes[at + 8 + size]);
    if (crc != static_cast<uint32_t>(crc32(0L, &bytes[at + 4], size + 4))) {
      bad("CRC mismatch in chunk " + type);
    }
    if (type == "IHDR") {
      if (size != 13) bad("IHDR size");
      width = get_u32(data);
      height = get_u32(data + 4);
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0) {
        bad("only 8-bit RGB/RGBA non-interlaced images are supported");
      }
      channels = data[9] == 2 ? 3 : 4;
      if (width == 0 || height == 0 || width > 16384 || height > 16384) bad("image size");
    } else if (type == "IDAT") {
      packed.insert(packed.end(), data, data + size);
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + size;
  }
  if (channels == 0) bad("no IHDR");
  const size_t stride = static_cast<size_t>(width) * channels;
  std::vector<uint8_t> raw((stride + 1) * height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, packed.data(), static_cast<uLong>(packed.size())) != Z_OK ||
      raw_size != raw.size()) {
    bad("image data does not inflate to the image size");
  }

  std::vector<uint8_t> previous(stride, 0), current(stride);
  Image image(static_cast<int>(width), static_cast<int>(height));
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t* row = raw.data() + static_cast<size_t>(y) * (stride + 1);
    const uint8_t filter = row[0];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<size_t>(channels) ? current[i - channels] : 0;
      const int b = previous[i];
      const int c = i >= static_cast<size_t>(channels) ? previous[i - channels] : 0;
      int predicted = 0;
      switch (filter) {
        case 0: predicted = 0; break;
        case 1: predicted = a; break;
        case 2: predicted = b; break;
        case 3: predicted = (a + b) / 2; break;
        case 4: predicted = paeth(a, b, c); break;
        default: bad("unknown filter " + std::to_string(filter));
      }
      current[i] = static_cast<uint8_t>(row[1 + i] + predicted);
    }
    for (uint32_t x = 0; x < width; ++x) {
      std::memcpy(image.pixel(static_cast<int>(x), static_cast<int>(y)),
                  &current[static_cast<size_t>(x) * channels], 3);
    }
    previous.swap(current);
  }
  return image;
}

void write_png(const std::string& path, const Image& image, int level) {
  const std::vector<uint8_t> png = encode_png(image, level);
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot write PNG '" + path + "': " + std::strerror(errno));
  if (std::fwrite(png.data(), 1, png.size(), file.get()) != png.size() ||
      std::fflush(file.get()) != 0) {
    throw std::runtime_error("cannot write PNG '" + path + "': " + std::strerror(errno));
  }
}

Image read_png(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot read PNG '" + path + "': " + std::strerror(errno));
  std::vector<uint8_t> bytes;
  uint8_t buffer[65536];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    bytes.insert(bytes.end(), buffer, buffer + got);
  }
  try {
    return decode_png(bytes);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("'" + path + "': " + error.what());
  }
}

}  // namespace fleet::render
