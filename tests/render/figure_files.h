#pragma once

// Test helpers for figure files: decode a PNG with libpng, and check that an SVG is
// well-formed XML with a tiny tag-balancing parser (no XML library needed).

#include <png.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/file_io.h"

namespace exsim::test {

/// A decoded PNG as 8-bit RGB.
struct DecodedPng {
  bool ok = false;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::string error;
  /// The pixel at (x, y), row 0 at the top.
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 3;
  }
};

inline DecodedPng decodePng(const std::string& path) {
  DecodedPng out;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    out.error = image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    out.error = image.message;
    png_image_free(&image);
    return out;
  }
  out.ok = true;
  return out;
}

/// Number of distinct colours (capped at 'cap').
inline std::size_t distinctColours(const DecodedPng& png, std::size_t cap = 100000) {
  std::vector<bool> seen(1u << 24, false);
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < png.rgb.size(); i += 3) {
    const std::uint32_t c = (png.rgb[i] << 16) | (png.rgb[i + 1] << 8) | png.rgb[i + 2];
    if (!seen[c]) {
      seen[c] = true;
      if (++n >= cap) break;
    }
  }
  return n;
}

/// Pixels within 'tol' (per channel) of (r, g, b) inside the rectangle [x0, x1) x [y0, y1).
inline std::size_t countNear(const DecodedPng& png, int r, int g, int b, int tol, int x0 = 0,
                             int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = png.width;
  if (y1 < 0) y1 = png.height;
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = png.at(x, y);
      if (std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol) ++n;
    }
  }
  return n;
}

/// Checks that 'xml' is well-formed: every tag closed in order, one root element named
/// 'root', quoted attributes, comments / processing instructions / CDATA skipped. Returns ""
/// if well-formed, else what is wrong.
inline std::string checkXml(const std::string& xml, const std::string& root,
                            std::string* root_tag = nullptr) {
  std::vector<std::string> stack;
  std::size_t i = 0, roots = 0;
  while (true) {
    const std::size_t lt = xml.find('<', i);
    if (lt == std::string::npos) break;
    if (xml.compare(lt, 4, "<!--") == 0) {
      const std::size_t e = xml.find("-->", lt + 4);
      if (e == std::string::npos) return "unterminated comment";
      i = e + 3;
      continue;
    }
    if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      const std::size_t e = xml.find("]]>", lt + 9);
      if (e == std::string::npos) return "unterminated CDATA";
      i = e + 3;
      continue;
    }
    if (xml.compare(lt, 2, "<?") == 0 || xml.compare(lt, 2, "<!") == 0) {
      const std::size_t e = xml.find('>', lt);
      if (e == std::string::npos) return "unterminated declaration";
      i = e + 1;
      continue;
    }
    // Scan the tag, honouring quoted attribute values.
    std::size_t j = lt + 1;
    char quote = 0;
    for (; j < xml.size(); ++j) {
      const char c = xml[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '<') {
        return "'<' inside a tag at " + std::to_string(j);
      } else if (c == '>') {
        break;
      }
    }
    if (j >= xml.size()) return "unterminated tag at " + std::to_string(lt);
    std::string tag = xml.substr(lt + 1, j - lt - 1);
    i = j + 1;
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool self_closing = !tag.empty() && tag.back() == '/';
    std::size_t name_start = closing ? 1 : 0, name_end = name_start;
    while (name_end < tag.size() && !std::isspace(static_cast<unsigned char>(tag[name_end])) &&
           tag[name_end] != '/')
      ++name_end;
    const std::string name = tag.substr(name_start, name_end - name_start);
    if (name.empty()) return "empty tag name at " + std::to_string(lt);
    if (closing) {
      if (stack.empty() || stack.back() != name)
        return "</" + name + "> does not close " + (stack.empty() ? "anything" : stack.back());
      stack.pop_back();
      continue;
    }
    if (stack.empty()) {
      ++roots;
      if (name != root) return "root element is <" + name + ">, expected <" + root + ">";
      if (root_tag) *root_tag = tag;
    }
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) return "<" + stack.back() + "> never closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

using exsim_test::readFile;

}  // namespace exsim::test
