#pragma once
/// @file
/// libapriltag's tag families by name, and a family's tag as its grid of cells (the library's
/// own codes laid out through the family's bit_x/bit_y, width_at_border and total_width).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct apriltag_family;

namespace vfo::vision {

/// A family created by libapriltag, destroyed by its own destroy function.
using AprilTagFamilyPtr = std::shared_ptr<apriltag_family>;

/// @throws std::invalid_argument for a name not in kAprilTagFamilies.
AprilTagFamilyPtr make_apriltag_family(const std::string& name);

/// The layout of a family's tags in cells.
struct TagLayout {
  int total_width = 0;      ///< cells across the whole tag (white quiet zone included)
  int width_at_border = 0;  ///< cells across the black border square (the tag size)
  int border_start = 0;     ///< first cell of the border square
  bool reversed_border = false;
};
TagLayout tag_layout(const apriltag_family& family);

/// Tag `id` of `family` as total_width² cells, row-major (row 0 at the top of the printed tag),
/// 1 = white. For the families with a normal border: a white ring outside the black border
/// square, the data bits inside it.
/// @throws std::invalid_argument for an id beyond the family or a family with a reversed border.
std::vector<std::uint8_t> tag_cells(const apriltag_family& family, int id);

}  // namespace vfo::vision
