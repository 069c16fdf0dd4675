#pragma once
/// Writing a file so that no reader ever sees it half written.

#include <filesystem>
#include <string_view>

namespace scout::io {

/// Writes `bytes` to a temporary file in the folder of `path`, then renames it
/// onto `path`. Throws scout::Error naming the file on failure, after removing
/// the temporary file; an existing `path` is then left as it was.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace scout::io
