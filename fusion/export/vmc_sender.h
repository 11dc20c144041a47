#pragma once
/// @file Live VMC streaming (OSC over UDP, through liblo): one OSC bundle per frame and
/// person, as VSeeFace, VirtualMotionCapture and Unity's EVMC4U receiver take it:
///   /VMC/Ext/OK 1, /VMC/Ext/T <seconds>, /VMC/Ext/Root/Pos "root" (identity),
///   /VMC/Ext/Bone/Pos <name> px py pz qx qy qz qw for each of the 52 bones,
///   /VMC/Ext/Blend/Val <name> <value> for each blend, /VMC/Ext/Blend/Apply.
/// VMC carries one avatar per stream, so people go to consecutive ports: the first person
/// seen to the base port, the next to base + 1, and so on up to max_people; a person keeps
/// their port for the run (a receiver per port drives one avatar).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "fusion/export/vmc_frame.h"
#include "fusion/output/smpl_writer.h"

namespace tcap::exporter {

/// Where and how to stream.
struct VmcOptions {
  std::string host = "127.0.0.1";
  int port = 39539;    ///< the first person's port (39539: VMC's usual receiver port)
  int max_people = 4;  ///< people streamed at once (ports port .. port + max_people - 1)
  /// @throws std::invalid_argument naming the field.
  void Validate() const;
};

/// Parses "HOST:PORT" (e.g. "127.0.0.1:39539") into options with the default max_people.
/// @throws std::invalid_argument quoting the text and the expected form.
VmcOptions ParseVmcAddress(const std::string& text);

/// Sends VMC bundles. Not thread-safe: one thread sends.
class VmcSender {
 public:
  /// @throws std::invalid_argument for invalid options or a host liblo cannot use.
  explicit VmcSender(VmcOptions options);
  ~VmcSender();
  VmcSender(const VmcSender&) = delete;
  VmcSender& operator=(const VmcSender&) = delete;

  /// Sends every person's frame (MakeVmcFrame) at capture time `time_s`; people beyond
  /// max_people are skipped and counted. Returns the bundles sent; a failed send is counted
  /// in failures() (UDP: a receiver that is not there is not an error of the run).
  int Send(const BodyModel& model, const std::vector<FittedPerson>& people, double time_s);

  /// The port person `id` streams to, or -1 before they were first sent.
  int PortOf(int id) const;
  int64_t sent() const { return sent_; }
  int64_t skipped() const { return skipped_; }
  int64_t failures() const { return failures_; }

 private:
  struct Destination;
  /// The person's destination, taking the next free port for a new one; nullptr when full.
  Destination* DestinationOf(int id);

  VmcOptions options_;
  std::map<int, std::unique_ptr<Destination>> destinations_;
  int64_t sent_ = 0, skipped_ = 0, failures_ = 0;
};

}  // namespace tcap::exporter
