#include "core/sensing/depth_image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "core/io/npy_array.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DepthImageIo, A16BitPngRoundTripsInMillimetres) {
  test::TemporaryDirectory dir;
  const std::vector<float> depth = {0.0f, 0.5f, 1.2345f, 65.535f, 0.001f, 2.0f};
  WriteDepthPng(dir.File("d.png"), 3, 2, depth, 0.001);
  const ImageValues image = ReadDepthImageFile(dir.File("d.png"), 0.001);
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  EXPECT_TRUE(image.integer);
  for (size_t i = 0; i < depth.size(); ++i) {
    EXPECT_NEAR(image.values[i], std::round(depth[i] * 1000.0) / 1000.0, 1e-6) << i;  // float input
  }
  const std::vector<std::uint8_t> mask = {0, 1, 1, 0, 0, 1};
  WriteMaskPng(dir.File("m.png"), 3, 2, mask);
  int w = 0, h = 0;
  EXPECT_EQ(ReadMaskFile(dir.File("m.png"), &w, &h), mask);
  EXPECT_EQ(w, 3);
}

TEST(DepthImageIo, NpyDepthIsMetresOrScaledUnits) {
  test::TemporaryDirectory dir;
  WriteNpy(dir.File("f.npy"), {2, 2}, {0.0, 0.5, 1.0, 1.5});
  EXPECT_EQ(ReadDepthImageFile(dir.File("f.npy"), 0).values, (std::vector<double>{0, 0.5, 1, 1.5}));
  WriteNpy(dir.File("mm.npy"), {1, 2}, {500.0, 1500.0});
  EXPECT_EQ(ReadDepthImageFile(dir.File("mm.npy"), 0.001).values, (std::vector<double>{0.5, 1.5}));
}

TEST(DepthImageIo, RefusesMalformedDepthWithOneSentence) {
  test::TemporaryDirectory dir;
  WriteDepthPng(dir.File("raw.png"), 2, 1, {0.5f, 0.6f}, 0.001);
  WriteMaskPng(dir.File("eight.png"), 2, 1, {1, 0});
  WriteNpy(dir.File("mm.npy"), {1, 2}, {500.0, 1500.0});
  WriteNpy(dir.File("nan.npy"), {1, 2}, {0.5, std::numeric_limits<double>::quiet_NaN()});
  WriteNpy(dir.File("negative.npy"), {1, 2}, {0.5, -0.1});
  WriteNpy(dir.File("cube.npy"), {1, 1, 2}, {0.5, 0.5});
  std::ofstream(dir.File("broken.png")) << "\x89PNG\r\n\x1a\n truncated";
  std::ofstream(dir.File("text.png")) << "not an image";
  const std::pair<std::function<void()>, std::string> cases[] = {
      {[&] { ReadDepthImageFile(dir.File("raw.png"), 0); },
       "holds 16-bit sensor units; give depth_scale, the metres per unit (0.001 for millimetres)"},
      {[&] { ReadDepthImageFile(dir.File("eight.png"), 0.001); },
       "holds 8-bit values, too coarse for depth; save 16-bit millimetres or float metres"},
      {[&] { ReadDepthImageFile(dir.File("mm.npy"), 0); },
       "holds depths up to 1500, beyond 20 m; if they are millimetres, give depth_scale: 0.001"},
      {[&] { ReadDepthImageFile(dir.File("nan.npy"), 0); },
       "holds nan at pixel (u 1, v 0); depths must be ≥ 0 and finite, with 0 marking a missing "
       "measurement"},
      {[&] { ReadDepthImageFile(dir.File("negative.npy"), 0); }, "holds -0.1 at pixel (u 1, v 0)"},
      {[&] { ReadDepthImageFile(dir.File("cube.npy"), 0); },
       "must hold one non-empty H x W array, got shape (1, 1, 2)"},
      {[&] { ReadDepthImageFile(dir.File("broken.png"), 0.001); }, "is not a readable PNG"},
      {[&] { ReadDepthImageFile(dir.File("text.png"), 0.001); }, "is not a PNG file"},
      {[&] { ReadDepthImageFile(dir.File("absent.png"), 0.001); }, "cannot be opened"},
  };
  for (const auto& [read, sentence] : cases) {
    const std::string message = Message(read);
    EXPECT_NE(message.find(sentence), std::string::npos) << message;
    EXPECT_EQ(message.rfind("image '", 0), 0u) << message;  // names the file first
  }
  EXPECT_NE(Message([&] {
              WriteDepthPng(dir.File("far.png"), 1, 1, {70.0f}, 0.001);
            }).find("does not fit 16 bits"),
            std::string::npos);
}

}  // namespace
}  // namespace placegrasp
