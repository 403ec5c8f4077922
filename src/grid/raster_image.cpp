#include "grid/raster_image.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "grid/error.h"
#include "grid/format_number.h"

namespace exsim {

namespace {

// The file's first 'max_bytes' bytes (all of it by default); 'whole' says whether that is
// the whole file.
std::string readImageFile(const std::string& path,
                          std::size_t max_bytes = std::numeric_limits<std::size_t>::max(),
                          bool* whole = nullptr) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": cannot read image: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open image file: " + std::strerror(errno));
  // A device or a pipe (/dev/zero, /dev/stdin) would be read without end.
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": cannot read image: not a regular file");
  }
  if (max_bytes == std::numeric_limits<std::size_t>::max()) {
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read image file");
    if (whole) *whole = true;
    return ss.str();
  }
  std::string b(max_bytes, '\0');
  in.read(b.data(), static_cast<std::streamsize>(max_bytes));
  if (in.bad()) throw InputError(path + ": cannot read image file");
  b.resize(static_cast<std::size_t>(in.gcount()));
  if (whole) *whole = b.size() < max_bytes || in.peek() == std::char_traits<char>::eof();
  return b;
}

std::string readWholeFile(const std::string& path) {
  return readImageFile(path);
}

std::string cellLimitMessage(const std::string& path, long long w, long long h,
                             std::size_t max_cells) {
  // The product in floating point: two 10-digit header fields overflow any integer type.
  return path + ": image of " + std::to_string(w) + " x " + std::to_string(h) + " = " +
         formatNumber(static_cast<double>(w) * static_cast<double>(h)) +
         " pixels exceeds the cell limit of " + std::to_string(max_cells) + " (max_cells)";
}

// ---- PGM -------------------------------------------------------------------------------

struct PgmHeader {
  bool ascii = false;
  int width = 0;
  int height = 0;
  std::uint32_t maxval = 0;
  std::size_t data_offset = 0;
};

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// Skips whitespace and '#' comments (to the end of the line).
void skipSpaceAndComments(const std::string& b, std::size_t& i) {
  while (i < b.size()) {
    if (isSpace(b[i])) {
      ++i;
    } else if (b[i] == '#') {
      while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
    } else {
      break;
    }
  }
}

// Reads one unsigned decimal header field; the digits must end at whitespace or a comment.
long long readHeaderNumber(const std::string& path, const std::string& b, std::size_t& i,
                           const char* field) {
  skipSpaceAndComments(b, i);
  if (i >= b.size()) {
    throw InputError(path + ": truncated PGM header: missing " + std::string(field));
  }
  if (!isDigit(b[i])) {
    throw InputError(path + ": bad PGM header: " + std::string(field) +
                     " must be a non-negative integer");
  }
  long long v = 0;
  int digits = 0;
  while (i < b.size() && isDigit(b[i])) {
    v = v * 10 + (b[i] - '0');
    ++i;
    if (++digits > 10) {
      throw InputError(path + ": bad PGM header: " + std::string(field) + " is too large");
    }
  }
  if (i >= b.size()) {
    throw InputError(path + ": truncated PGM header after " + std::string(field));
  }
  if (!isSpace(b[i]) && b[i] != '#') {
    throw InputError(path + ": bad PGM header: " + std::string(field) +
                     " must be a non-negative integer");
  }
  return v;
}

