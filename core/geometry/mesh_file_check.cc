#include "core/geometry/mesh_file_check.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/util/input_file.h"

namespace placegrasp {
namespace {

const char kReexport[] = "; the file looks truncated or hand-edited: export the mesh again";

struct PlyProperty {
  std::string type;
  std::string count_type;  // empty unless the property is a list
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
};

// Bytes of a PLY scalar type, 0 for a name the format does not define.
std::size_t ScalarBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool IsIntegerType(const std::string& type) {
  return ScalarBytes(type) > 0 && type.find("float") == std::string::npos && type != "double";
}

// Reads up to and including "end_header"; nullopt when the header is not one this check
// understands (assimp then reports on it).
std::optional<PlyHeader> ReadPlyHeader(std::istream& in) {
  std::string line;
  std::string magic;
  if (!std::getline(in, line) || !(std::istringstream(line) >> magic) ||
      (magic != "ply" && magic != "PLY")) {  // assimp takes either
    return std::nullopt;
  }
  PlyHeader header;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") return header;
    if (keyword == "format") {
      words >> header.format;
    } else if (keyword == "element") {
      PlyElement element;
      std::int64_t count = -1;
      if (!(words >> element.name >> count) || count < 0) return std::nullopt;
      element.count = static_cast<std::uint64_t>(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      PlyProperty property;
      words >> property.type;
      if (property.type == "list") words >> property.count_type >> property.type;
      const bool known = ScalarBytes(property.type) > 0 &&
                         (property.count_type.empty() || IsIntegerType(property.count_type));
      if (header.elements.empty() || !known) return std::nullopt;
      header.elements.back().properties.push_back(property);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

[[noreturn]] void ThrowShort(const std::string& path, const PlyElement& element,
                             std::uint64_t complete) {
  throw std::invalid_argument("mesh file '" + path + "' ends after " + std::to_string(complete) +
                              " of the " + std::to_string(element.count) + " '" + element.name +
                              "' entries its PLY header declares" + kReexport);
}

[[noreturn]] void ThrowExtra(const std::string& path) {
  throw std::invalid_argument("mesh file '" + path +
                              "' holds data past the elements its PLY header declares (assimp "
                              "would drop it)" +
                              kReexport);
}

void CheckAsciiPly(std::istream& in, const PlyHeader& header, const std::string& path) {
  std::string token;
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) continue;  // no data, however many it declares
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        if (!(in >> token)) ThrowShort(path, element, i);
        if (property.count_type.empty()) continue;
        std::int64_t entries = -1;
        if (!(std::istringstream(token) >> entries) || entries < 0) {
          throw std::invalid_argument("mesh file '" + path + "' has a list length '" + token +
                                      "' in '" + element.name + "' entry " + std::to_string(i) +
                                      kReexport);
        }
        for (std::int64_t k = 0; k < entries; ++k) {
          if (!(in >> token)) ThrowShort(path, element, i);
        }
      }
    }
  }
  if (in >> token) ThrowExtra(path);
}

std::uint64_t ReadUnsigned(const char* bytes, std::size_t size, bool big_endian) {
  std::uint64_t value = 0;
  for (std::size_t b = 0; b < size; ++b) {
    const std::size_t index = big_endian ? b : size - 1 - b;
    value = (value << 8) | static_cast<unsigned char>(bytes[index]);
  }
  return value;
}

void CheckBinaryPly(std::istream& in, const PlyHeader& header, const std::string& path) {
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool big_endian = header.format == "binary_big_endian";
  std::size_t at = 0;
  for (const PlyElement& element : header.elements) {
    const bool has_list =
        std::any_of(element.properties.begin(), element.properties.end(),
                    [](const PlyProperty& property) { return !property.count_type.empty(); });
    if (!has_list) {  // fixed-size rows: one comparison, whatever the declared count
      std::size_t row = 0;
      for (const PlyProperty& property : element.properties) row += ScalarBytes(property.type);
      const std::uint64_t rows_present = row == 0 ? element.count : (data.size() - at) / row;
      if (rows_present < element.count) ThrowShort(path, element, rows_present);
      at += static_cast<std::size_t>(element.count) * row;
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        if (property.count_type.empty()) {
          if (data.size() - at < ScalarBytes(property.type)) ThrowShort(path, element, i);
          at += ScalarBytes(property.type);
          continue;
        }
        const std::size_t count_bytes = ScalarBytes(property.count_type);
        if (data.size() - at < count_bytes) ThrowShort(path, element, i);
        const std::uint64_t entries = ReadUnsigned(&data[at], count_bytes, big_endian);
        at += count_bytes;
        const std::size_t item = ScalarBytes(property.type);
        if ((data.size() - at) / item < entries) ThrowShort(path, element, i);
        at += static_cast<std::size_t>(entries) * item;
      }
    }
  }
  // Whitespace after the data is a writer's trailing newline, which assimp reads past too.
  if (data.find_first_not_of(" \t\r\n", at) != std::string::npos) ThrowExtra(path);
}

void CheckPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::optional<PlyHeader> header = ReadPlyHeader(in);
  if (!header) return;
  if (header->format == "ascii") {
    CheckAsciiPly(in, *header, path);
  } else if (header->format == "binary_little_endian" || header->format == "binary_big_endian") {
    CheckBinaryPly(in, *header, path);
  }
}

// Binary STL: an 80-byte header, a triangle count, 50 bytes a triangle; assimp takes a file of
// exactly that size as binary, else one whose first line starts with "solid" (after spaces and
// tabs) as ASCII, and refuses the rest. A binary header may start with "solid" too, so a cut
// binary file is told apart by the NUL bytes of its count, which ASCII never has.
void CheckStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::uint64_t declared = data.size() >= 84 ? ReadUnsigned(&data[80], 4, false) : 0;
  if (data.size() >= 84 && data.size() == 84 + 50 * declared) return;
  const std::size_t first = data.find_first_not_of(" \t");
  const bool starts_solid = first != std::string::npos && data.compare(first, 5, "solid") == 0;
  const bool binary_bytes = data.substr(0, 84).find('\0') != std::string::npos;
  if (starts_solid && !binary_bytes) {
    const std::size_t last_line_end = data.find_last_not_of(std::string(" \t\r\n\0", 5));
    const std::size_t last_line = data.find_last_of('\n', last_line_end);
    std::istringstream words(data.substr(last_line == std::string::npos ? 0 : last_line + 1));
    std::string keyword;
    words >> keyword;
    if (LowerCase(keyword) != "endsolid") {
      throw std::invalid_argument("mesh file '" + path +
                                  "' is an ASCII STL without its closing 'endsolid' line" +
                                  kReexport);
    }
    return;
  }
  const std::size_t word = data.find_first_not_of(" \t\r\n");
  if (word != std::string::npos && !binary_bytes && LowerCase(data.substr(word, 5)) == "solid") {
    const std::string start = word == first ? "'" + data.substr(word, 5) + "'" : "an empty line";
    throw std::invalid_argument("mesh file '" + path + "' starts with " + start +
                                ", and assimp reads an ASCII STL only when its first line starts "
                                "with lower-case 'solid'; write 'solid' there or export the mesh "
                                "again");
  }
  if (data.size() < 84) {
    throw std::invalid_argument(
        "mesh file '" + path +
        "' is not an STL: it does not start with "
        "'solid' and is shorter than a binary STL's 84-byte header; export the mesh again");
  }
  throw std::invalid_argument("mesh file '" + path + "' is a binary STL of " +
                              std::to_string(data.size()) + " bytes, but the " +
                              std::to_string(declared) + " triangles its header declares take " +
                              std::to_string(84 + 50 * declared) +
                              "; the file looks truncated or is not an STL: export the mesh again");
}

}  // namespace

void RequireCompleteMeshFile(const std::string& path) {
  const std::string extension = LowerCaseExtension(path);
  if (extension == ".ply") CheckPly(path);
  if (extension == ".stl") CheckStl(path);
}

}  // namespace placegrasp
