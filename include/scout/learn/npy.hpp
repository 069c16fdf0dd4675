#pragma once
/// NumPy .npy files (format version 1.0, little-endian, C order), the
/// dataset's file format: numpy.load reads every file scout writes, and scout
/// reads the files numpy.save writes for the three element types it uses.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace scout::learn {

enum class NpyType : std::uint8_t { UInt8, Int32, Float32 };
/// NumPy's descr: "|u1", "<i4", "<f4".
const char* npyDescr(NpyType type) noexcept;
std::size_t npySize(NpyType type) noexcept;

/// A whole array in memory.
struct NpyArray {
  NpyType type = NpyType::UInt8;
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> bytes;                   ///< raw little-endian elements, C order
  [[nodiscard]] std::size_t count() const noexcept;  ///< product of shape
  /// Rows of the first axis (0 for a 0-d array).
  [[nodiscard]] std::size_t rows() const noexcept { return shape.empty() ? 0 : shape[0]; }
  template <typename T>
  [[nodiscard]] std::span<const T> as() const {
    return {reinterpret_cast<const T*>(bytes.data()), bytes.size() / sizeof(T)};
  }
};

/// Reads a .npy file. Throws ParseError naming the file (and byte offset) for a
/// missing file, a bad magic string or header, an unsupported type or order,
/// or a file shorter than its header says.
NpyArray readNpy(const std::filesystem::path& path);

/// Writes rows of a fixed row shape, then fixes the row count in the header.
/// The file appears under its name only when finish() succeeds (it is written
/// to NAME.partial and renamed), so a crash never leaves a truncated array.
class NpyWriter {
 public:
  /// `row_shape` is the shape of one row (empty for a 1-d array of scalars).
  NpyWriter(std::filesystem::path path, NpyType type, std::vector<std::size_t> row_shape);
  ~NpyWriter();
  NpyWriter(const NpyWriter&) = delete;
  NpyWriter& operator=(const NpyWriter&) = delete;

  /// Appends `rows` rows of raw elements (rows * row size * element size bytes).
  void append(const void* data, std::size_t rows);
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  /// Completes the file (header with the final row count) and renames it.
  void finish();

 private:
  std::string header(std::size_t rows) const;

  std::filesystem::path path_;
  std::filesystem::path partial_;
  NpyType type_;
  std::vector<std::size_t> row_shape_;
  std::size_t row_bytes_ = 0;
  std::size_t rows_ = 0;
  std::ofstream out_;
  bool finished_ = false;
};

/// Writes a whole array at once (atomically, as NpyWriter).
void writeNpy(const std::filesystem::path& path, NpyType type,
              const std::vector<std::size_t>& shape, const void* data);

}  // namespace scout::learn