PgmHeader readPgmHeader(const std::string& path, const std::string& b) {
  if (b.size() < 2 || b[0] != 'P') {
    throw InputError(path + ": not a PGM file (expected the magic number P2 or P5)");
  }
  if (b[1] != '2' && b[1] != '5') {
    throw InputError(path + ": not a grayscale PGM (magic P" + std::string(1, b[1]) +
                     "; expected P2 or P5)");
  }
  if (b.size() < 3 || (!isSpace(b[2]) && b[2] != '#')) {
    throw InputError(path + ": bad PGM header: expected whitespace after the magic number");
  }
  PgmHeader h;
  h.ascii = b[1] == '2';
  std::size_t i = 2;
  const long long w = readHeaderNumber(path, b, i, "width");
  const long long hh = readHeaderNumber(path, b, i, "height");
  const long long maxval = readHeaderNumber(path, b, i, "maxval");
  if (w == 0 || hh == 0) {
    throw InputError(path + ": PGM image is " + std::to_string(w) + " x " + std::to_string(hh) +
                     " pixels; expected at least 1 x 1");
  }
  if (w > std::numeric_limits<int>::max() || hh > std::numeric_limits<int>::max()) {
    throw InputError(cellLimitMessage(path, w, hh, std::numeric_limits<int>::max()));
  }
  if (maxval < 1 || maxval > 65535) {
    throw InputError(path + ": bad PGM header: maxval " + std::to_string(maxval) +
                     " is outside 1..65535");
  }
  // Exactly one whitespace character separates maxval from the raster.
  if (!isSpace(b[i])) {
    throw InputError(path + ": bad PGM header: expected one whitespace character after maxval");
  }
  h.width = static_cast<int>(w);
  h.height = static_cast<int>(hh);
  h.maxval = static_cast<std::uint32_t>(maxval);
  h.data_offset = i + 1;
  return h;
}

void checkCells(const std::string& path, long long w, long long h, std::size_t max_cells) {
  if (static_cast<unsigned long long>(w) * static_cast<unsigned long long>(h) > max_cells) {
    throw InputError(cellLimitMessage(path, w, h, max_cells));
  }
}

RasterImage decodePgm(const std::string& path, const std::string& b, std::size_t max_cells) {
  const PgmHeader h = readPgmHeader(path, b);
  checkCells(path, h.width, h.height, max_cells);
  const std::size_t n = static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.height);
  const std::size_t available = b.size() >= h.data_offset ? b.size() - h.data_offset : 0;
  RasterImage img;
  img.width = h.width;
  img.height = h.height;
  img.channels = 1;
  img.maxval = h.maxval;
  const auto badSample = [&](std::size_t k, unsigned v) {
    return InputError(path + ": pixel (" + std::to_string(k % img.width) + ", " +
                      std::to_string(k / img.width) + ") has value " + std::to_string(v) +
                      ", above maxval " + std::to_string(h.maxval));
  };
  if (!h.ascii) {
    const std::size_t bps = h.maxval < 256 ? 1 : 2;
    const std::size_t need = n * bps;
    if (available < need) {
      throw InputError(path + ": truncated PGM: " + std::to_string(h.width) + " x " +
                       std::to_string(h.height) + " pixels need " + std::to_string(need) +
                       " bytes of pixel data, the file holds " + std::to_string(available));
    }
    if (available > need) {
      throw InputError(path + ": PGM has " + std::to_string(available - need) +
                       " unexpected bytes after the pixel data (expected " + std::to_string(need) +
                       ")");
    }
    img.samples.resize(n);
    const auto* p = reinterpret_cast<const unsigned char*>(b.data() + h.data_offset);
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned v = bps == 1 ? p[k] : (static_cast<unsigned>(p[2 * k]) << 8) | p[2 * k + 1];
      if (v > h.maxval) throw badSample(k, v);
      img.samples[k] = static_cast<std::uint16_t>(v);
    }
    return img;
  }
  // ASCII: every sample takes at least one digit and one separator, so a file too short
  // for the header's promise is rejected before the raster is allocated.
  if (available + 1 < 2 * n) {
    throw InputError(path + ": truncated PGM: " + std::to_string(h.width) + " x " +
                     std::to_string(h.height) + " pixels cannot fit in " +
                     std::to_string(available) + " bytes of ASCII pixel data");
  }
  img.samples.resize(n);
  std::size_t i = h.data_offset - 1;
  for (std::size_t k = 0; k < n; ++k) {
    skipSpaceAndComments(b, i);
    if (i >= b.size()) {
      throw InputError(path + ": truncated PGM: found " + std::to_string(k) + " of " +
                       std::to_string(n) + " pixel values");
    }
    if (!isDigit(b[i])) {
      throw InputError(path + ": bad PGM pixel value at byte " + std::to_string(i) +
                       ": expected a decimal number");
    }
    unsigned v = 0;
    while (i < b.size() && isDigit(b[i])) {
      v = v * 10 + static_cast<unsigned>(b[i] - '0');
      if (v > 65535) throw badSample(k, v);
      ++i;
    }
    if (v > h.maxval) throw badSample(k, v);
    img.samples[k] = static_cast<std::uint16_t>(v);
  }
  skipSpaceAndComments(b, i);
  if (i != b.size()) {
    throw InputError(path + ": PGM has unexpected data after its " + std::to_string(n) +
                     " pixel values");
  }
  return img;
}

