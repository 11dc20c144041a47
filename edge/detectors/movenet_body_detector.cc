#include "edge/detectors/movenet_body_detector.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "edge/detectors/layout_conversion.h"

#include "edge/detectors/crop_transform.h"
#include "edge/detectors/hand_landmark_network.h"

namespace tcap {

void MoveNetBodyOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("MoveNetBodyOptions.") + field);
  };
  require(!model_dir.empty(), "model_dir is empty: set it to the folder tcap models import wrote");
  require(!model.empty(), "model is empty");
  require(min_keypoint_score >= 0 && min_keypoint_score <= 1, "min_keypoint_score must be in [0, 1]");
  require(same_person_limb_score > 0, "same_person_limb_score must be > 0");
  require(layout == "COCO17" || layout == "BODY25", "layout must be COCO17 or BODY25");
  decoder.Validate();
}

ViewDetections GroupedDetections(const std::vector<Eigen::Matrix3Xd>& people, double min_score, double same_person,
                                 const SkeletonLayout& layout) {
  for (const Eigen::Matrix3Xd& person : people) {
    if (person.cols() != layout.joint_count())
      throw std::invalid_argument("GroupedDetections: a person of " + std::to_string(person.cols()) +
                                  " keypoints for layout " + layout.name);
  }
  ViewDetections d = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
  // index[p][j]: person p's candidate of joint j, or -1.
  std::vector<std::vector<int>> index(people.size(), std::vector<int>(layout.joint_count(), -1));
  for (size_t p = 0; p < people.size(); ++p) {
    for (int j = 0; j < layout.joint_count(); ++j) {
      if (people[p](2, j) < min_score) continue;
      index[p][j] = static_cast<int>(d.candidates[j].size());
      d.candidates[j].push_back({people[p].col(j).head<2>(), people[p](2, j), {}});
    }
  }
  for (int l = 0; l < layout.limb_count(); ++l) {
    const auto [a, b] = layout.limbs[l];
    d.pafs[l] = Eigen::MatrixXd::Zero(d.candidates[a].size(), d.candidates[b].size());
    for (size_t p = 0; p < people.size(); ++p) {
      if (index[p][a] >= 0 && index[p][b] >= 0) d.pafs[l](index[p][a], index[p][b]) = same_person;
    }
  }
  return d;
}

MoveNetBodyDetector::MoveNetBodyDetector(MoveNetBodyOptions options)
    : options_((options.Validate(), std::move(options))), network_(options_.model_dir, options_.model) {
  const MoveNetHeadNames& h = options_.heads;
  const std::vector<std::string>& names = network_.spec().output_names;
  for (const std::string* head :
       {&h.keypoint_heatmap, &h.center_heatmap, &h.keypoint_regress, &h.keypoint_offset, &h.box_scale, &h.box_offset}) {
    if (std::find(names.begin(), names.end(), *head) == names.end()) {
      throw std::runtime_error(network_.onnx_path() + ": the model has no output '" + *head + "' (a MoveNet head); " +
                               kModelFix);
    }
  }
}

BodyDetections MoveNetBodyDetector::Detect(const cv::Mat& image) {
  const ViewFrame frame{0, 0, &image};
  const cv::Mat color = ColorImage(frame, "MoveNetBodyDetector");
  const NetworkSpec& spec = network_.spec();
  const CropTransform t = LetterboxTransform(color.cols, color.rows, spec.input_width, spec.input_height);
  const std::map<std::string, cv::Mat> out = network_.Run({WarpToInput(color, t, spec.input_width, spec.input_height)});

  const cv::Mat& heatmap = out.at(options_.heads.keypoint_heatmap);  // 1 x H x W x 17
  MoveNetHeads heads;
  heads.rows = heatmap.size[1];
  heads.cols = heatmap.size[2];
  heads.stride = static_cast<double>(spec.input_height) / heads.rows;
  heads.keypoint_heatmap = BatchRow(heatmap, 0);
  heads.center_heatmap = BatchRow(out.at(options_.heads.center_heatmap), 0);
  heads.keypoint_regress = BatchRow(out.at(options_.heads.keypoint_regress), 0);
  heads.keypoint_offset = BatchRow(out.at(options_.heads.keypoint_offset), 0);
  heads.box_scale = BatchRow(out.at(options_.heads.box_scale), 0);
  heads.box_offset = BatchRow(out.at(options_.heads.box_offset), 0);

  BodyDetections result;
  result.people = DecodeMoveNet(heads, options_.decoder);
  std::vector<Eigen::Matrix3Xd> keypoints;
  for (MoveNetPerson& person : result.people) {
    for (int k = 0; k < person.keypoints.cols(); ++k) {
      person.keypoints.col(k).head<2>() = t.ToImagePixel(person.keypoints.col(k).head<2>());
    }
    person.box.head<2>() = t.ToImagePixel(person.box.head<2>());
    person.box.tail<2>() = t.ToImagePixel(person.box.tail<2>());
    keypoints.push_back(person.keypoints);
  }
  if (options_.layout == "BODY25") {
    for (Eigen::Matrix3Xd& person : keypoints) person = Body25FromCoco17(person);
  }
  result.detections = GroupedDetections(keypoints, options_.min_keypoint_score, options_.same_person_limb_score,
                                        *FindLayout(options_.layout));
  return result;
}

}  // namespace tcap
