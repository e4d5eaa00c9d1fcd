#include "core/geometry/mesh_file_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "core/geometry/mesh_io.h"
#include "core/geometry/procedural_meshes.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

const TriangleMesh& Cube() {
  static const TriangleMesh cube = BoxMesh({1.0, 1.0, 1.0});
  return cube;
}

std::string PlyHeader(const std::string& format, std::size_t vertices, std::size_t faces) {
  return "ply\nformat " + format + " 1.0\ncomment made by the test\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

// The cube's data lines, `faces_written` of its faces.
std::string AsciiPlyBody(std::size_t faces_written) {
  std::string body;
  for (const auto& v : Cube().vertices) {
    body +=
        std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  for (std::size_t f = 0; f < faces_written; ++f) {
    const auto& face = Cube().faces[f];
    body += "3 " + std::to_string(face[0]) + " " + std::to_string(face[1]) + " " +
            std::to_string(face[2]) + "\n";
  }
  return body;
}

template <typename T>
void Append(std::string& bytes, T value, bool big_endian) {
  const char* raw = reinterpret_cast<const char*>(&value);
  std::string chunk(raw, raw + sizeof(T));  // the test machine is little-endian
  if (big_endian) chunk.assign(chunk.rbegin(), chunk.rend());
  bytes += chunk;
}

std::string BinaryPlyBody(bool big_endian) {
  std::string body;
  for (const auto& v : Cube().vertices) {
    for (int k = 0; k < 3; ++k) Append(body, static_cast<float>(v[k]), big_endian);
  }
  for (const auto& face : Cube().faces) {
    body += static_cast<char>(3);
    for (int k = 0; k < 3; ++k) Append(body, static_cast<std::int32_t>(face[k]), big_endian);
  }
  return body;
}

std::string BinaryStl(std::uint32_t declared, std::size_t triangles_written) {
  std::string bytes(80, ' ');
  Append(bytes, declared, false);
  for (std::size_t f = 0; f < triangles_written; ++f) {
    for (int k = 0; k < 3; ++k) Append(bytes, 0.0f, false);  // normal
    for (int corner = 0; corner < 3; ++corner) {
      const auto& v = Cube().vertices[Cube().faces[f][corner]];
      for (int k = 0; k < 3; ++k) Append(bytes, static_cast<float>(v[k]), false);
    }
    bytes += std::string(2, '\0');
  }
  return bytes;
}

std::string AsciiStl() {
  std::string text = "solid cube\n";
  for (const auto& face : Cube().faces) {
    text += "facet normal 0 0 0\n outer loop\n";
    for (int corner = 0; corner < 3; ++corner) {
      const auto& v = Cube().vertices[face[corner]];
      text += "  vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
              std::to_string(v.z()) + "\n";
    }
    text += " endloop\nendfacet\n";
  }
  return text + "endsolid cube\n";
}

class MeshFileCheck : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = dir_.File(name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  // The error for `bytes` written as `name`, or "" when the check passes.
  std::string ErrorFor(const std::string& name, const std::string& bytes) {
    const std::string path = Write(name, bytes);
    try {
      RequireCompleteMeshFile(path);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("export the mesh again"), std::string::npos);
      return e.what();
    }
    return "";
  }
  test::TemporaryDirectory dir_;
};

TEST_F(MeshFileCheck, AcceptsCompleteFilesAndTheirRoundTrip) {
  const std::size_t v = Cube().vertices.size();
  const std::size_t f = Cube().faces.size();
  EXPECT_EQ(ErrorFor("a.ply", PlyHeader("ascii", v, f) + AsciiPlyBody(f)), "");
  EXPECT_EQ(ErrorFor("b.ply", PlyHeader("binary_little_endian", v, f) + BinaryPlyBody(false)), "");
  const std::string big =
      Write("c.ply", PlyHeader("binary_big_endian", v, f) + BinaryPlyBody(true));
  EXPECT_EQ(LoadMesh(big).faces.size(), f);  // assimp agrees the big-endian file is whole
  EXPECT_EQ(ErrorFor("d.stl", AsciiStl()), "");
  EXPECT_EQ(ErrorFor("e.stl", BinaryStl(f, f)), "");
  std::string named = AsciiStl();
  named.replace(0, 10, "solid Caf\xC3\xA9");  // a UTF-8 name is still ASCII STL to assimp
  EXPECT_EQ(ErrorFor("named.stl", named), "");
  EXPECT_EQ(LoadMesh(Write("named_load.stl", named)).faces.size(), f);
  // A binary STL whose header starts with "solid" is still binary when its size fits.
  std::string solid_header = BinaryStl(f, f);
  solid_header.replace(0, 5, "solid");
  EXPECT_EQ(ErrorFor("f.stl", solid_header), "");
  WritePly(Cube(), dir_.File("written.ply"));
  EXPECT_NO_THROW(RequireCompleteMeshFile(dir_.File("written.ply")));
}

// Assimp reads each of these without an error (the ASCII PLY even reports every declared face).
TEST_F(MeshFileCheck, RefusesAsciiPlyShortOfItsHeaderOrLongerThanIt) {
  const std::size_t v = Cube().vertices.size();
  const std::size_t f = Cube().faces.size();
  EXPECT_NE(ErrorFor("short.ply", PlyHeader("ascii", v, f) + AsciiPlyBody(f - 2))
                .find("ends after 10 of the 12 'face' entries"),
            std::string::npos);
  EXPECT_NE(ErrorFor("promise.ply", PlyHeader("ascii", v, 40) + AsciiPlyBody(f))
                .find("ends after 12 of the 40 'face' entries"),
            std::string::npos);
  const std::string cut = PlyHeader("ascii", v, f) + AsciiPlyBody(f);
  EXPECT_NE(ErrorFor("cut.ply", cut.substr(0, cut.size() / 2)).find("'vertex' entries"),
            std::string::npos);
  EXPECT_NE(ErrorFor("extra.ply", PlyHeader("ascii", v, f - 1) + AsciiPlyBody(f))
                .find("holds data past the elements"),
            std::string::npos);
  EXPECT_NE(ErrorFor("list.ply", PlyHeader("ascii", v, f) + AsciiPlyBody(f) + "x")
                .find("holds data past"),
            std::string::npos);
  std::string upper = PlyHeader("ascii", v, f) + AsciiPlyBody(f - 2);
  upper.replace(0, 3, "PLY");  // assimp takes either magic word
  EXPECT_NE(ErrorFor("upper.ply", upper).find("ends after 10 of the 12"), std::string::npos);
  std::string body = AsciiPlyBody(f);
  body[body.find("\n3 ") + 1] = 'x';
  EXPECT_NE(ErrorFor("length.ply", PlyHeader("ascii", v, f) + body)
                .find("has a list length 'x' in 'face' entry 0"),
            std::string::npos);
}

TEST_F(MeshFileCheck, RefusesBinaryPlyShortOfItsHeaderOrLongerThanIt) {
  const std::size_t v = Cube().vertices.size();
  const std::size_t f = Cube().faces.size();
  const std::string whole = PlyHeader("binary_little_endian", v, f) + BinaryPlyBody(false);
  EXPECT_NE(ErrorFor("cut.ply", whole.substr(0, whole.size() - 7)).find("ends after 11 of the 12"),
            std::string::npos);
  EXPECT_NE(ErrorFor("vertex.ply", whole.substr(0, whole.size() - 13 * f - 5))
                .find("of the 8 'vertex' entries"),
            std::string::npos);
  EXPECT_NE(
      ErrorFor("huge.ply", PlyHeader("binary_little_endian", v, 4000000000u) + BinaryPlyBody(false))
          .find("ends after 12 of the 4000000000 'face' entries"),
      std::string::npos);
  EXPECT_NE(ErrorFor("extra.ply", whole + std::string(3, '\0')).find("holds data past"),
            std::string::npos);
  EXPECT_EQ(ErrorFor("newline.ply", whole + "\n"), "");  // a writer's trailing newline
}

TEST_F(MeshFileCheck, RefusesCutStlFiles) {
  const std::string text = AsciiStl();
  EXPECT_NE(ErrorFor("cut.stl", text.substr(0, text.size() / 2)).find("without its closing"),
            std::string::npos);
  const std::size_t f = Cube().faces.size();
  EXPECT_NE(
      ErrorFor("short.stl", BinaryStl(f, f - 3))
          .find("is a binary STL of 534 bytes, but the 12 triangles its header declares take 684"),
      std::string::npos);
  // A binary header may start with "solid"; its count's NUL bytes still tell it from ASCII.
  std::string solid = BinaryStl(f, f);
  solid.replace(0, 5, "solid");
  EXPECT_NE(ErrorFor("solid_cut.stl", solid.substr(0, solid.size() - 50))
                .find("is a binary STL of 634 bytes"),
            std::string::npos);
  EXPECT_NE(ErrorFor("solid_extra.stl", solid + std::string(10, '\0'))
                .find("is a binary STL of 694 bytes"),
            std::string::npos);
  // Assimp cannot tell what an STL that starts with "SOLID" is and refuses it.
  std::string upper = AsciiStl();
  upper.replace(0, 5, "SOLID");
  EXPECT_NE(ErrorFor("upper.stl", upper).find("starts with 'SOLID', and assimp reads an ASCII STL"),
            std::string::npos);
  EXPECT_NE(ErrorFor("empty_line.stl", "\n" + AsciiStl()).find("starts with an empty line"),
            std::string::npos);
  EXPECT_NE(ErrorFor("tiny.stl", std::string(40, 'x'))
                .find("is not an STL: it does not start with 'solid' and is shorter"),
            std::string::npos);
}

TEST_F(MeshFileCheck, LeavesOtherFormatsAndUnknownHeadersToAssimp) {
  EXPECT_EQ(ErrorFor("cube.obj", "v 0 0 0\n"), "");
  // An element without properties holds no data, whatever count it declares.
  std::string empty_element = PlyHeader("ascii", 8, 12) + AsciiPlyBody(12);
  empty_element.replace(empty_element.find("end_header"), 0, "element junk 9223372036854775807\n");
  EXPECT_EQ(ErrorFor("junk.ply", empty_element), "");
  std::string shouting = PlyHeader("ascii", 8, 12) + AsciiPlyBody(10);
  shouting.replace(shouting.find("element face"), 7, "ELEMENT");
  EXPECT_EQ(ErrorFor("shouting.ply", shouting), "");  // not a keyword: assimp's to judge
  EXPECT_EQ(ErrorFor("odd.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\n"
                     "end_header\n1\n"),
            "");
  EXPECT_THROW(LoadMesh(Write("odd2.ply",
                              "ply\nformat ascii 1.0\nelement vertex 3\n"
                              "property quad x\nend_header\n1\n")),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
