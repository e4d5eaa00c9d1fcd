#include "output/viewer_page.h"

#include <cmath>
#include <map>

#include "output/viewer_assets.h"

namespace placegrasp {
namespace {

using nlohmann::json;

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned word = 0;
    for (size_t k = 0; k < 3; ++k) {
      word = word << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(word >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Replaces each placeholder of the template (not of the inserted text) by its value.
std::string Fill(const std::string& page, const std::map<std::string, std::string>& values) {
  std::string out;
  for (size_t i = 0; i < page.size();) {
    bool replaced = false;
    for (const auto& [key, value] : values) {
      if (page.compare(i, key.size(), key) == 0) {
        out += value;
        i += key.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += page[i++];
  }
  return out;
}

double Rounded(double value, double unit) { return std::round(value / unit) * unit; }

}  // namespace

json ColumnMajor(const Eigen::Isometry3d& pose) {
  json out = json::array();
  for (int k = 0; k < 16; ++k) out.push_back(Rounded(pose.matrix().data()[k], 1e-9));
  return out;
}

json MeshJson(const TriangleMesh& mesh) {
  json positions = json::array(), triangles = json::array();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) positions.push_back(Rounded(v[k], 1e-5));
  }
  for (const Eigen::Vector3i& t : mesh.faces) {
    for (int k = 0; k < 3; ++k) triangles.push_back(t[k]);
  }
  return {{"positions", positions}, {"triangles", triangles}};
}

std::string ViewerPage(const std::string& title, const json& data, const char* script) {
  std::string data_text = data.dump();
  // "</" inside a JSON string would end the script element; "<\/" is the same string.
  for (size_t at = data_text.find("</"); at != std::string::npos; at = data_text.find("</", at)) {
    data_text.replace(at, 2, "<\\/");
  }
  const std::string prefix = "data:text/javascript;base64,";
  const json import_map = {{"imports",
                            {{"three", prefix + Base64(viewer_assets::kThree)},
                             {"three/addons/controls/OrbitControls.js",
                              prefix + Base64(viewer_assets::kOrbitControls)}}}};
  std::string license = viewer_assets::kThreeLicense;
  for (size_t at = license.find("--"); at != std::string::npos; at = license.find("--", at)) {
    license.replace(at, 2, "- -");
  }
  return Fill(viewer_assets::kPageTemplate, {{"@TITLE@", EscapeHtml(title)},
                                             {"@IMPORTMAP@", import_map.dump()},
                                             {"@LICENSE@", license},
                                             {"@DATA@", data_text},
                                             {"@VIEWER@", script}});
}

}  // namespace placegrasp
