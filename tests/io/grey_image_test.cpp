#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/io_test_support.hpp"
#include "scout/io/map_file.hpp"

namespace scout::io {
namespace {

using test::contains;
using test::makePng;
using test::parseErrorOf;
using test::TempDir;
using namespace std::string_literals;

Grid<std::uint8_t> pixelsOf(int width, int height, const std::vector<std::uint8_t>& values) {
  Grid<std::uint8_t> grid(width, height);
  std::copy(values.begin(), values.end(), grid.begin());
  return grid;
}

Grid<std::uint8_t> readFrom(const TempDir& dir, const std::string& name, const std::string& bytes) {
  test::writeBytes(dir / name, bytes);
  return readGreyImage(dir / name);
}

std::string readError(const TempDir& dir, const std::string& name, const std::string& bytes) {
  test::writeBytes(dir / name, bytes);
  return parseErrorOf([&] { readGreyImage(dir / name); });
}

// --- PGM ------------------------------------------------------------------------

TEST(GreyImage, ReadsBinaryPgmWithComments) {
  TempDir dir;
  const auto pixels = readFrom(
      dir, "a.pgm", "P5\n# made by hand\n3 2 # size\n255\n"s + "\x00\x80\xff"s + "\x01\x02\xfe"s);
  EXPECT_EQ(pixels, pixelsOf(3, 2, {0, 128, 255, 1, 2, 254}));
}

TEST(GreyImage, ReadsPlainPgm) {
  TempDir dir;
  EXPECT_EQ(readFrom(dir, "a.pgm", "P2\n# plain\n3 2\n255\n0 128 255\n1\n2\t254\n"),
            pixelsOf(3, 2, {0, 128, 255, 1, 2, 254}));
}

TEST(GreyImage, ScalesOtherMaxvalsTo8Bits) {
  TempDir dir;
  EXPECT_EQ(readFrom(dir, "wide.pgm", "P5 3 1 65535\n"s + "\x00\x00\x80\x00\xff\xff"s),
            pixelsOf(3, 1, {0, 128, 255}));
  EXPECT_EQ(readFrom(dir, "bits.pgm", "P2 2 1 1\n0 1\n"), pixelsOf(2, 1, {0, 255}));
  EXPECT_EQ(readFrom(dir, "ten.pgm", "P2 3 1 10\n0 5 10\n"), pixelsOf(3, 1, {0, 128, 255}));
}

TEST(GreyImage, WritesExactPgmAndReadsItBack) {
  TempDir dir;
  const auto pixels = pixelsOf(3, 2, {0, 205, 254, 7, 128, 255});
  writeGreyImage(dir / "out.pgm", pixels);
  EXPECT_EQ(test::readBytes(dir / "out.pgm"), "P5\n3 2\n255\n"s + "\x00\xcd\xfe\x07\x80\xff"s);
  EXPECT_EQ(readGreyImage(dir / "out.pgm"), pixels);
}

TEST(GreyImage, PgmBadMaxvalNamesTheByte) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n2 2\n0\n...."),
                       "bad.pgm: byte 7: maxval 0 out of range: expected 1..65535"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n2 2\n65536\n........"),
                       "bad.pgm: byte 7: maxval 65536 out of range: expected 1..65535"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n2 2\nlots\n...."),
                       "bad.pgm: byte 7: expected the maxval (a positive integer), got 'lots'"));
}

TEST(GreyImage, TruncatedPgmSaysHowManyBytesWereExpected) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n4 4\n255\n" + std::string(10, 'x')),
                       "bad.pgm: byte 11: truncated raster: expected 16 pixel bytes (4 x 4 x 1), "
                       "found 10"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n2 2\n300\n" + std::string(6, 'x')),
                       "expected 8 pixel bytes (2 x 2 x 2), found 6"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n2 2\n255"),
                       "bad.pgm: byte 10: expected the raster, found the end of the file"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P2\n3 1\n255\n1 2"),
                       "bad.pgm: byte 11: truncated raster: expected 3 pixel values (3 x 1)"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P2\n3 1\n255\n1 2   "),
                       "bad.pgm: byte 17: expected pixel value 3 of 3, got the end of the file"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n3"),
                       "bad.pgm: byte 4: expected the height (a positive integer), found the end "
                       "of the file"));
}

TEST(GreyImage, EveryTruncationOfAPgmIsAParseError) {
  TempDir dir;
  for (const std::string& good : {"P5\n# c\n3 2\n300\n"s + std::string(12, '\x01'),
                                  "P2\n# c\n3 2\n255\n10 20 30 40 50 60"s}) {
    for (std::size_t length = 0; length + 2 < good.size(); ++length) {
      SCOPED_TRACE(good.substr(0, length));
      EXPECT_TRUE(contains(readError(dir, "cut.pgm", good.substr(0, length)), "cut.pgm: byte "));
    }
  }
}

