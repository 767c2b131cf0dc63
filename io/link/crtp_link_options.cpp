// Parameter settings for the CRTP link (io/link/crtp_link_options.hpp).

#include "io/link/crtp_link_options.hpp"

#include <string>

namespace hoop::io {

Result<CrtpParamSetting> CrtpParamSetting::make(std::string_view group, std::string_view name,
                                                wire::ParamType type, double value) {
  auto request = wire::encode_param_set_by_name(group, name, type, value);
  if (!request) return request.error();
  CrtpParamSetting s;
  s.request_ = *request;
  s.group_ = wire::CrtpText::from(group);
  s.name_ = wire::CrtpText::from(name);
  s.type_ = type;
  s.value_ = value;
  return s;
}

Result<CrtpParamSetting> CrtpParamSetting::make(std::string_view dotted_name, wire::ParamType type,
                                                double value) {
  const auto dot = dotted_name.find('.');
  if (dot == std::string_view::npos || dotted_name.find('.', dot + 1) != std::string_view::npos) {
    return Error{"parameter '" + std::string(dotted_name) + "' is not group.name"};
  }
  return make(dotted_name.substr(0, dot), dotted_name.substr(dot + 1), type, value);
}

}  // namespace hoop::io
