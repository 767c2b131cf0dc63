#include "config/yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace hoop::config {

namespace {

// Sees only where each document starts.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark last = YAML::Mark::null_mark();
};

bool same_place(const YAML::Mark& a, const YAML::Mark& b) {
  return a.pos == b.pos && a.line == b.line && a.column == b.column;
}

ConfigError at(const std::string& name, const YAML::Mark& mark, std::string message) {
  return ConfigError{name, mark.is_null() ? 1 : mark.line + 1, mark.is_null() ? 1 : mark.column + 1,
                     "", std::move(message)};
}

}  // namespace

Result<YAML::Node, ConfigError> parse_one_document(std::string_view yaml, const std::string& name) {
  try {
    std::istringstream in{std::string(yaml)};
    YAML::Parser parser(in);
    DocumentStarts starts;
    // A document that starts where the last one did is the parser stuck on a token: in the
    // first document (","), after a good one ("- a\n,"), or after a document marker
    // ("a: 1\n---\n,", where the stuck token starts the third). A few documents tell a
    // second real one from a stuck parser; a stream of more real ones is refused either way.
    constexpr int kLook = 4;
    YAML::Mark marks[kLook];
    int documents = 0;
    while (documents < kLook && parser.HandleNextDocument(starts)) {
      marks[documents] = starts.last;
      if (documents > 0 && same_place(marks[documents], marks[documents - 1])) {
        return at(name, marks[documents], "YAML syntax error: no node can start here");
      }
      ++documents;
    }
    if (documents > 1) {
      return at(name, marks[1], "expected one YAML document, found a second one here");
    }
    return YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    return at(name, e.mark, "YAML syntax error: " + e.msg);
  }
}

}  // namespace hoop::config
