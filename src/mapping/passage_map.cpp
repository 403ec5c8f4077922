#include "mapping/passage_map.h"

#include "grid/large_vector.h"

namespace exsim {

void PassageMap::reset(int width, int height) {
  assignLarge(bytes_, static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
              std::uint8_t{0});
  blocks_x_ = (width + (1 << kBlockShift) - 1) >> kBlockShift;
  blocks_y_ = (height + (1 << kBlockShift) - 1) >> kBlockShift;
  counts_.assign(static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y_), 0);
  total_ = 0;
}

}  // namespace exsim
