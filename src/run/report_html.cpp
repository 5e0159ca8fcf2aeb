// index.html of the validation report (report.hpp): one static page, CSS inline, no scripts.
#include <cctype>
#include <sstream>

#include "flotsam/run/report.hpp"

namespace flotsam {
namespace {

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1200px; padding: 0 1em;
       color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.ok { color: #176b2c; font-weight: bold; }
.failed { color: #b00020; font-weight: bold; }
.skipped, .waiting { color: #777; }
.message { white-space: pre-wrap; font-family: monospace; font-size: 0.9em; }
section.case { border-top: 2px solid #ddd; margin-top: 2em; }
figure { display: inline-block; margin: 0.5em 1em 0.5em 0; }
figure img { max-width: 560px; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #555; }
code { background: #f4f4f4; padding: 0 0.2em; }
)";

// The README's inline markup that matters for reading it: `code` and **bold**; everything else
// is escaped text. A marker without its closing twin stays as it is.
std::string inline_markdown(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '`') {
      const auto close = text.find('`', i + 1);
      if (close != std::string::npos) {
        out += "<code>" + html_escape(text.substr(i + 1, close - i - 1)) + "</code>";
        i = close + 1;
        continue;
      }
    }
    if (text.compare(i, 2, "**") == 0) {
      const auto close = text.find("**", i + 2);
      if (close != std::string::npos) {
        out += "<strong>" + inline_markdown(text.substr(i + 2, close - i - 2)) + "</strong>";
        i = close + 2;
        continue;
      }
    }
    out += html_escape(std::string(1, text[i]));
    ++i;
  }
  return out;
}

std::string anchor(const std::string& path) {
  std::string id = "case-";
  for (unsigned char c : path) id += std::isalnum(c) ? static_cast<char>(c) : '-';
  return id;
}

const char* status_class(CaseStatus status) {
  if (status == CaseStatus::ok) return "ok";
  if (is_failure(status)) return "failed";
  if (status == CaseStatus::no_validation) return "skipped";
  return "waiting";
}

bool is_number(const std::string& text) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

void header_table(std::ostringstream& o, const ReportHeader& h,
                  const std::vector<CaseEntry>& cases) {
  int finished = 0;
  for (const CaseEntry& c : cases)
    if (c.status != CaseStatus::pending && c.status != CaseStatus::running) ++finished;
  o << "<table>\n"
    << "<tr><th>flotsam</th><td>" << html_escape(h.version) << " (commit <code>"
    << html_escape(h.commit) << "</code>)</td></tr>\n"
    << "<tr><th>started</th><td>" << html_escape(h.started) << "</td></tr>\n"
    << "<tr><th>machine</th><td>" << html_escape(h.cpu) << ", " << h.logical_cores
    << " logical cores, " << h.threads << " threads used</td></tr>\n"
    << "<tr><th>command</th><td><code>" << html_escape(h.command) << "</code></td></tr>\n"
    << "<tr><th>progress</th><td>" << finished << " of " << cases.size()
    << " cases finished</td></tr>\n</table>\n";
}

void summary_table(std::ostringstream& o, const std::vector<CaseEntry>& cases,
                   const std::vector<CaseResults>& results) {
  o << "<h2>Summary</h2>\n<table>\n<tr><th>case</th><th>status</th><th>levels run</th>"
       "<th>best error per metric</th><th>wall time [s]</th></tr>\n";
  double total = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseEntry& c = cases[i];
    total += c.wall_s;
    o << "<tr><td><a href=\"#" << anchor(c.path) << "\">" << html_escape(c.path) << "</a></td>"
      << "<td class=\"" << status_class(c.status) << "\">" << status_text(c.status) << "</td>"
      << "<td class=\"num\">" << results[i].levels_run << "</td>"
      << "<td>" << html_escape(best_errors_text(results[i])) << "</td>"
      << "<td class=\"num\">" << short_number(c.wall_s) << "</td></tr>\n";
  }
  o << "<tr><th colspan=\"4\">total</th><td class=\"num\">" << short_number(total)
    << "</td></tr>\n</table>\n";
}

void validation_table(std::ostringstream& o, const CaseResults& r) {
  if (r.validation_header.empty()) return;
  o << "<table>\n<tr>";
  for (const std::string& h : r.validation_header) o << "<th>" << html_escape(h) << "</th>";
  o << "</tr>\n";
  for (const auto& row : r.validation_rows) {
    o << "<tr>";
    for (const std::string& cell : row)
      o << (is_number(cell) ? "<td class=\"num\">" : "<td>") << html_escape(cell) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
}

void figure(std::ostringstream& o, const std::string& path, const std::string& caption) {
  o << "<figure><a href=\"" << html_escape(url_path(path)) << "\"><img src=\""
    << html_escape(url_path(path)) << "\" alt=\"" << html_escape(caption)
    << "\" loading=\"lazy\"></a><figcaption>" << html_escape(caption) << "</figcaption></figure>\n";
}

void case_section(std::ostringstream& o, const CaseEntry& c, const CaseResults& r) {
  o << "<section class=\"case\" id=\"" << anchor(c.path) << "\">\n<h2>" << html_escape(c.path)
    << "</h2>\n";
  if (!c.scene_name.empty()) o << "<p>scene <code>" << html_escape(c.scene_name) << "</code></p>\n";
  if (!c.about.empty()) o << "<p>" << inline_markdown(c.about) << "</p>\n";
  o << "<p class=\"" << status_class(c.status) << "\">" << status_text(c.status) << "</p>\n";
  if (!c.message.empty() && c.status != CaseStatus::no_validation)
    o << "<p class=\"message\">" << html_escape(c.message) << "</p>\n";
  validation_table(o, r);
  if (!r.error_plot.empty()) figure(o, r.error_plot, "error against run time");
  for (const auto& [dx, plots] : r.run_plots) {
    if (plots.empty()) continue;
    o << "<h3>dx = " << html_escape(dx) << "</h3>\n<div>\n";
    for (const std::string& png : plots)
      figure(o, png, "dx = " + dx + ": " + png.substr(png.find_last_of('/') + 1));
    o << "</div>\n";
  }
  o << "</section>\n";
}

}  // namespace

std::string report_html(const ReportHeader& header, const std::vector<CaseEntry>& cases,
                        const std::vector<CaseResults>& results) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>flotsam validation report</title>\n<style>" << kStyle << "</style>\n</head>\n"
    << "<body>\n<h1>flotsam validation report</h1>\n";
  header_table(o, header, cases);
  summary_table(o, cases, results);
  for (std::size_t i = 0; i < cases.size(); ++i) case_section(o, cases[i], results[i]);
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace flotsam
