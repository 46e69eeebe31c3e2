// Montages: the grid's size follows the cells, each image lands in its cell
// and a border takes its colour.
#include "render/montage.h"

#include <gtest/gtest.h>

namespace parkrl {
namespace {

Image solid(int w, int h, Image::Bgr c) {
  Image img;
  img.width_px = w;
  img.height_px = h;
  img.bgr.resize(static_cast<size_t>(3 * w * h));
  for (size_t i = 0; i < img.bgr.size(); i += 3) {
    img.bgr[i] = c.b;
    img.bgr[i + 1] = c.g;
    img.bgr[i + 2] = c.r;
  }
  return img;
}

TEST(Montage, CellsTileInRowsWithGapsAndBorders) {
  const Image red = solid(200, 100, {0, 0, 255}), blue = solid(200, 100, {255, 0, 0});
  const Image::Bgr green{0, 255, 0};
  const std::vector<MontageCell> cells = {{&red, std::nullopt}, {&blue, green}, {&red, std::nullopt}};
  // Two columns of 100 px cells of the first image's aspect (50 px high), 4 px gaps.
  const Image m = montage(cells, 2, 100);
  EXPECT_EQ(m.width_px, 2 * (100 + 4) + 4);
  EXPECT_EQ(m.height_px, 2 * (50 + 4) + 4);
  EXPECT_EQ(m.at(4 + 50, 4 + 25), (Image::Bgr{0, 0, 255}));              // first cell's middle
  EXPECT_EQ(m.at(4 + 104 + 50, 4 + 25), (Image::Bgr{255, 0, 0}));        // second cell's middle
  EXPECT_EQ(m.at(4 + 104, 4 + 25), green);                                // its border
  EXPECT_EQ(m.at(4 + 50, 4 + 54 + 25), (Image::Bgr{0, 0, 255}));         // second row
  EXPECT_EQ(m.at(4 + 104 + 50, 4 + 54 + 25), (Image::Bgr{25, 25, 25}));  // the empty cell: background
  // More columns than cells: one row.
  EXPECT_EQ(montage(cells, 10, 100).width_px, 3 * (100 + 4) + 4);
}

}  // namespace
}  // namespace parkrl
