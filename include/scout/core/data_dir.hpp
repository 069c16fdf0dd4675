#pragma once
/// Where scout's shipped files are: configs/, models/ (the default H3 and
/// cost-to-go models) and scripts/ (the report's plotting script). No path of
/// the source tree is compiled in; the folder is, in this order:
///   1. $SCOUT_SHARE_DIR, when set and not empty;
///   2. the first <dir>/share/scout (the install's data directory,
///      CMAKE_INSTALL_DATADIR/scout) in the folder of the file this code was
///      loaded from (the tool, or the Python extension module), then of the
///      running executable, or in one of the four above: an installed
///      <prefix>/bin/scout finds
///      <prefix>/share/scout, and in a build tree the tool (build/scout) and the
///      tests (build/tests/MODULE/...) find build/share/scout, which the build
///      links to the source tree's folders.

#include <filesystem>
#include <optional>

namespace scout {

/// The folder of the shipped files, or nullopt when there is none.
std::optional<std::filesystem::path> shareDir();

/// shareDir() / relative (links resolved) when that file or folder exists,
/// else nullopt.
std::optional<std::filesystem::path> shippedFile(const std::filesystem::path& relative);

}  // namespace scout
