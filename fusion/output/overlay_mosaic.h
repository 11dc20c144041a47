#pragma once
/// @file Several pictures in one: the per-frame mosaic of every camera's overlay and the
/// contact sheet of a few mosaic frames (`tcap render`). Pure imgproc.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace tcap {

/// The even pixel count at or below `value`, at least 2: video encoders (4:2:0 chroma)
/// want even frame sizes.
int EvenPixels(double value);

/// A grid of equal cells, filled row by row.
struct TileGrid {
  int columns = 1, rows = 1;
  cv::Size cell;  ///< every cell's size (pixels), even width and height (video encoders want them)

  /// The whole grid's size.
  cv::Size Size() const { return {columns * cell.width, rows * cell.height}; }
};

/// The grid for `count` pictures of size `tile` that fits within `bounds` with the
/// largest cells, never enlarging a picture: over every column count, the one whose scale
/// min(1, bounds / grid of tiles) is largest; on a tie (small tiles, all at full size) the
/// one whose shape is closest to the bounds'. So four portrait phone tiles go side by side
/// in 1920 x 1080, four landscape ones in a 2 x 2 grid.
/// @throws std::invalid_argument for count < 1 or an empty tile or bounds.
TileGrid FitTileGrid(int count, const cv::Size& tile, const cv::Size& bounds);

/// `images` (8-bit BGR) placed in `grid` row by row, each resized to fit its cell with its
/// aspect ratio kept, centred on black, with captions[i] written in its top-left corner
/// (captions may be shorter than images; empty captions are not drawn). Empty images leave
/// their cell black.
/// @throws std::invalid_argument when there are more images than cells or one is not BGR.
cv::Mat TileImages(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, const TileGrid& grid);

/// Writes `text` in white on a dark box at the top-left (`bottom` false) or bottom-left
/// corner of `image`, sized for the image's height.
void DrawCaption(const std::string& text, bool bottom, cv::Mat* image);

/// The `count` frames, evenly spaced, of `frames` frames 0 .. frames - 1 for a contact
/// sheet: first and last included; all frames when count >= frames; none for count <= 0.
std::vector<int> SheetFrames(int frames, int count);

}  // namespace tcap
