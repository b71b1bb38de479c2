#include "sumonav/maps/xml_scanner.hpp"

#include <charconv>

#include "sumonav/core/errors.hpp"

namespace sumonav::maps {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool ends_name(char c) { return is_space(c) || c == '/' || c == '>' || c == '=' || c == '<'; }

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

const XmlAttribute* XmlTag::find(std::string_view attribute) const {
  for (const XmlAttribute& a : attributes) {
    if (a.name == attribute) return &a;
  }
  return nullptr;
}

XmlScanner::XmlScanner(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

std::string XmlScanner::where(std::size_t line) const { return source_ + ":" + std::to_string(line); }

void XmlScanner::fail(std::size_t line, const std::string& message) const { throw DataError(where(line), message); }

void XmlScanner::advance_to(std::size_t pos) {
  for (; pos_ < pos && pos_ < text_.size(); ++pos_) {
    if (text_[pos_] == '\n') ++line_;
  }
}

void XmlScanner::skip_past(std::string_view terminator, const char* what) {
  const std::size_t start_line = line_;
  const std::size_t end = text_.find(terminator, pos_);
  if (end == std::string_view::npos) fail(start_line, std::string("unterminated ") + what);
  advance_to(end + terminator.size());
}

std::string XmlScanner::decode(std::string_view raw, std::size_t line) const {
  std::string out;
  out.reserve(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const char c = raw[k];
    if (c == '<') fail(line, "'<' inside an attribute value");
    if (c != '&') {
      out += c;
      continue;
    }
    const std::size_t semi = raw.find(';', k);
    if (semi == std::string_view::npos) fail(line, "unterminated entity in '" + std::string(raw) + "'");
    const std::string_view name = raw.substr(k + 1, semi - k - 1);
    if (name == "lt")
      out += '<';
    else if (name == "gt")
      out += '>';
    else if (name == "amp")
      out += '&';
    else if (name == "quot")
      out += '"';
    else if (name == "apos")
      out += '\'';
    else if (name.size() > 1 && name[0] == '#') {
      const bool hex = name[1] == 'x' || name[1] == 'X';
      const std::string_view digits = name.substr(hex ? 2 : 1);
      unsigned long cp = 0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty() || cp > 0x10FFFF) {
        fail(line, "bad character reference '&" + std::string(name) + ";'");
      }
      append_utf8(out, cp);
    } else {
      fail(line, "unknown entity '&" + std::string(name) + ";'");
    }
    k = semi;
  }
  return out;
}

bool XmlScanner::next(XmlTag& tag) {
  while (true) {
    const std::size_t lt = text_.find('<', pos_);
    if (lt == std::string_view::npos) {
      advance_to(text_.size());
      if (!open_.empty()) {
        fail(open_.back().second, "element <" + open_.back().first + "> is never closed");
      }
      return false;
    }
    advance_to(lt);
    const std::string_view rest = text_.substr(lt);
    if (rest.rfind("<!--", 0) == 0) {
      skip_past("-->", "comment");
      continue;
    }
    if (rest.rfind("<![CDATA[", 0) == 0) {
      skip_past("]]>", "CDATA section");
      continue;
    }
    if (rest.rfind("<?", 0) == 0) {
      skip_past("?>", "processing instruction");
      continue;
    }
    if (rest.rfind("<!", 0) == 0) {
      skip_past(">", "declaration");
      continue;
    }
    break;
  }

  tag = XmlTag{};
  tag.line = line_;
  std::size_t p = pos_ + 1;
  const auto at_end = [&] { return p >= text_.size(); };
  const auto unterminated = [&] { fail(tag.line, "unterminated tag <" + tag.name); };
  const bool closing = !at_end() && text_[p] == '/';
  if (closing) ++p;
  const std::size_t name_begin = p;
  while (!at_end() && !ends_name(text_[p])) ++p;
  tag.name = std::string(text_.substr(name_begin, p - name_begin));
  if (tag.name.empty()) fail(tag.line, "a '<' that does not start a tag");

  if (closing) {
    while (!at_end() && is_space(text_[p])) ++p;
    if (at_end() || text_[p] != '>') unterminated();
    advance_to(p + 1);
    if (open_.empty() || open_.back().first != tag.name) {
      fail(tag.line,
           "</" + tag.name + "> does not close " +
               (open_.empty() ? std::string("any open element")
                              : "<" + open_.back().first + "> of line " + std::to_string(open_.back().second)));
    }
    open_.pop_back();
    tag.kind = XmlTag::Kind::end;
    return true;
  }

  while (true) {
    const std::size_t ws = p;
    while (!at_end() && is_space(text_[p])) ++p;
    if (at_end()) unterminated();
    if (text_[p] == '>') {
      advance_to(p + 1);
      tag.kind = XmlTag::Kind::start;
      open_.emplace_back(tag.name, tag.line);
      return true;
    }
    if (text_[p] == '/') {
      if (p + 1 >= text_.size() || text_[p + 1] != '>') unterminated();
      advance_to(p + 2);
      tag.kind = XmlTag::Kind::empty;
      return true;
    }
    advance_to(p);  // keeps line_ at the attribute for its error messages
    if (p == ws) fail(line_, "attributes of <" + tag.name + "> must be separated by white space");
    const std::size_t attr_begin = p;
    while (!at_end() && !ends_name(text_[p])) ++p;
    XmlAttribute a;
    a.name = std::string(text_.substr(attr_begin, p - attr_begin));
    a.line = line_;
    if (a.name.empty()) fail(line_, "unexpected '" + std::string(1, text_[p]) + "' in <" + tag.name + ">");
    while (!at_end() && is_space(text_[p])) ++p;
    if (at_end() || text_[p] != '=') fail(a.line, "attribute " + a.name + " of <" + tag.name + "> has no value");
    ++p;
    while (!at_end() && is_space(text_[p])) ++p;
    if (at_end() || (text_[p] != '"' && text_[p] != '\'')) {
      fail(a.line, "value of attribute " + a.name + " of <" + tag.name + "> is not quoted");
    }
    const char quote = text_[p];
    const std::size_t value_end = text_.find(quote, p + 1);
    if (value_end == std::string_view::npos) fail(a.line, "value of attribute " + a.name + " is not closed");
    a.value = decode(text_.substr(p + 1, value_end - p - 1), a.line);
    p = value_end + 1;
    tag.attributes.push_back(std::move(a));
  }
}

}  // namespace sumonav::maps