// ---- PNG -------------------------------------------------------------------------------

// The largest expansion of deflate: a 258-byte match in (at best) 2 bits.
constexpr unsigned long long kMaxDeflateRatio = 1032;

// Everything libpng callbacks touch lives here, reached through a pointer, so that nothing
// in the setjmp frame changes after setjmp (longjmp would leave such locals indeterminate).
struct PngState {
  const std::string* bytes = nullptr;
  std::size_t pos = 8;
  std::size_t max_cells = 0;
  char error[512] = {};
  std::vector<unsigned char> raw;
  std::vector<png_bytep> rows;
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
};

[[noreturn]] void onPngError(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(st->error, sizeof st->error, "%s", msg ? msg : "unknown libpng error");
  png_longjmp(png, 1);
}

void onPngWarning(png_structp /*png*/, png_const_charp /*msg*/) {}

void onPngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* st = static_cast<PngState*>(png_get_io_ptr(png));
  if (st->bytes->size() - st->pos < n) png_error(png, "unexpected end of file (truncated PNG)");
  std::memcpy(out, st->bytes->data() + st->pos, n);
  st->pos += n;
}

// Decodes into 'st'; false on any libpng error, with the message in st.error. Header-only
// when 'header_only' is set.
bool decodePngC(PngState& st, bool header_only) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &st, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(st.error, sizeof st.error, "cannot create the libpng reader");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(st.error, sizeof st.error, "cannot create the libpng info struct");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &st, onPngRead);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  st.width = png_get_image_width(png, info);
  st.height = png_get_image_height(png, info);
  if (header_only) {
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
  }
  if (static_cast<unsigned long long>(st.width) * st.height > st.max_cells) {
    std::snprintf(st.error, sizeof st.error,
                  "image of %u x %u = %llu pixels exceeds the cell limit of %zu (max_cells)",
                  static_cast<unsigned>(st.width), static_cast<unsigned>(st.height),
                  static_cast<unsigned long long>(st.width) * st.height, st.max_cells);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  // Deflate expands at most 1032-fold, so a file of B bytes holds at most 1032 * B bytes of
  // filtered rows (a filter byte, then the packed pixels, per row). A header promising more
  // is a lie: refuse it before allocating the rows, not after reading past the data.
  const unsigned long long file_rows_bytes =
      (static_cast<unsigned long long>(png_get_rowbytes(png, info)) + 1) * st.height;
  if (file_rows_bytes > kMaxDeflateRatio * st.bytes->size()) {
    std::snprintf(st.error, sizeof st.error,
                  "the header promises %u x %u pixels (%llu bytes of rows), more than a %zu-byte "
                  "file can hold (truncated or corrupt)",
                  static_cast<unsigned>(st.width), static_cast<unsigned>(st.height),
                  file_rows_bytes, st.bytes->size());
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  st.channels = png_get_channels(png, info);
  st.bit_depth = png_get_bit_depth(png, info);
  const png_size_t rowbytes = png_get_rowbytes(png, info);
  st.raw.resize(rowbytes * st.height);
  st.rows.resize(st.height);
  for (png_uint_32 y = 0; y < st.height; ++y) st.rows[y] = st.raw.data() + y * rowbytes;
  png_read_image(png, st.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool hasPngSignature(const std::string& b) {
  return b.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(b.data()), 0, 8) == 0;
}

RasterImage decodePng(const std::string& path, const std::string& b, std::size_t max_cells) {
  if (!hasPngSignature(b)) throw InputError(path + ": not a PNG file (bad signature)");
  PngState st;
  st.bytes = &b;
  st.max_cells = max_cells;
  if (!decodePngC(st, false)) throw InputError(path + ": cannot read PNG: " + st.error);
  if (st.width == 0 || st.height == 0) {
    throw InputError(path + ": PNG image is 0 x 0 pixels; expected at least 1 x 1");
  }
  if (st.channels < 1 || st.channels > 4 || (st.bit_depth != 8 && st.bit_depth != 16)) {
    throw InputError(path + ": unsupported PNG layout (" + std::to_string(st.channels) +
                     " channels, " + std::to_string(st.bit_depth) + " bits)");
  }
  RasterImage img;
  img.width = static_cast<int>(st.width);
  img.height = static_cast<int>(st.height);
  img.channels = st.channels;
  img.maxval = st.bit_depth == 16 ? 65535u : 255u;
  const std::size_t n = static_cast<std::size_t>(st.width) * st.height * st.channels;
  img.samples.resize(n);
  const std::size_t rowbytes = st.raw.size() / st.height;
  const std::size_t per_row = static_cast<std::size_t>(st.width) * st.channels;
  for (std::size_t y = 0; y < st.height; ++y) {
    const unsigned char* row = st.raw.data() + y * rowbytes;
    std::uint16_t* out = img.samples.data() + y * per_row;
    for (std::size_t k = 0; k < per_row; ++k) {
      out[k] = st.bit_depth == 16 ? static_cast<std::uint16_t>((row[2 * k] << 8) | row[2 * k + 1])
                                  : row[k];
    }
  }
  return img;
}

}  // namespace

RasterImage readPgm(const std::string& path, std::size_t max_cells) {
  return decodePgm(path, readWholeFile(path), max_cells);
}

RasterImage readPng(const std::string& path, std::size_t max_cells) {
  return decodePng(path, readWholeFile(path), max_cells);
}

RasterImage readRasterImage(const std::string& path, std::size_t max_cells) {
  const std::string b = readWholeFile(path);
  if (b.empty()) throw InputError(path + ": image file is empty; expected a PGM or PNG image");
  if (b[0] == 'P') return decodePgm(path, b, max_cells);
  if (hasPngSignature(b)) return decodePng(path, b, max_cells);
  throw InputError(path + ": unrecognised image format; expected a PGM (P2/P5) or PNG file");
}

namespace {

// The size from the header in 'b' (the file or its start); throws InputError.
RasterSize rasterSizeOf(const std::string& path, const std::string& b) {
  if (!b.empty() && b[0] == 'P') {
    const PgmHeader h = readPgmHeader(path, b);
    return {h.width, h.height};
  }
  if (hasPngSignature(b)) {
    PngState st;
    st.bytes = &b;
    if (!decodePngC(st, true)) throw InputError(path + ": cannot read PNG: " + st.error);
    return {static_cast<int>(st.width), static_cast<int>(st.height)};
  }
  throw InputError(path + ": unrecognised image format; expected a PGM (P2/P5) or PNG file");
}

}  // namespace

RasterSize readRasterSize(const std::string& path) {
  // The header is at the start: read 4 KiB, not a whole (megabyte) map. A header that does
  // not parse from the start is read again from the whole file, so every answer and every
  // message is the one the whole file gives (a header longer than that, a truncated file).
  bool whole = false;
  const std::string start = readImageFile(path, std::size_t{4096}, &whole);
  if (whole) return rasterSizeOf(path, start);
  try {
    return rasterSizeOf(path, start);
  } catch (const InputError&) {
    return rasterSizeOf(path, readWholeFile(path));
  }
}

void writePgm(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& pixels) {
  if (width <= 0 || height <= 0 ||
      pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw InputError(path + ": cannot write a " + std::to_string(width) + " x " +
                     std::to_string(height) + " PGM from " + std::to_string(pixels.size()) +
                     " pixels");
  }
  // Write to a temporary file and rename, so a failed write never leaves half a map.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open for writing: " + std::strerror(errno));
    out << "P5\n" << width << " " << height << "\n255\n";
    out.write(reinterpret_cast<const char*>(pixels.data()),
              static_cast<std::streamsize>(pixels.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot rename the temporary file: " + ec.message());
  }
}

}  // namespace exsim
