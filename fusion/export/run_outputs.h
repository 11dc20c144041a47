#pragma once
/// @file What an export reads of a run folder (`tcap process`, `tcap replay`, `tcap
/// cluster`): OUT/keypoints3d/NNNNNN.json (3D skeletons, keypoints3d_io.h) and
/// OUT/smpl/NNNNNN.json (fitted SMPL-X bodies, smpl_writer.h), gathered per person.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/skeleton/detections.h"
#include "fusion/output/smpl_writer.h"

namespace tcap::exporter {

/// One person in one run frame; either may be missing (a run without fitting has no fits;
/// a fit of a frame whose skeleton file is gone has no skeleton).
struct PersonFrame {
  std::optional<Skeleton3D> skeleton;  ///< from keypoints3d/
  std::optional<FittedPerson> fit;     ///< from smpl/
  bool present() const { return skeleton || fit; }
};

/// A person over the run: frames[f] is run frame first_frame + f, from the first frame the
/// person appears in to the last; frames between where they are absent are empty.
struct PersonTrack {
  int id = 0;
  int first_frame = 0;
  std::vector<PersonFrame> frames;
  int last_frame() const { return first_frame + static_cast<int>(frames.size()) - 1; }
};

/// Reads every `<6 digits>.json` of RUN/keypoints3d and RUN/smpl (other files are
/// ignored; either folder may be missing, not both). People are keyed by track id.
/// @throws IoError naming the folder when the run folder or both output folders are
/// missing, and naming the file and field for a bad file (the readers' messages).
std::map<int, PersonTrack> ReadPersonTracks(const std::string& run_dir);

}  // namespace tcap::exporter
