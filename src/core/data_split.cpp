#include "scout/core/data_split.hpp"

#include "scout/core/error.hpp"

namespace scout {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

const char* toString(FileSplit split) noexcept {
  switch (split) {
    case FileSplit::Training:
      return "train";
    case FileSplit::Development:
      return "dev";
    case FileSplit::Evaluation:
      return "eval";
    case FileSplit::All:
      break;
  }
  return "all";
}

FileSplit parseFileSplit(const std::string& text, const std::string& parameter) {
  for (const FileSplit split :
       {FileSplit::All, FileSplit::Training, FileSplit::Development, FileSplit::Evaluation}) {
    if (text == toString(split)) return split;
  }
  throw ParameterError(parameter, "'" + text + "'", "all, train, dev or eval");
}

FileSplit fileSplitOf(std::string_view file_name) noexcept {
  const std::uint64_t part = fnv1a64(file_name) % 10;
  if (part < 7) return FileSplit::Training;
  return part < 9 ? FileSplit::Development : FileSplit::Evaluation;
}

bool inFileSplit(std::string_view file_name, FileSplit split) noexcept {
  return split == FileSplit::All || fileSplitOf(file_name) == split;
}

}  // namespace scout
