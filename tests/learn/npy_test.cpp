#include "scout/learn/npy.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "scout/core/error.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

fs::path tempPath(const std::string& name) {
  const fs::path dir = scout::testing::processTempDir() / "npy";
  fs::create_directories(dir);
  return dir / name;
}

void clearTempDir() { fs::remove_all(scout::testing::processTempDir() / "npy"); }

TEST(Npy, RoundTripsEveryType) {
  clearTempDir();
  const std::vector<float> f{1.5F, -2.0F, 3.25F};
  writeNpy(tempPath("f.npy"), NpyType::Float32, {3}, f.data());
  const NpyArray a = readNpy(tempPath("f.npy"));
  EXPECT_EQ(a.type, NpyType::Float32);
  EXPECT_EQ(a.shape, std::vector<std::size_t>{3});
  EXPECT_EQ(std::vector<float>(a.as<float>().begin(), a.as<float>().end()), f);

  const std::vector<std::uint8_t> u{1, 2, 3, 4, 5, 6};
  writeNpy(tempPath("u.npy"), NpyType::UInt8, {2, 3}, u.data());
  const NpyArray b = readNpy(tempPath("u.npy"));
  EXPECT_EQ(b.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(b.bytes, u);

  NpyWriter w(tempPath("i.npy"), NpyType::Int32, {});
  const std::int32_t v[2] = {7, -9};
  w.append(v, 2);
  w.append(v, 1);
  EXPECT_FALSE(fs::exists(tempPath("i.npy")));  // only after finish()
  w.finish();
  const NpyArray c = readNpy(tempPath("i.npy"));
  EXPECT_EQ(c.shape, std::vector<std::size_t>{3});
  EXPECT_EQ(c.as<std::int32_t>()[2], 7);
}

TEST(Npy, HeaderIsWhatNumpyWrites) {
  const float x = 1;
  writeNpy(tempPath("h.npy"), NpyType::Float32, {1}, &x);
  std::ifstream in(tempPath("h.npy"), std::ios::binary);
  std::string head(128, '\0');
  in.read(head.data(), 128);
  ASSERT_TRUE(in);
  EXPECT_EQ(head.substr(0, 6), "\x93NUMPY");
  EXPECT_NE(head.find("{'descr': '<f4', 'fortran_order': False, 'shape': (1,), }"),
            std::string::npos);
  EXPECT_EQ(head.back(), '\n');  // data start 64-byte aligned
}

TEST(Npy, RejectsBadFiles) {
  EXPECT_THROW(readNpy(tempPath("missing.npy")), ParseError);
  std::ofstream(tempPath("bad.npy")) << "not numpy";
  EXPECT_THROW(readNpy(tempPath("bad.npy")), ParseError);
  const std::vector<float> f(100, 1.0F);
  writeNpy(tempPath("cut.npy"), NpyType::Float32, {100}, f.data());
  fs::resize_file(tempPath("cut.npy"), 200);
  try {
    readNpy(tempPath("cut.npy"));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.npy"), std::string::npos);
  }
}

// Inputs the fuzzer (fuzz/README.md) and review found: a header length or a
// shape beyond the file's bytes (and a shape whose product wraps around 2^64)
// are ParseErrors, never a giant allocation, a std::out_of_range or an array
// that claims data it does not hold.
TEST(Npy, RefusesSizesBeyondTheFile) {
  const fs::path dir = fs::path(SCOUT_SOURCE_DIR) / "fuzz" / "regressions" / "npy";
  for (const char* name :
       {"huge_header_v2.npy", "shape_digits.npy", "shape_huge.npy", "shape_overflow.npy"}) {
    EXPECT_THROW((void)readNpy(dir / name), ParseError) << name;
  }
}

}  // namespace
}  // namespace scout::learn
