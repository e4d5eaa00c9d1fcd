#include "core/io/npy_array.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A version-1 header padded as numpy pads it.
std::string Header(const std::string& dict) {
  std::string header = dict;
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  return std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(header.size() & 0xff) +
         static_cast<char>(header.size() >> 8) + header;
}

TEST(NpyArray, RoundTripsFloat64) {
  test::TemporaryDirectory dir;
  const std::vector<double> values = {1.5, -2, 3e-9, 4, 5, 6};
  WriteNpy(dir.File("a.npy"), {2, 3}, values);
  const NpyArray a = ReadNpy(dir.File("a.npy"));
  EXPECT_EQ(a.shape, (std::vector<size_t>{2, 3}));
  EXPECT_EQ(a.values, values);
  WriteNpy(dir.File("b.npy"), {3}, {1, 2, 3});
  EXPECT_EQ(ReadNpy(dir.File("b.npy")).shape, std::vector<size_t>{3});
}

TEST(NpyArray, ReadsFloat32AsNumpyWritesIt) {
  test::TemporaryDirectory dir;
  const float data[2] = {0.25f, -8.0f};
  WriteBytes(dir.File("f.npy"),
             Header("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }") +
                 std::string(reinterpret_cast<const char*>(data), sizeof data));
  const NpyArray a = ReadNpy(dir.File("f.npy"));
  EXPECT_EQ(a.values, (std::vector<double>{0.25, -8.0}));
}

TEST(NpyArray, RefusesWhatItCannotReadWithOneSentence) {
  test::TemporaryDirectory dir;
  const double one = 1.0;
  const std::string payload(reinterpret_cast<const char*>(&one), sizeof one);
  const std::pair<std::string, std::string> cases[] = {
      {"not numpy at all", "is not a NumPy .npy file"},
      {Header("{'descr': '<i8', 'fortran_order': False, 'shape': (1,), }") + payload,
       "holds dtype '<i8'; save it as float64, float32, uint16 or uint8"},
      {Header("{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }") + payload,
       "holds dtype '>f8'"},
      {Header("{'descr': '<f8', 'fortran_order': True, 'shape': (1,), }") + payload,
       "is in Fortran order"},
      {Header("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }") + payload,
       "holds fewer values than its shape says"},
      {Header("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }") + payload + payload,
       "holds more data than its shape says"},
      {Header("{'descr': '<f8', 'fortran_order': False, 'shape': (x,), }") + payload,
       "has a malformed shape"},
  };
  for (const auto& [bytes, message] : cases) {
    WriteBytes(dir.File("bad.npy"), bytes);
    try {
      ReadNpy(dir.File("bad.npy"));
      ADD_FAILURE() << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ReadNpy(dir.File("missing.npy")), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
