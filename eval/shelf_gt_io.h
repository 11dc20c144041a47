#pragma once
/// @file The Shelf ground truth text file (FORMAT.md 5: gt.txt / gt_dev.txt, SHELF15).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tcap {

/// One annotated person in one frame: actor id and the 15 SHELF15 joints (world metres,
/// one column per joint, order of Shelf15Layout()).
struct ShelfPerson {
  int id = -1;
  Eigen::Matrix<double, 3, 15> joints = Eigen::Matrix<double, 3, 15>::Zero();
};

/// Ground truth per frame: the annotated persons of frame f are result[f].
using ShelfGroundTruth = std::vector<std::vector<ShelfPerson>>;

/// Loads a Shelf ground-truth file. The header must announce 15 joints; the 4th matrix row
/// (valid flags, always 1) is read and ignored.
/// @throws IoError "file:line: frame f, person p: expected ..., found ..." for a missing
/// file, a joint count other than 15, a person count outside 0..64, a negative or repeated
/// id, non-finite values, a truncated file or data after the last frame.
ShelfGroundTruth LoadShelfGroundTruth(const std::string& path);

}  // namespace tcap
