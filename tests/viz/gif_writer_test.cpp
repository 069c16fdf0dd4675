#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/viz/image.hpp"
#include "support/temp_dir.hpp"

namespace scout::viz {
namespace {

namespace fs = std::filesystem;

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kGreen{0, 170, 0};
constexpr Rgb kBlue{40, 90, 255};

class GifWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<scout::testing::TempDir>("viz");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }
  std::unique_ptr<scout::testing::TempDir> tmp_;
  fs::path dir_;
};

struct DecodedGif {
  int width = 0;
  int height = 0;
  int palette_size = 0;
  bool loops = false;
  std::vector<Image> frames;
  std::vector<int> delays_cs;
};

// Reads every frame back with giflib; each frame covers the whole screen.
DecodedGif readGif(const fs::path& path) {
  DecodedGif out;
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (gif == nullptr) {
    ADD_FAILURE() << path << ": " << GifErrorString(error);
    return out;
  }
  if (DGifSlurp(gif) == GIF_ERROR) {
    ADD_FAILURE() << path << ": " << GifErrorString(gif->Error);
    DGifCloseFile(gif, &error);
    return out;
  }
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  out.palette_size = gif->SColorMap != nullptr ? gif->SColorMap->ColorCount : 0;
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& saved = gif->SavedImages[i];
    for (int e = 0; e + 1 < saved.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = saved.ExtensionBlocks[e];
      const ExtensionBlock& data = saved.ExtensionBlocks[e + 1];
      out.loops |= block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
                   std::memcmp(block.Bytes, "NETSCAPE2.0", 11) == 0 && data.ByteCount == 3 &&
                   data.Bytes[0] == 1 && data.Bytes[1] == 0 && data.Bytes[2] == 0;
    }
    GraphicsControlBlock control{};
    EXPECT_EQ(DGifSavedExtensionToGCB(gif, i, &control), GIF_OK) << "frame " << i;
    out.delays_cs.push_back(control.DelayTime);
    EXPECT_EQ(saved.ImageDesc.Width, gif->SWidth);
    EXPECT_EQ(saved.ImageDesc.Height, gif->SHeight);
    Image frame(saved.ImageDesc.Width, saved.ImageDesc.Height);
    for (std::size_t p = 0; p < frame.size(); ++p) {
      const GifColorType c = gif->SColorMap->Colors[saved.RasterBits[p]];
      frame[p] = Rgb{c.Red, c.Green, c.Blue};
    }
    out.frames.push_back(frame);
  }
  DGifCloseFile(gif, &error);
  return out;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<Image> sampleFrames() {
  Image first(4, 3, kBlack);
  first(Cell{1, 1}) = kBlue;
  Image second = first;
  second(Cell{2, 1}) = kGreen;
  second(Cell{3, 2}) = kWhite;
  Image third(4, 3, kWhite);
  return {first, second, third};
}

TEST_F(GifWriterTest, WritesLoopingFramesWithTheirDelaysAndColours) {
  const fs::path path = dir_ / "episode.gif";
  GifWriter writer(path, 4, 3);
  const std::vector<Image> frames = sampleFrames();
  writer.addFrame(frames[0], 10);
  writer.addFrame(frames[1], 20);
  writer.addFrame(frames[2], 350);
  EXPECT_FALSE(fs::exists(path)) << "the file appears only on close()";
  writer.close();
  EXPECT_FALSE(fs::exists(dir_ / "episode.gif.tmp"));

  const DecodedGif gif = readGif(path);
  EXPECT_EQ(gif.width, 4);
  EXPECT_EQ(gif.height, 3);
  EXPECT_EQ(gif.palette_size, 256);
  EXPECT_TRUE(gif.loops);
  EXPECT_EQ(gif.delays_cs, (std::vector<int>{10, 20, 350}));
  ASSERT_EQ(gif.frames.size(), 3U);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(gif.frames[i], frames[i]) << i;
  EXPECT_EQ(readBytes(path).substr(0, 6), "GIF89a");
}

TEST_F(GifWriterTest, SameFramesGiveTheSameBytes) {
  for (const char* name : {"a.gif", "b.gif"}) {
    GifWriter writer(dir_ / name, 4, 3);
    for (const Image& frame : sampleFrames()) writer.addFrame(frame, 5);
  }
  EXPECT_EQ(readBytes(dir_ / "a.gif"), readBytes(dir_ / "b.gif"));
}

TEST_F(GifWriterTest, DestructorClosesTheFile) {
  {
    GifWriter writer(dir_ / "closed.gif", 4, 3);
    writer.addFrame(sampleFrames()[1], 7);
  }
  const DecodedGif gif = readGif(dir_ / "closed.gif");
  ASSERT_EQ(gif.frames.size(), 1U);
  EXPECT_EQ(gif.frames[0], sampleFrames()[1]);
  EXPECT_EQ(gif.delays_cs, std::vector<int>{7});
}

TEST_F(GifWriterTest, ColoursBeyondThePaletteMapToTheNearestEntry) {
  // 256 reds fill the palette; 44 more colours, each 100 from its red, follow.
  Image frame(300, 1);
  for (int x = 0; x < 300; ++x) {
    frame(Cell{x, 0}) =
        Rgb{static_cast<std::uint8_t>(x % 256), x < 256 ? std::uint8_t{0} : std::uint8_t{100}, 0};
  }
  {
    GifWriter writer(dir_ / "many.gif", 300, 1);
    writer.addFrame(frame, 1);
  }
  const DecodedGif gif = readGif(dir_ / "many.gif");
  ASSERT_EQ(gif.frames.size(), 1U);
  for (int x = 0; x < 300; ++x) {
    const Rgb expected{static_cast<std::uint8_t>(x % 256), 0, 0};
    EXPECT_EQ(gif.frames[0](Cell{x, 0}), expected) << x;
  }
}

TEST_F(GifWriterTest, MissingDirectoryThrowsWithThePathAndLeavesNoFile) {
  const fs::path path = dir_ / "missing" / "x.gif";
  try {
    GifWriter writer(path, 4, 3);
    FAIL() << "expected scout::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(GifWriterTest, RejectsMisuse) {
  EXPECT_THROW(GifWriter(dir_ / "zero.gif", 0, 3), ParameterError);
  GifWriter writer(dir_ / "misuse.gif", 4, 3);
  EXPECT_THROW(writer.addFrame(Image(3, 3), 1), Error);
  EXPECT_THROW(writer.addFrame(sampleFrames()[0], -1), ParameterError);
  EXPECT_THROW(writer.addFrame(sampleFrames()[0], 65536), ParameterError);
  writer.addFrame(sampleFrames()[0], 1);
  writer.close();
  writer.close();
  EXPECT_THROW(writer.addFrame(sampleFrames()[0], 1), Error);
  EXPECT_EQ(readGif(dir_ / "misuse.gif").frames.size(), 1U);
}

TEST_F(GifWriterTest, ClosingWithoutFramesThrowsAndLeavesNoFile) {
  GifWriter writer(dir_ / "empty.gif", 4, 3);
  EXPECT_THROW(writer.close(), Error);
  EXPECT_TRUE(fs::is_empty(dir_));
  writer.close();
}

}  // namespace
}  // namespace scout::viz
