#include "fusion/export/vmc_sender.h"

#include <lo/lo.h>

#include <stdexcept>

#include "common/io/host_port.h"
namespace tcap::exporter {

struct VmcSender::Destination {
  lo_address address = nullptr;
  int port = 0;
  ~Destination() {
    if (address) lo_address_free(address);
  }
};

namespace {

/// A message of a string followed by floats.
lo_message NamedFloats(const std::string& name, std::initializer_list<double> values) {
  lo_message m = lo_message_new();
  lo_message_add_string(m, name.c_str());
  for (double v : values) lo_message_add_float(m, static_cast<float>(v));
  return m;
}

/// The whole frame as one bundle (sent immediately: VMC receivers apply on arrival).
lo_bundle Bundle(const VmcFrame& frame, double time_s) {
  lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
  lo_message ok = lo_message_new();
  lo_message_add_int32(ok, 1);
  lo_bundle_add_message(bundle, "/VMC/Ext/OK", ok);
  lo_message t = lo_message_new();
  lo_message_add_float(t, static_cast<float>(time_s));
  lo_bundle_add_message(bundle, "/VMC/Ext/T", t);
  lo_bundle_add_message(bundle, "/VMC/Ext/Root/Pos", NamedFloats("root", {0, 0, 0, 0, 0, 0, 1}));
  for (const VmcBone& b : frame.bones) {
    const Eigen::Vector3d& p = b.position;
    const Eigen::Quaterniond& q = b.rotation;
    lo_bundle_add_message(bundle, "/VMC/Ext/Bone/Pos",
                          NamedFloats(b.name, {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}));
  }
  for (const auto& [name, value] : frame.blends)
    lo_bundle_add_message(bundle, "/VMC/Ext/Blend/Val", NamedFloats(name, {value}));
  lo_bundle_add_message(bundle, "/VMC/Ext/Blend/Apply", lo_message_new());
  return bundle;
}

}  // namespace

void VmcOptions::Validate() const {
  if (host.empty()) throw std::invalid_argument("VmcOptions: host must not be empty");
  if (port < 1 || port > 65535) throw std::invalid_argument("VmcOptions: port must be in 1..65535");
  if (max_people < 1 || port + max_people - 1 > 65535)
    throw std::invalid_argument("VmcOptions: max_people must be >= 1 and its ports <= 65535");
}

VmcOptions ParseVmcAddress(const std::string& text) {
  const std::optional<HostPort> parsed = ParseHostPort(text);
  if (!parsed || parsed->host.empty())
    throw std::invalid_argument("VMC address \"" + text + "\": expected HOST:PORT, e.g. 127.0.0.1:39539");
  VmcOptions options;
  options.host = parsed->host;
  options.port = parsed->port;
  options.Validate();
  return options;
}

VmcSender::VmcSender(VmcOptions options) : options_(std::move(options)) { options_.Validate(); }

VmcSender::~VmcSender() = default;

VmcSender::Destination* VmcSender::DestinationOf(int id) {
  if (const auto it = destinations_.find(id); it != destinations_.end()) return it->second.get();
  if (static_cast<int>(destinations_.size()) >= options_.max_people) return nullptr;
  auto d = std::make_unique<Destination>();
  d->port = options_.port + static_cast<int>(destinations_.size());
  d->address = lo_address_new(options_.host.c_str(), std::to_string(d->port).c_str());
  if (!d->address) throw std::invalid_argument("VMC host \"" + options_.host + "\" cannot be used");
  return destinations_.emplace(id, std::move(d)).first->second.get();
}

int VmcSender::Send(const BodyModel& model, const std::vector<FittedPerson>& people, double time_s) {
  int sent = 0;
  for (const FittedPerson& person : people) {
    Destination* d = DestinationOf(person.id);
    if (!d) {
      ++skipped_;
      continue;
    }
    lo_bundle bundle = Bundle(MakeVmcFrame(model, person), time_s);
    if (lo_send_bundle(d->address, bundle) < 0) ++failures_;
    else ++sent;
    lo_bundle_free_recursive(bundle);
  }
  sent_ += sent;
  return sent;
}

int VmcSender::PortOf(int id) const {
  const auto it = destinations_.find(id);
  return it == destinations_.end() ? -1 : it->second->port;
}

}  // namespace tcap::exporter
