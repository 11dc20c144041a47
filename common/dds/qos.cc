#include "common/dds/qos.h"

#include <new>
#include <utility>

namespace tcap::dds {
namespace {

dds_qos_t* NewQos() {
  dds_qos_t* q = dds_create_qos();
  if (q == nullptr) throw std::bad_alloc();
  return q;
}

void Reliable(dds_qos_t* q) { dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, kMaxBlockingTime); }
void BestEffort(dds_qos_t* q) { dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0); }
void KeepLast(dds_qos_t* q, int32_t depth) { dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth); }

}  // namespace

Qos::Qos() : qos_(NewQos()) {}
Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}
Qos::Qos(const Qos& other) : qos_(NewQos()) {
  if (other.qos_ != nullptr) dds_copy_qos(qos_, other.qos_);
}
Qos& Qos::operator=(const Qos& other) {
  if (this == &other) return *this;
  if (qos_ == nullptr) qos_ = NewQos();  // this was moved from
  if (other.qos_ != nullptr) dds_copy_qos(qos_, other.qos_); else dds_reset_qos(qos_);
  return *this;
}
Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
Qos& Qos::operator=(Qos&& other) noexcept {
  std::swap(qos_, other.qos_);
  return *this;
}

Qos MakeQos(QosPreset preset) {
  Qos qos;
  dds_qos_t* q = qos.get();
  // Volatile is Cyclone's default; set anyway so the table above is the whole truth.
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  switch (preset) {
    case QosPreset::kCalibration:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      KeepLast(q, 1);
      break;
    case QosPreset::kDetections:
      Reliable(q);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      KeepLast(q, 4);
      break;
    case QosPreset::kSkeletons:
    case QosPreset::kPartObservations:
      Reliable(q);
      KeepLast(q, 4);
      break;
    case QosPreset::kBodyModels:
      Reliable(q);
      KeepLast(q, 8);
      break;
    case QosPreset::kMasks:
      BestEffort(q);
      KeepLast(q, 1);
      break;
    case QosPreset::kHealth:
      BestEffort(q);
      KeepLast(q, 1);
      dds_qset_deadline(q, kHealthDeadline);
      dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, kHealthDeadline);
      break;
  }
  return qos;
}

std::string_view PresetName(QosPreset preset) {
  switch (preset) {
    case QosPreset::kCalibration: return "calibration";
    case QosPreset::kDetections: return "detections";
    case QosPreset::kSkeletons: return "skeletons";
    case QosPreset::kPartObservations: return "part observations";
    case QosPreset::kBodyModels: return "body models";
    case QosPreset::kMasks: return "masks";
    case QosPreset::kHealth: return "health";
  }
  return "unknown";
}

}  // namespace tcap::dds
