#include "vfo/vision/apriltag_family.hpp"

#include <stdexcept>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
}

namespace vfo::vision {

AprilTagFamilyPtr make_apriltag_family(const std::string& name) {
  if (name == "tag36h11") return AprilTagFamilyPtr(tag36h11_create(), tag36h11_destroy);
  if (name == "tag25h9") return AprilTagFamilyPtr(tag25h9_create(), tag25h9_destroy);
  if (name == "tag16h5") return AprilTagFamilyPtr(tag16h5_create(), tag16h5_destroy);
  if (name == "tagStandard41h12") return AprilTagFamilyPtr(tagStandard41h12_create(), tagStandard41h12_destroy);
  throw std::invalid_argument("vision.family: unknown AprilTag family '" + name + "'");
}

TagLayout tag_layout(const apriltag_family& f) {
  TagLayout l;
  l.total_width = f.total_width;
  l.width_at_border = f.width_at_border;
  l.border_start = (f.total_width - f.width_at_border) / 2;
  l.reversed_border = f.reversed_border;
  return l;
}

std::vector<std::uint8_t> tag_cells(const apriltag_family& f, int id) {
  if (id < 0 || static_cast<std::uint32_t>(id) >= f.ncodes) {
    throw std::invalid_argument("vision.id " + std::to_string(id) + " is not in family " + f.name + " (" +
                                std::to_string(f.ncodes) + " codes)");
  }
  if (f.reversed_border) {
    throw std::invalid_argument(std::string("family ") + f.name + " has a reversed border: not drawn");
  }
  const TagLayout l = tag_layout(f);
  const int n = l.total_width;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(n) * n, 0);
  const int b0 = l.border_start, b1 = l.border_start + l.width_at_border - 1;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      if (r < b0 || r > b1 || c < b0 || c > b1) cells[static_cast<std::size_t>(r) * n + c] = 1;
    }
  }
  // Bit i of the code (most significant first) is the cell (bit_x[i], bit_y[i]) counted from the
  // border square's corner, as the detector samples it.
  const std::uint64_t code = f.codes[id];
  for (std::uint32_t i = 0; i < f.nbits; ++i) {
    if (code & (std::uint64_t{1} << (f.nbits - i - 1))) {
      const int c = static_cast<int>(f.bit_x[i]) + b0, r = static_cast<int>(f.bit_y[i]) + b0;
      if (r >= 0 && r < n && c >= 0 && c < n) cells[static_cast<std::size_t>(r) * n + c] = 1;
    }
  }
  return cells;
}

}  // namespace vfo::vision
