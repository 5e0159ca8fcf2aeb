// yaml-cpp 0.7 (Debian 12) never gets past a ',' outside [...] or {...}: YAML::LoadAll then
// makes empty documents at that same place until memory runs out (found by fuzz/scene_fuzz on
// the text ","). So the documents are first counted with yaml-cpp's event parser, which stops
// at the second document, or at one that starts where the one before it did, and only then is
// the first document loaded.
#include "flotsam/io/scene_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

#include "flotsam/core/errors.hpp"

namespace flotsam::scene_yaml {
namespace {

// Where each document starts; nothing else of the events is needed.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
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
};

[[noreturn]] void syntax_error(const std::string& file, const YAML::Mark& mark,
                               const std::string& what) {
  throw InputError(SourceLocation{file, mark.line + 1, mark.column + 1, ""},
                   "YAML syntax error: " + what +
                       "; check the indentation, colons and brackets on or just before this line");
}

}  // namespace

YAML::Node load_scene_document(const std::string& text, const std::string& file) {
  DocumentStarts documents;
  YAML::Node document;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (documents.starts.size() < 2 && parser.HandleNextDocument(documents)) {
    }
    const std::vector<YAML::Mark>& at = documents.starts;
    if (at.size() == 2 && at[1].pos == at[0].pos)
      syntax_error(file, at[0],
                   "the parser cannot read past this point (a ',' outside [...] or "
                   "{...}?)");
    if (at.size() == 2)
      throw InputError(SourceLocation{file, at[1].line + 1, 0, ""},
                       "a scene is one YAML document; remove the '---' that starts a second one");
    document = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    syntax_error(file, e.mark, e.msg);
  }
  if (!document.IsDefined() || document.IsNull())
    throw InputError(SourceLocation{file, 0, 0, ""},
                     "the scene is empty; it needs at least dimensions, fluid, resolution, time "
                     "and fluid_blocks");
  if (!document.IsMap())
    throw InputError(SourceLocation{file, document.Mark().line + 1, 0, ""},
                     "the top level of a scene must be a mapping of keys (dimensions: 3, ...), "
                     "not a list or a single value");
  return document;
}

}  // namespace flotsam::scene_yaml
