#pragma once
// A small well-formedness checker for the HTML the report writes: every element opened is
// closed in order (void elements and "/>" excepted), attribute values are quoted, script and
// style bodies are raw text, and every '&' in text starts a character reference.
// Returns "" when the document is fine, otherwise the first problem with its byte offset.

#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace sumonav::test {

inline std::string check_html(const std::string& doc) {
  static const std::set<std::string> kVoid = {"meta", "br", "hr", "img", "input", "link", "wbr"};
  std::vector<std::string> open;
  const auto at = [](std::size_t pos) { return " at byte " + std::to_string(pos); };
  const auto check_entity = [&](std::size_t amp, std::size_t end) -> std::string {
    std::size_t i = amp + 1;
    if (i < end && doc[i] == '#') ++i;
    const std::size_t start = i;
    while (i < end && std::isalnum(static_cast<unsigned char>(doc[i]))) ++i;
    if (i == start || i >= end || doc[i] != ';') return "bare '&'" + at(amp);
    return "";
  };
  std::size_t i = 0;
  while (i < doc.size()) {
    if (doc[i] == '&') {
      const std::string e = check_entity(i, doc.size());
      if (!e.empty()) return e;
      ++i;
      continue;
    }
    if (doc[i] != '<') {
      ++i;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      const std::size_t end = doc.find("-->", i);
      if (end == std::string::npos) return "unclosed comment" + at(i);
      i = end + 3;
      continue;
    }
    if (doc.compare(i, 2, "<!") == 0) {
      i = doc.find('>', i);
      if (i == std::string::npos) return "unclosed declaration";
      ++i;
      continue;
    }
    const bool closing = i + 1 < doc.size() && doc[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < doc.size() && (std::isalnum(static_cast<unsigned char>(doc[j])) || doc[j] == '-')) ++j;
    std::string name = doc.substr(name_start, j - name_start);
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    if (name.empty()) return "'<' that starts no tag" + at(i);
    // Attributes: name, or name="value" / name='value'; a raw '<' or an unquoted value is an error.
    bool self_closing = false;
    while (true) {
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size()) return "unterminated tag <" + name + at(i);
      if (doc[j] == '>') break;
      if (doc.compare(j, 2, "/>") == 0) {
        self_closing = true;
        ++j;
        break;
      }
      if (closing) return "attribute in closing tag </" + name + at(j);
      const std::size_t attr = j;
      while (j < doc.size() && !std::isspace(static_cast<unsigned char>(doc[j])) && doc[j] != '=' && doc[j] != '>' &&
             doc[j] != '/') {
        if (doc[j] == '<' || doc[j] == '"' || doc[j] == '\'') return "bad attribute name" + at(j);
        ++j;
      }
      if (j == attr) return "bad attribute" + at(j);
      if (j < doc.size() && doc[j] == '=') {
        ++j;
        if (j >= doc.size() || (doc[j] != '"' && doc[j] != '\'')) return "unquoted attribute value" + at(j);
        const char q = doc[j];
        const std::size_t end = doc.find(q, j + 1);
        if (end == std::string::npos) return "unterminated attribute value" + at(j);
        for (std::size_t k = j + 1; k < end; ++k) {
          if (doc[k] == '<') return "raw '<' in attribute value" + at(k);
          if (doc[k] == '&') {
            const std::string e = check_entity(k, end + 1);
            if (!e.empty()) return e;
          }
        }
        j = end + 1;
      }
    }
    const std::size_t after = j + 1;
    if (closing) {
      if (open.empty() || open.back() != name) {
        return "</" + name + "> closes " + (open.empty() ? std::string("nothing") : "<" + open.back() + ">") + at(i);
      }
      open.pop_back();
      i = after;
      continue;
    }
    if (self_closing || kVoid.count(name) > 0) {
      i = after;
      continue;
    }
    if (name == "script" || name == "style") {
      const std::size_t end = doc.find("</" + name + ">", after);
      if (end == std::string::npos) return "unclosed <" + name + ">" + at(i);
      i = end + name.size() + 3;
      continue;
    }
    open.push_back(name);
    i = after;
  }
  if (!open.empty()) return "unclosed <" + open.back() + "> (" + std::to_string(open.size()) + " open)";
  return "";
}

}  // namespace sumonav::test
