#pragma once
/// The replay viewer's script (web/, TypeScript bundled by esbuild), embedded
/// in the library at build time so that replay.html needs no file beside it.

#include <string_view>

namespace scout::viewer {

/// The bundled viewer script; a short script that says how to build the viewer
/// when the build had no npm (SCOUT_BUILD_VIEWER off or npm missing).
[[nodiscard]] std::string_view viewerBundle() noexcept;
/// False when viewerBundle() is that fallback.
[[nodiscard]] bool viewerBundleBuilt() noexcept;

}  // namespace scout::viewer