TEST(GreyImage, PgmWrongMagicIsAnError) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P6\n1 1\n255\nabc"),
                       "bad.pgm: byte 0: expected the PGM magic 'P2' or 'P5', got 'P6'"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", ""),
                       "bad.pgm: byte 0: expected the PGM magic 'P2' or 'P5', got ''"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P55 1 1 255\n."),
                       "bad.pgm: byte 2: expected whitespace before the width"));
}

TEST(GreyImage, PgmOversizedOrNonNumericHeaderFailsBeforeAllocating) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n100000 100000\n255\n..."),
                       "bad.pgm: byte 16: width 100000 x height 100000 = 10000000000 cells "
                       "exceeds the limit of 268435456 cells"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n999999999 2\n255\n..."),
                       "bad.pgm: byte 3: width 999999999 out of range: expected 1..268435456"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n12 -4\n255\n..."),
                       "bad.pgm: byte 6: expected the height (a positive integer), got '-4'"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5\n0 4\n255\n..."),
                       "bad.pgm: byte 3: width 0 out of range"));
}

TEST(GreyImage, PgmValuesAboveMaxvalAndTrailingBytesAreErrors) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5 2 1 100\n"s + "\x10\xc8"s),
                       "bad.pgm: byte 12: pixel value 200 exceeds maxval 100"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P2 2 1 100\n7 101\n"),
                       "bad.pgm: byte 13: pixel value 101 exceeds maxval 100"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P2 2 1 100\n7 x1\n"),
                       "bad.pgm: byte 13: expected pixel value 2 of 2, got 'x1'"));
  EXPECT_TRUE(contains(readError(dir, "bad.pgm", "P5 1 1 255\nab"),
                       "bad.pgm: byte 12: 1 unexpected bytes after the 1 x 1 raster"));
  // Trailing whitespace is harmless and common.
  EXPECT_EQ(readFrom(dir, "ok.pgm", "P5 1 1 255\na\n"), pixelsOf(1, 1, {'a'}));
}

// --- PNG ------------------------------------------------------------------------

TEST(GreyImage, PngRoundTripIsByteIdenticalAndTimeless) {
  TempDir dir;
  Grid<std::uint8_t> pixels(37, 21);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  writeGreyImage(dir / "a.png", pixels);
  writeGreyImage(dir / "b.png", pixels);
  const std::string bytes = test::readBytes(dir / "a.png");
  EXPECT_EQ(bytes, test::readBytes(dir / "b.png"));
  EXPECT_EQ(bytes.find("tIME"), std::string::npos);
  EXPECT_EQ(readGreyImage(dir / "a.png"), pixels);
  EXPECT_EQ(test::listFolder(dir.path()), (std::vector<std::string>{"a.png", "b.png"}));
}

TEST(GreyImage, ReadsEveryPngColourType) {
  TempDir dir;
  const auto expected = pixelsOf(2, 1, {10, 201});
  // Grey 8-bit, grey 16-bit (scaled), grey + alpha (alpha ignored).
  EXPECT_EQ(readFrom(dir, "g8.png", makePng(2, 1, 8, 0, {"\x0a\xc9"s})), expected);
  EXPECT_EQ(readFrom(dir, "g16.png", makePng(2, 1, 16, 0, {"\x0a\x0a\xc9\xc9"s})), expected);
  EXPECT_EQ(readFrom(dir, "ga.png", makePng(2, 1, 8, 4, {"\x0a\x00\xc9\x7f"s})), expected);
  // RGB and RGBA: channels averaged with rounding ((10+10+11)/3 = 10.3, 200.7).
  EXPECT_EQ(readFrom(dir, "rgb.png", makePng(2, 1, 8, 2, {"\x0a\x0a\x0b\xc8\xc9\xc9"s})), expected);
  EXPECT_EQ(readFrom(dir, "rgba.png", makePng(2, 1, 8, 6, {"\x0a\x0a\x0b\x00\xc8\xc9\xc9\x10"s})),
            expected);
  // Palette (1-bit indices) and 1-bit grey.
  EXPECT_EQ(readFrom(dir, "pal.png", makePng(2, 1, 1, 3, {"\x40"s}, "\x0a\x0a\x0a\xc9\xc9\xc9"s)),
            expected);
  EXPECT_EQ(readFrom(dir, "g1.png", makePng(3, 1, 1, 0, {"\xa0"s})), pixelsOf(3, 1, {255, 0, 255}));
}

TEST(GreyImage, PaletteTransparencyIsIgnored) {
  TempDir dir;
  const std::string png =
      test::pngStart(2, 1, 8, 3) + test::pngChunk("PLTE", "\x0a\x0a\x0a\xc9\xc9\xc9"s) +
      test::pngChunk("tRNS", "\x00\x80"s) +
      test::pngChunk("IDAT", test::zlibStored("\x00\x00\x01"s)) + test::pngChunk("IEND", "");
  EXPECT_EQ(readFrom(dir, "t.png", png), pixelsOf(2, 1, {10, 201}));
}

