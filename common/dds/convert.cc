#include "common/dds/convert.h"

#include <stdexcept>

#include "common/skeleton/layout.h"

namespace tcap::dds {
namespace {

// Far above any real detector or rig; larger counts mean a corrupt or hostile sample.
constexpr size_t kMaxCandidates = 1024;
constexpr size_t kMaxPersons = 1024;

[[noreturn]] void Malformed(const std::string& type, const std::string& what) {
  throw MalformedSample(type + ": " + what);
}

std::string Where(const char* what, size_t index) { return std::string(what) + " " + std::to_string(index); }

const SkeletonLayout& RequireLayout(const std::string& name, const std::string& type) {
  const SkeletonLayout* layout = FindLayout(name);
  if (layout == nullptr) Malformed(type, "unknown skeleton layout '" + name + "' (expected BODY25, COCO17 or SHELF15)");
  return *layout;
}

void ToWire(const NamedCount& c, tcap_NamedCount* out, const char* field) {
  CopyBounded(out->name, c.first, field);
  out->value = c.second;
}

}  // namespace

void ToWire(const Header& header, tcap_SampleHeader* out) {
  out->camera_id = header.camera_id;
  out->frame_id = header.frame_id;
  out->capture_time_ns = header.capture_time_ns;
  out->send_time_ns = header.send_time_ns;
  CopyBounded(out->node_id, header.node_id, "SampleHeader.node_id");
}

Header FromWire(const tcap_SampleHeader& header) {
  if (header.frame_id > static_cast<uint64_t>(kMaxFrameId))
    Malformed("SampleHeader (camera " + std::to_string(header.camera_id) + ")",
              "frame id " + std::to_string(header.frame_id) + " is beyond " + std::to_string(kMaxFrameId));
  return Header{header.camera_id, header.frame_id, header.capture_time_ns, header.send_time_ns,
                StringOf(header.node_id)};
}

// ------------------------------------------------------------------------ detections

void ValidateDetections(const DetectionsMessage& m) {
  const std::string type = "BodyDetections (camera " + std::to_string(m.header.camera_id) + ", frame " +
                           std::to_string(m.header.frame_id) + ")";
  const SkeletonLayout& layout = RequireLayout(m.layout, type);
  const auto& cands = m.view.candidates;
  if (const auto error = DetectionsShapeError(m.view, layout)) Malformed(type, *error);
  if (m.view.tau_person_ids.size() > kMaxPersons) Malformed(type, "tau_person_ids: too many persons");
  for (size_t j = 0; j < cands.size(); ++j)
    if (cands[j].size() > kMaxCandidates) Malformed(type, Where("joint", j) + ": too many candidates");
  if (const auto error = DetectionsValueError(m.view, layout)) Malformed(type, *error);
}

Owned<tcap_BodyDetections> ToWire(const DetectionsMessage& m) {
  ValidateDetections(m);
  Owned<tcap_BodyDetections> out;
  ToWire(m.header, &out->header);
  CopyBounded(out->layout, m.layout, "BodyDetections.layout");
  const std::vector<int>& tau_ids = m.view.tau_person_ids;
  int32_t* ids = AllocSequence(&out->tau_person_ids, tau_ids.size());
  for (size_t i = 0; i < tau_ids.size(); ++i) ids[i] = tau_ids[i];
  const auto& cands = m.view.candidates;
  tcap_JointCandidates* joints = AllocSequence(&out->joints, cands.size());
  for (size_t j = 0; j < cands.size(); ++j) {
    tcap_Candidate* wire = AllocSequence(&joints[j].candidates, cands[j].size());
    for (size_t c = 0; c < cands[j].size(); ++c) {
      wire[c].x = static_cast<float>(cands[j][c].pixel.x());
      wire[c].y = static_cast<float>(cands[j][c].pixel.y());
      wire[c].score = static_cast<float>(cands[j][c].score);
      const auto& tau = cands[j][c].tau;
      if (tau.empty()) continue;
      float* t = AllocSequence(&wire[c].tau, tau.size());
      for (size_t k = 0; k < tau.size(); ++k) t[k] = tau[k];
    }
  }
  tcap_PafMatrix* pafs = AllocSequence(&out->pafs, m.view.pafs.size());
  for (size_t k = 0; k < m.view.pafs.size(); ++k) {
    const Eigen::MatrixXd& paf = m.view.pafs[k];
    pafs[k].rows = static_cast<uint32_t>(paf.rows());
    pafs[k].cols = static_cast<uint32_t>(paf.cols());
    float* v = AllocSequence(&pafs[k].values, static_cast<size_t>(paf.size()));
    for (Eigen::Index r = 0; r < paf.rows(); ++r)
      for (Eigen::Index c = 0; c < paf.cols(); ++c) v[r * paf.cols() + c] = static_cast<float>(paf(r, c));
  }
  return out;
}

DetectionsMessage FromWire(const tcap_BodyDetections& s) {
  DetectionsMessage m;
  m.header = FromWire(s.header);
  m.layout = StringOf(s.layout);
  const std::string type = "BodyDetections (camera " + std::to_string(m.header.camera_id) + ", frame " +
                           std::to_string(m.header.frame_id) + ")";
  // Bound the allocations by what a valid layout can hold before trusting any length.
  const SkeletonLayout& layout = RequireLayout(m.layout, type);
  if (s.joints._length != static_cast<uint32_t>(layout.joint_count()) ||
      s.pafs._length != static_cast<uint32_t>(layout.limb_count()))
    Malformed(type, "expected " + std::to_string(layout.joint_count()) + " joints and " +
                        std::to_string(layout.limb_count()) + " pafs for " + layout.name + ", found " +
                        std::to_string(s.joints._length) + " and " + std::to_string(s.pafs._length));
  if (s.tau_person_ids._length > kMaxPersons) Malformed(type, "tau_person_ids: too many persons");
  for (const int32_t id : View(s.tau_person_ids)) m.view.tau_person_ids.push_back(id);
  m.view.candidates.resize(s.joints._length);
  size_t j = 0;
  for (const tcap_JointCandidates& joint : View(s.joints)) {
    if (joint.candidates._length > kMaxCandidates) Malformed(type, Where("joint", j) + ": too many candidates");
    for (const tcap_Candidate& c : View(joint.candidates)) {
      JointCandidate jc;
      jc.pixel = Eigen::Vector2d(c.x, c.y);
      jc.score = c.score;
      if (c.tau._length > kMaxPersons) Malformed(type, Where("joint", j) + ": too many tau values");
      const auto tau = View(c.tau);
      jc.tau.assign(tau.begin(), tau.end());
      m.view.candidates[j].push_back(std::move(jc));
    }
    ++j;
  }
  size_t k = 0;
  for (const tcap_PafMatrix& paf : View(s.pafs)) {
    if (static_cast<uint64_t>(paf.rows) * paf.cols != paf.values._length || paf.rows > kMaxCandidates ||
        paf.cols > kMaxCandidates)
      Malformed(type, Where("paf", k) + ": " + std::to_string(paf.values._length) + " values for a " +
                          std::to_string(paf.rows) + "x" + std::to_string(paf.cols) + " matrix");
    Eigen::MatrixXd mat(paf.rows, paf.cols);
    for (uint32_t r = 0; r < paf.rows; ++r)
      for (uint32_t c = 0; c < paf.cols; ++c) mat(r, c) = paf.values._buffer[r * paf.cols + c];
    m.view.pafs.push_back(std::move(mat));
    ++k;
  }
  ValidateDetections(m);
  return m;
}

// ------------------------------------------------------------------------ skeletons

Owned<tcap_Skeletons> ToWire(const SkeletonsMessage& m) {
  Owned<tcap_Skeletons> out;
  ToWire(m.header, &out->header);
  CopyBounded(out->layout, m.layout, "Skeletons.layout");
  tcap_Person3D* persons = AllocSequence(&out->persons, m.persons.size());
  for (size_t p = 0; p < m.persons.size(); ++p) {
    const Skeleton3D& s = m.persons[p];
    persons[p].id = s.id;
    tcap_Joint3D* joints = AllocSequence(&persons[p].joints, static_cast<size_t>(s.joints.cols()));
    for (Eigen::Index j = 0; j < s.joints.cols(); ++j)
      joints[j] = tcap_Joint3D{static_cast<float>(s.joints(0, j)), static_cast<float>(s.joints(1, j)),
                               static_cast<float>(s.joints(2, j)), static_cast<float>(s.joints(3, j))};
  }
  return out;
}

SkeletonsMessage FromWire(const tcap_Skeletons& s) {
  SkeletonsMessage m;
  m.header = FromWire(s.header);
  m.layout = StringOf(s.layout);
  const std::string type = "Skeletons (frame " + std::to_string(m.header.frame_id) + ")";
  const SkeletonLayout& layout = RequireLayout(m.layout, type);
  if (s.persons._length > kMaxPersons) Malformed(type, "too many persons");
  for (const tcap_Person3D& p : View(s.persons)) {
    if (p.joints._length != static_cast<uint32_t>(layout.joint_count()))
      Malformed(type, "person " + std::to_string(p.id) + ": " + std::to_string(p.joints._length) + " joints, " +
                          layout.name + " has " + std::to_string(layout.joint_count()));
    Skeleton3D sk;
    sk.id = p.id;
    sk.joints.resize(4, p.joints._length);
    Eigen::Index j = 0;
    for (const tcap_Joint3D& q : View(p.joints)) {
      sk.joints.col(j++) << q.x, q.y, q.z, q.c;
    }
    if (!sk.joints.allFinite()) Malformed(type, "person " + std::to_string(p.id) + " has non-finite joints");
    m.persons.push_back(std::move(sk));
  }
  return m;
}

// ------------------------------------------------------------------------ calibration

Owned<tcap_CameraCalibration> ToWire(const Camera& camera, const Header& header) {
  Owned<tcap_CameraCalibration> out;
  ToWire(header, &out->header);
  CopyBounded(out->name, camera.name(), "CameraCalibration.name");
  const Eigen::Matrix<double, 3, 4> rt = camera.cam_from_world();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out->K[r * 3 + c] = camera.K()(r, c);
    for (int c = 0; c < 4; ++c) out->cam_from_world[r * 4 + c] = rt(r, c);
  }
  out->width = camera.width();
  out->height = camera.height();
  double* d = AllocSequence(&out->distortion, camera.distortion().size());
  for (size_t i = 0; i < camera.distortion().size(); ++i) d[i] = camera.distortion()[i];
  return out;
}

