// Strict reading of a scenario's YAML (yaml_document.hpp).

#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::scenarios::detail {
namespace {

// Node counts saturate just above the bound: an alias chain's expansion overflows any integer.
long long plus(long long a, long long b) { return std::min(a + b, kMaxYamlNodes + 1); }

std::string at(const std::string& path, const YAML::Mark& m) {
  return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Walks the parser's events: counts the nodes aliases expand to and checks every mapping's keys.
class Screen final : public YAML::EventHandler {
 public:
  explicit Screen(std::string path) : path_(std::move(path)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) problem(mark, "a scenario is one YAML document, this is a second");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, "~", true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = sizes_.find(anchor);
    const long long n = it == sizes_.end() ? 1 : it->second;
    key_check(mark, nullptr, "an alias");
    add(mark, n);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, value, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 public:
  /// The first problem found, after the parser has read the whole text (its own syntax errors
  /// come first: a truncated file is reported as such, not by what its events looked like).
  void throw_problem() const {
    if (!problem_.empty()) throw ConfigError(problem_where_, problem_);
  }

 private:
  void problem(const YAML::Mark& mark, const std::string& message) {
    if (!problem_.empty()) return;
    problem_where_ = at(path_, mark);
    problem_ = message;
  }

  struct Open {
    bool map = false;
    YAML::anchor_t anchor = 0;
    long long nodes = 1;
    bool next_is_key = true;
    std::map<std::string, YAML::Mark> keys;
  };

  // A map's key position must hold a plain scalar; `value` null: not a scalar.
  void key_check(const YAML::Mark& mark, const std::string* value, const char* what) {
    if (stack_.empty() || !stack_.back().map) return;
    Open& m = stack_.back();
    const bool is_key = m.next_is_key;
    m.next_is_key = !m.next_is_key;
    if (!is_key) return;
    if (value == nullptr) {
      problem(mark, std::string("a key must be a plain name, not ") + what);
      return;
    }
    const auto [it, fresh] = m.keys.emplace(*value, mark);
    if (!fresh) {
      problem(mark, "duplicate key '" + *value + "' (first at line " + std::to_string(it->second.line + 1) +
                        ", column " + std::to_string(it->second.column + 1) + "): YAML keeps only one");
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value, bool null) {
    if (null) {
      key_check(mark, nullptr, "an empty value");
    } else {
      key_check(mark, &value, "");
    }
    if (anchor != 0) sizes_[anchor] = 1;
    add(mark, 1);
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    key_check(mark, nullptr, map ? "a mapping" : "a list");
    if (stack_.size() >= 64) problem(mark, "nested more than 64 levels deep");
    Open o;
    o.map = map;
    o.anchor = anchor;
    stack_.push_back(std::move(o));
    count(mark, 1);
  }
  void close() {
    Open o = std::move(stack_.back());
    stack_.pop_back();
    if (o.anchor != 0) sizes_[o.anchor] = o.nodes;
    if (!stack_.empty()) stack_.back().nodes = plus(stack_.back().nodes, o.nodes);
  }
  void add(const YAML::Mark& mark, long long n) {
    if (!stack_.empty()) stack_.back().nodes = plus(stack_.back().nodes, n);
    count(mark, n);
  }
  void count(const YAML::Mark& mark, long long n) {
    total_ = plus(total_, n);
    if (total_ > kMaxYamlNodes) {
      problem(mark, "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                        " nodes (aliases of aliases?); a scenario is far smaller");
    }
  }

  std::string path_;
  std::string problem_where_;
  std::string problem_;
  int documents_ = 0;
  long long total_ = 0;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, long long> sizes_;
};

}  // namespace

YAML::Node load_strict_yaml(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw ConfigError(path, "is a folder, not a scenario file");
  std::string text;
  try {
    text = read_file(path);
  } catch (const Error&) {
    throw ConfigError(path, "cannot read the scenario file (does it exist, and is it a file?)");
  }
  if (text.size() > kMaxYamlBytes) {
    throw ConfigError(path, "is " + std::to_string(text.size()) + " bytes; a scenario is at most " +
                                std::to_string(kMaxYamlBytes) + " bytes");
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < nul; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    throw ConfigError(path + ":" + std::to_string(line) + ":" + std::to_string(nul - line_start + 1),
                      "a NUL byte: a scenario is text");
  }
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    Screen screen(path);
    while (parser.HandleNextDocument(screen)) {
    }
    screen.throw_problem();
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(at(path, e.mark), "not valid YAML: " + e.msg);
  }
}

}  // namespace sumonav::scenarios::detail
