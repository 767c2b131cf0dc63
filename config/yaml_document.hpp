#pragma once
// Parsing exactly one YAML document, around a defect of the yaml-cpp that Debian 12 ships
// (0.7.0): YAML::LoadAll loops for ever, allocating until the machine runs out of memory, on
// a stream whose first node cannot start where it stands (a stray ',' before anything else:
// jbeder/yaml-cpp issue 1040, fixed upstream by pull request 1319). Its parser then reports
// the same empty document again and again without consuming a token. So the documents are
// counted with the parser's event interface, looking at four at most and stopping at one
// that starts where the last one did, and the one document is built by YAML::Load, which
// parses one. Found by the config loader's fuzz target (tests/fuzz/config_loader_fuzz.cpp).

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "config/config_error.hpp"
#include "core/util/result.hpp"

namespace hoop::config {

// The document (a null node for an empty stream), or the error: a YAML syntax error at its
// place, more than one document, or a node that cannot start where it stands.
Result<YAML::Node, ConfigError> parse_one_document(std::string_view yaml, const std::string& name);

}  // namespace hoop::config
