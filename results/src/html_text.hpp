#pragma once
// Text for report.html: escaping and locale-independent number formatting (the report must
// read the same whatever the process locale, and be byte-identical for the same results).

#include <cstddef>
#include <string>
#include <string_view>

namespace sumonav::results::html {

/// `text` with &, <, >, " and ' replaced by character references, safe in element content and
/// in double- or single-quoted attribute values.
std::string escape(std::string_view text);

/// `v` with exactly `decimals` decimals ("-0.0" printed as "0.0"); "nan"/"inf" for non-finite.
std::string fixed(double v, int decimals);

/// Like fixed() without trailing zeros or a trailing point ("120", "2.5").
std::string trimmed(double v, int decimals);

/// fixed(v, decimals), or an em dash for a value that does not exist (NaN).
std::string cell(double v, int decimals);

}  // namespace sumonav::results::html

namespace sumonav::results::html {

/// `text` reduced to characters safe in an id attribute and a CSS selector ([A-Za-z0-9_-]),
/// any other byte becoming '-'.
std::string id_token(std::string_view text);

/// `text` cut to at most `max_bytes` bytes on a UTF-8 character boundary, with an ellipsis
/// appended when something was cut.
std::string shorten(std::string_view text, std::size_t max_bytes);

/// A page script that reports in the page title whether every figure rendered ("report-ok",
/// or "report-error: ..." for an empty or sizeless figure or any script error): a headless
/// browser's --dump-dom then tells a test whether the page works. Used by report.html and
/// canyon.html.
extern const char* const kFigureCheckScript;

/// The style sheet of report.html, shared by the pages that look like it (the ablation's).
extern const char* const kReportStyle;

}  // namespace sumonav::results::html
