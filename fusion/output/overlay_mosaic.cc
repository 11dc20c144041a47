#include "fusion/output/overlay_mosaic.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcap {

int EvenPixels(double value) {
  // A hair of slack, so that 1920 / 2176 * 544 gives 480 and not 478.
  return std::max(2, 2 * static_cast<int>(std::floor(value / 2.0 + 1e-9)));
}

TileGrid FitTileGrid(int count, const cv::Size& tile, const cv::Size& bounds) {
  if (count < 1 || tile.width <= 0 || tile.height <= 0 || bounds.width <= 0 || bounds.height <= 0)
    throw std::invalid_argument("FitTileGrid: needs at least one tile and non-empty tile and bounds sizes");
  // How far a grid's shape is from the bounds' (log of the aspect ratios' quotient).
  const auto misfit = [&](int columns, int rows) {
    return std::abs(std::log(static_cast<double>(columns * tile.width) * bounds.height /
                             (static_cast<double>(rows * tile.height) * bounds.width)));
  };
  TileGrid best;
  double best_scale = 0;
  for (int columns = 1; columns <= count; ++columns) {
    const int rows = (count + columns - 1) / columns;
    const double scale = std::min({1.0, static_cast<double>(bounds.width) / (columns * tile.width),
                                   static_cast<double>(bounds.height) / (rows * tile.height)});
    const bool tie = std::abs(scale - best_scale) < 1e-9;
    if ((!tie && scale > best_scale) || (tie && misfit(columns, rows) < misfit(best.columns, best.rows))) {
      best_scale = scale;
      best.columns = columns;
      best.rows = rows;
    }
  }
  best.cell = {EvenPixels(best_scale * tile.width), EvenPixels(best_scale * tile.height)};
  return best;
}

cv::Mat TileImages(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, const TileGrid& grid) {
  if (images.size() > static_cast<size_t>(grid.columns * grid.rows))
    throw std::invalid_argument("TileImages: " + std::to_string(images.size()) + " images for " +
                                std::to_string(grid.columns * grid.rows) + " cells");
  cv::Mat mosaic(grid.Size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Rect cell_rect(static_cast<int>(i % grid.columns) * grid.cell.width,
                             static_cast<int>(i / grid.columns) * grid.cell.height, grid.cell.width, grid.cell.height);
    cv::Mat cell = mosaic(cell_rect);
    const cv::Mat& image = images[i];
    if (!image.empty()) {
      if (image.type() != CV_8UC3) throw std::invalid_argument("TileImages: image " + std::to_string(i) + " is not BGR");
      const double scale = std::min(static_cast<double>(cell.cols) / image.cols, static_cast<double>(cell.rows) / image.rows);
      const cv::Size size(std::clamp(static_cast<int>(std::lround(scale * image.cols)), 1, cell.cols),
                          std::clamp(static_cast<int>(std::lround(scale * image.rows)), 1, cell.rows));
      cv::Mat target = cell(cv::Rect((cell.cols - size.width) / 2, (cell.rows - size.height) / 2, size.width, size.height));
      cv::resize(image, target, size, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    }
    if (i < captions.size() && !captions[i].empty()) DrawCaption(captions[i], false, &cell);
  }
  return mosaic;
}

void DrawCaption(const std::string& text, bool bottom, cv::Mat* image) {
  const double font_scale = std::clamp(image->rows / 900.0, 0.35, 1.5);
  const int thickness = font_scale > 0.8 ? 2 : 1;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, thickness, &baseline);
  const int pad = std::max(2, size.height / 3);
  const int top = bottom ? image->rows - size.height - baseline - 2 * pad : 0;
  const cv::Rect box = cv::Rect(0, top, size.width + 2 * pad, size.height + baseline + 2 * pad) &
                       cv::Rect(0, 0, image->cols, image->rows);
  cv::Mat region = (*image)(box);
  region.convertTo(region, -1, 0.35);  // darkened, not hidden: the picture stays visible under the text
  cv::putText(*image, text, {pad, top + pad + size.height}, cv::FONT_HERSHEY_SIMPLEX, font_scale, {255, 255, 255},
              thickness, cv::LINE_AA);
}

std::vector<int> SheetFrames(int frames, int count) {
  std::vector<int> picked;
  if (frames <= 0 || count <= 0) return picked;
  if (count >= frames) {
    for (int f = 0; f < frames; ++f) picked.push_back(f);
    return picked;
  }
  if (count == 1) return {frames / 2};
  for (int i = 0; i < count; ++i)
    picked.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (count - 1))));
  return picked;
}

}  // namespace tcap
