#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/viz/image.hpp"

namespace scout::viz {
namespace {

constexpr std::size_t kPaletteSize = 256;
// The global palette follows the "GIF89a" signature (6 bytes) and the logical
// screen descriptor (7 bytes).
constexpr std::streamoff kPaletteOffset = 13;

int squaredDistance(Rgb a, Rgb b) {
  const int dr = a.r - b.r;
  const int dg = a.g - b.g;
  const int db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

// GifErrorString has no text for codes newer than the library.
std::string gifError(int code) {
  const char* text = GifErrorString(code);
  return text != nullptr ? text : "giflib error " + std::to_string(code);
}

}  // namespace

struct GifWriter::State {
  std::filesystem::path path;
  std::filesystem::path temporary;
  GifFileType* gif = nullptr;  // null once closed
  int width = 0;
  int height = 0;
  std::vector<Rgb> palette;
  std::unordered_map<std::uint32_t, GifPixelType> index_of;  // every colour seen so far
  std::vector<GifPixelType> line;
  int frames = 0;

  GifPixelType indexOf(Rgb colour) {
    const std::uint32_t key = (std::uint32_t{colour.r} << 16) | (colour.g << 8) | colour.b;
    auto [it, inserted] = index_of.try_emplace(key, 0);
    if (!inserted) return it->second;
    if (palette.size() < kPaletteSize) {
      it->second = static_cast<GifPixelType>(palette.size());
      palette.push_back(colour);
    } else {
      std::size_t best = 0;
      for (std::size_t i = 1; i < palette.size(); ++i) {
        if (squaredDistance(palette[i], colour) < squaredDistance(palette[best], colour)) best = i;
      }
      it->second = static_cast<GifPixelType>(best);
    }
    return it->second;
  }

  // Drops the partial file and throws; the writer is closed afterwards.
  [[noreturn]] void fail(const std::string& why) {
    if (gif != nullptr) EGifCloseFile(std::exchange(gif, nullptr), nullptr);
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error("cannot write " + path.string() + ": " + why);
  }
  void check(int result) {
    if (result == GIF_ERROR) fail(gifError(gif->Error));
  }
};

GifWriter::GifWriter(const std::filesystem::path& path, int width, int height) {
  requireInRange("GIF width", width, 1, 65535);
  requireInRange("GIF height", height, 1, 65535);
  auto state = std::make_unique<State>();
  state->path = path;
  state->temporary = path;
  state->temporary += ".tmp";
  state->width = width;
  state->height = height;
  state->line.resize(static_cast<std::size_t>(width));
  int error = 0;
  // Opened here rather than by EGifOpenFileName, which creates files readable
  // by their owner only; this gives the usual 0666 less the umask.
  const int fd = ::open(state->temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) state->fail(std::strerror(errno));
  state->gif = EGifOpenFileHandle(fd, &error);
  if (state->gif == nullptr) {
    ::close(fd);
    state->fail(gifError(error));
  }

  // The colours are known only once every frame is in, so a zeroed palette
  // holds their place here and close() fills it in.
  std::array<GifColorType, kPaletteSize> colours{};
  ColorMapObject palette{};
  palette.ColorCount = static_cast<int>(kPaletteSize);
  palette.BitsPerPixel = 8;
  palette.Colors = colours.data();
  EGifSetGifVersion(state->gif, true);
  state->check(EGifPutScreenDesc(state->gif, width, height, 8, 0, &palette));

  // NETSCAPE2.0 with a loop count of 0: browsers and viewers loop forever.
  const GifByteType application[] = "NETSCAPE2.0";
  const GifByteType loop[] = {1, 0, 0};
  state->check(EGifPutExtensionLeader(state->gif, APPLICATION_EXT_FUNC_CODE));
  state->check(EGifPutExtensionBlock(state->gif, 11, application));
  state->check(EGifPutExtensionBlock(state->gif, 3, loop));
  state->check(EGifPutExtensionTrailer(state->gif));
  state_ = state.release();
}

GifWriter::~GifWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; callers who need the error call close().
  }
  delete state_;
}

void GifWriter::addFrame(const Image& frame, int delay_cs) {
  requireInRange("GIF frame delay [cs]", delay_cs, 0, 65535);
  State& s = *state_;
  if (s.gif == nullptr) throw Error("GifWriter: " + s.path.string() + " is already closed");
  if (frame.width() != s.width || frame.height() != s.height) {
    throw Error("GifWriter: frame of " + std::to_string(frame.width()) + " x " +
                std::to_string(frame.height()) + " pixels for " + s.path.string() + ", which is " +
                std::to_string(s.width) + " x " + std::to_string(s.height));
  }
  GraphicsControlBlock control{};
  control.DisposalMode = DISPOSE_DO_NOT;
  control.UserInputFlag = false;
  control.DelayTime = delay_cs;
  control.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  EGifGCBToExtension(&control, extension);
  s.check(EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, 4, extension));
  s.check(EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, nullptr));
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      s.line[static_cast<std::size_t>(x)] = s.indexOf(frame(Cell{x, y}));
    }
    s.check(EGifPutLine(s.gif, s.line.data(), s.width));
  }
  ++s.frames;
}

void GifWriter::close() {
  State& s = *state_;
  if (s.gif == nullptr) return;
  // Readers (giflib's own included) reject a GIF without an image.
  if (s.frames == 0) s.fail("no frames were added");
  int error = 0;
  if (EGifCloseFile(std::exchange(s.gif, nullptr), &error) == GIF_ERROR) {
    s.fail(gifError(error));
  }
  std::array<char, 3 * kPaletteSize> bytes{};
  for (std::size_t i = 0; i < s.palette.size(); ++i) {
    bytes[3 * i] = static_cast<char>(s.palette[i].r);
    bytes[3 * i + 1] = static_cast<char>(s.palette[i].g);
    bytes[3 * i + 2] = static_cast<char>(s.palette[i].b);
  }
  {
    std::fstream file(s.temporary, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(kPaletteOffset);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) s.fail("cannot write the palette");
  }
  std::error_code renamed;
  std::filesystem::rename(s.temporary, s.path, renamed);
  if (renamed) s.fail(renamed.message());
}

}  // namespace scout::viz
