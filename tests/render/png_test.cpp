#include "render/png.hpp"

#include <gtest/gtest.h>

#include "render/render_error.hpp"

namespace gnplab {

TEST(Png, EncodeDecodeRoundTrip) {
  Image image;
  image.width = 3;
  image.height = 2;
  for (int i = 0; i < 6; ++i) {
    image.rgba.insert(image.rgba.end(), {static_cast<std::uint8_t>(40 * i), 7, static_cast<std::uint8_t>(255 - i), 255});
  }
  const std::vector<std::uint8_t> bytes = encodePng(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  const Image back = decodePng(bytes);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(back.at(2, 1), (Rgba{200, 7, 250, 255}));
}

TEST(Png, BadDataIsAClearError) {
  const std::vector<std::uint8_t> junk{1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_THROW((void)decodePng(junk), RenderError);
  Image image;
  image.width = 4;
  image.height = 4;
  image.rgba.assign(64, 128);
  std::vector<std::uint8_t> bytes = encodePng(image);
  bytes.resize(bytes.size() / 2);
  try {
    (void)decodePng(bytes);
    FAIL() << "a truncated PNG decoded";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("libpng"), std::string::npos);
  }
  EXPECT_THROW((void)encodePng(Image{}), RenderError);
}

}  // namespace gnplab
