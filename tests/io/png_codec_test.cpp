#include "scout/io/png_codec.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "scout/core/error.hpp"

namespace scout::io {
namespace {

std::vector<std::uint8_t> ramp(std::size_t n) {
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(i * 37 % 256);
  return out;
}

TEST(PngCodecTest, GreyAndRgbRoundTrip) {
  for (const int channels : {1, 3}) {
    const int width = 7;
    const int height = 5;
    const std::vector<std::uint8_t> pixels =
        ramp(static_cast<std::size_t>(width * height * channels));
    const std::string bytes = encodePng(width, height, channels, pixels.data());
    const PngPixels back = decodePng("t.png", bytes);
    EXPECT_EQ(back.width, width);
    EXPECT_EQ(back.height, height);
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.data, pixels) << channels << " channel(s)";
  }
}

TEST(PngCodecTest, RefusesBadArgumentsAndBrokenFiles) {
  const std::vector<std::uint8_t> pixels(16, 0);
  EXPECT_THROW(encodePng(2, 2, 2, pixels.data()), ParameterError);
  EXPECT_THROW(encodePng(0, 2, 1, pixels.data()), ParameterError);
  const std::string bytes = encodePng(4, 4, 1, pixels.data());
  try {
    decodePng("cut.png", bytes.substr(0, bytes.size() / 2));
    FAIL() << "a truncated PNG was decoded";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decodePng("text.png", "not a png at all"), ParseError);
}

}  // namespace
}  // namespace scout::io
