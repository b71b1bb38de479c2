#include "sumonav/sim/route_validation.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sim {
namespace {

bool xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The number std::stod (what SUMO's StringUtils::toDouble calls) makes of `value`, blanks on
// either side allowed; nullopt when it is no number at all. Out of range reads as infinity.
std::optional<double> as_number(const std::string& value) {
  std::size_t b = 0;
  std::size_t e = value.size();
  while (b < e && xml_space(value[b])) ++b;
  while (e > b && xml_space(value[e - 1])) --e;
  if (b == e) return std::nullopt;
  const std::string core = value.substr(b, e - b);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(core.c_str(), &end);
  if (end != core.c_str() + core.size()) return std::nullopt;
  if (errno == ERANGE && std::fabs(v) > 1.0) return HUGE_VAL;
  return v;
}

void append_utf8(std::string& out, unsigned long code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// An attribute value as the XML parser hands it over: literal blanks normalized to spaces,
// character references and the five predefined entities replaced. An unknown reference is
// kept as written (the parser refuses the file itself).
std::string decoded(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c != '&') {
      out += xml_space(c) ? ' ' : c;
      continue;
    }
    const std::size_t semi = raw.find(';', i);
    if (semi == std::string::npos) {
      out += c;
      continue;
    }
    const std::string ref = raw.substr(i + 1, semi - i - 1);
    std::optional<unsigned long> code;
    if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const char* first = ref.data() + (hex ? 2 : 1);
      const char* last = ref.data() + ref.size();
      unsigned long n = 0;
      const auto [ptr, ec] = std::from_chars(first, last, n, hex ? 16 : 10);
      if (ec == std::errc() && ptr == last && first != last && n <= 0x10FFFF) code = n;
    } else if (ref == "amp") {
      code = '&';
    } else if (ref == "lt") {
      code = '<';
    } else if (ref == "gt") {
      code = '>';
    } else if (ref == "quot") {
      code = '"';
    } else if (ref == "apos") {
      code = '\'';
    }
    if (!code) {
      out += c;
      continue;
    }
    append_utf8(out, *code);
    i = semi;
  }
  return out;
}

// Reads the elements of one XML file in order, each with its attributes and the line on which
// every attribute starts.
class XmlScanner {
 public:
  struct Attribute {
    std::string name;
    std::string value;  // decoded
    int line = 0;
  };
  struct Element {
    std::string name;
    int line = 0;
    std::vector<Attribute> attributes;
  };

  XmlScanner(std::string text, std::string path) : text_(std::move(text)), path_(std::move(path)) {}

  // The next start tag; false at the end of the file.
  bool next(Element& e) {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string::npos) return false;
      advance_to(lt);
      if (starts_with("<!--")) {
        skip_past("-->", "comment");
      } else if (starts_with("<![CDATA[")) {
        skip_past("]]>", "CDATA section");
      } else if (starts_with("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts_with("<!")) {
        skip_declaration();
      } else if (starts_with("</")) {
        skip_past(">", "end tag");
      } else {
        read_start_tag(e);
        return true;
      }
    }
  }

 private:
  bool starts_with(const char* s) const { return text_.compare(pos_, std::char_traits<char>::length(s), s) == 0; }

  void advance_to(std::size_t to) {
    for (; pos_ < to; ++pos_) {
      if (text_[pos_] == '\n') ++line_;
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw DataError(path_ + ":" + std::to_string(line), what);
  }

  void skip_past(const char* end, const char* what) {
    const int start = line_;
    const std::size_t at = text_.find(end, pos_);
    if (at == std::string::npos) fail(start, std::string("unterminated ") + what);
    advance_to(at + std::char_traits<char>::length(end));
  }

  // <!DOCTYPE ...>: an internal subset could declare entities that SUMO's parser expands into
  // values this screen never sees.
  void skip_declaration() {
    const int start = line_;
    const std::size_t gt = text_.find('>', pos_);
    if (gt == std::string::npos) fail(start, "unterminated declaration");
    if (text_.find('[', pos_) < gt) {
      fail(start, "a document type with its own declarations (entities) is not accepted in SUMO input files");
    }
    advance_to(gt + 1);
  }

  void skip_blanks() {
    while (pos_ < text_.size() && xml_space(text_[pos_])) advance_to(pos_ + 1);
  }

  std::string read_name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !xml_space(text_[pos_]) && text_[pos_] != '=' && text_[pos_] != '>' &&
           text_[pos_] != '/' && text_[pos_] != '<') {
      ++pos_;
    }
    return text_.substr(start, pos_ - start);
  }

  void read_start_tag(Element& e) {
    e = Element{};
    e.line = line_;
    ++pos_;
    e.name = read_name();
    for (;;) {
      skip_blanks();
      if (pos_ >= text_.size()) fail(e.line, "unterminated <" + e.name + "> tag");
      const char c = text_[pos_];
      if (c == '>') {
        ++pos_;
        return;
      }
      if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '>') {
        pos_ += 2;
        return;
      }
      Attribute a;
      a.line = line_;
      a.name = read_name();
      if (a.name.empty()) fail(line_, "unexpected '" + std::string(1, c) + "' in the <" + e.name + "> tag");
      skip_blanks();
      if (pos_ >= text_.size() || text_[pos_] != '=') {
        fail(a.line, "attribute '" + a.name + "' of <" + e.name + "> has no value");
      }
      advance_to(pos_ + 1);
      skip_blanks();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
        fail(a.line, "the value of attribute '" + a.name + "' of <" + e.name + "> is not quoted");
      }
      const char quote = text_[pos_];
      const std::size_t close = text_.find(quote, pos_ + 1);
      if (close == std::string::npos) fail(a.line, "unterminated value of attribute '" + a.name + "'");
      a.value = decoded(text_.substr(pos_ + 1, close - pos_ - 1));
      advance_to(close + 1);
      e.attributes.push_back(std::move(a));
    }
  }

  std::string text_;
  std::string path_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