Camera FromWire(const tcap_CameraCalibration& s) {
  Eigen::Matrix3d K;
  Eigen::Matrix<double, 3, 4> rt;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) K(r, c) = s.K[r * 3 + c];
    for (int c = 0; c < 4; ++c) rt(r, c) = s.cam_from_world[r * 4 + c];
  }
  const auto dist = View(s.distortion);
  try {
    return Camera(StringOf(s.name), K, rt, s.width, s.height, std::vector<double>(dist.begin(), dist.end()));
  } catch (const std::invalid_argument& e) {
    Malformed("CameraCalibration (camera " + std::to_string(s.header.camera_id) + ")", e.what());
  }
}

// ------------------------------------------------------------------------ health

Owned<tcap_NodeHealth> ToWire(const HealthReport& r) {
  Owned<tcap_NodeHealth> out;
  CopyBounded(out->node_id, r.node_id, "NodeHealth.node_id");
  CopyBounded(out->role, r.role, "NodeHealth.role");
  out->send_time_ns = r.send_time_ns;
  out->last_frame_id = r.last_frame_id;
  out->frames = r.frames;
  out->fps = static_cast<float>(r.fps);
  tcap_StageLatency* stages = AllocSequence(&out->stages, r.stages.size());
  for (size_t i = 0; i < r.stages.size(); ++i) {
    const StageLatency& st = r.stages[i];
    CopyBounded(stages[i].name, st.name, "NodeHealth.stages.name");
    stages[i].p50_ms = static_cast<float>(st.p50_ms);
    stages[i].p90_ms = static_cast<float>(st.p90_ms);
    stages[i].p99_ms = static_cast<float>(st.p99_ms);
    stages[i].max_ms = static_cast<float>(st.max_ms);
    stages[i].count = st.count;
  }
  tcap_NamedCount* queues = AllocSequence(&out->queue_depths, r.queue_depths.size());
  for (size_t i = 0; i < r.queue_depths.size(); ++i) ToWire(r.queue_depths[i], &queues[i], "NodeHealth.queue_depths.name");
  out->dropped = r.dropped;
  out->late = r.late;
  tcap_NamedCount* counters = AllocSequence(&out->counters, r.counters.size());
  for (size_t i = 0; i < r.counters.size(); ++i) ToWire(r.counters[i], &counters[i], "NodeHealth.counters.name");
  tcap_CameraCheck* checks = AllocSequence(&out->calibration, r.calibration.size());
  for (size_t i = 0; i < r.calibration.size(); ++i) {
    const CameraCheckHealth& c = r.calibration[i];
    CopyBounded(checks[i].camera, c.camera, "NodeHealth.calibration.camera");
    checks[i].median_px = static_cast<float>(c.median_px);
    checks[i].p90_px = static_cast<float>(c.p90_px);
    checks[i].shift_px = static_cast<float>(c.shift_px);
    checks[i].count = c.count;
    checks[i].moved = c.moved;
    checks[i].moved_at_frame = c.moved_at_frame;
  }
  out->frames_lost = r.frames_lost;
  return out;
}

HealthReport FromWire(const tcap_NodeHealth& s) {
  HealthReport r;
  r.node_id = StringOf(s.node_id);
  r.role = StringOf(s.role);
  r.send_time_ns = s.send_time_ns;
  r.last_frame_id = s.last_frame_id;
  r.frames = s.frames;
  r.fps = s.fps;
  for (const tcap_StageLatency& st : View(s.stages))
    r.stages.push_back(StageLatency{StringOf(st.name), st.p50_ms, st.p90_ms, st.p99_ms, st.max_ms, st.count});
  for (const tcap_NamedCount& q : View(s.queue_depths)) r.queue_depths.emplace_back(StringOf(q.name), q.value);
  r.dropped = s.dropped;
  r.late = s.late;
  for (const tcap_NamedCount& c : View(s.counters)) r.counters.emplace_back(StringOf(c.name), c.value);
  for (const tcap_CameraCheck& c : View(s.calibration))
    r.calibration.push_back({StringOf(c.camera), c.median_px, c.p90_px, c.shift_px, c.count, c.moved, c.moved_at_frame});
  r.frames_lost = s.frames_lost;
  return r;
}

}  // namespace tcap::dds
