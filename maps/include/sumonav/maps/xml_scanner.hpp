#pragma once
// A small, strict XML tag scanner for SUMO's data files (networks, polygons, routes,
// additionals): it yields start, end and empty-element tags with their attributes (character
// and the five predefined entity references decoded) and the line of each, skips comments,
// processing instructions, DOCTYPE and CDATA, checks that tags nest, and throws DataError
// "source:line" on anything malformed (an unknown entity too: DTD entities are not expanded).
// Character data is ignored; no namespaces. That is all SUMO writes.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sumonav::maps {

struct XmlAttribute {
  std::string name;
  std::string value;
  std::size_t line = 0;
};

struct XmlTag {
  enum class Kind { start, end, empty };
  Kind kind = Kind::start;
  std::string name;
  std::size_t line = 0;  ///< line of the '<' (1-based)
  std::vector<XmlAttribute> attributes;

  /// The attribute named `name`, or nullptr.
  const XmlAttribute* find(std::string_view attribute) const;
};

class XmlScanner {
 public:
  /// `text` must outlive the scanner; `source` names it in errors.
  XmlScanner(std::string_view text, std::string source);
  /// The next tag, false at the end of the text. Throws DataError at the first malformation
  /// (including, at the end, an element left open).
  bool next(XmlTag& tag);
  const std::string& source() const noexcept { return source_; }
  /// "source:line".
  std::string where(std::size_t line) const;

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const;
  void advance_to(std::size_t pos);
  void skip_past(std::string_view terminator, const char* what);
  std::string decode(std::string_view raw, std::size_t line) const;

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::vector<std::pair<std::string, std::size_t>> open_;  // element names and their lines
};

}  // namespace sumonav::maps
