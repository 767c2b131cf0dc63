#include "io/mocap/mocap_factory.hpp"

#include <string>
#include <variant>

namespace hoop::io {

Result<std::unique_ptr<MocapSource>> open_mocap(const uri::MocapEndpoint& endpoint,
                                                const MocapBodies& /*bodies*/, TimeBase /*time*/) {
  if (std::holds_alternative<uri::SimEndpoint>(endpoint)) {
    return Error{"sim:// is the daemon's in-process world, not a source io opens"};
  }
  return Error{std::string(uri::scheme_name(endpoint)) + ":// sources are not built yet"};
}

}  // namespace hoop::io