const XmlScanner::Attribute* find_attribute(const XmlScanner::Element& e, const char* name) {
  for (const XmlScanner::Attribute& a : e.attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::vector<std::string> files_of_sumocfg(const std::string& sumocfg_path, const char* option) {
  const std::string text = read_file(sumocfg_path);
  const auto value = maps::xml_attribute(text, option, "value");
  std::vector<std::string> out;
  if (!value) return out;
  std::size_t start = 0;
  while (start <= value->size()) {
    const std::size_t comma = value->find(',', start);
    std::string item = value->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) {
      const std::filesystem::path p(item);
      out.push_back(p.is_absolute()
                        ? p.string()
                        : (std::filesystem::path(sumocfg_path).parent_path() / p).lexically_normal().string());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

void validate_route_file(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw DataError(path, "is a directory, not a SUMO route or additional file");
  std::string text;
  try {
    text = read_file(path);
  } catch (const Error&) {
    throw DataError(path, "cannot open route file (does it exist and is it readable?)");
  }
  XmlScanner scanner(std::move(text), path);
  XmlScanner::Element e;
  double last_depart = -1e300;
  std::string last_id;
  while (scanner.next(e)) {
    for (const XmlScanner::Attribute& a : e.attributes) {
      const std::optional<double> v = as_number(a.value);
      if (v && !std::isfinite(*v)) {
        throw DataError(path + ":" + std::to_string(a.line),
                        "attribute '" + a.name + "' of <" + e.name + "> is '" + a.value +
                            "', not a finite number (libsumo aborts its host process on such values)");
      }
    }
    const bool flow = e.name == "flow" || e.name == "personFlow" || e.name == "containerFlow";
    if (!(flow || e.name == "vehicle" || e.name == "trip" || e.name == "person" || e.name == "container")) continue;
    const XmlScanner::Attribute* depart = find_attribute(e, flow ? "begin" : "depart");
    if (depart == nullptr) continue;
    const std::optional<double> t = as_number(depart->value);
    if (!t) continue;  // "triggered", ...
    const XmlScanner::Attribute* id = find_attribute(e, "id");
    const std::string name = id != nullptr ? id->value : "?";
    if (*t < last_depart) {
      throw DataError(path + ":" + std::to_string(depart->line),
                      e.name + " '" + name + "' departs at " + depart->value + " s, before '" + last_id +
                          "' listed above it: SUMO needs route files "
                          "sorted by departure time and would drop it with only a warning");
    }
    last_depart = *t;
    last_id = name;
  }
}

std::vector<std::string> route_files_of_sumocfg(const std::string& sumocfg_path) {
  return files_of_sumocfg(sumocfg_path, "route-files");
}

std::vector<std::string> additional_files_of_sumocfg(const std::string& sumocfg_path) {
  return files_of_sumocfg(sumocfg_path, "additional-files");
}

}  // namespace sumonav::sim
