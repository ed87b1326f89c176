#include "wsd/core/xml_guard.h"

#include <cstring>

#include "wsd/core/errors.h"

namespace wsd {
namespace {
// The offset just past the first `terminator` at or after `from`, or text.size() when absent.
size_t Past(const std::string& text, size_t from, const char* terminator) {
  const size_t found = text.find(terminator, from);
  return found == std::string::npos ? text.size() : found + std::strlen(terminator);
}
}  // namespace

void CheckXmlDepth(const std::string& text, const std::string& path, size_t max_depth) {
  size_t depth = 0;
  for (size_t i = 0; i < text.size();) {
    if (text[i] != '<') {
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      i = Past(text, i + 4, "-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = Past(text, i + 9, "]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      i = Past(text, i + 2, "?>");
    } else if (text.compare(i, 2, "<!") == 0) {
      i = Past(text, i + 2, ">");
    } else if (text.compare(i, 2, "</") == 0) {
      if (depth > 0) --depth;
      i = Past(text, i + 2, ">");
    } else {  // a start tag: to its '>' outside quoted attribute values
      const size_t start = i;
      char quote = 0;
      for (++i; i < text.size(); ++i) {
        const char c = text[i];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool empty_element = i < text.size() && text[i - 1] == '/';
      if (i < text.size()) ++i;
      if (!empty_element && ++depth > max_depth)
        throw InputError(path, "byte " + std::to_string(start), "",
                         "XML elements nest deeper than " + std::to_string(max_depth) +
                             " levels (a URDF needs about 5); refusing to parse it");
    }
  }
}

}  // namespace wsd
