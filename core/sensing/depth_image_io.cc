#include "core/sensing/depth_image_io.h"

#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/io/npy_array.h"
#include "core/util/input_file.h"

namespace placegrasp {
namespace {

// Depths beyond this many metres are no depth camera's; without a scale they are millimetres.
constexpr double kMaxPlausibleDepth = 20.0;
// Refuses a corrupted header before it allocates.
constexpr double kMaxPixels = 1e8;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument("image '" + path + "' " + what);
}

bool IsPng(const std::string& path) { return LowerCaseExtension(path) == ".png"; }

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp. The functions that set its jump point hold no C++ object,
// so a jump skips no destructor; the message is kept in a plain buffer.
struct PngError {
  char message[256] = "";
};
[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message);
  png_longjmp(png, 1);
}
void OnPngWarning(png_structp, png_const_charp) {}

struct PngHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  bool reading = true;
  ~PngHandles() {
    if (reading) {
      png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    } else {
      png_destroy_write_struct(&png, info ? &info : nullptr);
    }
  }
};

bool ReadPngHeader(PngHandles* h, std::FILE* file, png_uint_32* width, png_uint_32* height,
                   int* colour, int* bits) {
  if (setjmp(png_jmpbuf(h->png))) return false;
  png_init_io(h->png, file);
  png_set_sig_bytes(h->png, 8);
  png_read_info(h->png, h->info);
  *width = png_get_image_width(h->png, h->info);
  *height = png_get_image_height(h->png, h->info);
  *colour = png_get_color_type(h->png, h->info);
  *bits = png_get_bit_depth(h->png, h->info);
  if (*bits == 16) png_set_swap(h->png);  // PNG stores big-endian samples
  png_read_update_info(h->png, h->info);
  return true;
}

bool ReadPngRows(PngHandles* h, png_bytep* rows) {
  if (setjmp(png_jmpbuf(h->png))) return false;
  png_read_image(h->png, rows);
  return true;
}

bool WritePngRows(PngHandles* h, std::FILE* file, png_uint_32 width, png_uint_32 height, int bits,
                  png_bytep* rows) {
  if (setjmp(png_jmpbuf(h->png))) return false;
  png_init_io(h->png, file);
  png_set_IHDR(h->png, h->info, width, height, bits, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(h->png, h->info);
  if (bits == 16) png_set_swap(h->png);
  png_write_image(h->png, rows);
  png_write_end(h->png, nullptr);
  return true;
}

// One channel of a file and its bit depth: 8 or 16 for PNG and integer .npy, 0 for floats.
struct Channel {
  ImageValues image;
  int bits = 0;
};

Channel ReadPng(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) Fail(path, "cannot be opened");
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    Fail(path, "is not a PNG file");
  }
  PngError error;
  PngHandles h;
  h.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnPngError, OnPngWarning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.info) throw std::runtime_error("libpng could not allocate its reader");
  png_uint_32 width = 0, height = 0;
  int colour = 0;
  Channel channel;
  if (!ReadPngHeader(&h, file.get(), &width, &height, &colour, &channel.bits)) {
    Fail(path, std::string("is not a readable PNG (") + error.message + ")");
  }
  if (colour != PNG_COLOR_TYPE_GRAY || (channel.bits != 8 && channel.bits != 16)) {
    Fail(path, "must be one greyscale channel of 8 or 16 bits (it has PNG colour type " +
                   std::to_string(colour) + " at " + std::to_string(channel.bits) + " bits)");
  }
  if (static_cast<double>(width) * height > kMaxPixels) Fail(path, "has more than 10^8 pixels");
  const size_t row_bytes = png_get_rowbytes(h.png, h.info);
  std::vector<unsigned char> data(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 v = 0; v < height; ++v) rows[v] = data.data() + v * row_bytes;
  if (!ReadPngRows(&h, rows.data())) {
    Fail(path, std::string("is not a readable PNG (") + error.message + ")");
  }
  ImageValues& image = channel.image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.integer = true;
  image.values.resize(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < image.values.size(); ++i) {
    std::uint16_t sample = data[i];
    if (channel.bits == 16) std::memcpy(&sample, data.data() + 2 * i, 2);
    image.values[i] = sample;
  }
  return channel;
}

