// A grid of images scaled into equal cells, with an optional coloured border
// per image (e.g. outcome colours). Thread-safe.
#pragma once

#include <optional>
#include <vector>

#include "render/image.h"

namespace parkrl {

struct MontageCell {
  const Image* image = nullptr;
  std::optional<Image::Bgr> border;
};

Image montage(const std::vector<MontageCell>& cells, int columns, int cell_width_px);

}  // namespace parkrl
