#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace placegrasp {

/// A numeric array from a NumPy .npy file, as doubles in row-major (C) order.
struct NpyArray {
  std::vector<size_t> shape;
  std::vector<double> values;
  std::string dtype;  ///< as in the header: "<f8", "<f4", "<u2" or "|u1"
};

/// Reads a .npy file (format versions 1–3) holding little-endian float64, float32, uint16 or uint8
/// in C order, as numpy.save writes them.
/// @throws std::invalid_argument naming the file and what is wrong: not a .npy file, another
/// dtype, Fortran order, or a data size that does not match the shape.
NpyArray ReadNpy(const std::string& path);

/// Writes `values` (row-major, shape `shape`) as a float64 .npy file (format 1.0).
/// @throws std::invalid_argument when the sizes disagree or the file cannot be written.
void WriteNpy(const std::string& path, const std::vector<size_t>& shape,
              const std::vector<double>& values);

}  // namespace placegrasp
