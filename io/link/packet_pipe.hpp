#pragma once
// What carries CRTP packets between the daemon and the vehicle: the seam between the link's
// protocol logic (io/link/crtp_link: setpoints, thrust lock, battery, supervision), which is
// the same for every carrier, and the carriers themselves (Crazyradio over USB, UDP datagrams,
// CAN frames). A pipe is used by one thread, the daemon's radio thread; send() and receive()
// must not allocate.

#include <cmath>
#include <optional>
#include <string_view>

#include "io/wire/crtp_packet.hpp"

namespace hoop::io {

struct PipeSend {
  bool sent = false;   // handed to the carrier (the USB transfer completed, the socket took it)
  bool acked = false;  // the vehicle acknowledged it (Crazyradio); carriers without acks: false
  int retries = 0;     // radio retransmissions before the ack (or before giving up)
  // The downlink packet that came back with the ack (Crazyradio only; UDP and CAN packets from
  // the vehicle arrive through receive()).
  std::optional<wire::CrtpPacket> reply;
  // The last signal strength the carrier knows of (dBm; the Crazyradio reads it from the
  // Crazyflie's empty acks); NaN when it reports none.
  float rssi_dbm = NAN;
  // Why the carrier failed (device unplugged, interface down); a static string, empty when
  // sent. A failed carrier keeps failing until reopened.
  std::string_view error;
};

class PacketPipe {
 public:
  virtual ~PacketPipe() = default;
  // True for carriers whose send() reports the vehicle's acknowledgement (the Crazyradio);
  // for the others the link is alive while packets keep arriving through receive().
  virtual bool acknowledges() const = 0;
  // One packet out. On an acknowledging carrier this waits for the ack (a few ms at most).
  virtual PipeSend send(const wire::CrtpPacket& packet) = 0;
  // A packet the vehicle sent on its own, if one is waiting; never blocks.
  virtual std::optional<wire::CrtpPacket> receive() = 0;
};

}  // namespace hoop::io
