// report.md of the validation report (report.hpp): the tables of index.html in Markdown, the
// images as relative links.
#include <sstream>

#include "flotsam/run/report.hpp"

namespace flotsam {
namespace {

void table_row(std::ostringstream& o, const std::vector<std::string>& cells) {
  o << "|";
  for (const std::string& c : cells) o << " " << markdown_cell(c) << " |";
  o << "\n";
}

void table_rule(std::ostringstream& o, std::size_t columns) {
  o << "|";
  for (std::size_t i = 0; i < columns; ++i) o << "---|";
  o << "\n";
}

void image_link(std::ostringstream& o, const std::string& path, const std::string& caption) {
  o << "![" << markdown_cell(caption) << "](" << url_path(path) << ")\n";
}

}  // namespace

std::string report_markdown(const ReportHeader& h, const std::vector<CaseEntry>& cases,
                            const std::vector<CaseResults>& results) {
  std::ostringstream o;
  int finished = 0;
  double total = 0.0;
  for (const CaseEntry& c : cases) {
    if (c.status != CaseStatus::pending && c.status != CaseStatus::running) ++finished;
    total += c.wall_s;
  }
  o << "# flotsam validation report\n\n"
    << "- flotsam " << h.version << " (commit `" << h.commit << "`)\n"
    << "- started " << h.started << "\n"
    << "- machine: " << h.cpu << ", " << h.logical_cores << " logical cores, " << h.threads
    << " threads used\n"
    << "- command: `" << h.command << "`\n"
    << "- " << finished << " of " << cases.size() << " cases finished\n\n"
    << "## Summary\n\n";
  table_row(o, {"case", "status", "levels run", "best error per metric", "wall time [s]"});
  table_rule(o, 5);
  for (std::size_t i = 0; i < cases.size(); ++i)
    table_row(o,
              {cases[i].path, status_text(cases[i].status), std::to_string(results[i].levels_run),
               best_errors_text(results[i]), short_number(cases[i].wall_s)});
  table_row(o, {"total", "", "", "", short_number(total)});

  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseEntry& c = cases[i];
    const CaseResults& r = results[i];
    o << "\n## " << c.path << "\n\n";
    if (!c.scene_name.empty()) o << "scene `" << c.scene_name << "`\n\n";
    if (!c.about.empty()) o << c.about << "\n\n";
    o << "**" << status_text(c.status) << "**";
    if (!c.message.empty() && c.status != CaseStatus::no_validation)
      o << ": " << markdown_cell(c.message);
    o << "\n\n";
    if (!r.validation_header.empty()) {
      table_row(o, r.validation_header);
      table_rule(o, r.validation_header.size());
      for (const auto& row : r.validation_rows) table_row(o, row);
      o << "\n";
    }
    if (!r.error_plot.empty()) image_link(o, r.error_plot, "error against run time");
    for (const auto& [dx, plots] : r.run_plots)
      for (const std::string& png : plots)
        image_link(o, png, "dx = " + dx + ": " + png.substr(png.find_last_of('/') + 1));
  }
  return o.str();
}

}  // namespace flotsam
