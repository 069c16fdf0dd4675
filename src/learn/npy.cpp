#include "scout/learn/npy.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <sstream>

#include "scout/core/error.hpp"

namespace scout::learn {

const char* npyDescr(NpyType type) noexcept {
  switch (type) {
    case NpyType::UInt8:
      return "|u1";
    case NpyType::Int32:
      return "<i4";
    case NpyType::Float32:
      return "<f4";
  }
  return "?";
}

std::size_t npySize(NpyType type) noexcept { return type == NpyType::UInt8 ? 1 : 4; }

std::size_t NpyArray::count() const noexcept {
  std::size_t n = 1;
  for (const std::size_t s : shape) n *= s;
  return n;
}

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
// The header is padded to this many bytes (a multiple of 64, as NumPy wants),
// so the row count can be rewritten in place when the writer finishes.
constexpr std::size_t kHeaderBytes = 128;

std::string shapeText(const std::vector<std::size_t>& shape) {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < shape.size(); ++i)
    s << shape[i] << (i + 1 < shape.size() ? ", " : "");
  if (shape.size() == 1) s << ',';
  s << ')';
  return s.str();
}

std::string makeHeader(NpyType type, const std::vector<std::size_t>& shape) {
  std::string dict = std::string("{'descr': '") + npyDescr(type) +
                     "', 'fortran_order': False, 'shape': " + shapeText(shape) + ", }";
  const std::size_t fixed = kMagicSize + 2 + 2;
  if (fixed + dict.size() + 1 > kHeaderBytes) {
    throw Error("npy: shape " + shapeText(shape) + " does not fit the fixed header");
  }
  dict.append(kHeaderBytes - fixed - dict.size() - 1, ' ');
  dict.push_back('\n');
  std::string out(kMagic, kMagicSize);
  out.push_back('\x01');
  out.push_back('\x00');
  const auto len = static_cast<std::uint16_t>(dict.size());
  out.push_back(static_cast<char>(len & 0xff));
  out.push_back(static_cast<char>(len >> 8));
  return out + dict;
}

// The value of `key` in NumPy's header dict, e.g. "'<f4'" or "(3, 4)".
std::string dictValue(const std::string& dict, const std::string& key, const std::string& file) {
  const std::string quoted = "'" + key + "'";
  const std::size_t k = dict.find(quoted);
  if (k == std::string::npos)
    throw ParseError(file, ParseError::ByteOffset{10}, "header has no " + quoted);
  std::size_t v = dict.find(':', k + quoted.size());
  if (v == std::string::npos) throw ParseError(file, ParseError::ByteOffset{10}, "bad header");
  ++v;
  while (v < dict.size() && dict[v] == ' ') ++v;
  std::size_t end = v;
  if (v < dict.size() && dict[v] == '(') {
    end = dict.find(')', v);
    if (end == std::string::npos) throw ParseError(file, ParseError::ByteOffset{10}, "bad shape");
    return dict.substr(v, end - v + 1);
  }
  while (end < dict.size() && dict[end] != ',' && dict[end] != '}') ++end;
  std::string value = dict.substr(v, end - v);
  while (!value.empty() && value.back() == ' ') value.pop_back();
  return value;
}

}  // namespace

