#include "fusion/quality/part_rates.h"

#include <limits>
#include <set>

namespace tcap::quality {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::array<PartRate, kPartKinds> Unknown() {
  std::array<PartRate, kPartKinds> rates;
  rates.fill({kNaN, kNaN});
  return rates;
}

}  // namespace

std::array<PartRate, kPartKinds> MeasurePartRates(const QualityInputs& inputs, const TrackSamples& track) {
  if (!inputs.parts_recorded || track.frame_index.empty()) return Unknown();
  std::array<std::size_t, kPartKinds> seen{}, views{};
  for (std::size_t f : track.frame_index) {
    std::array<std::set<int>, kPartKinds> observing;
    for (const PartObservation& part : inputs.frames[f].parts)
      if (part.person_id == track.id) observing[static_cast<int>(part.part)].insert(part.view);
    for (int k = 0; k < kPartKinds; ++k) {
      seen[k] += observing[k].empty() ? 0 : 1;
      views[k] += observing[k].size();
    }
  }
  std::array<PartRate, kPartKinds> rates;
  const double frames = static_cast<double>(track.frame_index.size());
  for (int k = 0; k < kPartKinds; ++k) rates[k] = {seen[k] / frames, views[k] / frames};
  return rates;
}

std::array<PartRate, kPartKinds> PoolPartRates(const std::vector<std::array<PartRate, kPartKinds>>& rates,
                                               const std::vector<std::size_t>& frames) {
  std::array<PartRate, kPartKinds> pooled{};
  std::size_t total = 0;
  for (std::size_t t = 0; t < rates.size(); ++t) {
    total += frames[t];
    for (int k = 0; k < kPartKinds; ++k) {
      pooled[k].rate += rates[t][k].rate * frames[t];
      pooled[k].mean_views += rates[t][k].mean_views * frames[t];
    }
  }
  if (total == 0) return Unknown();
  for (PartRate& p : pooled) p = {p.rate / total, p.mean_views / total};
  return pooled;
}

}  // namespace tcap::quality
