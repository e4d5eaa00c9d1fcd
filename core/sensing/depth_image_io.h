#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace placegrasp {

/// A single-channel image as read from a file: row-major values, `width` × `height`.
struct ImageValues {
  int width = 0, height = 0;
  std::vector<double> values;
  bool integer = false;  ///< the file held integers (16-bit PNG, uint8/uint16 .npy)
};

/// Reads a depth image and returns its depths in metres (0 where there is no measurement).
/// Formats: 16-bit greyscale PNG or uint16 .npy (raw sensor units, so `depth_scale` metres per
/// unit is required, e.g. 0.001 for millimetres), or float .npy (metres unless `depth_scale`
/// says otherwise). `depth_scale` ≤ 0 means "not given".
/// @throws std::invalid_argument naming the file: unreadable, not one H×W channel, an 8-bit PNG,
/// integers without a scale, negative, infinite or NaN values (mark missing depth with 0), or
/// float depths beyond 20 m with no scale given (they look like millimetres).
ImageValues ReadDepthImageFile(const std::string& path, double depth_scale);

/// Reads an object mask (8- or 16-bit greyscale PNG, or .npy): 1 where the value is non-zero.
/// @throws std::invalid_argument naming the file when it cannot be read as one H×W channel.
std::vector<std::uint8_t> ReadMaskFile(const std::string& path, int* width, int* height);

/// Writes depths [m] as a 16-bit greyscale PNG of round(depth / depth_scale), 0 staying 0.
/// @throws std::invalid_argument when a depth does not fit 16 bits at that scale or the file
/// cannot be written.
void WriteDepthPng(const std::string& path, int width, int height, const std::vector<float>& depth,
                   double depth_scale);

/// Writes a mask (0 or 1 per pixel) as an 8-bit greyscale PNG of 0 and 255.
void WriteMaskPng(const std::string& path, int width, int height,
                  const std::vector<std::uint8_t>& mask);

}  // namespace placegrasp
