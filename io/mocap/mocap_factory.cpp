#include "io/mocap/mocap_factory.hpp"

#include <variant>

#include "io/dds/dds_pose_source.hpp"
#include "io/mocap/natnet_source.hpp"

namespace hoop::io {

Result<std::unique_ptr<MocapSource>> open_mocap(const uri::MocapEndpoint& endpoint,
                                                const MocapBodies& bodies, TimeBase time,
                                                MocapLog log) {
  if (const auto* natnet = std::get_if<uri::NatnetEndpoint>(&endpoint)) {
    NatnetOptions options;
    options.command_port = natnet->command_port;
    if (log) {
      options.log = [log](NatnetLogLevel level, std::string_view text) {
        log(level == NatnetLogLevel::kWarning, text);
      };
    }
    auto source =
        open_natnet_source(*natnet, NatnetBodies{bodies.quad, bodies.hoop}, time, options);
    if (!source) return source.error();
    return std::unique_ptr<MocapSource>(std::move(source).value());
  }
  if (const auto* dds = std::get_if<uri::DdsEndpoint>(&endpoint)) {
    auto source = DdsPoseSource::open(*dds, bodies.quad, bodies.hoop, time);
    if (!source) return source.error();
    return std::unique_ptr<MocapSource>(std::move(source).value());
  }
  return Error{"sim:// is the daemon's in-process world, not a source io opens"};
}

}  // namespace hoop::io
