#include "io/link/link_factory.hpp"

#include <string>
#include <variant>

namespace hoop::io {

Result<std::unique_ptr<RadioLink>> open_link(const uri::LinkEndpoint& endpoint,
                                             const LinkOptions& /*options*/) {
  if (std::holds_alternative<uri::SimEndpoint>(endpoint)) {
    return Error{"sim:// is the daemon's in-process world, not a link io opens"};
  }
  return Error{std::string(uri::scheme_name(endpoint)) + ":// links are not built yet"};
}

}  // namespace hoop::io