NpyArray readNpy(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ParseError(file, "cannot open the .npy file");
  // Sizes in the file are checked against the bytes present before anything
  // is allocated.
  const auto file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  char magic[kMagicSize + 2];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, kMagicSize) != 0) {
    throw ParseError(file, ParseError::ByteOffset{0}, "not a NumPy .npy file (bad magic string)");
  }
  const int major = static_cast<unsigned char>(magic[6]);
  std::size_t header_len = 0;
  unsigned char len[4] = {0, 0, 0, 0};
  if (major == 1) {
    if (!in.read(reinterpret_cast<char*>(len), 2))
      throw ParseError(file, ParseError::ByteOffset{8}, "truncated header");
    header_len = len[0] | (static_cast<std::size_t>(len[1]) << 8);
  } else if (major == 2 || major == 3) {
    if (!in.read(reinterpret_cast<char*>(len), 4))
      throw ParseError(file, ParseError::ByteOffset{8}, "truncated header");
    header_len = len[0] | (static_cast<std::size_t>(len[1]) << 8) |
                 (static_cast<std::size_t>(len[2]) << 16) |
                 (static_cast<std::size_t>(len[3]) << 24);
  } else {
    throw ParseError(file, ParseError::ByteOffset{6},
                     "unsupported .npy version " + std::to_string(major));
  }
  const std::uint64_t header_start = major == 1 ? 10 : 12;
  if (header_len > file_size - std::min(file_size, header_start)) {
    throw ParseError(file, ParseError::ByteOffset{8},
                     "header of " + std::to_string(header_len) + " bytes, but the file has " +
                         std::to_string(file_size) + " bytes in all");
  }
  std::string dict(header_len, '\0');
  if (!in.read(dict.data(), static_cast<std::streamsize>(header_len))) {
    throw ParseError(file, ParseError::ByteOffset{10}, "truncated header");
  }
  NpyArray a;
  const std::string descr = dictValue(dict, "descr", file);
  if (descr == "'|u1'" || descr == "'<u1'" || descr == "'|b1'") {
    a.type = NpyType::UInt8;
  } else if (descr == "'<i4'") {
    a.type = NpyType::Int32;
  } else if (descr == "'<f4'") {
    a.type = NpyType::Float32;
  } else {
    throw ParseError(file, ParseError::ByteOffset{10},
                     "element type " + descr + ": expected '|u1', '<i4' or '<f4'");
  }
  if (dictValue(dict, "fortran_order", file) != "False") {
    throw ParseError(file, ParseError::ByteOffset{10}, "Fortran order: expected C order");
  }
  const std::string shape = dictValue(dict, "shape", file);
  std::string number;
  for (std::size_t i = 1; i < shape.size(); ++i) {
    const char c = shape[i];
    if (c >= '0' && c <= '9') {
      number.push_back(c);
    } else if (c == ',' || c == ')') {
      if (!number.empty()) {
        std::size_t value = 0;
        const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
        if (ec != std::errc() || end != number.data() + number.size()) {
          throw ParseError(file, ParseError::ByteOffset{header_start},
                           "shape " + shape + ": a dimension too large");
        }
        a.shape.push_back(value);
      }
      number.clear();
    } else if (c != ' ' && c != 'L') {
      throw ParseError(file, ParseError::ByteOffset{10}, "bad shape " + shape);
    }
  }
  // The element count and byte size, refusing a shape whose product
  // overflows (it would wrap to a small size and describe data not there).
  const std::uint64_t data_start = header_start + header_len;
  const std::uint64_t available = file_size - data_start;
  const bool empty = std::find(a.shape.begin(), a.shape.end(), 0U) != a.shape.end();
  std::uint64_t bytes = empty ? 0 : npySize(a.type);
  for (const std::size_t dim : a.shape) {
    if (dim != 0 && bytes > std::numeric_limits<std::uint64_t>::max() / dim) {
      bytes = std::numeric_limits<std::uint64_t>::max();
      break;
    }
    bytes *= dim;
  }
  if (bytes > available) {
    throw ParseError(
        file, ParseError::ByteOffset{static_cast<std::size_t>(file_size)},
        "shape " + shape + " needs " +
            (bytes == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                                : std::to_string(bytes)) +
            " bytes of data, but the file ends after " + std::to_string(available));
  }
  a.bytes.resize(static_cast<std::size_t>(bytes));
  if (!in.read(reinterpret_cast<char*>(a.bytes.data()), static_cast<std::streamsize>(bytes))) {
    throw ParseError(file,
                     ParseError::ByteOffset{static_cast<std::size_t>(data_start + in.gcount())},
                     "file ends before its " + std::to_string(bytes) + " bytes of data");
  }
  return a;
}

NpyWriter::NpyWriter(std::filesystem::path path, NpyType type, std::vector<std::size_t> row_shape)
    : path_(std::move(path)), type_(type), row_shape_(std::move(row_shape)) {
  partial_ = path_;
  partial_ += ".partial";
  row_bytes_ = npySize(type_);
  for (const std::size_t s : row_shape_) row_bytes_ *= s;
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error(partial_.string() + ": cannot create the file");
  const std::string h = header(0);
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
}

NpyWriter::~NpyWriter() {
  if (!finished_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
  }
}

std::string NpyWriter::header(std::size_t rows) const {
  std::vector<std::size_t> shape{rows};
  shape.insert(shape.end(), row_shape_.begin(), row_shape_.end());
  return makeHeader(type_, shape);
}

void NpyWriter::append(const void* data, std::size_t rows) {
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(rows * row_bytes_));
  rows_ += rows;
}

void NpyWriter::finish() {
  const std::string h = header(rows_);
  out_.seekp(0);
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
  out_.close();
  if (!out_) throw Error(partial_.string() + ": write failed");
  std::filesystem::rename(partial_, path_);
  finished_ = true;
}

void writeNpy(const std::filesystem::path& path, NpyType type,
              const std::vector<std::size_t>& shape, const void* data) {
  std::vector<std::size_t> row_shape;
  std::size_t rows = 1;
  if (!shape.empty()) {
    rows = shape[0];
    row_shape.assign(shape.begin() + 1, shape.end());
  }
  NpyWriter writer(path, type, row_shape);
  writer.append(data, rows);
  writer.finish();
}

}  // namespace scout::learn