TEST(GreyImage, ReadsInterlacedPng) {
  TempDir dir;
  // Adam7 on 2 x 1: pass 1 holds pixel (0, 0), pass 6 pixel (1, 0), the rest are empty.
  EXPECT_EQ(readFrom(dir, "i.png", makePng(2, 1, 8, 0, {"\x0a"s, "\xc9"s}, {}, 1)),
            pixelsOf(2, 1, {10, 201}));
}

TEST(GreyImage, PngWrongSignatureIsAnError) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "bad.png", "P5 1 1 255\n."),
                       "bad.png: byte 0: expected the PNG signature, got 'P5 1 1 2'"));
}

TEST(GreyImage, EveryTruncationOfAPngIsAParseError) {
  TempDir dir;
  Grid<std::uint8_t> pixels(9, 5);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 31);
  writeGreyImage(dir / "good.png", pixels);
  const std::string good = test::readBytes(dir / "good.png");
  for (std::size_t length = 0; length < good.size(); ++length) {
    SCOPED_TRACE(length);
    const std::string message = readError(dir, "cut.png", good.substr(0, length));
    EXPECT_TRUE(contains(message, "cut.png: byte "));
  }
  EXPECT_TRUE(
      contains(readError(dir, "cut.png", good.substr(0, 40)), "PNG: unexpected end of file"));
}

TEST(GreyImage, CorruptPngsAreParseErrors) {
  TempDir dir;
  const std::string good = makePng(2, 1, 8, 0, {"\x0a\xc9"s});
  std::string bad_crc = good;
  bad_crc[bad_crc.find("IDAT") + 6] ^= 0x01;
  EXPECT_TRUE(contains(readError(dir, "crc.png", bad_crc), "crc.png: byte "));
  EXPECT_TRUE(contains(readError(dir, "depth.png", makePng(2, 1, 7, 0, {"\x0a\xc9"s})),
                       "depth.png: byte 33: PNG: Invalid IHDR data"));
  // A valid zlib header followed by bytes that are no deflate stream.
  const std::string garbage = test::pngStart(2, 1, 8, 0) +
                              test::pngChunk("IDAT", "\x78\x01\xff\xff\xff\xff"s) +
                              test::pngChunk("IEND", "");
  EXPECT_TRUE(contains(readError(dir, "zlib.png", garbage), "zlib.png: byte "));
  // Flipping any single byte must give a grid or a ParseError, never a crash.
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string flipped = good;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    test::writeBytes(dir / "flip.png", flipped);
    try {
      readGreyImage(dir / "flip.png");
    } catch (const ParseError&) {
    }
  }
}

TEST(GreyImage, PngOversizedHeaderFailsBeforeAllocating) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "huge.png", makePng(100000, 100000, 8, 0, {"\x00"s})),
                       "huge.png: byte 16: PNG: width 100000 x height 100000 = 10000000000 "
                       "cells exceeds the limit of 268435456 cells"));
  EXPECT_TRUE(contains(readError(dir, "big.png", makePng(16000, 16000, 8, 0, {"\x00"s})),
                       "big.png: byte 16: PNG: header says 16000 x 16000 pixels, more than the"));
}

// --- dispatch and plain image maps -------------------------------------------------

TEST(GreyImage, ReadsByContentWhenTheExtensionIsUnknown) {
  TempDir dir;
  EXPECT_EQ(readFrom(dir, "a.img", "P2 1 1 255\n9\n"), pixelsOf(1, 1, {9}));
  EXPECT_EQ(readFrom(dir, "b.img", makePng(1, 1, 8, 0, {"\x09"s})), pixelsOf(1, 1, {9}));
  EXPECT_TRUE(contains(readError(dir, "c.bmp", "BM...."),
                       "c.bmp: byte 0: unrecognised image: expected a PGM (P2 or P5) or PNG"));
}

TEST(GreyImage, WritingOtherExtensionsOrEmptyImagesIsAParameterError) {
  TempDir dir;
  EXPECT_THROW(writeGreyImage(dir / "a.bmp", pixelsOf(1, 1, {0})), ParameterError);
  EXPECT_THROW(writeGreyImage(dir / "a.png", Grid<std::uint8_t>{}), ParameterError);
  EXPECT_TRUE(test::listFolder(dir.path()).empty());
}

TEST(GreyImage, ImageMapIsOccupiedBelow128) {
  TempDir dir;
  test::writeBytes(dir / "m.pgm", "P5 4 1 255\n"s + "\x00\x7f\x80\xff"s);
  EXPECT_EQ(readImageMap(dir / "m.pgm"), test::gridFromAscii({"##.."}));
}

TEST(GreyImage, MissingImageIsAParseError) {
  TempDir dir;
  EXPECT_TRUE(
      contains(parseErrorOf([&] { readGreyImage(dir / "none.png"); }), "none.png: file not found"));
}

}  // namespace
}  // namespace scout::io
