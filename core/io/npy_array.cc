#include "core/io/npy_array.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace placegrasp {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicSize = 6;
// Far beyond any grasp or point file; refuses a corrupted header before it allocates.
constexpr size_t kMaxHeaderBytes = 1 << 16;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(".npy file '" + path + "' " + what);
}

}  // namespace

NpyArray ReadNpy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot be opened");
  char magic[kMagicSize + 2] = {};
  if (!in.read(magic, kMagicSize + 2) || std::memcmp(magic, kMagic, kMagicSize) != 0) {
    Fail(path, "is not a NumPy .npy file (no \\x93NUMPY magic)");
  }
  const int major = static_cast<unsigned char>(magic[kMagicSize]);
  size_t header_size = 0;
  unsigned char length[4] = {};
  if (major == 1) {
    if (!in.read(reinterpret_cast<char*>(length), 2)) Fail(path, "ends inside its header");
    header_size = length[0] | (length[1] << 8);
  } else if (major == 2 || major == 3) {
    if (!in.read(reinterpret_cast<char*>(length), 4)) Fail(path, "ends inside its header");
    header_size =
        length[0] | (length[1] << 8) | (length[2] << 16) | (static_cast<size_t>(length[3]) << 24);
  } else {
    Fail(path, "has format version " + std::to_string(major) + "; versions 1 to 3 are read");
  }
  if (header_size > kMaxHeaderBytes) Fail(path, "has a header longer than 64 kB");
  std::string header(header_size, '\0');
  if (!in.read(header.data(), static_cast<std::streamsize>(header_size))) {
    Fail(path, "ends inside its header");
  }
  std::smatch m;
  if (!std::regex_search(header, m, std::regex("'descr'\\s*:\\s*'([^']*)'"))) {
    Fail(path, "has no dtype ('descr') in its header");
  }
  const std::string descr = m[1];
  size_t item = 0;
  if (descr == "<f8") {
    item = 8;
  } else if (descr == "<f4") {
    item = 4;
  } else if (descr == "<u2") {
    item = 2;
  } else if (descr == "|u1") {
    item = 1;
  } else {
    Fail(path, "holds dtype '" + descr +
                   "'; save it as float64, float32, uint16 or uint8 (little-endian)");
  }
  if (!std::regex_search(header, m, std::regex("'fortran_order'\\s*:\\s*(True|False)"))) {
    Fail(path, "has no 'fortran_order' in its header");
  }
  if (m[1] == "True") Fail(path, "is in Fortran order; save a C-ordered array");
  if (!std::regex_search(header, m, std::regex("'shape'\\s*:\\s*\\(([^)]*)\\)"))) {
    Fail(path, "has no 'shape' in its header");
  }
  NpyArray array;
  array.dtype = descr;
  size_t count = 1;
  std::stringstream dims(m[1].str());
  for (std::string dim; std::getline(dims, dim, ',');) {
    if (dim.find_first_not_of(" ") == std::string::npos) continue;
    size_t value = 0;
    try {
      value = std::stoull(dim);
    } catch (const std::exception&) {
      Fail(path, "has a malformed shape '(" + m[1].str() + ")'");
    }
    array.shape.push_back(value);
    if (value != 0 && count > (size_t{1} << 32) / value) Fail(path, "is larger than 2^32 values");
    count *= value;
  }
  // The data must be in the file before it is allocated: a header can claim any shape (found by
  // the .npy fuzzer: a 100-byte file asking for gigabytes).
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  const auto position = in.tellg();
  if (ec || position < 0 || file_bytes - static_cast<std::uintmax_t>(position) < count * item) {
    Fail(path, "holds fewer values than its shape says");
  }
  std::vector<char> raw(count * item);
  if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size()))) {
    Fail(path, "holds fewer values than its shape says");
  }
  if (in.peek() != std::char_traits<char>::eof()) {
    Fail(path, "holds more data than its shape says");
  }
  array.values.resize(count);
  for (size_t i = 0; i < count; ++i) {
    if (item == 8) {
      std::memcpy(&array.values[i], raw.data() + 8 * i, 8);
    } else if (item == 4) {
      float f;
      std::memcpy(&f, raw.data() + 4 * i, 4);
      array.values[i] = f;
    } else if (item == 2) {
      std::uint16_t u;
      std::memcpy(&u, raw.data() + 2 * i, 2);
      array.values[i] = u;
    } else {
      array.values[i] = static_cast<unsigned char>(raw[i]);
    }
  }
  return array;
}

void WriteNpy(const std::string& path, const std::vector<size_t>& shape,
              const std::vector<double>& values) {
  size_t count = 1;
  std::string dims;
  for (size_t d : shape) {
    count *= d;
    dims += std::to_string(d) + ",";
  }
  if (count != values.size()) {
    throw std::invalid_argument("WriteNpy: shape holds " + std::to_string(count) +
                                " values, given " + std::to_string(values.size()));
  }
  if (shape.size() > 1) dims.pop_back();  // numpy writes (n,) but (n, m)
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + dims + "), }";
  // Magic (6) + version (2) + length (2) + header + '\n' is a multiple of 64.
  while ((kMagicSize + 4 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument("cannot write .npy file '" + path + "'");
  out.write(kMagic, kMagicSize);
  const char version[2] = {1, 0};
  out.write(version, 2);
  const unsigned char length[2] = {static_cast<unsigned char>(header.size() & 0xff),
                                   static_cast<unsigned char>(header.size() >> 8)};
  out.write(reinterpret_cast<const char*>(length), 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(values.size() * sizeof(double)));
  if (!out) throw std::invalid_argument("cannot write .npy file '" + path + "'");
}

}  // namespace placegrasp
