// A guard run on the text of every XML file before it reaches an XML parser (TinyXML under
// urdfdom recurses once per nesting level, so 50 000 nested elements overflow the stack).
#pragma once

#include <cstddef>
#include <string>

namespace wsd {

// The deepest element nesting an XML file wsd reads may have (docs/limits.md): a URDF nests
// robot/link/visual/geometry/mesh, 5 levels; 100 leaves room for any real file.
constexpr size_t kMaxXmlDepth = 100;

// Scans `text` for element nesting (start tags, end tags, empty-element tags; comments, CDATA,
// processing instructions, declarations and quoted attribute values skipped) without building
// anything, in O(size) time and O(1) memory. An InputError naming `path` and the byte offset
// where the nesting first exceeds `max_depth`; well-formedness is left to the parser.
void CheckXmlDepth(const std::string& text, const std::string& path, size_t max_depth = kMaxXmlDepth);

}  // namespace wsd