void WritePng(const std::string& path, int width, int height, int bits,
              const std::vector<std::uint16_t>& samples) {
  const size_t bytes = bits / 8;
  std::vector<unsigned char> data(samples.size() * bytes);
  for (size_t i = 0; i < samples.size(); ++i) {
    if (bits == 16) {
      std::memcpy(data.data() + 2 * i, &samples[i], 2);
    } else {
      data[i] = static_cast<unsigned char>(samples[i]);
    }
  }
  std::vector<png_bytep> rows(height);
  for (int v = 0; v < height; ++v) rows[v] = data.data() + static_cast<size_t>(v) * width * bytes;
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw std::invalid_argument("cannot write image '" + path + "'");
  PngError error;
  PngHandles h;
  h.reading = false;
  h.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, OnPngError, OnPngWarning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.info) throw std::runtime_error("libpng could not allocate its writer");
  if (!WritePngRows(&h, file.get(), width, height, bits, rows.data()) ||
      std::fflush(file.get()) != 0) {
    throw std::invalid_argument("cannot write image '" + path + "' " + error.message);
  }
}

Channel ReadChannel(const std::string& path) {
  if (IsPng(path)) return ReadPng(path);
  const NpyArray array = ReadNpy(path);
  if (array.shape.size() != 2 || array.shape[0] == 0 || array.shape[1] == 0) {
    std::ostringstream m;
    m << "must hold one non-empty H x W array, got shape (";
    for (size_t i = 0; i < array.shape.size(); ++i) m << (i ? ", " : "") << array.shape[i];
    Fail(path, m.str() + ")");
  }
  Channel channel;
  channel.image.height = static_cast<int>(array.shape[0]);
  channel.image.width = static_cast<int>(array.shape[1]);
  channel.image.values = array.values;
  channel.bits = array.dtype == "<u2" ? 16 : array.dtype == "|u1" ? 8 : 0;
  channel.image.integer = channel.bits != 0;
  return channel;
}

}  // namespace

ImageValues ReadDepthImageFile(const std::string& path, double depth_scale) {
  Channel channel = ReadChannel(path);
  ImageValues& image = channel.image;
  const bool scaled = depth_scale > 0;
  if (channel.bits == 8) {
    Fail(path, "holds 8-bit values, too coarse for depth; save 16-bit millimetres or float metres");
  }
  if (channel.bits == 16 && !scaled) {
    Fail(path,
         "holds 16-bit sensor units; give depth_scale, the metres per unit (0.001 for "
         "millimetres)");
  }
  double top = 0;
  for (size_t i = 0; i < image.values.size(); ++i) {
    const double value = image.values[i];
    if (!std::isfinite(value) || value < 0) {
      std::ostringstream m;
      m << "holds " << value << " at pixel (u " << i % image.width << ", v " << i / image.width
        << "); depths must be ≥ 0 and finite, with 0 marking a missing measurement";
      Fail(path, m.str());
    }
    top = std::max(top, value);
  }
  if (!scaled && top > kMaxPlausibleDepth) {
    std::ostringstream m;
    m << "holds depths up to " << top << ", beyond " << kMaxPlausibleDepth
      << " m; if they are millimetres, give depth_scale: 0.001";
    Fail(path, m.str());
  }
  if (scaled) {
    for (double& value : image.values) value *= depth_scale;
  }
  return image;
}

std::vector<std::uint8_t> ReadMaskFile(const std::string& path, int* width, int* height) {
  const Channel channel = ReadChannel(path);
  std::vector<std::uint8_t> mask(channel.image.values.size());
  for (size_t i = 0; i < mask.size(); ++i) {
    const double value = channel.image.values[i];
    if (!std::isfinite(value)) Fail(path, "holds a non-finite mask value");
    mask[i] = value != 0 ? 1 : 0;
  }
  *width = channel.image.width;
  *height = channel.image.height;
  return mask;
}

void WriteDepthPng(const std::string& path, int width, int height, const std::vector<float>& depth,
                   double depth_scale) {
  if (!(depth_scale > 0) || depth.size() != static_cast<size_t>(width) * height) {
    throw std::invalid_argument(
        "WriteDepthPng: the depth scale must be positive and the image "
        "size must match the depths");
  }
  std::vector<std::uint16_t> samples(depth.size());
  for (size_t i = 0; i < depth.size(); ++i) {
    const double units = std::round(depth[i] / depth_scale);
    if (!(units >= 0 && units <= 65535)) {
      std::ostringstream m;
      m << "cannot write image '" << path << "': depth " << depth[i]
        << " m does not fit 16 bits at " << depth_scale << " m per unit";
      throw std::invalid_argument(m.str());
    }
    samples[i] = static_cast<std::uint16_t>(units);
  }
  WritePng(path, width, height, 16, samples);
}

void WriteMaskPng(const std::string& path, int width, int height,
                  const std::vector<std::uint8_t>& mask) {
  if (mask.size() != static_cast<size_t>(width) * height) {
    throw std::invalid_argument("WriteMaskPng: the image size must match the mask");
  }
  std::vector<std::uint16_t> samples(mask.size());
  for (size_t i = 0; i < mask.size(); ++i) samples[i] = mask[i] ? 255 : 0;
  WritePng(path, width, height, 8, samples);
}

}  // namespace placegrasp
